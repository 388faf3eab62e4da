#include "drive/parport.h"

#include <linux/parport.h>
#include <linux/ppdev.h>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/ioctl.h>
#include <unistd.h>

namespace rrr::drive {

namespace {
// C0 (nStrobe), C1 (nAutoFd) and C3 (nSelectIn) are inverted between register and pin.
constexpr std::uint8_t kControlHardwareInvert = PARPORT_CONTROL_STROBE | PARPORT_CONTROL_AUTOFD |
                                                PARPORT_CONTROL_SELECT;
}  // namespace

std::optional<Pin> parsePin(const std::string& text) {
    std::string t = text;
    Pin pin;
    if (!t.empty() && t.front() == '!') {
        pin.invert = true;
        t.erase(0, 1);
    }
    if (t.size() != 2) return std::nullopt;
    const char port = static_cast<char>(t[0] & ~0x20);
    if (t[1] < '0' || t[1] > '9') return std::nullopt;
    pin.bit = t[1] - '0';
    if (port == 'D' && pin.bit <= 7) {
        pin.port = Pin::Port::Data;
    } else if (port == 'C' && pin.bit <= 3) {
        pin.port = Pin::Port::Control;
    } else {
        return std::nullopt;
    }
    return pin;
}

std::string pinName(const Pin& pin) {
    return std::string(pin.invert ? "!" : "") + (pin.port == Pin::Port::Data ? "D" : "C") +
           std::to_string(pin.bit);
}

std::string explainParportError(const std::string& device, int err, const char* step) {
    std::string why;
    switch (err) {
    case ENOENT:
    case ENODEV:
    case ENXIO:
        why = "no such device (is there a parallel port, and is the parport_pc/ppdev module loaded?)";
        break;
    case EACCES:
    case EPERM:
        why = "permission denied (add the user to the 'lp' group and log in again)";
        break;
    case EBUSY:
        why = "busy: another driver has it (e.g. the 'lp' printer driver: rmmod lp)";
        break;
    case ENOTTY:
    case EINVAL:
        why = "not a parallel port device";
        break;
    default:
        why = std::strerror(err);
        break;
    }
    return device + ": " + step + " failed: " + why;
}

PpdevOutput::~PpdevOutput() { close(); }

std::optional<std::string> PpdevOutput::open(const std::string& device) {
    close();
    const int fd = ::open(device.c_str(), O_RDWR | O_CLOEXEC);
    if (fd < 0) return explainParportError(device, errno, "open");
    // Exclusive access: no other parport client may toggle pins between our writes.
    if (::ioctl(fd, PPEXCL) != 0) {
        const int err = errno;
        ::close(fd);
        return explainParportError(device, err, "PPEXCL");
    }
    if (::ioctl(fd, PPCLAIM) != 0) {
        const int err = errno;
        ::close(fd);
        return explainParportError(device, err, "PPCLAIM");
    }
    m_fd = fd;
    m_claimed = true;
    m_device = device;
    m_failure.reset();
    return std::nullopt;
}

void PpdevOutput::close() {
    if (m_fd < 0) return;
    if (m_claimed) ::ioctl(m_fd, PPRELEASE);
    m_claimed = false;
    ::close(m_fd);
    m_fd = -1;
}

void PpdevOutput::writeData(std::uint8_t value) {
    if (m_fd < 0) return;
    unsigned char v = value;
    if (::ioctl(m_fd, PPWDATA, &v) != 0) noteFailure("PPWDATA");
}

void PpdevOutput::writeControl(std::uint8_t value) {
    if (m_fd < 0) return;
    unsigned char v = static_cast<unsigned char>((value & 0x0F) ^ kControlHardwareInvert);
    if (::ioctl(m_fd, PPWCONTROL, &v) != 0) noteFailure("PPWCONTROL");
}

void PpdevOutput::noteFailure(const char* step) {
    // The first failure says it: a port that went away fails every write after it.
    if (!m_failure) m_failure = explainParportError(m_device, errno, step);
}

namespace {
std::function<std::unique_ptr<ParportOutput>()>& outputFactory() {
    static std::function<std::unique_ptr<ParportOutput>()> factory;
    return factory;
}
}  // namespace

std::unique_ptr<ParportOutput> makePpdevOutput() {
    if (const auto& f = outputFactory()) return f();
    return std::make_unique<PpdevOutput>();
}

void setParportOutputFactory(std::function<std::unique_ptr<ParportOutput>()> factory) { outputFactory() = std::move(factory); }

}  // namespace rrr::drive

#pragma once
//! The PC parallel port: pin naming, the output-port interface and its Linux ppdev
//! implementation. No Qt here: the step generator thread writes through it.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace rrr::drive {

//! An output pin: data bits D0..D7 (pins 2..9) or control bits C0..C3 (pins 1, 14, 16, 17).
struct Pin {
    enum class Port : std::uint8_t { Data, Control } port = Port::Data;
    int bit = 0;
    bool invert = false;
    bool operator==(const Pin&) const = default;
};

//! Parses "D0".."D7", "C0".."C3", optionally prefixed with '!' (inverted).
std::optional<Pin> parsePin(const std::string& text);
std::string pinName(const Pin& pin);

//! Where the step generator writes the two output registers.
class ParportOutput {
public:
    virtual ~ParportOutput() = default;
    //! Opens and claims the port; returns an explanation on failure.
    virtual std::optional<std::string> open(const std::string& device) = 0;
    virtual void close() = 0;
    virtual bool isOpen() const = 0;
    //! Data register D0..D7, as levels on the pins.
    virtual void writeData(std::uint8_t value) = 0;
    //! Control register C0..C3 as levels on the pins (the hardware inversion of C0, C1
    //! and C3 is undone by the implementation).
    virtual void writeControl(std::uint8_t value) = 0;
    //! Why the port stopped taking writes (the device went away, a write failed), or
    //! nullopt while every write has gone out.
    virtual std::optional<std::string> failure() const { return std::nullopt; }
};

//! Linux ppdev (/dev/parportN): PPEXCL then PPCLAIM, PPWDATA / PPWCONTROL, release on close.
class PpdevOutput : public ParportOutput {
public:
    ~PpdevOutput() override;
    std::optional<std::string> open(const std::string& device) override;
    void close() override;
    bool isOpen() const override { return m_fd >= 0; }
    void writeData(std::uint8_t value) override;
    void writeControl(std::uint8_t value) override;
    std::optional<std::string> failure() const override { return m_failure; }

private:
    void noteFailure(const char* step);

    int m_fd = -1;
    bool m_claimed = false;
    std::string m_device;
    std::optional<std::string> m_failure;
};

//! Words for an errno from opening or claiming a parallel port.
std::string explainParportError(const std::string& device, int err, const char* step);

//! The port a ParportMachine opens when it is given none: ppdev, unless a factory was set.
std::unique_ptr<ParportOutput> makePpdevOutput();
//! Replaces the ppdev port for every ParportMachine made afterwards (tests and tools that
//! record or simulate the port, e.g. `rrr run --parport` against a recording port);
//! an empty factory restores ppdev.
void setParportOutputFactory(std::function<std::unique_ptr<ParportOutput>()> factory);

}  // namespace rrr::drive

#include "recording_output.h"

#include <algorithm>

namespace rrr::test {

std::optional<std::string> RecordingOutput::open(const std::string& device) {
    std::lock_guard lock(m_log->mutex);
    m_log->openedDevice = device;
    m_log->open = true;
    return std::nullopt;
}

void RecordingOutput::close() {
    std::lock_guard lock(m_log->mutex);
    m_log->open = false;
}

bool RecordingOutput::record(bool control, std::uint8_t value) {
    const std::int64_t t = m_clock->now_ns();
    std::lock_guard lock(m_log->mutex);
    if (m_log->failAfterWrites >= 0 && static_cast<long>(m_log->writes.size()) >= m_log->failAfterWrites) m_log->failed = true;
    if (m_log->failed) return false;
    m_log->writes.push_back({t, control, value});
    if (m_log->armOn && m_log->failAfterWrites < 0 && m_log->armOn(m_log->writes.back()))
        m_log->failAfterWrites = static_cast<long>(m_log->writes.size()) + m_log->armedWrites;
    return true;
}

void RecordingOutput::writeData(std::uint8_t value) { record(false, value); }

void RecordingOutput::writeControl(std::uint8_t value) { record(true, value); }

std::optional<std::string> RecordingOutput::failure() const {
    std::lock_guard lock(m_log->mutex);
    if (!m_log->failed) return std::nullopt;
    return m_log->openedDevice + ": PPWDATA failed: No such device (the port went away)";
}

namespace {

// Appended rather than "M" + ...: GCC 12 warns falsely (-Wrestrict) on that form.
std::string motorName(int i) {
    std::string s("M");
    s.append(std::to_string(i + 1));
    return s;
}

bool level(const drive::Pin& pin, std::uint8_t data, std::uint8_t control) {
    const std::uint8_t reg = pin.port == drive::Pin::Port::Data ? data : control;
    return (((reg >> pin.bit) & 1) != 0) != pin.invert;
}

}  // namespace

Decoded decodeStepDir(const std::vector<PortWrite>& writes, const drive::ParportConfig& config) {
    Decoded d;
    std::uint8_t data = 0;
    std::uint8_t control = 0;
    std::array<bool, 3> step{};
    std::array<bool, 3> dir{};
    std::array<std::int64_t, 3> rise{}, fall{}, dirChange{};
    std::array<bool, 3> hadFall{}, hadDir{};
    bool first = true;
    for (const PortWrite& w : writes) {
        (w.control ? control : data) = w.value;
        for (int i = 0; i < 3; ++i) {
            const bool s = level(config.step[i], data, control);
            const bool r = level(config.dir[i], data, control);
            const std::string m = motorName(i);
            if (first) {
                step[i] = s;
                dir[i] = r;
                continue;
            }
            if (r != dir[i]) {
                if (step[i]) d.violations.push_back(m + " direction changed while the step pin is high");
                if (hadFall[i] && w.t_ns - fall[i] < config.dirHold_ns)
                    d.violations.push_back(m + " direction hold " + std::to_string(w.t_ns - fall[i]) + " ns");
                dir[i] = r;
                dirChange[i] = w.t_ns;
                hadDir[i] = true;
            }
            if (s && !step[i]) {
                if (hadDir[i] && w.t_ns - dirChange[i] < config.dirSetup_ns)
                    d.violations.push_back(m + " direction setup " + std::to_string(w.t_ns - dirChange[i]) + " ns");
                if (hadFall[i] && w.t_ns - fall[i] < config.stepSpace_ns)
                    d.violations.push_back(m + " step space " + std::to_string(w.t_ns - fall[i]) + " ns");
                rise[i] = w.t_ns;
                d.steps[i] += dir[i] ? 1 : -1;
                d.stepTimes[i].push_back(w.t_ns);
                d.stepSigns[i].push_back(dir[i] ? 1 : -1);
            } else if (!s && step[i]) {
                if (w.t_ns - rise[i] < config.stepLength_ns)
                    d.violations.push_back(m + " step length " + std::to_string(w.t_ns - rise[i]) + " ns");
                fall[i] = w.t_ns;
                hadFall[i] = true;
            }
            step[i] = s;
        }
        first = false;
    }
    for (int i = 0; i < 3; ++i)
        if (step[i]) d.violations.push_back(motorName(i) + " step pin left high");
    return d;
}

Decoded decodePhases(const std::vector<PortWrite>& writes, const drive::ParportConfig& config) {
    Decoded d;
    const bool half = config.mode == drive::DriveMode::HalfStep;
    auto indexOf = [&](std::uint8_t pattern) -> int {
        if (half) {
            const auto& seq = drive::halfStepSequence();
            const auto it = std::find(seq.begin(), seq.end(), pattern);
            return it == seq.end() ? -1 : static_cast<int>(it - seq.begin());
        }
        const auto& seq = drive::fullStepSequence();
        const auto it = std::find(seq.begin(), seq.end(), pattern);
        return it == seq.end() ? -1 : static_cast<int>(it - seq.begin());
    };
    const int n = half ? 8 : 4;
    std::uint8_t data = 0;
    std::uint8_t control = 0;
    std::array<int, 3> last{-2, -2, -2};
    for (const PortWrite& w : writes) {
        (w.control ? control : data) = w.value;
        for (int i = 0; i < 3; ++i) {
            std::uint8_t pattern = 0;
            for (int k = 0; k < 4; ++k)
                if (level(config.phase[i][k], data, control)) pattern = static_cast<std::uint8_t>(pattern | (1u << k));
            const int idx = indexOf(pattern);
            const std::string m = motorName(i);
            if (idx < 0) {
                // A write of the other register can show a half-updated motor only if the
                // generator wrote one motor's pins in two steps; flag any foreign pattern.
                if (last[i] != -2) d.violations.push_back(m + " pattern not in the sequence: " + std::to_string(pattern));
                continue;
            }
            if (last[i] == -2) {
                last[i] = idx;
                continue;
            }
            if (idx == last[i]) continue;
            const int fwd = (idx - last[i] + n) % n;
            if (fwd == 1) {
                ++d.steps[i];
                d.stepSigns[i].push_back(1);
            } else if (fwd == n - 1) {
                --d.steps[i];
                d.stepSigns[i].push_back(-1);
            } else {
                d.violations.push_back(m + " skipped from phase " + std::to_string(last[i]) + " to " + std::to_string(idx));
                d.stepSigns[i].push_back(0);
            }
            d.stepTimes[i].push_back(w.t_ns);
            last[i] = idx;
        }
    }
    return d;
}

}  // namespace rrr::test

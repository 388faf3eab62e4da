#pragma once
//! A parallel port that records every register write with its time, and a decoder that
//! turns the recorded pin levels back into motor steps and checks the timing rules.

#include "drive/clock.h"
#include "drive/parport.h"
#include "drive/step_generator.h"

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace rrr::test {

struct PortWrite {
    std::int64_t t_ns = 0;
    bool control = false;
    std::uint8_t value = 0;
};

class RecordingOutput : public drive::ParportOutput {
public:
    //! Shared so that the test keeps reading it after the generator took ownership.
    struct Log {
        std::mutex mutex;
        std::vector<PortWrite> writes;
        std::string openedDevice;
        bool open = false;
        //! Failure injection: after this many writes the device is gone (-1: never); later
        //! writes are not recorded and failure() says why.
        long failAfterWrites = -1;
        //! Failure injection at a moment of the writer's own: the first write for which
        //! `armOn` holds sets failAfterWrites to `armedWrites` writes after it (whatever
        //! the test's thread is doing meanwhile).
        std::function<bool(const PortWrite&)> armOn;
        long armedWrites = 0;
        bool failed = false;
        std::vector<PortWrite> snapshot() {
            std::lock_guard lock(mutex);
            return writes;
        }
    };
    //! Writes are timed on `clock` (null: the steady clock), the generator's own.
    explicit RecordingOutput(std::shared_ptr<Log> log, std::shared_ptr<const drive::Clock> clock = nullptr)
        : m_log(std::move(log)), m_clock(clock ? std::move(clock) : drive::steadyClock()) {}
    std::optional<std::string> open(const std::string& device) override;
    void close() override;
    bool isOpen() const override { return m_log->open; }
    void writeData(std::uint8_t value) override;
    void writeControl(std::uint8_t value) override;
    std::optional<std::string> failure() const override;

private:
    //! Records a write unless the injected failure has come; true when recorded.
    bool record(bool control, std::uint8_t value);
    std::shared_ptr<Log> m_log;
    std::shared_ptr<const drive::Clock> m_clock;
};

//! Result of decoding a recorded pin history.
struct Decoded {
    std::array<std::int64_t, 3> steps{};
    //! Timing rules broken ("M1 step length 3100 ns < 20000 ns"), empty when all held.
    std::vector<std::string> violations;
    //! Times [ns] of each motor's steps.
    std::array<std::vector<std::int64_t>, 3> stepTimes;
    //! Direction (+1 or −1) of each of those steps.
    std::array<std::vector<int>, 3> stepSigns;
};

//! Step/direction: counts rising step edges by the direction level, checks step length,
//! step space, direction setup and hold.
Decoded decodeStepDir(const std::vector<PortWrite>& writes, const drive::ParportConfig& config);
//! Phase modes: every change of a motor's four pins must be one place along the sequence.
Decoded decodePhases(const std::vector<PortWrite>& writes, const drive::ParportConfig& config);

}  // namespace rrr::test

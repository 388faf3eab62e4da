// The pen on the machines, through the controller: the move to a run's start travels with
// the pen up, GRBL waits the pen's settle time after every M3/M5, and hostile controllers
// (M3 refused, silence, an alarm, a reboot, the cable pulled, a parallel port that goes
// away) end the run once, saying why and where, with the pen up or said to be unknown.
#include "controller_bench.h"

#include "drive/grbl_machine.h"
#include "drive/path_limits.h"
#include "drive/grbl_settings.h"
#include "control/machine_controller.h"
#include "control/machine_session.h"
#include "drive/parport_machine.h"

#include "io/robot_file.h"
#include "motion/gcode.h"
#include "motion/timing.h"
#include "motion/trajectory.h"

#include <QElapsedTimer>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <ostream>

using namespace rrr::drive;
using namespace rrr::control;
using rrr::test::GrblEmulator;

namespace {

// From near the thesis home pose: the pen down for lines 3 and 4, up again on line 5.
const char* kPenPath = "G0 X0 Y1000 A150\nM3\nG1 X40 F6000\nG1 Y1040\nM5\n";
// The pen goes down on line 2 (M3), before line 3's G1 draws: a refused M3 names line 2.
constexpr int kPenDownLine = 2;

//! Zero at the home cranks turned a little: the run starts with a move to its first point.
CrankDegrees offHome() {
    const CrankDegrees h = MachineController::homeCranks();
    return {h[0] + 3.0, h[1] + 3.0, h[2] + 3.0};
}

//! A run of kPenPath on the controller, at 60 °/s and 600 °/s² per motor.
struct PenBench : rrr::test::ControllerBench {
    rrr::Robot robot = rrr::presetRobot("thesis");
    std::optional<rrr::Path> path;
    std::vector<rrr::TrajectorySample> samples;
    std::vector<MotionOutcome> ends;
    std::vector<RunProgress> at;

    PenBench() : ControllerBench(60, 600) {
        QObject::connect(&controller, &MachineController::runFinished, [this](const MotionOutcome& o, const RunProgress& p) {
            ends.push_back(o);
            at.push_back(p);
        });
        const rrr::PathResult parsed = rrr::parseGcode(kPenPath, rrr::WorkingMode{}, robot.size());
        EXPECT_TRUE(parsed.path) << parsed.error.text();
        if (!parsed.path) return;
        path = *parsed.path;
        const rrr::CrankRateLimits limits = rateLimitsOf(session.motors());
        rrr::Timing timing = rrr::timeOptimal(robot, *path, limits);
        EXPECT_EQ(timing.status, rrr::TimingStatus::Ok);
        samples = rrr::sampleWithinLimits(robot, *path, timing, limits).samples;
    }
    bool connectGrbl(const GrblEmulator& emu, double settle_s = 0.15) {
        return ControllerBench::connectGrbl(emu, rrr::test::quickGrbl(settle_s));
    }
    //! Connected to GRBL on `emu` and zeroed off home: the run starts with an approach.
    bool readyOnGrbl(const GrblEmulator& emu, double settle_s = 0.15) { return connectGrbl(emu, settle_s) && zero(offHome()); }
    //! The same on a recording parallel port with the pen on D6.
    bool readyOnParport(const ParportConfig& config, const std::shared_ptr<rrr::test::RecordingOutput::Log>& log) {
        return connectParport(config, log) && zero(offHome());
    }
    Refused run(const RunOptions& options = {}) { return controller.runPath(robot, *path, samples, options); }
    //! The run ended, and nothing else ends it afterwards (a second end would be a defect).
    bool endedOnce(int timeout_ms) {
        if (!QTest::qWaitFor([&] { return !ends.empty(); }, timeout_ms)) return false;
        // Longer than any wait of the drive (hold 0.8 s, then the reset's answer timeout).
        passTime(4.0);
        return ends.size() == 1;
    }
    std::string detail() const { return ends.empty() ? std::string() : ends[0].detail.toStdString(); }
};

GrblEmulator::Options booted() { return rrr::test::bootedGrbl(); }

//! How many times `text` is in the emulator's log of lines.
int countLines(const std::vector<std::string>& lines, const std::string& text) {
    return static_cast<int>(std::count(lines.begin(), lines.end(), text));
}

}  // namespace

TEST(PenRun, GrblApproachLiftsAPenLeftDownAndEveryPenChangeSettles) {
    GrblEmulator emu(booted());
    PenBench b;
    ASSERT_TRUE(b.readyOnGrbl(emu, 0.25));
    // Another program (or a run cut off) left the pen down; the drive does not know it.
    static_cast<GrblMachine*>(b.machine())->sendCommand("M3");
    ASSERT_TRUE(QTest::qWaitFor([&] { return emu.spindleOn(); }, 2000));
    ASSERT_FALSE(b.machine()->penDown().has_value());
    ASSERT_FALSE(b.run());
    ASSERT_TRUE(b.endedOnce(20000));
    ASSERT_EQ(b.ends[0].end, MotionEnd::Done) << b.detail();
    EXPECT_FALSE(b.ends[0].penUnknown);
    const auto events = emu.spindleEvents();
    // Ours, then: up before the approach's G1, down for line 3, up at the end.
    ASSERT_EQ(events.size(), 4u);
    EXPECT_TRUE(events[0].on);
    EXPECT_FALSE(events[1].on);
    EXPECT_EQ(events[1].motionLines, 0) << "the pen went up only after a motion line";
    EXPECT_TRUE(events[2].on);
    EXPECT_GE(events[2].motionLines, 1) << "the approach moved with the pen down";
    EXPECT_FALSE(events[3].on);
    // The motion waits the settle time after each change that motion follows.
    for (std::size_t k = 1; k < 3; ++k) {
        ASSERT_GT(events[k].nextMotion_ns, 0) << k;
        EXPECT_GE(events[k].nextMotion_ns - events[k].t_ns, 250000000) << k;
    }
    const auto lines = emu.lines();
    EXPECT_EQ(countLines(lines, "G4 P0.25"), 3) << "a dwell after the approach's M5, the run's M3 and its M5";
    EXPECT_EQ(emu.dwells(), (std::vector<double>{0.25, 0.25, 0.25}));
    EXPECT_EQ(b.machine()->penDown(), false);
    EXPECT_FALSE(emu.spindleOn());
}

TEST(PenRun, GrblWithoutSettleSendsNoDwell) {
    GrblEmulator emu(booted());
    PenBench b;
    ASSERT_TRUE(b.readyOnGrbl(emu, 0.0));
    ASSERT_FALSE(b.run());
    ASSERT_TRUE(b.endedOnce(20000));
    ASSERT_EQ(b.ends[0].end, MotionEnd::Done) << b.detail();
    EXPECT_TRUE(emu.dwells().empty());
    EXPECT_EQ(emu.spindleEvents().size(), 3u);  // up for the approach, down, up
}

TEST(PenRun, GrblRefusingM3EndsTheRunNamingTheLine) {
    GrblEmulator::Options o = booted();
    o.fault = GrblEmulator::Fault::ErrorOnSpindle;
    GrblEmulator emu(o);
    PenBench b;
    ASSERT_TRUE(b.readyOnGrbl(emu));
    ASSERT_FALSE(b.run());
    ASSERT_TRUE(b.endedOnce(10000));
    EXPECT_EQ(b.ends[0].end, MotionEnd::Aborted) << b.detail();
    EXPECT_NE(b.detail().find("M3"), std::string::npos) << b.detail();
    EXPECT_NE(b.detail().find("error 20"), std::string::npos) << b.detail();
    EXPECT_NE(b.detail().find("line " + std::to_string(kPenDownLine)), std::string::npos) << b.detail();
    EXPECT_EQ(b.detail().find("line 3"), std::string::npos) << "named the G1 after the refused M3: " << b.detail();
    EXPECT_EQ(b.at[0].sourceLine, kPenDownLine);
    EXPECT_FALSE(b.ends[0].penUnknown) << b.detail();
    EXPECT_EQ(b.machine()->penDown(), false);
    EXPECT_FALSE(emu.spindleOn());
    // Sane afterwards: connected, nothing running, the next request answered at once.
    EXPECT_FALSE(b.controller.running());
    EXPECT_TRUE(b.machine()->isConnected());
    EXPECT_FALSE(b.controller.busy());
}

TEST(PenRun, GrblSilentAfterM3IsLostWithThePenUnknown) {
    GrblEmulator emu(booted());
    emu.armFaultOnSpindle(GrblEmulator::Fault::Silent, 0);
    PenBench b;
    ASSERT_TRUE(b.readyOnGrbl(emu));
    ASSERT_FALSE(b.run());
    ASSERT_TRUE(b.endedOnce(10000));
    EXPECT_EQ(b.ends[0].end, MotionEnd::Lost) << b.detail();
    EXPECT_TRUE(b.ends[0].penUnknown) << b.detail();
    EXPECT_NE(b.detail().find("pen"), std::string::npos) << b.detail();
    EXPECT_NE(b.detail().find("line "), std::string::npos) << b.detail();
    EXPECT_FALSE(b.machine()->penDown().has_value());
    EXPECT_FALSE(b.controller.running());
    EXPECT_EQ(b.machine()->state(), MachineState::Disconnected);
}

TEST(PenRun, GrblAlarmWithThePenDownEndsWithThePenUp) {
    GrblEmulator emu(booted());
    emu.armFaultOnSpindle(GrblEmulator::Fault::Alarm, 300);
    PenBench b;
    ASSERT_TRUE(b.readyOnGrbl(emu));
    ASSERT_FALSE(b.run());
    ASSERT_TRUE(QTest::qWaitFor([&] { return b.machine()->penDown() == true; }, 5000));
    ASSERT_TRUE(b.endedOnce(10000));
    EXPECT_EQ(b.ends[0].end, MotionEnd::Aborted) << b.detail();
    EXPECT_NE(b.detail().find("Alarm 1"), std::string::npos) << b.detail();
    EXPECT_NE(b.detail().find("line "), std::string::npos) << b.detail();
    EXPECT_FALSE(b.ends[0].penUnknown) << b.detail();
    EXPECT_EQ(b.machine()->penDown(), false);
    EXPECT_FALSE(emu.spindleOn());
    // A hard-limit alarm loses the position: absolute moves wait for set zero or homing.
    EXPECT_FALSE(b.controller.zeroed());
    EXPECT_FALSE(b.controller.running());
}

TEST(PenRun, GrblRebootMidRunIsLostWithThePenUp) {
    GrblEmulator emu(booted());
    emu.armFaultOnSpindle(GrblEmulator::Fault::Reboot, 300);
    PenBench b;
    ASSERT_TRUE(b.readyOnGrbl(emu));
    ASSERT_FALSE(b.run());
    ASSERT_TRUE(b.endedOnce(10000));
    EXPECT_EQ(b.ends[0].end, MotionEnd::Lost) << b.detail();
    EXPECT_NE(b.detail().find("restarted"), std::string::npos) << b.detail();
    EXPECT_NE(b.detail().find("line "), std::string::npos) << b.detail();
    EXPECT_FALSE(b.ends[0].penUnknown) << b.detail();
    EXPECT_EQ(b.machine()->penDown(), false);
    EXPECT_FALSE(emu.spindleOn());
    EXPECT_FALSE(b.controller.zeroed());
    EXPECT_FALSE(b.controller.running());
}

TEST(PenRun, GrblCablePulledMidRunIsLostWithThePenUnknown) {
    GrblEmulator emu(booted());
    emu.armFaultOnSpindle(GrblEmulator::Fault::Unplug, 300);
    PenBench b;
    ASSERT_TRUE(b.readyOnGrbl(emu));
    ASSERT_FALSE(b.run());
    ASSERT_TRUE(b.endedOnce(10000));
    EXPECT_EQ(b.ends[0].end, MotionEnd::Lost) << b.detail();
    EXPECT_TRUE(b.ends[0].penUnknown) << b.detail();
    EXPECT_NE(b.detail().find("not known"), std::string::npos) << b.detail();
    EXPECT_FALSE(b.machine()->penDown().has_value());
    EXPECT_EQ(b.machine()->state(), MachineState::Disconnected);
    EXPECT_FALSE(b.controller.running());
}

TEST(PenRun, GrblCancelAndEstopWithThePenDownEndWithItUp) {
    for (const bool estop : {false, true}) {
        GrblEmulator emu(booted());
        PenBench b;
        ASSERT_TRUE(b.readyOnGrbl(emu));
        ASSERT_FALSE(b.run());
        ASSERT_TRUE(QTest::qWaitFor([&] { return b.machine()->penDown() == true; }, 5000)) << estop;
        const auto down = emu.positionSteps();  // drawing: the motors move on with the pen down
        ASSERT_TRUE(QTest::qWaitFor([&] { return emu.positionSteps() != down; }, 5000)) << estop;
        if (estop) b.controller.emergencyStop();
        else b.controller.cancelRun();
        ASSERT_TRUE(b.endedOnce(10000)) << estop;
        EXPECT_EQ(b.ends[0].end, estop ? MotionEnd::Stopped : MotionEnd::Cancelled) << b.detail();
        EXPECT_FALSE(b.ends[0].penUnknown) << b.detail();
        if (estop) {
            EXPECT_NE(b.detail().find("the pen goes up with the E-stop"), std::string::npos) << b.detail();
        }
        ASSERT_TRUE(QTest::qWaitFor([&] { return !emu.spindleOn(); }, 3000)) << estop;
        EXPECT_TRUE(QTest::qWaitFor([&] { return b.machine()->penDown() == false; }, 3000)) << estop;
        EXPECT_FALSE(b.controller.running());
        EXPECT_TRUE(b.machine()->isConnected());
    }
}

namespace {

ParportConfig penPort() {
    ParportConfig cfg;
    cfg.realtime = false;
    cfg.pen = *parsePin("D6");
    cfg.penSettle_ns = 50000000;
    return cfg;
}

bool penLevel(std::uint8_t data) { return ((data >> 6) & 1) != 0; }

}  // namespace

TEST(PenRun, ParportApproachStepsWithThePenUp) {
    auto log = std::make_shared<rrr::test::RecordingOutput::Log>();
    PenBench b;
    const ParportConfig cfg = penPort();
    ASSERT_TRUE(b.readyOnParport(cfg, log));
    ASSERT_FALSE(b.run());
    ASSERT_TRUE(b.endedOnce(20000));
    ASSERT_EQ(b.ends[0].end, MotionEnd::Done) << b.detail();
    // Every step before the pen first went down (the approach) was made with it up, and the
    // run drew: the pen went down once and came up again.
    const auto writes = log->snapshot();
    const rrr::test::Decoded d = rrr::test::decodeStepDir(writes, cfg);
    std::int64_t firstDown = -1;
    int downs = 0;
    bool pen = false;
    for (const auto& w : writes) {
        if (w.control) continue;
        if (penLevel(w.value) && !pen) {
            ++downs;
            if (firstDown < 0) firstDown = w.t_ns;
        }
        pen = penLevel(w.value);
    }
    EXPECT_EQ(downs, 1);
    EXPECT_FALSE(pen);
    ASSERT_GT(firstDown, 0);
    int approachSteps = 0;
    for (int i = 0; i < 3; ++i)
        approachSteps += static_cast<int>(std::count_if(d.stepTimes[i].begin(), d.stepTimes[i].end(), [&](std::int64_t t) { return t < firstDown; }));
    EXPECT_GT(approachSteps, 0) << "there was no approach to check";
    EXPECT_EQ(b.machine()->penDown(), false);
}

TEST(PenRun, ParportDeviceGoneMidRunIsLostWithThePenUnknown) {
    auto log = std::make_shared<rrr::test::RecordingOutput::Log>();
    PenBench b;
    const ParportConfig cfg = penPort();
    ASSERT_TRUE(b.readyOnParport(cfg, log));
    // Once the pen is down, the port goes away a few writes later. Armed in the output, on
    // the step thread's own write: waiting on this thread to see the pen down could miss it
    // on a loaded machine (pen down, up and the end delivered in one turn of the loop) and
    // arm the fault after the run had ended.
    {
        std::lock_guard lock(log->mutex);
        log->armOn = [](const rrr::test::PortWrite& w) { return !w.control && penLevel(w.value); };
        log->armedWrites = 20;
    }
    ASSERT_FALSE(b.run());
    ASSERT_TRUE(b.endedOnce(10000));
    EXPECT_EQ(b.ends[0].end, MotionEnd::Lost) << b.detail();
    EXPECT_NE(b.detail().find("parallel port failed"), std::string::npos) << b.detail();
    EXPECT_NE(b.detail().find("line "), std::string::npos) << b.detail();
    EXPECT_TRUE(b.ends[0].penUnknown) << b.detail();
    EXPECT_FALSE(b.machine()->penDown().has_value());
    EXPECT_EQ(b.machine()->state(), MachineState::Disconnected);
    EXPECT_FALSE(b.controller.zeroed());
    EXPECT_FALSE(b.controller.running());
    // Nothing was written once the port had gone.
    EXPECT_EQ(log->snapshot().size(), static_cast<std::size_t>(log->failAfterWrites));
}

TEST(GrblSettingsFile, RoundTripAndBadValuesKeepTheDefault) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    QSettings settings(dir.filePath(QStringLiteral("rrr.ini")), QSettings::IniFormat);
    EXPECT_EQ(loadGrblSettings(settings).penSettle_s, 0.15);
    saveGrblSettings(settings, GrblSettings{0.4});
    EXPECT_EQ(loadGrblSettings(settings).penSettle_s, 0.4);
    for (const QVariant& bad : {QVariant(QStringLiteral("soon")), QVariant(-1.0), QVariant(6.0)}) {
        settings.setValue(QStringLiteral("drive/grbl/penSettle_s"), bad);
        EXPECT_EQ(loadGrblSettings(settings).penSettle_s, 0.15) << bad.toString().toStdString();
    }
    const auto why = GrblSettings{7.0}.validate();
    ASSERT_TRUE(why);
    EXPECT_NE(why->toStdString().find("settle"), std::string::npos);
    // The session hands the stored value to the GRBL options.
    MachineSession session(nullptr, false);
    EXPECT_TRUE(session.setGrblSettings(GrblSettings{9.0}).has_value());
    EXPECT_FALSE(session.setGrblSettings(GrblSettings{0.3}));
    EXPECT_EQ(session.grblOptions().penSettle_s, 0.3);
}

TEST(GrblSettingsFile, KeepDtrIsKeptWithThemAndReachesTheOptions) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    QSettings settings(dir.filePath(QStringLiteral("rrr.ini")), QSettings::IniFormat);
    EXPECT_FALSE(loadGrblSettings(settings).keepDtr);
    GrblSettings grbl;
    grbl.keepDtr = true;
    saveGrblSettings(settings, grbl);
    EXPECT_TRUE(loadGrblSettings(settings).keepDtr);
    EXPECT_EQ(loadGrblSettings(settings), grbl);
    MachineSession session(nullptr, false);
    EXPECT_FALSE(session.grblOptions().keepDtr);
    ASSERT_FALSE(session.setGrblSettings(grbl));
    EXPECT_TRUE(session.grblOptions().keepDtr);
    // The pen's settle time and DTR are set apart: one leaves the other as it was.
    GrblSettings settle = session.grblSettings();
    settle.penSettle_s = 0.5;
    ASSERT_FALSE(session.setGrblSettings(settle));
    EXPECT_TRUE(session.grblOptions().keepDtr);
}

TEST(PenRun, ParportCancelAndEstopWithThePenDownEndWithItUp) {
    for (const bool estop : {false, true}) {
        auto log = std::make_shared<rrr::test::RecordingOutput::Log>();
        PenBench b;
        const ParportConfig cfg = penPort();
        ASSERT_TRUE(b.readyOnParport(cfg, log));
        ASSERT_FALSE(b.run());
        ASSERT_TRUE(QTest::qWaitFor([&] { return b.machine()->penDown() == true; }, 10000)) << estop;
        const Steps down = b.machine()->position();  // drawing: the motors move on with the pen down
        ASSERT_TRUE(QTest::qWaitFor([&] { return b.machine()->position() != down; }, 5000)) << estop;
        if (estop) b.controller.emergencyStop();
        else b.controller.cancelRun();
        ASSERT_TRUE(b.endedOnce(10000)) << estop;
        EXPECT_EQ(b.ends[0].end, estop ? MotionEnd::Stopped : MotionEnd::Cancelled) << b.detail();
        EXPECT_FALSE(b.ends[0].penUnknown) << b.detail();
        EXPECT_EQ(b.machine()->penDown(), false);
        // The pin itself: low (up) in the last data write.
        const auto writes = log->snapshot();
        const auto last = std::find_if(writes.rbegin(), writes.rend(), [](const rrr::test::PortWrite& w) { return !w.control; });
        ASSERT_NE(last, writes.rend());
        EXPECT_FALSE(penLevel(last->value)) << estop;
    }
}

// Hostile controllers during the pen-up move to the run's start: whatever the controller
// does there, the trajectory never starts, the user is told why within a bounded time, and
// the drive says where the machine is (connected and at a known position, or declared lost)
// and where the pen is.
namespace {

using F = GrblEmulator::Fault;

struct ApproachFault {
    const char* name;
    //! Makes the emulator misbehave, armed to fire during the approach's motion.
    std::function<void(GrblEmulator::Options&)> misbehave;
    MotionEnd end;
    std::vector<std::string> said;  //!< one of these is in the outcome's detail
    //! Afterwards: still connected, and the position still known (zeroed).
    bool connected;
    bool zeroed;
};

void PrintTo(const ApproachFault& f, std::ostream* os) { *os << f.name; }

//! The status report text for a coordinate of `steps` motor steps (the default motors).
std::string grblUnitsOfSteps(double steps) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.3f", steps / MotorSettings{}.stepsPerDegree());
    return buf;
}

// A slow approach (about a second at 2 °/s), so that the faults fire in its middle.
constexpr double kSlowApproach_deg_s = 2.0;
constexpr int kFaultAfter_ms = 300;

class PenRunApproach : public ::testing::TestWithParam<ApproachFault> {};

}  // namespace

TEST_P(PenRunApproach, HostileControllerNeverStartsTheRun) {
    const ApproachFault& c = GetParam();
    GrblEmulator::Options o = booted();
    c.misbehave(o);
    GrblEmulator emu(o);
    PenBench b;
    ASSERT_TRUE(b.readyOnGrbl(emu));
    const int motionBefore = emu.motionLineCount();
    RunOptions slow;
    slow.approachSpeed_deg_s = kSlowApproach_deg_s;
    QElapsedTimer clock;
    clock.start();
    ASSERT_FALSE(b.run(slow));
    ASSERT_TRUE(b.endedOnce(8000)) << c.name;
    // Bounded: the approach (about a second), then at most the answer timeout and a stop.
    EXPECT_LT(clock.elapsed(), 5000) << c.name;
    EXPECT_EQ(b.ends[0].end, c.end) << b.detail();
    bool named = false;
    for (const std::string& s : c.said) named |= b.detail().find(s) != std::string::npos;
    EXPECT_TRUE(named) << b.detail();
    EXPECT_NE(b.detail().find("the move to the path's start"), std::string::npos) << b.detail();
    EXPECT_EQ(b.at[0].phase, RunProgress::Phase::Finished);
    EXPECT_EQ(b.at[0].t_s, 0.0) << "the run did not start";
    // Not a line of the run reached the controller: the approach's G1 was the only motion,
    // and the pen never went down.
    EXPECT_EQ(emu.motionLineCount(), motionBefore + 1) << c.name;
    const auto lines = emu.lines();
    EXPECT_EQ(countLines(lines, "M3"), 0) << c.name;
    for (const auto& e : emu.spindleEvents()) EXPECT_FALSE(e.on) << c.name;
    // The pen went up before the approach moved, and the driver knows it.
    EXPECT_FALSE(b.ends[0].penUnknown) << b.detail();
    EXPECT_EQ(b.machine()->penDown(), false) << c.name;
    EXPECT_FALSE(b.controller.running());
    EXPECT_FALSE(b.controller.busy());
    EXPECT_EQ(b.machine()->isConnected(), c.connected) << c.name;
    if (c.connected) {
        EXPECT_EQ(b.controller.zeroed(), c.zeroed) << c.name;
        if (c.zeroed) {
            // The position kept is the one reported (where the approach started: nothing
            // moved), not the approach's target.
            EXPECT_EQ(b.controller.commandedSteps(), b.machine()->position());
            EXPECT_EQ(b.machine()->position(), stepsFor(b.session.motors(), offHome()));
        } else {
            // Declared unknown: no absolute move or run until set zero or homing.
            const Refused again = b.run();
            ASSERT_TRUE(again);
            EXPECT_TRUE(again->reason == Refusal::Reason::NotZeroed || again->reason == Refusal::Reason::Alarm) << again->text.toStdString();
        }
    } else {
        EXPECT_EQ(b.machine()->state(), MachineState::Disconnected);
        EXPECT_TRUE(b.run()) << "a run on a lost machine";
    }
}

INSTANTIATE_TEST_SUITE_P(
    Hostile, PenRunApproach,
    ::testing::Values(
        ApproachFault{"garbage_lines",
                      [](GrblEmulator::Options& o) {
                          o.fault = F::Garbage;
                          o.faultAfterMotion_ms = kFaultAfter_ms;
                      },
                      MotionEnd::Lost, {"not GRBL", "no valid answer"}, false, false},
        ApproachFault{"garbage_without_line_ends",
                      [](GrblEmulator::Options& o) {
                          o.fault = F::Garbage;
                          o.garbageNewlines = false;
                          o.faultAfterMotion_ms = kFaultAfter_ms;
                      },
                      MotionEnd::Lost, {"without line ends", "no valid answer"}, false, false},
        ApproachFault{"malformed_status",
                      [](GrblEmulator::Options& o) {
                          o.fault = F::MalformedStatus;
                          o.faultAfterMotion_ms = kFaultAfter_ms;
                      },
                      MotionEnd::Lost, {"unreadable status reports"}, false, false},
        ApproachFault{"huge_1e300",
                      [](GrblEmulator::Options& o) {
                          o.fault = F::HugeStatus;
                          o.hugeNumber = "1e300";
                          o.faultAfterMotion_ms = kFaultAfter_ms;
                      },
                      MotionEnd::Lost, {"unreadable status reports"}, false, false},
        ApproachFault{"nan",
                      [](GrblEmulator::Options& o) {
                          o.fault = F::HugeStatus;
                          o.hugeNumber = "nan";
                          o.hugeAxis = 1;
                          o.faultAfterMotion_ms = kFaultAfter_ms;
                      },
                      MotionEnd::Lost, {"unreadable status reports"}, false, false},
        ApproachFault{"huge_99999999999_steps",
                      [](GrblEmulator::Options& o) {
                          o.fault = F::HugeStatus;
                          o.hugeNumber = grblUnitsOfSteps(99999999999.0);
                          o.hugeField = GrblEmulator::HugeField::WPos;
                          o.hugeAxis = 0;
                          o.faultAfterMotion_ms = kFaultAfter_ms;
                      },
                      MotionEnd::Lost, {"unreadable status reports"}, false, false},
        ApproachFault{"ack_without_motion", [](GrblEmulator::Options& o) { o.fault = F::AckWithoutMotion; }, MotionEnd::Aborted,
                      {"did not move there"}, true, true},
        ApproachFault{"alarm",
                      [](GrblEmulator::Options& o) {
                          o.fault = F::Alarm;
                          o.faultAfterMotion_ms = kFaultAfter_ms;
                      },
                      MotionEnd::Aborted, {"Alarm 1: hard limit"}, true, false},
        ApproachFault{"reset_banner",
                      [](GrblEmulator::Options& o) {
                          o.fault = F::Reboot;
                          o.rebootKeepsPosition = true;
                          o.faultAfterMotion_ms = kFaultAfter_ms;
                      },
                      MotionEnd::Lost, {"restarted"}, true, false},
        ApproachFault{"silent",
                      [](GrblEmulator::Options& o) {
                          o.fault = F::Silent;
                          o.faultAfterMotion_ms = kFaultAfter_ms;
                      },
                      MotionEnd::Lost, {"no answer"}, false, false},
        ApproachFault{"cable_pulled",
                      [](GrblEmulator::Options& o) {
                          o.fault = F::Unplug;
                          o.faultAfterMotion_ms = kFaultAfter_ms;
                      },
                      MotionEnd::Lost, {"cable pulled"}, false, false}),
    [](const ::testing::TestParamInfo<ApproachFault>& info) { return std::string(info.param.name); });

// Trajectory runs: the resampling, GRBL streaming against the emulator (fed planner,
// refused lines, alarms, unplugging, E-stop, cancel) and path runs through the controller
// on the simulated machine.
#include "grbl_emulator.h"
#include "recording_output.h"

#include "drive/crank_run.h"
#include "drive/grbl_machine.h"
#include "drive/machine_controller.h"
#include "drive/machine_session.h"
#include "drive/parport_machine.h"
#include "drive/path_limits.h"

#include "io/robot_file.h"
#include "motion/gcode.h"
#include "motion/timing.h"
#include "motion/trajectory.h"

#include <QEventLoop>
#include <QSignalSpy>
#include <QTest>
#include <QTimer>

#include <gtest/gtest.h>

#include <cmath>

using namespace rrr::drive;
using rrr::test::GrblEmulator;

namespace {

MotorSet unlimitedMotors() {
    MotorSet motors;
    for (auto& m : motors) {
        m.maxSpeed_deg_s = 90;
        m.accel_deg_s2 = 900;
        m.softLimits = false;
    }
    return motors;
}

//! 1 kHz samples of cranks turning at `rate` [°/s] each, for `duration_s`.
CrankRun rampRun(const MotorSet& motors, const CrankDegrees& rate, double duration_s, const Steps& from = {}) {
    std::vector<double> t;
    std::vector<CrankDegrees> deg;
    const CrankDegrees start = degreesOf(motors, from);
    const int n = static_cast<int>(std::lround(duration_s * 1000.0));
    for (int k = 0; k <= n; ++k) {
        const double s = k / 1000.0;
        t.push_back(s);
        deg.push_back({start[0] + rate[0] * s, start[1] + rate[1] * s, start[2] + rate[2] * s});
    }
    return resampleRun(t, deg, motors);
}

GrblOptions quickOptions() {
    GrblOptions o;
    o.bannerWait_ms = 150;
    o.answerTimeout_ms = 1000;
    return o;
}

GrblEmulator::Options booted(double timeScale = 1.0) {
    GrblEmulator::Options o;
    o.bannerOnStart = true;
    o.timeScale = timeScale;
    return o;
}

struct GrblRig {
    explicit GrblRig(GrblEmulator::Options eo, MotorSet motors = unlimitedMotors())
        : emu(eo), grbl(QString::fromStdString(emu.slavePath()), quickOptions(), motors) {
        QObject::connect(&grbl, &Machine::motionFinished, [this](const MotionOutcome& o) { outcomes.push_back(o); });
        QObject::connect(&grbl, &Machine::runProgress, [this](int k) { progress.push_back(k); });
    }
    bool connect() {
        grbl.connectMachine();
        return QTest::qWaitFor([&] { return grbl.state() == MachineState::Idle; }, 3000);
    }
    //! Woken by the signal itself, with a deadline.
    bool waitEnd(int timeout_ms) {
        if (!outcomes.empty()) return true;
        QEventLoop loop;
        QTimer timer;
        timer.setSingleShot(true);
        QObject::connect(&timer, &QTimer::timeout, &loop, &QEventLoop::quit);
        auto c = QObject::connect(&grbl, &Machine::motionFinished, &loop, &QEventLoop::quit, Qt::QueuedConnection);
        timer.start(timeout_ms);
        loop.exec();
        QObject::disconnect(c);
        return !outcomes.empty();
    }
    GrblEmulator emu;
    GrblMachine grbl;
    std::vector<MotionOutcome> outcomes;
    std::vector<int> progress;
};

}  // namespace

TEST(CrankRunResample, KnotsEverySegmentAndEveryOneMoves) {
    const MotorSet motors = unlimitedMotors();
    const CrankRun run = rampRun(motors, {30.0, -20.0, 25.0}, 1.0);
    ASSERT_EQ(run.segments(), 50);
    EXPECT_DOUBLE_EQ(run.duration(), 1.0);
    for (int k = 1; k <= run.segments(); ++k) {
        EXPECT_NEAR(run.knots[k].t_s - run.knots[k - 1].t_s, kRunSegment_s, 1e-9) << k;
        EXPECT_NE(run.knots[k].steps, run.knots[k - 1].steps) << k;
        EXPECT_EQ(run.knots[k].steps, stepsFor(motors, run.knots[k].deg)) << k;
    }
    EXPECT_NEAR(run.knots.back().deg[0], 30.0, 1e-12);
    EXPECT_NEAR(run.knots.back().deg[1], -20.0, 1e-12);
}

TEST(CrankRunResample, SlowStretchesAreMergedUntilAStep) {
    const MotorSet motors = unlimitedMotors();
    // 1 °/s: a step (0.41°) every 0.41 s, so most 20 ms knots move nothing.
    const CrankRun run = rampRun(motors, {1.0, 0.0, 0.0}, 2.0);
    ASSERT_GE(run.segments(), 4);
    ASSERT_LE(run.segments(), 5);
    for (int k = 1; k <= run.segments(); ++k) EXPECT_NE(run.knots[k].steps, run.knots[k - 1].steps) << k;
    // The last knot carries the exact end, whatever was merged into it.
    EXPECT_NEAR(run.knots.back().deg[0], 2.0, 1e-12);
    EXPECT_DOUBLE_EQ(run.duration(), 2.0);
    // Bad input gives no run.
    EXPECT_TRUE(resampleRun({0.0, 0.0}, {CrankDegrees{}, CrankDegrees{}}, motors).knots.empty());
    EXPECT_TRUE(resampleRun({0.0}, {}, motors).knots.empty());
}

TEST(GrblRun, TwoThousandSegmentsKeepThePlannerFed) {
    // 40 s of trajectory at twice the speed: 20 s, 100 lines/s to keep up with (twice what
    // a real run needs); the planner must never run dry. At four times, on a loaded machine
    // the line round trips (three lines fit the RX buffer) fell behind: 1 603 starvations.
    GrblRig rig(booted(2.0));
    ASSERT_TRUE(rig.connect());
    const CrankRun run = rampRun(rig.grbl.motors(), {30.0, -20.0, 25.0}, 40.0);
    ASSERT_EQ(run.segments(), 2000);
    ASSERT_FALSE(rig.grbl.runTrajectory(run));
    EXPECT_TRUE(rig.grbl.isMoving());
    ASSERT_TRUE(rig.waitEnd(60000));
    ASSERT_EQ(rig.outcomes.size(), 1u);
    EXPECT_EQ(rig.outcomes[0].end, MotionEnd::Done) << rig.outcomes[0].detail.toStdString();
    EXPECT_EQ(rig.outcomes[0].runKnot, 2000);
    EXPECT_EQ(rig.emu.positionSteps(), run.knots.back().steps);
    EXPECT_EQ(rig.grbl.position(), run.knots.back().steps);
    EXPECT_EQ(rig.emu.stateName(), "Idle");
    EXPECT_EQ(rig.emu.plannerStarvations(), 0);
    EXPECT_EQ(rig.emu.motionLineCount(), 2000);
    EXPECT_FALSE(rig.emu.rxOverrun());
    EXPECT_LE(rig.emu.maxRxFill(), 127);
    ::testing::Test::RecordProperty("planner_starvations", rig.emu.plannerStarvations());
    ::testing::Test::RecordProperty("max_rx_fill", rig.emu.maxRxFill());
    // Progress came in order and ended at the last segment.
    ASSERT_GE(rig.progress.size(), 10u);
    EXPECT_TRUE(std::is_sorted(rig.progress.begin(), rig.progress.end()));
    EXPECT_EQ(rig.progress.back(), 2000);
    // Every line fits GRBL's line buffer and names a feed.
    for (const auto& l : rig.emu.lines())
        if (l.rfind("G1", 0) == 0) {
            EXPECT_LT(l.size(), 80u) << l;
            EXPECT_NE(l.find('F'), std::string::npos) << l;
        }
}

TEST(GrblRun, TheTimingHolds) {
    // Real time: a 1.5 s trajectory takes 1.5 s on the emulator (its blocks start late by
    // at most its 1 ms poll each, and the end waits for a status report).
    GrblRig rig(booted(1.0));
    ASSERT_TRUE(rig.connect());
    const CrankRun run = rampRun(rig.grbl.motors(), {30.0, 10.0, -25.0}, 1.5);
    QElapsedTimer clock;
    clock.start();
    ASSERT_FALSE(rig.grbl.runTrajectory(run));
    ASSERT_TRUE(rig.waitEnd(10000));
    const double took_s = clock.elapsed() / 1000.0;
    EXPECT_EQ(rig.outcomes[0].end, MotionEnd::Done) << rig.outcomes[0].detail.toStdString();
    EXPECT_GE(took_s, 1.5 * 0.98);
    EXPECT_LE(took_s, 1.5 + 0.075 + 0.6);  // 75 segments × 1 ms, plus the final report
    EXPECT_EQ(rig.emu.plannerStarvations(), 0);
}

TEST(GrblRun, RefusedLineStopsTheRunAndSaysWhich) {
    GrblEmulator::Options eo = booted(1.0);
    eo.fault = GrblEmulator::Fault::ErrorOnMotion;
    eo.faultAfterMotion_ms = 400;
    GrblRig rig(eo);
    ASSERT_TRUE(rig.connect());
    const CrankRun run = rampRun(rig.grbl.motors(), {30.0, -20.0, 25.0}, 3.0);
    ASSERT_FALSE(rig.grbl.runTrajectory(run));
    ASSERT_TRUE(rig.waitEnd(8000));
    const MotionOutcome& o = rig.outcomes[0];
    EXPECT_EQ(o.end, MotionEnd::Aborted);
    EXPECT_NE(o.detail.indexOf("refused run segment"), -1) << o.detail.toStdString();
    EXPECT_NE(o.detail.indexOf("error"), -1) << o.detail.toStdString();
    // About 400 ms in: segment 20 at 20 ms each, and the planner had more queued.
    EXPECT_GT(o.runKnot, 10);
    EXPECT_LT(o.runKnot, run.segments());
    // Stopped for good: feed hold then reset, no alarm, and nothing resumes.
    ASSERT_TRUE(QTest::qWaitFor([&] { return rig.grbl.state() == MachineState::Idle; }, 3000));
    const auto at = rig.emu.positionSteps();
    const int lines = rig.emu.motionLineCount();
    QTest::qWait(400);
    EXPECT_EQ(rig.emu.positionSteps(), at);
    EXPECT_EQ(rig.emu.motionLineCount(), lines);
    EXPECT_NE(at, run.knots.back().steps);
    EXPECT_EQ(rig.emu.stateName(), "Idle");
    EXPECT_EQ(rig.outcomes.size(), 1u);
}

TEST(GrblRun, AlarmMidRunAborts) {
    GrblEmulator::Options eo = booted(1.0);
    eo.fault = GrblEmulator::Fault::Alarm;
    eo.alarmCode = 1;
    eo.faultAfterMotion_ms = 300;
    GrblRig rig(eo);
    ASSERT_TRUE(rig.connect());
    const CrankRun run = rampRun(rig.grbl.motors(), {30.0, -20.0, 25.0}, 3.0);
    ASSERT_FALSE(rig.grbl.runTrajectory(run));
    ASSERT_TRUE(rig.waitEnd(8000));
    EXPECT_EQ(rig.outcomes[0].end, MotionEnd::Aborted);
    EXPECT_NE(rig.outcomes[0].detail.indexOf("Alarm 1"), -1) << rig.outcomes[0].detail.toStdString();
    EXPECT_GE(rig.outcomes[0].runKnot, 0);
    EXPECT_LT(rig.outcomes[0].runKnot, run.segments());
    const int lines = rig.emu.motionLineCount();
    QTest::qWait(300);
    EXPECT_EQ(rig.emu.motionLineCount(), lines);  // nothing more was streamed into the alarm
}

TEST(GrblRun, UnplugMidRunIsLost) {
    GrblEmulator::Options eo = booted(1.0);
    eo.fault = GrblEmulator::Fault::Unplug;
    eo.faultAfterMotion_ms = 300;
    GrblRig rig(eo);
    ASSERT_TRUE(rig.connect());
    const CrankRun run = rampRun(rig.grbl.motors(), {30.0, -20.0, 25.0}, 3.0);
    ASSERT_FALSE(rig.grbl.runTrajectory(run));
    ASSERT_TRUE(rig.waitEnd(8000));
    EXPECT_EQ(rig.outcomes[0].end, MotionEnd::Lost) << rig.outcomes[0].detail.toStdString();
    EXPECT_EQ(rig.grbl.state(), MachineState::Disconnected);
}

TEST(GrblRun, CancelStopsAndNothingResumes) {
    GrblRig rig(booted(1.0));
    ASSERT_TRUE(rig.connect());
    const CrankRun run = rampRun(rig.grbl.motors(), {30.0, -20.0, 25.0}, 3.0);
    ASSERT_FALSE(rig.grbl.runTrajectory(run));
    ASSERT_TRUE(QTest::qWaitFor([&] { return rig.emu.positionSteps()[0] > 20; }, 3000));
    rig.grbl.cancelRun();
    ASSERT_TRUE(rig.waitEnd(5000));
    EXPECT_EQ(rig.outcomes[0].end, MotionEnd::Cancelled) << rig.outcomes[0].detail.toStdString();
    // The end comes with GRBL's restart banner; its first report follows.
    ASSERT_TRUE(QTest::qWaitFor([&] { return rig.grbl.state() == MachineState::Idle; }, 2000));
    EXPECT_EQ(rig.emu.realtimeCount(0x18), 1);
    rig.grbl.resume();  // a cycle start after the reset has nothing to resume
    const auto at = rig.emu.positionSteps();
    QTest::qWait(300);
    EXPECT_EQ(rig.emu.positionSteps(), at);
    EXPECT_LT(at[0], run.knots.back().steps[0]);
    // The machine takes the next motion at once.
    ASSERT_FALSE(rig.grbl.moveTo(Steps{0, 0, 0}, 90.0));
    EXPECT_TRUE(rig.waitEnd(5000));
}

TEST(GrblRun, RefusedWhenNotAtTheStartOrNotReady) {
    GrblRig rig(booted(1.0));
    CrankRun run = rampRun(rig.grbl.motors(), {30.0, 0.0, 0.0}, 0.5);
    auto why = rig.grbl.runTrajectory(run);
    ASSERT_TRUE(why);
    EXPECT_EQ(why->reason, Refusal::Reason::NotConnected);
    ASSERT_TRUE(rig.connect());
    const CrankRun elsewhere = rampRun(rig.grbl.motors(), {30.0, 0.0, 0.0}, 0.5, Steps{10, 0, 0});
    why = rig.grbl.runTrajectory(elsewhere);
    ASSERT_TRUE(why);
    EXPECT_EQ(why->reason, Refusal::Reason::BadRequest);
    EXPECT_EQ(rig.emu.motionLineCount(), 0);
    // Soft limits hold for every knot, not only the last.
    MotorSet limited = rig.grbl.motors();
    for (auto& m : limited) m.softLimits = true, m.maxDeg = 10.0;
    rig.grbl.setMotors(limited);
    why = rig.grbl.runTrajectory(run);  // reaches 15°
    ASSERT_TRUE(why);
    EXPECT_EQ(why->reason, Refusal::Reason::SoftLimit);
    EXPECT_EQ(rig.emu.motionLineCount(), 0);
}

TEST(GrblRun, EmulatorCountsAPlannerThatRanDry) {
    // The measure must see starvation when it happens: a second line sent only after the
    // first block has finished is one.
    GrblRig rig(booted(4.0));
    ASSERT_TRUE(rig.connect());
    rig.grbl.sendCommand("G90 G1 X1 F600");
    ASSERT_TRUE(QTest::qWaitFor([&] { return rig.emu.positionSteps()[0] == rig.grbl.motors()[0].stepsForDegrees(1.0); }, 3000));
    QTest::qWait(50);
    rig.grbl.sendCommand("G1 X2 F600");
    rig.grbl.sendCommand("G4 P0");
    ASSERT_TRUE(QTest::qWaitFor([&] { return rig.emu.positionSteps()[0] == rig.grbl.motors()[0].stepsForDegrees(2.0); }, 3000));
    EXPECT_EQ(rig.emu.plannerStarvations(), 1);
    // A program that ends with its G4 P0 is not a starvation.
    rig.grbl.sendCommand("G1 X3 F600");
    rig.grbl.sendCommand("G4 P0");
    ASSERT_TRUE(QTest::qWaitFor([&] { return rig.emu.positionSteps()[0] == rig.grbl.motors()[0].stepsForDegrees(3.0); }, 3000));
    QTest::qWait(50);
    rig.grbl.sendCommand("G1 X4 F600");
    ASSERT_TRUE(QTest::qWaitFor([&] { return rig.emu.positionSteps()[0] == rig.grbl.motors()[0].stepsForDegrees(4.0); }, 3000));
    EXPECT_EQ(rig.emu.plannerStarvations(), 1);
}

namespace {

//! A path from G-code, timed optimally within `motors`' limits and sampled at 1 kHz.
struct TimedPath {
    rrr::Robot robot = rrr::presetRobot("thesis");
    std::optional<rrr::Path> path;
    std::vector<rrr::TrajectorySample> samples;
    TimedPath(const std::string& gcode, const MotorSet& motors) {
        rrr::PathResult parsed = rrr::parseGcode(gcode, rrr::WorkingMode{}, robot.size());
        EXPECT_TRUE(parsed.path) << parsed.error.text();
        if (!parsed.path) return;
        path = *parsed.path;
        rrr::CrankRateLimits limits;
        for (int i = 0; i < 3; ++i) {
            limits.speed[i] = rrr::degToRad(motors[i].maxSpeed_deg_s);
            limits.accel[i] = rrr::degToRad(motors[i].accel_deg_s2);
        }
        rrr::Timing timing = rrr::timeOptimal(robot, *path, limits);
        EXPECT_EQ(timing.status, rrr::TimingStatus::Ok);
        samples = rrr::sampleWithinLimits(robot, *path, timing, limits).samples;
    }
};

// Starts at the thesis home pose (cranks 9.602°, 115.369°, 235.772° in +++); lines 2 and 3.
const char* kSquare = "G0 X0 Y1000 A150\nG1 X40 F6000\nG1 Y1040\n";

struct SimBench {
    MachineSession session{nullptr, false};
    MachineController controller{&session, std::nullopt};
    std::vector<RunProgress> progress;
    std::vector<std::pair<MotionOutcome, RunProgress>> ends;
    SimBench() {
        MotorSet motors = session.motors();
        for (auto& m : motors) {
            m.maxSpeed_deg_s = 60;
            m.accel_deg_s2 = 600;
        }
        EXPECT_FALSE(session.setMotors(motors));
        session.machine()->connectMachine();
        QObject::connect(&controller, &MachineController::runProgress, [this](const RunProgress& p) { progress.push_back(p); });
        QObject::connect(&controller, &MachineController::runFinished,
                         [this](const MotionOutcome& o, const RunProgress& at) { ends.emplace_back(o, at); });
        EXPECT_FALSE(controller.setZero(MachineController::homeCranks()));
    }
    bool ended(int timeout_ms = 10000) {
        return QTest::qWaitFor([&] { return !ends.empty(); }, timeout_ms);
    }
};

}  // namespace

TEST(ControllerRun, SimulatedPathRunEndsAtTheLastCranks) {
    SimBench b;
    const TimedPath tp(kSquare, b.session.motors());
    ASSERT_GT(tp.samples.size(), 100u);
    ASSERT_FALSE(b.controller.runPath(tp.robot, *tp.path, tp.samples));
    EXPECT_TRUE(b.controller.running());
    // A second run is refused while this one goes.
    const auto again = b.controller.runPath(tp.robot, *tp.path, tp.samples);
    ASSERT_TRUE(again);
    EXPECT_EQ(again->reason, Refusal::Reason::Busy);
    ASSERT_TRUE(b.ended());
    ASSERT_EQ(b.ends.size(), 1u);
    EXPECT_EQ(b.ends[0].first.end, MotionEnd::Done) << b.ends[0].first.detail.toStdString();
    EXPECT_FALSE(b.controller.running());
    // The commanded angles are the last sample's cranks; the machine is idle at their steps.
    const auto& last = tp.samples.back().angles.crank;
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(b.controller.commanded()[i], rrr::radToDeg(last[i]), 1e-9) << i;
    EXPECT_EQ(b.session.machine()->position(), b.controller.commandedSteps());
    EXPECT_EQ(b.session.machine()->state(), MachineState::Idle);
    // First the move to the start, then the path with its G-code lines, in order.
    ASSERT_GE(b.progress.size(), 3u);
    EXPECT_EQ(b.progress.front().phase, RunProgress::Phase::Approach);
    bool line2 = false, line3 = false;
    for (std::size_t k = 1; k < b.progress.size(); ++k) {
        EXPECT_GE(b.progress[k].t_s, b.progress[k - 1].t_s);
        line2 = line2 || b.progress[k].sourceLine == 2;
        line3 = line3 || b.progress[k].sourceLine == 3;
    }
    EXPECT_TRUE(line2);
    EXPECT_TRUE(line3);
    EXPECT_EQ(b.ends[0].second.segment, b.ends[0].second.segments);
    EXPECT_DOUBLE_EQ(b.ends[0].second.fraction, 1.0);
    // Again from where it ended: the path starts elsewhere, so a checked move goes first.
    b.ends.clear();
    ASSERT_FALSE(b.controller.runPath(tp.robot, *tp.path, tp.samples));
    ASSERT_TRUE(b.ended());
    EXPECT_EQ(b.ends[0].first.end, MotionEnd::Done) << b.ends[0].first.detail.toStdString();
}

TEST(PathLimits, TheMotorsSettingsAsPathLimits) {
    MotorSet motors;
    motors[0].maxSpeed_deg_s = 30.0;
    motors[0].accel_deg_s2 = 90.0;
    motors[1].maxSpeed_deg_s = 60.0;
    motors[1].accel_deg_s2 = 600.0;
    motors[2].softLimits = false;
    motors[0].minDeg = -90.0;
    motors[0].maxDeg = 180.0;
    const rrr::CrankRateLimits rates = rateLimitsOf(motors, 0.5);
    EXPECT_NEAR(rates.speed[0], rrr::degToRad(15.0), 1e-15);
    EXPECT_NEAR(rates.accel[0], rrr::degToRad(22.5), 1e-15);  // × 0.5²: the same path, twice as long
    EXPECT_NEAR(rates.speed[1], rrr::degToRad(30.0), 1e-15);
    EXPECT_NEAR(rates.accel[1], rrr::degToRad(150.0), 1e-15);
    const rrr::CrankLimits cranks = crankLimitsOf(motors);
    EXPECT_NEAR(cranks.min[0], rrr::degToRad(-90.0), 1e-15);
    EXPECT_NEAR(cranks.max[0], rrr::degToRad(180.0), 1e-15);
    EXPECT_TRUE(std::isinf(cranks.min[2]) && cranks.min[2] < 0.0);
    EXPECT_TRUE(std::isinf(cranks.max[2]) && cranks.max[2] > 0.0);
}

TEST(ControllerRun, ARunEndsFollowAndMayRunPathSaysWhyNot) {
    SimBench b;
    const TimedPath tp(kSquare, b.session.motors());
    EXPECT_FALSE(b.controller.mayRunPath());
    std::vector<QString> followEnds;
    QObject::connect(&b.controller, &MachineController::followChanged, [&](bool on, const QString& why) {
        if (!on) followEnds.push_back(why);
    });
    b.controller.setFollow(true);
    ASSERT_FALSE(b.controller.runPath(tp.robot, *tp.path, tp.samples));
    EXPECT_FALSE(b.controller.following());
    ASSERT_EQ(followEnds.size(), 1u);
    EXPECT_EQ(followEnds[0], QStringLiteral("a path run started"));
    // While it runs, mayRunPath() gives runPath()'s own refusal.
    const auto busy = b.controller.mayRunPath();
    ASSERT_TRUE(busy);
    EXPECT_EQ(busy->reason, Refusal::Reason::Busy);
    ASSERT_TRUE(b.ended());
    EXPECT_FALSE(b.controller.mayRunPath());
    b.controller.emergencyStop();
    const auto latched = b.controller.mayRunPath();
    ASSERT_TRUE(latched);
    EXPECT_EQ(latched->reason, Refusal::Reason::Estop);
    const auto refused = b.controller.runPath(tp.robot, *tp.path, tp.samples);
    ASSERT_TRUE(refused);
    EXPECT_EQ(refused->text, latched->text);
}

TEST(ControllerRun, EstopRefusesAndStopsARun) {
    SimBench b;
    const TimedPath tp(kSquare, b.session.motors());
    b.controller.emergencyStop();
    auto why = b.controller.runPath(tp.robot, *tp.path, tp.samples);
    ASSERT_TRUE(why);
    EXPECT_EQ(why->reason, Refusal::Reason::Estop);
    b.controller.clearEstop();
    ASSERT_FALSE(b.controller.runPath(tp.robot, *tp.path, tp.samples));
    ASSERT_TRUE(QTest::qWaitFor([&] { return !b.progress.empty() && b.progress.back().phase == RunProgress::Phase::Running &&
                                             b.progress.back().segment > 3; }, 5000));
    b.controller.emergencyStop();
    ASSERT_TRUE(b.ended());
    EXPECT_EQ(b.ends[0].first.end, MotionEnd::Stopped);
    EXPECT_NE(b.ends[0].first.detail.indexOf("line"), -1) << b.ends[0].first.detail.toStdString();
    EXPECT_TRUE(b.controller.estopLatched());
    const Steps at = b.session.machine()->position();
    b.controller.resume();
    QTest::qWait(150);
    EXPECT_EQ(b.session.machine()->position(), at);
    why = b.controller.runPath(tp.robot, *tp.path, tp.samples);
    ASSERT_TRUE(why);
    EXPECT_EQ(why->reason, Refusal::Reason::Estop);
    EXPECT_EQ(b.controller.commandedSteps(), at);
}

TEST(ControllerRun, HoldPausesAndResumeFinishes) {
    SimBench b;
    const TimedPath tp(kSquare, b.session.motors());
    ASSERT_FALSE(b.controller.runPath(tp.robot, *tp.path, tp.samples));
    ASSERT_TRUE(QTest::qWaitFor([&] { return !b.progress.empty() && b.progress.back().phase == RunProgress::Phase::Running &&
                                             b.progress.back().segment > 3; }, 5000));
    b.controller.hold();
    EXPECT_EQ(b.session.machine()->state(), MachineState::Hold);
    const Steps at = b.session.machine()->position();
    QTest::qWait(300);
    EXPECT_EQ(b.session.machine()->position(), at);
    EXPECT_TRUE(b.ends.empty());
    b.controller.resume();
    ASSERT_TRUE(b.ended());
    EXPECT_EQ(b.ends[0].first.end, MotionEnd::Done) << b.ends[0].first.detail.toStdString();
    EXPECT_EQ(b.session.machine()->position(), b.controller.commandedSteps());
}

TEST(ControllerRun, CancelEndsWhereTheMachineStopped) {
    SimBench b;
    const TimedPath tp(kSquare, b.session.motors());
    ASSERT_FALSE(b.controller.runPath(tp.robot, *tp.path, tp.samples));
    ASSERT_TRUE(QTest::qWaitFor([&] { return !b.progress.empty() && b.progress.back().phase == RunProgress::Phase::Running &&
                                             b.progress.back().segment > 3; }, 5000));
    b.controller.cancelRun();
    ASSERT_TRUE(b.ended());
    EXPECT_EQ(b.ends[0].first.end, MotionEnd::Cancelled);
    EXPECT_EQ(b.controller.commandedSteps(), b.session.machine()->position());
    EXPECT_FALSE(b.controller.running());
}

TEST(ControllerRun, AStartInAnotherWorkingModeIsRefused) {
    SimBench b;
    // The same square in working mode -++: the machine stands in +++.
    TimedPath tp(kSquare, b.session.motors());
    rrr::PathResult other = rrr::parseGcode(kSquare, rrr::WorkingMode::parse("-++").value(), tp.robot.size());
    ASSERT_TRUE(other.path);
    rrr::CrankRateLimits limits;
    for (int i = 0; i < 3; ++i) limits.speed[i] = rrr::degToRad(60), limits.accel[i] = rrr::degToRad(600);
    rrr::Timing timing = rrr::timeOptimal(tp.robot, *other.path, limits);
    ASSERT_EQ(timing.status, rrr::TimingStatus::Ok);
    const auto samples = rrr::sampleWithinLimits(tp.robot, *other.path, timing, limits).samples;
    const auto why = b.controller.runPath(tp.robot, *other.path, samples);
    ASSERT_TRUE(why);
    EXPECT_EQ(why->reason, Refusal::Reason::PathRefused) << why->text.toStdString();
    EXPECT_FALSE(b.controller.running());
    EXPECT_FALSE(b.session.machine()->isMoving());
}

TEST(ParportRun, NotYetSupportedIsARefusalThatSendsNothing) {
    // The step generator runs one trapezoidal move at a time; trajectory segments are not
    // queued to it yet, so a run is refused with the reason rather than run badly.
    auto log = std::make_shared<rrr::test::RecordingOutput::Log>();
    ParportConfig cfg;
    cfg.realtime = false;
    ParportMachine machine(cfg, unlimitedMotors(), std::make_unique<rrr::test::RecordingOutput>(log));
    machine.connectMachine();
    ASSERT_EQ(machine.state(), MachineState::Idle);
    const std::size_t writes = log->snapshot().size();
    const auto why = machine.runTrajectory(rampRun(machine.motors(), {30.0, 0.0, 0.0}, 0.5));
    ASSERT_TRUE(why);
    EXPECT_EQ(why->reason, Refusal::Reason::Controller);
    EXPECT_NE(why->text.indexOf("cannot run a trajectory"), -1) << why->text.toStdString();
    EXPECT_FALSE(machine.isMoving());
    QTest::qWait(50);
    EXPECT_EQ(log->snapshot().size(), writes);
    EXPECT_EQ(machine.position(), (Steps{0, 0, 0}));
    machine.disconnectMachine();
}

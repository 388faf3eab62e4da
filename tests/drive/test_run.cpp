// Trajectory runs: the resampling, GRBL streaming against the emulator (fed planner,
// refused lines, alarms, unplugging, E-stop, cancel) and path runs through the controller
// on the simulated machine.
#include "controller_bench.h"
#include "grbl_emulator.h"
#include "grbl_rig.h"
#include "skipped_time.h"
#include "status_polls.h"
#include "timed_path.h"
#include "recording_output.h"

#include "drive/crank_run.h"
#include "drive/grbl_machine.h"
#include "control/machine_controller.h"
#include "control/machine_session.h"
#include "drive/parport_machine.h"
#include "drive/path_limits.h"
#include "drive/simulated_machine.h"

#include "io/robot_file.h"
#include "motion/gcode.h"
#include "motion/timing.h"
#include "motion/trajectory.h"

#include <QEventLoop>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTest>
#include <QTimer>

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

using namespace rrr::drive;
using namespace rrr::control;
using rrr::test::GrblEmulator;
using rrr::test::TimedPath;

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
struct Samples {
    std::vector<double> t;
    std::vector<CrankDegrees> deg;
};
Samples rampSamples(const MotorSet& motors, const CrankDegrees& rate, double duration_s, const Steps& from = {}) {
    Samples out;
    const CrankDegrees start = degreesOf(motors, from);
    const int n = static_cast<int>(std::lround(duration_s * 1000.0));
    for (int k = 0; k <= n; ++k) {
        const double s = k / 1000.0;
        out.t.push_back(s);
        out.deg.push_back({start[0] + rate[0] * s, start[1] + rate[1] * s, start[2] + rate[2] * s});
    }
    return out;
}

//! The same ramp as a run with a knot every kRunSegment_s at its rounded steps: the streams
//! the machines are tested on, fixed whatever the resampling chooses (tested apart below).
CrankRun rampRun(const MotorSet& motors, const CrankDegrees& rate, double duration_s, const Steps& from = {}) {
    const Samples s = rampSamples(motors, rate, duration_s, from);
    CrankRun run;
    const int every = static_cast<int>(std::lround(kRunSegment_s * 1000.0));
    for (std::size_t k = 0; k < s.t.size(); k += static_cast<std::size_t>(every))
        run.knots.push_back(RunKnot{s.t[k], s.deg[k], stepsFor(motors, s.deg[k]), static_cast<int>(k)});
    if (run.knots.back().sample + 1 != static_cast<int>(s.t.size()))
        run.knots.push_back(RunKnot{s.t.back(), s.deg.back(), stepsFor(motors, s.deg.back()), static_cast<int>(s.t.size()) - 1});
    return run;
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

//! The driver alone on the emulator, with every limit lifted.
struct UnlimitedGrbl : rrr::test::GrblRig {
    explicit UnlimitedGrbl(GrblEmulator::Options eo) : GrblRig(eo, unlimitedMotors(), quickOptions()) {}
};

}  // namespace

TEST(CrankRunResample, KnotsComeOnWholeStepsAtLeastASegmentApart) {
    const MotorSet motors = unlimitedMotors();
    const Samples s = rampSamples(motors, {30.0, -20.0, 25.0}, 1.0);
    const CrankRun run = resampleRun(s.t, s.deg, motors);
    // M1 leads at 72.6 steps/s: three steps take 41 ms, so about 24 segments, not 50.
    ASSERT_GE(run.segments(), 20);
    ASSERT_LE(run.segments(), 25);
    EXPECT_DOUBLE_EQ(run.duration(), 1.0);
    const double perSample = 30.0 * motors[0].stepsPerDegree() / 1000.0;
    for (int k = 1; k <= run.segments(); ++k) {
        const RunKnot& a = run.knots[k - 1];
        const RunKnot& b = run.knots[k];
        EXPECT_GE(b.t_s - a.t_s, kRunSegment_s - 1e-9) << k;
        EXPECT_GE(b.steps[0] - a.steps[0], rrr::kRunMinSteps) << k;
        EXPECT_FALSE(b.dwell);
        // Cranks that turn one way keep their own rounded steps.
        EXPECT_EQ(b.steps, stepsFor(motors, b.deg)) << k;
        // Each knot but the last on a whole step of the lead motor (within a sample's motion).
        if (k < run.segments()) {
            EXPECT_LE(std::abs(b.deg[0] * motors[0].stepsPerDegree() - static_cast<double>(b.steps[0])), perSample + 1e-9) << k;
        }
    }
    EXPECT_NEAR(run.knots.back().deg[0], 30.0, 1e-12);
    EXPECT_NEAR(run.knots.back().deg[1], -20.0, 1e-12);
}

TEST(CrankRunResample, SlowStretchesMergeIntoSegmentsOfThreeSteps) {
    const MotorSet motors = unlimitedMotors();
    // 1 °/s: a step (0.41°) every 0.41 s; 4 s make 9.7 steps: knots at steps 3 and 6, and the
    // last 0.7 step merged into the segment from 6 to the end (10).
    const Samples s = rampSamples(motors, {1.0, 0.0, 0.0}, 4.0);
    const CrankRun run = resampleRun(s.t, s.deg, motors);
    ASSERT_EQ(run.segments(), 3);
    EXPECT_EQ(run.knots[1].steps[0], 3);
    EXPECT_EQ(run.knots[2].steps[0], 6);
    EXPECT_EQ(run.knots[3].steps[0], 10);
    // Each knot's time is where the crank reaches its step: 3 / 2.42 steps/° = 1.24 s.
    EXPECT_NEAR(run.knots[1].t_s, 3.0 / motors[0].stepsPerDegree(), 0.0011);
    EXPECT_NEAR(run.knots[2].t_s, 6.0 / motors[0].stepsPerDegree(), 0.0011);
    // The last knot carries the exact end, whatever was merged into it.
    EXPECT_NEAR(run.knots.back().deg[0], 4.0, 1e-12);
    EXPECT_DOUBLE_EQ(run.duration(), 4.0);
    // Bad input gives no run.
    EXPECT_TRUE(resampleRun({0.0, 0.0}, {CrankDegrees{}, CrankDegrees{}}, motors).knots.empty());
    EXPECT_TRUE(resampleRun({0.0}, {}, motors).knots.empty());
    EXPECT_TRUE(resampleRun({0.0, 1.0}, {CrankDegrees{}, CrankDegrees{NAN, 0, 0}}, motors).knots.empty());
}

TEST(CrankRunResample, AnInvertedMotorCountsDownAndStillStepsOneWay) {
    MotorSet motors = unlimitedMotors();
    motors[1].invert = true;
    const Samples s = rampSamples(motors, {30.0, 20.0, 0.0}, 1.0);
    const CrankRun run = resampleRun(s.t, s.deg, motors);
    ASSERT_GE(run.segments(), 10);
    for (int k = 1; k <= run.segments(); ++k) {
        EXPECT_LT(run.knots[k].steps[1], run.knots[k - 1].steps[1]) << k;
        EXPECT_EQ(run.knots[k].steps, stepsFor(motors, run.knots[k].deg)) << k;
    }
}

TEST(GrblRun, TwoThousandSegmentsKeepThePlannerFed) {
    // 40 s of trajectory at twice the speed: 20 s, 100 lines/s to keep up with (twice what
    // a real run needs); the planner must never run dry. At four times, on a loaded machine
    // the line round trips (three lines fit the RX buffer) fell behind: 1 603 starvations.
    UnlimitedGrbl rig(booted(2.0));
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
    UnlimitedGrbl rig(booted(1.0));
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
    UnlimitedGrbl rig(eo);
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
    ASSERT_TRUE(rrr::test::afterStatusPolls(rig.emu));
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
    UnlimitedGrbl rig(eo);
    ASSERT_TRUE(rig.connect());
    const CrankRun run = rampRun(rig.grbl.motors(), {30.0, -20.0, 25.0}, 3.0);
    ASSERT_FALSE(rig.grbl.runTrajectory(run));
    ASSERT_TRUE(rig.waitEnd(8000));
    EXPECT_EQ(rig.outcomes[0].end, MotionEnd::Aborted);
    EXPECT_NE(rig.outcomes[0].detail.indexOf("Alarm 1"), -1) << rig.outcomes[0].detail.toStdString();
    EXPECT_GE(rig.outcomes[0].runKnot, 0);
    EXPECT_LT(rig.outcomes[0].runKnot, run.segments());
    const int lines = rig.emu.motionLineCount();
    ASSERT_TRUE(rrr::test::afterStatusPolls(rig.emu));
    EXPECT_EQ(rig.emu.motionLineCount(), lines);  // nothing more was streamed into the alarm
}

TEST(GrblRun, AStuckControllerIsStoppedAndTheCauseNamedNotItsEcho) {
    // GRBL reports Run for ever and ignores the feed hold: the drive's stall check stops it
    // with feed hold and soft reset, and the reset provokes ALARM:3 (reset while in motion).
    GrblEmulator::Options eo = booted(1.0);
    eo.fault = GrblEmulator::Fault::Stuck;
    eo.faultAfterMotion_ms = 300;
    UnlimitedGrbl rig(eo);
    ASSERT_TRUE(rig.connect());
    QStringList errors;
    QObject::connect(&rig.grbl, &Machine::error, [&](const QString& e) { errors << e; });
    const CrankRun run = rampRun(rig.grbl.motors(), {30.0, -20.0, 25.0}, 3.0);
    ASSERT_FALSE(rig.grbl.runTrajectory(run));
    ASSERT_TRUE(rig.waitEnd(9000));
    const MotionOutcome& o = rig.outcomes[0];
    const std::string detail = o.detail.toStdString();
    std::cout << "  outcome: " << detail << "\n";
    EXPECT_EQ(o.end, MotionEnd::Aborted) << detail;
    EXPECT_NE(detail.find("no progress for 3.0 s in Run at "), std::string::npos) << detail;
    EXPECT_NE(detail.find("; stopped with feed hold and soft reset"), std::string::npos) << detail;
    EXPECT_NE(detail.find("alarm 3"), std::string::npos) << detail;  // what the reset left behind, after the cause
    EXPECT_EQ(detail.find("Alarm 3:"), std::string::npos) << detail;
    EXPECT_LT(detail.find("no progress"), detail.find("alarm 3"));
    EXPECT_GE(rig.emu.realtimeCount('!'), 1);
    EXPECT_EQ(rig.emu.realtimeCount(0x18), 1);
    // The echo is a message, not an error of its own.
    EXPECT_TRUE(errors.isEmpty()) << errors.join('\n').toStdString();
    EXPECT_EQ(rig.outcomes.size(), 1u);
}

TEST(GrblRun, UnplugMidRunIsLost) {
    GrblEmulator::Options eo = booted(1.0);
    eo.fault = GrblEmulator::Fault::Unplug;
    eo.faultAfterMotion_ms = 300;
    UnlimitedGrbl rig(eo);
    ASSERT_TRUE(rig.connect());
    const CrankRun run = rampRun(rig.grbl.motors(), {30.0, -20.0, 25.0}, 3.0);
    ASSERT_FALSE(rig.grbl.runTrajectory(run));
    ASSERT_TRUE(rig.waitEnd(8000));
    EXPECT_EQ(rig.outcomes[0].end, MotionEnd::Lost) << rig.outcomes[0].detail.toStdString();
    EXPECT_EQ(rig.grbl.state(), MachineState::Disconnected);
}

TEST(GrblRun, CancelStopsAndNothingResumes) {
    UnlimitedGrbl rig(booted(1.0));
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
    ASSERT_TRUE(rrr::test::afterStatusPolls(rig.emu));
    EXPECT_EQ(rig.emu.positionSteps(), at);
    EXPECT_LT(at[0], run.knots.back().steps[0]);
    // The machine takes the next motion at once.
    ASSERT_FALSE(rig.grbl.moveTo(Steps{0, 0, 0}, 90.0));
    EXPECT_TRUE(rig.waitEnd(5000));
}

TEST(GrblRun, RefusedWhenNotAtTheStartOrNotReady) {
    UnlimitedGrbl rig(booted(1.0));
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
    UnlimitedGrbl rig(booted(4.0));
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

// Starts at the thesis home pose (cranks 9.602°, 115.369°, 235.772° in +++); lines 2 and 3.
const char* kSquare = "G0 X0 Y1000 A150\nG1 X40 F6000\nG1 Y1040\n";

//! The simulated machine at 60 °/s and 600 °/s², zeroed at home, recording the run's reports.
struct SimBench : rrr::test::ControllerBench {
    rrr::test::SkippedTime time{session};
    std::vector<RunProgress> progress;
    std::vector<std::pair<MotionOutcome, RunProgress>> ends;
    SimBench() : ControllerBench(60, 600) {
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
    std::vector<FollowChange::Kind> kinds;
    QObject::connect(&b.controller, &MachineController::followChanged, [&](const FollowChange& change) {
        kinds.push_back(change.kind);
        if (change.kind == FollowChange::Kind::Ended) followEnds.push_back(change.why);
    });
    b.controller.setFollow(true);
    ASSERT_FALSE(b.controller.runPath(tp.robot, *tp.path, tp.samples));
    EXPECT_FALSE(b.controller.following());
    ASSERT_EQ(followEnds.size(), 1u);
    EXPECT_EQ(followEnds[0], QStringLiteral("a path run started"));
    EXPECT_EQ(kinds, (std::vector<FollowChange::Kind>{FollowChange::Kind::On, FollowChange::Kind::Ended}));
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
    b.time.pass(1.0);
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
    b.time.pass(1.0);  // a held run's clock stands still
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

namespace {

//! 1 kHz samples of cranks swinging back and forth (every motor reverses), resampled.
CrankRun swingRun(const MotorSet& motors, double duration_s) {
    std::vector<double> t;
    std::vector<CrankDegrees> deg;
    const int n = static_cast<int>(std::lround(duration_s * 1000.0));
    for (int k = 0; k <= n; ++k) {
        const double s = k / 1000.0;
        const double w = 2.0 * M_PI * s / duration_s;
        deg.push_back({20.0 * std::sin(w), -12.0 * std::sin(2.0 * w), 8.0 * (1.0 - std::cos(w))});
        t.push_back(s);
    }
    return resampleRun(t, deg, motors);
}

//! Where each step of motor `i` is due [s from the start] and its direction, by the rule
//! of StepGenerator::runTrajectory: step j of n in a segment at (j − ½)/n of it.
std::vector<std::pair<double, int>> expectedSteps(const CrankRun& run, int i) {
    std::vector<std::pair<double, int>> out;
    for (int k = 1; k <= run.segments(); ++k) {
        const std::int64_t d = run.knots[k].steps[i] - run.knots[k - 1].steps[i];
        const std::int64_t n = std::llabs(d);
        const double ta = run.knots[k - 1].t_s, tb = run.knots[k].t_s;
        for (std::int64_t j = 1; j <= n; ++j)
            out.emplace_back(ta + (static_cast<double>(j) - 0.5) / static_cast<double>(n) * (tb - ta), d > 0 ? 1 : -1);
    }
    return out;
}

struct ParportRig {
    std::shared_ptr<rrr::test::RecordingOutput::Log> log = std::make_shared<rrr::test::RecordingOutput::Log>();
    ParportConfig cfg;
    std::unique_ptr<ParportMachine> machine;
    std::vector<MotionOutcome> outcomes;
    std::vector<int> progress;
    std::vector<MachineState> states;
    explicit ParportRig(const MotorSet& motors = unlimitedMotors()) {
        cfg.realtime = false;
        machine = std::make_unique<ParportMachine>(cfg, motors, std::make_unique<rrr::test::RecordingOutput>(log));
        QObject::connect(machine.get(), &Machine::motionFinished, [this](const MotionOutcome& o) { outcomes.push_back(o); });
        QObject::connect(machine.get(), &Machine::runProgress, [this](int k) { progress.push_back(k); });
        QObject::connect(machine.get(), &Machine::stateChanged, [this](MachineState s) { states.push_back(s); });
        machine->connectMachine();
    }
    bool ended(int timeout_ms) {
        return QTest::qWaitFor([&] { return !outcomes.empty(); }, timeout_ms);
    }
    rrr::test::Decoded decoded() { return rrr::test::decodeStepDir(log->snapshot(), cfg); }
    //! Waits until the step thread has written nothing for `quiet_ms` (it looks at its
    //! requests every millisecond, so 50 ms of silence is fifty looks); false after timeout_ms.
    bool quiet(int quiet_ms = 50, int timeout_ms = 3000) {
        QElapsedTimer since;
        since.start();
        std::size_t writes = log->snapshot().size();
        return QTest::qWaitFor([&] {
            const std::size_t now = log->snapshot().size();
            if (now != writes) {
                writes = now;
                since.restart();
            }
            return since.elapsed() >= quiet_ms;
        }, timeout_ms);
    }
};

}  // namespace

TEST(ParportRun, EverySegmentStepsInItsTimeAndTheRunEndsAtTheLastKnot) {
    ParportRig rig;
    ASSERT_EQ(rig.machine->state(), MachineState::Idle);
    const CrankRun run = swingRun(rig.machine->motors(), 1.5);
    ASSERT_GT(run.segments(), 50);
    const std::int64_t called = monotonicNs();
    ASSERT_FALSE(rig.machine->runTrajectory(run));
    EXPECT_EQ(rig.machine->state(), MachineState::Run);
    ASSERT_TRUE(rig.ended(10000));
    ASSERT_EQ(rig.outcomes.size(), 1u);
    EXPECT_EQ(rig.outcomes[0].end, MotionEnd::Done) << rig.outcomes[0].detail.toStdString();
    EXPECT_EQ(rig.outcomes[0].runKnot, run.segments());
    EXPECT_EQ(rig.machine->position(), run.knots.back().steps);
    EXPECT_EQ(rig.machine->state(), MachineState::Idle);
    ASSERT_FALSE(rig.progress.empty());
    EXPECT_TRUE(std::is_sorted(rig.progress.begin(), rig.progress.end()));
    EXPECT_EQ(rig.progress.back(), run.segments());

    const rrr::test::Decoded d = rig.decoded();
    EXPECT_EQ(d.steps, run.knots.back().steps);
    EXPECT_TRUE(d.violations.empty()) << d.violations.front();
    // Each motor made exactly its steps, in order and direction; each came at its time in
    // its segment. The start is the median offset (the thread wakes up after the call).
    std::vector<double> offsets;
    for (int i = 0; i < 3; ++i) {
        const auto want = expectedSteps(run, i);
        ASSERT_EQ(d.stepTimes[i].size(), want.size()) << "M" << i + 1;
        for (std::size_t k = 0; k < want.size(); ++k) {
            ASSERT_EQ(d.stepSigns[i][k], want[k].second) << "M" << i + 1 << " step " << k;
            offsets.push_back(static_cast<double>(d.stepTimes[i][k] - called) * 1e-9 - want[k].first);
        }
    }
    std::vector<double> sorted = offsets;
    std::sort(sorted.begin(), sorted.end());
    const double start = sorted[sorted.size() / 2];
    EXPECT_GE(start, 0.0);
    EXPECT_LT(start, 0.05);
    std::vector<double> err;
    for (double o : offsets) err.push_back(std::abs(o - start));
    std::sort(err.begin(), err.end());
    // Without real-time priority on a shared machine a few edges come late; most are on time.
    EXPECT_LT(err[err.size() / 2], 0.0005) << "median step lateness";
    EXPECT_LT(err[err.size() * 9 / 10], 0.003) << "90th percentile";
    // The steps of a segment fall inside it (a late edge on a loaded machine may not).
    std::size_t outside = 0;
    for (int i = 0; i < 3; ++i) {
        const auto want = expectedSteps(run, i);
        std::size_t k = 0;
        for (int s = 1; s <= run.segments(); ++s) {
            const std::int64_t n = std::llabs(run.knots[s].steps[i] - run.knots[s - 1].steps[i]);
            for (std::int64_t j = 0; j < n; ++j, ++k) {
                const double at = static_cast<double>(d.stepTimes[i][k] - called) * 1e-9 - start;
                if (at < run.knots[s - 1].t_s - 1e-4 || at > run.knots[s].t_s + 1e-4) ++outside;
            }
        }
    }
    EXPECT_LE(outside, offsets.size() / 100 + 2) << "of " << offsets.size();
}

TEST(ParportRun, HoldStopsAlongThePathAndResumeFinishes) {
    ParportRig rig;
    const CrankRun run = rampRun(rig.machine->motors(), {40.0, -30.0, 20.0}, 2.0);
    ASSERT_FALSE(rig.machine->runTrajectory(run));
    ASSERT_TRUE(QTest::qWaitFor([&] { return !rig.progress.empty() && rig.progress.back() >= 10; }, 5000));
    rig.machine->hold();
    EXPECT_EQ(rig.machine->state(), MachineState::Hold);
    // It slows down (ramp v/a = 0.1 s) and then stays.
    ASSERT_TRUE(rig.quiet());
    const Steps at = rig.machine->position();
    const std::size_t writes = rig.log->snapshot().size();
    QTest::qWait(50);
    EXPECT_EQ(rig.machine->position(), at);
    EXPECT_EQ(rig.log->snapshot().size(), writes);
    EXPECT_TRUE(rig.outcomes.empty());
    EXPECT_NE(at, run.knots.back().steps);
    // On the path: the three motors stopped at the same fraction of their ramps.
    const double f0 = static_cast<double>(at[0]) / static_cast<double>(run.knots.back().steps[0]);
    for (int i = 1; i < 3; ++i)
        EXPECT_NEAR(static_cast<double>(at[i]) / static_cast<double>(run.knots.back().steps[i]), f0, 0.03) << i;
    const std::int64_t lastBeforeHold_ns = rig.log->snapshot().back().t_ns;
    const std::int64_t resumedAt_ns = monotonicNs();
    rig.machine->resume();
    EXPECT_EQ(rig.machine->state(), MachineState::Run);
    ASSERT_TRUE(rig.ended(10000));
    EXPECT_EQ(rig.outcomes[0].end, MotionEnd::Done) << rig.outcomes[0].detail.toStdString();
    EXPECT_EQ(rig.machine->position(), run.knots.back().steps);
    const rrr::test::Decoded d = rig.decoded();
    EXPECT_EQ(d.steps, run.knots.back().steps);
    EXPECT_TRUE(d.violations.empty()) << d.violations.front();
    // Slowing down and starting again, not a dead stop: the intervals around the hold grow.
    const auto& t = d.stepTimes[0];
    std::int64_t widest = 0;
    for (std::size_t k = 1; k < t.size(); ++k) widest = std::max(widest, t[k] - t[k - 1]);
    EXPECT_GT(widest, resumedAt_ns - lastBeforeHold_ns);  // the hold itself
}

TEST(ParportRun, CancelSlowsToAStopAndEndsThere) {
    ParportRig rig;
    const CrankRun run = rampRun(rig.machine->motors(), {40.0, -30.0, 20.0}, 2.0);
    ASSERT_FALSE(rig.machine->runTrajectory(run));
    ASSERT_TRUE(QTest::qWaitFor([&] { return !rig.progress.empty() && rig.progress.back() >= 10; }, 5000));
    rig.machine->cancelRun();
    ASSERT_TRUE(rig.ended(3000));
    EXPECT_EQ(rig.outcomes[0].end, MotionEnd::Cancelled);
    EXPECT_EQ(rig.outcomes[0].detail, "run cancelled");
    EXPECT_GE(rig.outcomes[0].runKnot, 10);
    EXPECT_LT(rig.outcomes[0].runKnot, run.segments());
    const Steps at = rig.machine->position();
    EXPECT_NE(at, run.knots.back().steps);
    const rrr::test::Decoded d = rig.decoded();
    EXPECT_EQ(d.steps, at);
    EXPECT_TRUE(d.violations.empty()) << d.violations.front();
    // A ramp down, not a dead stop: the stop takes ½·v/a of trajectory time (five steps of
    // M1 here), and the last steps come at a falling rate (at most 0.64 of the cruise one
    // by then, so the interval is at least 1.55 times as long).
    const auto& t = d.stepTimes[0];
    ASSERT_GT(t.size(), 10u);
    const auto n = t.size();
    EXPECT_GT(static_cast<double>(t[n - 1] - t[n - 2]), 1.4 * static_cast<double>(t[n / 2 + 1] - t[n / 2]));
    QTest::qWait(50);  // fifty looks of the step thread
    EXPECT_EQ(rig.machine->position(), at);
    // The machine takes the next motion.
    ASSERT_FALSE(rig.machine->moveTo(Steps{0, 0, 0}, 90.0));
    ASSERT_TRUE(QTest::qWaitFor([&] { return rig.outcomes.size() == 2; }, 5000));
    EXPECT_TRUE(rig.outcomes[1].done());
}

TEST(ParportRun, EstopStopsThePulsesAtOnce) {
    ParportRig rig;
    QSignalSpy confirmed(rig.machine.get(), &Machine::emergencyStopFinished);
    const CrankRun run = rampRun(rig.machine->motors(), {40.0, -30.0, 20.0}, 2.0);
    ASSERT_FALSE(rig.machine->runTrajectory(run));
    ASSERT_TRUE(QTest::qWaitFor([&] { return !rig.progress.empty() && rig.progress.back() >= 10; }, 5000));
    const std::int64_t stopAt = monotonicNs();
    rig.machine->emergencyStop();
    ASSERT_TRUE(rig.ended(2000));
    EXPECT_EQ(rig.outcomes[0].end, MotionEnd::Stopped);
    EXPECT_EQ(rig.outcomes[0].detail, "emergency stop");
    ASSERT_TRUE(confirmed.count() == 1 || confirmed.wait(1000));
    const auto writes = rig.log->snapshot();
    // Nothing after the halt but the outputs going idle (within the thread's 1 ms check;
    // the bound allows for a loaded machine without real-time priority).
    EXPECT_LT(writes.back().t_ns - stopAt, 20000000);
    EXPECT_EQ(writes.back().value & 0b010101, 0);
    const Steps at = rig.machine->position();
    EXPECT_EQ(rig.decoded().steps, at);
    QTest::qWait(50);  // fifty looks of the step thread
    EXPECT_EQ(rig.log->snapshot().size(), writes.size());
    EXPECT_NE(at, run.knots.back().steps);
}

TEST(ParportRun, HoldThenEstopStops) {
    ParportRig rig;
    const CrankRun run = rampRun(rig.machine->motors(), {40.0, -30.0, 20.0}, 2.0);
    ASSERT_FALSE(rig.machine->runTrajectory(run));
    ASSERT_TRUE(QTest::qWaitFor([&] { return !rig.progress.empty() && rig.progress.back() >= 5; }, 5000));
    rig.machine->hold();
    ASSERT_TRUE(rig.quiet());  // at rest in the hold
    rig.machine->emergencyStop();
    ASSERT_TRUE(rig.ended(2000));
    EXPECT_EQ(rig.outcomes[0].end, MotionEnd::Stopped);
    EXPECT_EQ(rig.machine->state(), MachineState::Idle);
    rig.machine->resume();
    QTest::qWait(50);  // fifty looks of the step thread
    EXPECT_EQ(rig.decoded().steps, rig.machine->position());
}

TEST(ParportRun, RefusedWhenNotAtTheStartAndSendsNothing) {
    ParportRig rig;
    const std::size_t writes = rig.log->snapshot().size();
    const auto why = rig.machine->runTrajectory(rampRun(rig.machine->motors(), {30.0, 0.0, 0.0}, 0.5, Steps{10, 0, 0}));
    ASSERT_TRUE(why);
    EXPECT_EQ(why->reason, Refusal::Reason::BadRequest);
    EXPECT_FALSE(rig.machine->isMoving());
    QTest::qWait(50);
    EXPECT_EQ(rig.log->snapshot().size(), writes);
}

TEST(ControllerRun, ParportPathRunEndsAtTheLastCranksInSteps) {
    MachineSession session{nullptr, false};
    MotorSet motors = session.motors();
    for (auto& m : motors) m.maxSpeed_deg_s = 60, m.accel_deg_s2 = 600;
    ASSERT_FALSE(session.setMotors(motors));
    auto log = std::make_shared<rrr::test::RecordingOutput::Log>();
    ParportConfig cfg;
    cfg.realtime = false;
    session.useMachine(std::make_unique<ParportMachine>(cfg, motors, std::make_unique<rrr::test::RecordingOutput>(log)),
                       Backend::Parport);
    MachineController controller{&session, std::nullopt};
    std::vector<std::pair<MotionOutcome, RunProgress>> ends;
    QObject::connect(&controller, &MachineController::runFinished,
                     [&](const MotionOutcome& o, const RunProgress& at) { ends.emplace_back(o, at); });
    session.machine()->connectMachine();
    ASSERT_TRUE(QTest::qWaitFor([&] { return session.machine()->state() == MachineState::Idle; }, 2000));
    ASSERT_FALSE(controller.setZero(MachineController::homeCranks()));
    ASSERT_TRUE(QTest::qWaitFor([&] { return session.machine()->position() == controller.commandedSteps(); }, 2000));
    const Steps home = session.machine()->position();
    const TimedPath tp(kSquare, motors);
    ASSERT_FALSE(controller.runPath(tp.robot, *tp.path, tp.samples));
    ASSERT_TRUE(QTest::qWaitFor([&] { return !ends.empty(); }, 15000));
    EXPECT_EQ(ends[0].first.end, MotionEnd::Done) << ends[0].first.detail.toStdString();
    const auto& last = tp.samples.back().angles.crank;
    Steps want{};
    for (int i = 0; i < 3; ++i) want[i] = motors[i].stepsForDegrees(rrr::radToDeg(last[i]));
    EXPECT_EQ(controller.commandedSteps(), want);
    EXPECT_EQ(session.machine()->position(), want);
    EXPECT_EQ(session.machine()->state(), MachineState::Idle);
    // The pulses on the port add up to the same steps, from home.
    const rrr::test::Decoded d = rrr::test::decodeStepDir(log->snapshot(), cfg);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(d.steps[i], want[i] - home[i]) << i;
    EXPECT_TRUE(d.violations.empty()) << d.violations.front();
}

namespace {

//! 1 kHz samples of cranks turning at constant rates for 1.2 s, the pen down from 0.4 s to
//! 0.8 s (up before and after), resampled with the pen.
CrankRun penRun(const MotorSet& motors) {
    std::vector<double> t;
    std::vector<CrankDegrees> deg;
    std::vector<bool> pen;
    for (int k = 0; k <= 1200; ++k) {
        const double s = k / 1000.0;
        t.push_back(s);
        deg.push_back({30.0 * s, -20.0 * s, 25.0 * s});
        pen.push_back(s >= 0.4 && s < 0.8);
    }
    return resampleRun(t, deg, motors, kRunSegment_s, pen);
}

//! The knots before which the pen changes, with the new state.
std::vector<std::pair<int, bool>> penChanges(const CrankRun& run) {
    std::vector<std::pair<int, bool>> out;
    for (int k = 0; k < run.segments(); ++k)
        if (k == 0 || run.penAfter(k) != run.penAfter(k - 1)) out.emplace_back(k, run.penAfter(k));
    return out;
}

}  // namespace

TEST(CrankRunResample, PenChangesAreKnots) {
    const CrankRun run = penRun(unlimitedMotors());
    ASSERT_TRUE(run.pen);
    const auto changes = penChanges(run);
    ASSERT_EQ(changes.size(), 3u);
    EXPECT_FALSE(changes[0].second);
    EXPECT_TRUE(changes[1].second);
    EXPECT_FALSE(changes[2].second);
    // The last sample before each change is a knot: 399 and 799.
    EXPECT_EQ(run.knots[changes[1].first].sample, 399);
    EXPECT_EQ(run.knots[changes[2].first].sample, 799);
    EXPECT_TRUE(resampleRun({0.0, 1.0}, {CrankDegrees{}, CrankDegrees{10, 0, 0}}, unlimitedMotors(), kRunSegment_s, {true}).knots.empty());
}

TEST(GrblRun, PenCommandsReachTheSpindleInOrderWithTheMotion) {
    UnlimitedGrbl rig(booted(1.0));
    ASSERT_TRUE(rig.connect());
    std::vector<bool> pens;
    QObject::connect(&rig.grbl, &Machine::penChanged, [&](bool down) { pens.push_back(down); });
    const CrankRun run = penRun(rig.grbl.motors());
    const auto changes = penChanges(run);
    ASSERT_FALSE(rig.grbl.runTrajectory(run));
    ASSERT_TRUE(rig.waitEnd(10000));
    EXPECT_EQ(rig.outcomes[0].end, MotionEnd::Done) << rig.outcomes[0].detail.toStdString();
    EXPECT_EQ(rig.emu.positionSteps(), run.knots.back().steps);
    // The spindle enable: off at the start, on and off where the pen changes, off at the end;
    // each at the knot's steps, after that knot's motion line and before the next one's.
    const auto events = rig.emu.spindleEvents();
    ASSERT_EQ(events.size(), changes.size() + 1);
    for (std::size_t k = 0; k < changes.size(); ++k) {
        EXPECT_EQ(events[k].on, changes[k].second) << k;
        EXPECT_EQ(events[k].steps, run.knots[changes[k].first].steps) << k;
        EXPECT_EQ(events[k].motionLines, changes[k].first) << k;
    }
    EXPECT_FALSE(events.back().on);
    EXPECT_EQ(events.back().steps, run.knots.back().steps);
    EXPECT_EQ(events.back().motionLines, run.segments());
    EXPECT_FALSE(rig.emu.spindleOn());
    EXPECT_EQ(pens, (std::vector<bool>{false, true, false}));
    EXPECT_EQ(rig.grbl.penDown(), false);
    // The pen lines end a planner's stretch on purpose: no starvation counted.
    EXPECT_EQ(rig.emu.plannerStarvations(), 0);
}

TEST(ParportRun, PenPinMovesAtRestAndTheRunWaitsForItToSettle) {
    auto log = std::make_shared<rrr::test::RecordingOutput::Log>();
    ParportConfig cfg;
    cfg.realtime = false;
    cfg.pen = *parsePin("!D6");
    cfg.penSettle_ns = 80000000;
    ParportMachine machine(cfg, unlimitedMotors(), std::make_unique<rrr::test::RecordingOutput>(log));
    std::vector<bool> pens;
    QObject::connect(&machine, &Machine::penChanged, [&](bool down) { pens.push_back(down); });
    QSignalSpy done(&machine, &Machine::motionFinished);
    machine.connectMachine();
    const CrankRun run = penRun(machine.motors());
    const auto changes = penChanges(run);
    ASSERT_FALSE(machine.runTrajectory(run));
    ASSERT_TRUE(done.wait(10000));
    EXPECT_TRUE(done[0][0].value<MotionOutcome>().done()) << done[0][0].value<MotionOutcome>().detail.toStdString();
    EXPECT_EQ(machine.position(), run.knots.back().steps);
    const auto writes = log->snapshot();
    // Pen level changes (inverted pin: low is down), with the steps made before each.
    std::vector<std::pair<std::int64_t, bool>> levels;
    bool last = true;  // idle: up, so the inverted pin is high
    bool first = true;
    for (const auto& w : writes) {
        if (w.control) continue;
        const bool down = ((w.value >> 6) & 1) == 0;
        if (first || down != !last) levels.emplace_back(w.t_ns, down);
        first = false;
        last = !down;
    }
    // Down at the first change knot, up at the second, and up at the end (already up).
    std::vector<std::pair<std::int64_t, bool>> downs;
    for (std::size_t k = 1; k < levels.size(); ++k)
        if (levels[k].second != levels[k - 1].second) downs.push_back(levels[k]);
    ASSERT_EQ(downs.size(), 2u);
    EXPECT_TRUE(downs[0].second);
    EXPECT_FALSE(downs[1].second);
    const rrr::test::Decoded d = rrr::test::decodeStepDir(writes, cfg);
    EXPECT_TRUE(d.violations.empty()) << d.violations.front();
    for (int c = 0; c < 2; ++c) {
        const Steps at = run.knots[changes[c + 1].first].steps;
        const std::int64_t when = downs[c].first;
        for (int i = 0; i < 3; ++i) {
            const auto& times = d.stepTimes[i];
            const auto before = std::count_if(times.begin(), times.end(), [&](std::int64_t t) { return t < when; });
            EXPECT_EQ(before, std::llabs(at[i])) << "change " << c << " M" << i + 1;  // each motor turns one way
            // Nothing moves until the pen has settled.
            const auto after = std::find_if(times.begin(), times.end(), [&](std::int64_t t) { return t > when; });
            if (after != times.end()) {
                EXPECT_GE(*after - when, cfg.penSettle_ns) << "change " << c << " M" << i + 1;
            }
        }
    }
    EXPECT_EQ(pens, (std::vector<bool>{false, true, false}));
}

TEST(ControllerRun, SimulatedMachineReportsThePen) {
    SimBench b;
    std::vector<bool> pens;
    QObject::connect(b.session.machine(), &Machine::penChanged, [&](bool down) { pens.push_back(down); });
    // Travel to the start with the pen up, draw the two sides, lift.
    const TimedPath tp("G0 X0 Y1000 A150\nM3\nG1 X40 F6000\nG1 Y1040\nM5\n", b.session.motors());
    ASSERT_FALSE(b.controller.runPath(tp.robot, *tp.path, tp.samples));
    ASSERT_TRUE(b.ended());
    EXPECT_EQ(b.ends[0].first.end, MotionEnd::Done) << b.ends[0].first.detail.toStdString();
    // Up for the travel to the start, down for the drawing, up at the end.
    EXPECT_EQ(pens, (std::vector<bool>{false, true, false}));
    EXPECT_EQ(b.session.machine()->penDown(), false);
}

namespace {

//! 1 kHz samples from zero: M1 turns at 30 °/s for 0.4 s, the path waits 0.3 s (a dwell, its
//! samples marked), and M1 turns on for 0.4 s; resampled with the dwell.
CrankRun dwellRun(const MotorSet& motors) {
    std::vector<double> t;
    std::vector<CrankDegrees> deg;
    std::vector<bool> dwell;
    for (int k = 0; k <= 1100; ++k) {
        const double turned = k < 400 ? 0.03 * k : k < 700 ? 12.0 : 12.0 + 0.03 * (k - 700);
        t.push_back(k * 0.001);
        deg.push_back({turned, 0.0, 0.0});
        dwell.push_back(k >= 400 && k < 700);
    }
    return resampleRun(t, deg, motors, kRunSegment_s, {}, dwell);
}

//! The run's dwell segment (the knot that ends it), or -1.
int dwellKnot(const CrankRun& run) {
    for (int k = 1; k <= run.segments(); ++k)
        if (run.knots[k].dwell) return k;
    return -1;
}

}  // namespace

TEST(CrankRunResample, APathDwellIsASegmentOfItsOwnThatMovesNoStep) {
    const MotorSet motors = unlimitedMotors();
    const CrankRun run = dwellRun(motors);
    const int k = dwellKnot(run);
    ASSERT_GT(k, 0);
    EXPECT_EQ(run.knots[k].steps, run.knots[k - 1].steps);
    EXPECT_EQ(run.knots[k].steps[0], motors[0].stepsForDegrees(12.0));
    EXPECT_NEAR(run.knots[k].t_s - run.knots[k - 1].t_s, 0.3, 0.0011);
    for (int j = 1; j <= run.segments(); ++j)
        if (j != k) {
            EXPECT_NE(run.knots[j].steps, run.knots[j - 1].steps) << j;
        }
    EXPECT_DOUBLE_EQ(run.duration(), 1.1);
}

TEST(SimulatedRun, ADwellHoldsTheMotorsAtRestForItsTime) {
    MotorSet motors = unlimitedMotors();
    SimulatedMachine sim(motors);
    const auto clock = std::make_shared<ManualClock>(50 * 1000000000LL);
    sim.setClock(clock);
    sim.connectMachine();
    ASSERT_EQ(sim.position(), Steps{});
    const CrankRun run = dwellRun(motors);
    const int k = dwellKnot(run);
    ASSERT_GT(k, 0);
    const double from = run.knots[k - 1].t_s, to = run.knots[k].t_s;
    QSignalSpy done(&sim, &Machine::motionFinished);
    ASSERT_FALSE(sim.runTrajectory(run));
    // Before the dwell the motor turns, through it it stands at the dwell's steps, after it
    // it turns on; the run ends at its time.
    std::vector<std::pair<double, Steps>> seen;
    // (Whole milliseconds of simulated time: 5 ms, then 10 ms steps.)
    clock->advance(5 * 1000000LL);
    for (int ms = 5; ms < 1200; ms += 10) {
        const double at = ms / 1000.0;
        if (ms > 5) clock->advance(10 * 1000000LL);
        sim.advance();
        seen.emplace_back(at, sim.position());
    }
    for (const auto& [at, steps] : seen) {
        if (at > from + 0.01 && at < to - 0.01) {
            EXPECT_EQ(steps, run.knots[k].steps) << at;
        } else if (at < from - 0.1 || (at > to + 0.1 && at < 1.0)) {
            EXPECT_NE(steps, run.knots[k].steps) << at;
        }
    }
    ASSERT_EQ(done.count(), 1);
    EXPECT_TRUE(done[0][0].value<MotionOutcome>().done());
    EXPECT_EQ(sim.position(), run.knots.back().steps);
}

TEST(ParportRun, ADwellMakesNoStepForItsTime) {
    ParportRig rig;
    const CrankRun run = dwellRun(rig.machine->motors());
    const int k = dwellKnot(run);
    ASSERT_GT(k, 0);
    ASSERT_FALSE(rig.machine->runTrajectory(run));
    ASSERT_TRUE(rig.ended(10000));
    EXPECT_EQ(rig.outcomes[0].end, MotionEnd::Done) << rig.outcomes[0].detail.toStdString();
    const rrr::test::Decoded d = rig.decoded();
    EXPECT_TRUE(d.violations.empty()) << d.violations.front();
    EXPECT_EQ(d.steps, run.knots.back().steps);
    // The longest pause between M1's steps is the dwell, after exactly the dwell's steps.
    const auto& times = d.stepTimes[0];
    ASSERT_GT(times.size(), 10u);
    std::size_t widest = 1;
    for (std::size_t j = 1; j < times.size(); ++j)
        if (times[j] - times[j - 1] > times[widest] - times[widest - 1]) widest = j;
    EXPECT_EQ(static_cast<std::int64_t>(widest), run.knots[k].steps[0]);
    EXPECT_GE(static_cast<double>(times[widest] - times[widest - 1]) * 1e-9, run.knots[k].t_s - run.knots[k - 1].t_s);
}

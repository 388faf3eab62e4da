// Parallel port: the step generator against a recording port, decoded back into steps.
#include "recording_output.h"

#include "control/machine_session.h"
#include "drive/parport.h"
#include "drive/parport_machine.h"
#include "drive/parport_settings.h"
#include "drive/profile.h"
#include "drive/step_generator.h"

#include <QSettings>
#include <QSignalSpy>
#include <QTest>
#include <QTranslator>

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <thread>

using namespace rrr::drive;
using namespace rrr::control;
using rrr::test::Decoded;
using rrr::test::RecordingOutput;

namespace {

MotorSet brisk() {
    MotorSet motors;
    for (auto& m : motors) {
        m.maxSpeed_deg_s = 400;   // ≈ 970 steps/s
        m.accel_deg_s2 = 4000;
    }
    return motors;
}

bool waitIdle(const StepGenerator& g, int timeout_ms = 10000) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
    while (g.busy()) {
        if (std::chrono::steady_clock::now() > end) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return true;
}

//! Waits (the step thread is real) until motor `motor` has made at least `steps` steps.
bool waitSteps(const StepGenerator& g, int motor, std::int64_t steps, int timeout_ms = 5000) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
    while (std::abs(g.position()[motor]) < steps) {
        if (std::chrono::steady_clock::now() > end) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return true;
}

std::string joined(const std::vector<std::string>& v) {
    std::string s;
    for (std::size_t i = 0; i < v.size() && i < 5; ++i) s += v[i] + "; ";
    return s;
}

}  // namespace

TEST(Parport, PinNames) {
    auto p = parsePin("!D5");
    ASSERT_TRUE(p);
    EXPECT_EQ(p->port, Pin::Port::Data);
    EXPECT_EQ(p->bit, 5);
    EXPECT_TRUE(p->invert);
    EXPECT_EQ(pinName(*p), "!D5");
    EXPECT_EQ(parsePin("c3")->port, Pin::Port::Control);
    for (const char* bad : {"D8", "C4", "X1", "", "D", "D12", "!"}) EXPECT_FALSE(parsePin(bad)) << bad;
}

TEST(Parport, ConfigRejectsPinsUsedTwice) {
    ParportConfig c;
    c.dir[2] = c.step[0];
    auto e = c.validate();
    ASSERT_TRUE(e);
    EXPECT_NE(e->find("M3 direction"), std::string::npos) << *e;
    EXPECT_NE(e->find("D0"), std::string::npos) << *e;
    c = {};
    c.stepLength_ns = -1;
    EXPECT_TRUE(c.validate());
}

TEST(Parport, PpdevErrorsAreExplained) {
    PpdevOutput out;
    auto e = out.open("/dev/rrr-no-such-parport");
    ASSERT_TRUE(e);
    EXPECT_NE(e->find("no such device"), std::string::npos) << *e;
    EXPECT_NE(e->find("/dev/rrr-no-such-parport"), std::string::npos);
    EXPECT_FALSE(out.isOpen());
    // A device that is not a parallel port fails at the claim.
    e = out.open("/dev/null");
    ASSERT_TRUE(e);
    EXPECT_NE(e->find("PPEXCL"), std::string::npos) << *e;
    EXPECT_NE(e->find("not a parallel port"), std::string::npos) << *e;
    EXPECT_NE(explainParportError("/dev/parport0", EACCES, "open").find("'lp' group"), std::string::npos);
    EXPECT_NE(explainParportError("/dev/parport0", EBUSY, "PPCLAIM").find("another driver"), std::string::npos);
}

TEST(Parport, MachineReportsMissingDevice) {
    ParportConfig c;
    c.device = "/dev/rrr-no-such-parport";
    ParportMachine machine(c, brisk());
    QSignalSpy errors(&machine, &Machine::error);
    machine.connectMachine();
    ASSERT_EQ(errors.count(), 1);
    EXPECT_TRUE(errors[0][0].toString().contains("no such device"));
    EXPECT_EQ(machine.state(), MachineState::Disconnected);
}

TEST(StepGenerator, StepDirMoveDecodesToTheTargetWithinTimingLimits) {
    auto log = std::make_shared<RecordingOutput::Log>();
    ParportConfig cfg;
    cfg.realtime = false;
    StepGenerator gen(std::make_unique<RecordingOutput>(log), cfg);
    ASSERT_FALSE(gen.start());
    EXPECT_EQ(log->openedDevice, "/dev/parport0");
    const MotorSet motors = brisk();
    const Steps target{300, -180, 75};
    ASSERT_TRUE(gen.move(target, 900.0, motors));
    ASSERT_TRUE(waitIdle(gen));
    // And back through zero: every direction flips.
    const Steps back{-40, 20, -10};
    ASSERT_TRUE(gen.move(back, 900.0, motors));
    ASSERT_TRUE(waitIdle(gen));
    gen.stop();
    EXPECT_FALSE(log->open);
    const Decoded d = rrr::test::decodeStepDir(log->snapshot(), cfg);
    EXPECT_EQ(gen.position(), back);
    EXPECT_EQ(d.steps, back);
    EXPECT_TRUE(d.violations.empty()) << joined(d.violations);
    EXPECT_EQ(d.stepTimes[0].size(), 300u + 340u);
    // Speed ramps: the first intervals are longer than the cruise ones.
    const auto& t = d.stepTimes[0];
    EXPECT_GT(t[1] - t[0], 2 * (t[150] - t[149]));
    EXPECT_GT(gen.jitter().count, 0u);
}

// On a clock that jumps to each sleep's end the thread makes every edge exactly when it is
// due: no lateness at all, the same writes at the same times on every run, and the move
// lasts the profile's time. Simulated time, so this takes no longer than computing it.
TEST(StepGenerator, OnSimulatedTimeEveryEdgeIsOnItsScheduleAndRunsRepeat) {
    const MotorSet motors = brisk();
    const Steps target{600, -250, 90};
    ParportConfig cfg;
    cfg.realtime = false;
    const auto record = [&](JitterStats& jitter, std::int64_t& start_ns) {
        auto clock = std::make_shared<ManualClock>(5 * 1000000000LL, ManualClock::Sleeps::Jump);
        auto log = std::make_shared<RecordingOutput::Log>();
        StepGenerator gen(std::make_unique<RecordingOutput>(log, clock), cfg, clock);
        EXPECT_FALSE(gen.start());
        start_ns = clock->now_ns();
        EXPECT_TRUE(gen.move(target, 900.0, motors));
        EXPECT_TRUE(waitIdle(gen));
        EXPECT_EQ(gen.position(), target);
        jitter = gen.jitter();
        gen.stop();
        return log->snapshot();
    };
    JitterStats first{}, second{};
    std::int64_t start1 = 0, start2 = 0;
    const auto a = record(first, start1);
    const auto b = record(second, start2);
    ASSERT_FALSE(a.empty());
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        ASSERT_EQ(a[i].t_ns, b[i].t_ns) << "write " << i;
        ASSERT_EQ(a[i].value, b[i].value) << "write " << i;
        ASSERT_EQ(a[i].control, b[i].control) << "write " << i;
    }
    EXPECT_EQ(first.count, second.count);
    EXPECT_GT(first.count, 0u);
    EXPECT_EQ(first.max_us, 0.0);
    const Decoded d = rrr::test::decodeStepDir(a, cfg);
    EXPECT_EQ(d.steps, target);
    EXPECT_TRUE(d.violations.empty()) << joined(d.violations);
    // Each step's rising edge is where the profile puts it, to the nanosecond, after the
    // direction setup; the last one within a step's time of the profile's end.
    const CoordinatedMove move(Steps{}, target, 900.0, motors);
    const std::int64_t t0 = start1 + cfg.dirSetup_ns;
    for (int m = 0; m < 3; ++m) {
        ASSERT_EQ(d.stepTimes[m].size(), static_cast<std::size_t>(std::abs(target[m]))) << "M" << m + 1;
        for (std::size_t k = 0; k < d.stepTimes[m].size(); ++k) {
            const auto due = move.profile().timeAt(move.pathOfStep(m, static_cast<std::int64_t>(k) + 1));
            ASSERT_TRUE(due);
            ASSERT_EQ(d.stepTimes[m][k], t0 + std::llround(*due * 1e9)) << "M" << m + 1 << " step " << k + 1;
        }
    }
    EXPECT_NEAR(static_cast<double>(d.stepTimes[0].back() - t0) * 1e-9, move.profile().duration(), 0.02);
}

TEST(StepGenerator, InvertedPinsAndCustomTimings) {
    auto log = std::make_shared<RecordingOutput::Log>();
    ParportConfig cfg;
    cfg.realtime = false;
    cfg.step[1] = *parsePin("!C2");
    cfg.dir[1] = *parsePin("!D7");
    cfg.stepLength_ns = 50000;
    cfg.stepSpace_ns = 30000;
    cfg.dirSetup_ns = 100000;
    cfg.dirHold_ns = 100000;
    StepGenerator gen(std::make_unique<RecordingOutput>(log), cfg);
    ASSERT_FALSE(gen.start());
    ASSERT_TRUE(gen.move({-25, 60, 0}, 500.0, brisk()));
    ASSERT_TRUE(waitIdle(gen));
    ASSERT_TRUE(gen.move({0, -60, 5}, 500.0, brisk()));
    ASSERT_TRUE(waitIdle(gen));
    gen.stop();
    const Decoded d = rrr::test::decodeStepDir(log->snapshot(), cfg);
    EXPECT_EQ(d.steps, (Steps{0, -60, 5}));
    EXPECT_TRUE(d.violations.empty()) << joined(d.violations);
    // The decoder does catch a broken rule: demanding longer pulses fails.
    ParportConfig stricter = cfg;
    stricter.stepLength_ns = 5000000;
    EXPECT_FALSE(rrr::test::decodeStepDir(log->snapshot(), stricter).violations.empty());
}

class PhaseModes : public ::testing::TestWithParam<DriveMode> {};

TEST_P(PhaseModes, SequencesDecodeToTheTarget) {
    auto log = std::make_shared<RecordingOutput::Log>();
    ParportConfig cfg;
    cfg.realtime = false;
    cfg.mode = GetParam();
    StepGenerator gen(std::make_unique<RecordingOutput>(log), cfg);
    ASSERT_FALSE(gen.start());
    ASSERT_TRUE(gen.move({37, -22, 13}, 800.0, brisk()));
    ASSERT_TRUE(waitIdle(gen));
    ASSERT_TRUE(gen.move({30, -10, -3}, 800.0, brisk()));
    ASSERT_TRUE(waitIdle(gen));
    gen.stop();
    const auto writes = log->snapshot();
    const Decoded d = rrr::test::decodePhases(writes, cfg);
    EXPECT_EQ(d.steps, (Steps{30, -10, -3}));
    EXPECT_TRUE(d.violations.empty()) << joined(d.violations);
    // M3 is on the control port: its pins were written there.
    bool control = false;
    for (const auto& w : writes) control |= w.control;
    EXPECT_TRUE(control);
}

INSTANTIATE_TEST_SUITE_P(Bipolar, PhaseModes, ::testing::Values(DriveMode::FullStep, DriveMode::HalfStep));

TEST(StepGenerator, SequencesAreBipolar) {
    // Full step: two coils on in every state; half step alternates one and two.
    for (auto p : fullStepSequence()) EXPECT_EQ(__builtin_popcount(p), 2);
    for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(__builtin_popcount(halfStepSequence()[i]), i % 2 ? 2 : 1);
    // Never both ends of a coil driven high (a short through the H-bridge).
    for (auto p : halfStepSequence()) {
        EXPECT_NE(p & 0b0011, 0b0011);
        EXPECT_NE(p & 0b1100, 0b1100);
    }
}

TEST(StepGenerator, HaltClearsStepOutputsAtOnce) {
    auto log = std::make_shared<RecordingOutput::Log>();
    ParportConfig cfg;
    cfg.realtime = false;
    StepGenerator gen(std::make_unique<RecordingOutput>(log), cfg);
    ASSERT_FALSE(gen.start());
    ASSERT_TRUE(gen.move({5000, 5000, 5000}, 900.0, brisk()));
    ASSERT_TRUE(waitSteps(gen, 0, 100));
    const std::int64_t haltAt = monotonicNs();
    gen.halt();
    ASSERT_TRUE(waitIdle(gen, 1000));
    const auto writes = log->snapshot();
    ASSERT_FALSE(writes.empty());
    // The last write leaves every step pin low and came at the next 1 ms check of the
    // thread; the bound allows for scheduling delays of a loaded machine without
    // real-time priority (bench_drive measures the real timing).
    EXPECT_LT(writes.back().t_ns - haltAt, 20000000);
    EXPECT_EQ(writes.back().value & 0b010101, 0);
    EXPECT_TRUE(gen.lastMoveHalted());
    const Steps p = gen.position();
    EXPECT_GT(p[0], 0);
    EXPECT_LT(p[0], 5000);
    const Decoded d = rrr::test::decodeStepDir(writes, cfg);
    EXPECT_EQ(d.steps, p);
    gen.stop();
}

TEST(StepGenerator, CancelDeceleratesToAStop) {
    auto log = std::make_shared<RecordingOutput::Log>();
    ParportConfig cfg;
    cfg.realtime = false;
    StepGenerator gen(std::make_unique<RecordingOutput>(log), cfg);
    ASSERT_FALSE(gen.start());
    MotorSet motors = brisk();
    for (auto& m : motors) m.accel_deg_s2 = 1000;
    ASSERT_TRUE(gen.move({4000, 0, 0}, 900.0, motors));
    // Well into the cruise (the ramp up takes about 110 steps at 1000°/s²).
    ASSERT_TRUE(waitSteps(gen, 0, 300));
    gen.cancel();
    ASSERT_TRUE(waitIdle(gen, 3000));
    gen.stop();
    const Decoded d = rrr::test::decodeStepDir(log->snapshot(), cfg);
    const auto& t = d.stepTimes[0];
    ASSERT_GT(t.size(), 20u);
    EXPECT_LT(t.size(), 4000u);
    EXPECT_EQ(d.steps[0], gen.position()[0]);
    // The last intervals grow: a ramp down, not a dead stop.
    const auto n = t.size();
    EXPECT_GT(t[n - 1] - t[n - 2], 2 * (t[n / 2 + 1] - t[n / 2]));
}

TEST(ParportMachine, MovesThroughTheMachineInterface) {
    auto log = std::make_shared<RecordingOutput::Log>();
    ParportConfig cfg;
    cfg.realtime = false;
    ParportMachine machine(cfg, brisk(), std::make_unique<RecordingOutput>(log));
    machine.connectMachine();
    ASSERT_EQ(machine.state(), MachineState::Idle);
    QSignalSpy done(&machine, &Machine::motionFinished);
    const Steps target{120, 60, -30};
    ASSERT_FALSE(machine.moveTo(target, 300.0));
    ASSERT_TRUE(done.wait(5000));
    EXPECT_TRUE(done[0][0].value<MotionOutcome>().done());
    EXPECT_EQ(machine.position(), target);
    machine.setZero({0, 0, 0});
    EXPECT_EQ(machine.position(), (Steps{0, 0, 0}));
    // E-stop during a jog.
    ASSERT_FALSE(machine.jogContinuous(0, +1, 100.0));
    ASSERT_TRUE(QTest::qWaitFor([&] { return machine.position()[0] >= 10; }, 3000));
    machine.emergencyStop();
    ASSERT_TRUE(done.wait(2000));
    EXPECT_EQ(done[1][0].value<MotionOutcome>().end, MotionEnd::Stopped);
    EXPECT_EQ(done[1][0].value<MotionOutcome>().detail, "emergency stop");
    machine.disconnectMachine();
    EXPECT_FALSE(log->open);
}

TEST(ParportSettings, RoundTripAndBadValues) {
    QSettings s(QSettings::IniFormat, QSettings::UserScope, "rrr-studio-tests", "parport");
    s.clear();
    ParportConfig c;
    c.device = "/dev/parport1";
    c.mode = DriveMode::HalfStep;
    c.step[0] = *parsePin("!D6");
    c.phase[2][1] = *parsePin("!C1");
    c.dirSetup_ns = 35000;
    c.realtime = false;
    saveParportConfig(s, c);
    const ParportConfig back = loadParportConfig(s);
    EXPECT_EQ(back.device, "/dev/parport1");
    EXPECT_EQ(back.mode, DriveMode::HalfStep);
    EXPECT_EQ(back.step[0], c.step[0]);
    EXPECT_EQ(back.phase[2][1], c.phase[2][1]);
    EXPECT_EQ(back.dirSetup_ns, 35000);
    EXPECT_FALSE(back.realtime);
    EXPECT_FALSE(back.pen);  // no pen output unless one is chosen
    // The pen pin (phase modes use all twelve outputs, so in step/direction mode).
    ParportConfig withPen;
    withPen.pen = *parsePin("!C3");
    withPen.penSettle_ns = 250000000;
    saveParportConfig(s, withPen);
    EXPECT_EQ(s.value("drive/parport/pen").toString(), "!C3");
    const ParportConfig penBack = loadParportConfig(s);
    ASSERT_TRUE(penBack.pen);
    EXPECT_EQ(*penBack.pen, *withPen.pen);
    EXPECT_EQ(penBack.penSettle_ns, 250000000);
    saveParportConfig(s, c);
    // The pen pin cannot be a step pin.
    ParportConfig penOnStep = c;
    penOnStep.mode = DriveMode::StepDir;
    penOnStep.pen = penOnStep.step[1];
    ASSERT_TRUE(penOnStep.validate());
    EXPECT_NE(penOnStep.validate()->find("pen"), std::string::npos);
    EXPECT_EQ(s.value("drive/parport/step1").toString(), "!D6");
    // Unreadable values keep the defaults; clashing pins fall back to the default set.
    s.setValue("drive/parport/mode", "warp");
    s.setValue("drive/parport/stepLength_ns", -5);
    EXPECT_EQ(loadParportConfig(s).mode, DriveMode::StepDir);
    EXPECT_EQ(loadParportConfig(s).stepLength_ns, 20000);
    s.setValue("drive/parport/mode", "step-dir");
    s.setValue("drive/parport/dir2", "D2");  // the step pin of M2 too
    const ParportConfig clash = loadParportConfig(s);
    EXPECT_FALSE(clash.validate());
    EXPECT_EQ(clash.step, ParportConfig{}.step);
    EXPECT_EQ(clash.device, "/dev/parport1");
    EXPECT_EQ(parseDriveMode("Full-Step"), DriveMode::FullStep);
    EXPECT_FALSE(parseDriveMode("microstep"));
    s.clear();
}

namespace {

//! A translator that marks every text of one context, to see which texts go through it.
class MarkingTranslator : public QTranslator {
public:
    QString translate(const char* context, const char* source, const char*, int) const override {
        if (QLatin1String(context) != QLatin1String("rrr::drive::ParportConfig")) return {};
        return QStringLiteral("«") + QString::fromUtf8(source) + QStringLiteral("»");
    }
    bool isEmpty() const override { return false; }
};

}  // namespace

TEST(ParportSettings, ProblemsReachTheUserTranslated) {
    ParportConfig c;
    c.mode = DriveMode::StepDir;
    c.dir[2] = c.step[0];
    // Untranslated, the words of validate().
    ASSERT_TRUE(c.validate());
    ASSERT_TRUE(validateParport(c));
    EXPECT_EQ(validateParport(c)->toStdString(), *c.validate());
    EXPECT_EQ(*c.validate(), "M3 direction: pin " + pinName(Pin{c.step[0].port, c.step[0].bit, false}) + " is used twice");
    MarkingTranslator marks;
    ASSERT_TRUE(QCoreApplication::installTranslator(&marks));
    const QString twice = *validateParport(c);
    ParportConfig phases;
    phases.mode = DriveMode::HalfStep;
    phases.phase[1][3] = phases.phase[0][0];
    const QString phase = *validateParport(phases);
    ParportConfig pen;
    pen.mode = DriveMode::StepDir;
    pen.pen = pen.step[1];
    const QString penText = *validateParport(pen);
    ParportConfig late;
    late.penSettle_ns = 6000000000LL;
    const QString settle = *validateParport(late);
    QCoreApplication::removeTranslator(&marks);
    // Every part of the message went through the translator, the pin's name put in.
    const std::string step1 = pinName(Pin{c.step[0].port, c.step[0].bit, false});
    EXPECT_EQ(twice.toStdString(), "««M3 direction»: pin " + step1 + " is used twice»");
    EXPECT_EQ(phase.toStdString(), "««M2 phase 4»: pin " + pinName(Pin{phases.phase[0][0].port, phases.phase[0][0].bit, false}) + " is used twice»");
    EXPECT_EQ(penText.toStdString(), "««pen»: pin " + pinName(Pin{pen.step[1].port, pen.step[1].bit, false}) + " is used twice»");
    EXPECT_EQ(settle.toStdString(), "«the pen's settle time must be 0 to 5 s»");
    // The session refuses with the same words.
    MachineSession session(nullptr, false);
    const auto why = session.setParportConfig(c);
    ASSERT_TRUE(why);
    EXPECT_EQ(*why, validateParport(c));
}

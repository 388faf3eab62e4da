// Motor settings, profiles and coordinated moves: the arithmetic every backend shares.
#include "control/machine_controller.h"
#include "control/machine_session.h"
#include "drive/motor_settings.h"
#include "drive/profile.h"
#include "drive/simulated_machine.h"

#include <QSettings>
#include <QTest>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

using namespace rrr::drive;
using namespace rrr::control;

TEST(MotorSettings, DefaultsMatchThePrototype) {
    MotorSettings m;
    EXPECT_EQ(m.stepsPerRev, 200);
    EXPECT_EQ(m.microsteps, 1);
    EXPECT_DOUBLE_EQ(m.gearRatio, 122.0 / 28.0);
    // 200 steps per motor turn × 122/28 motor turns per crank turn.
    EXPECT_NEAR(m.stepsPerDegree() * 360.0, 871.428571, 1e-5);
}

TEST(MotorSettings, AngleStepRoundTripIsExact) {
    MotorSettings m;
    m.microsteps = 16;
    for (std::int64_t n = -50000; n <= 50000; n += 7) EXPECT_EQ(m.toSteps(m.toRadians(n)), n);
    m.invert = true;
    EXPECT_EQ(m.toSteps(rrr::degToRad(90.0)), -std::llround(90.0 * m.stepsPerDegree()));
    EXPECT_NEAR(m.toDegrees(m.toSteps(rrr::degToRad(90.0))), 90.0, 0.5 / m.stepsPerDegree());
}

TEST(MotorSettings, AbsoluteTargetsDoNotDrift) {
    // 10 000 jogs of 0.1° each: rounding the absolute angle once lands on 1000°, where
    // summing rounded 0.1° increments (0 steps each at 2.42 steps/°) would never move.
    MotorSettings m;
    double angle = 0.0;
    for (int i = 0; i < 10000; ++i) angle += rrr::degToRad(0.1);
    EXPECT_EQ(m.toSteps(angle), std::llround(1000.0 * m.stepsPerDegree()));
    EXPECT_EQ(std::llround(0.1 * m.stepsPerDegree()), 0);
}

TEST(MotorSettings, SoftLimitMessagesNameMotorAndLimit) {
    MotorSet motors;
    motors[1].minDeg = -10;
    motors[1].maxDeg = 200;
    Steps t{0, motors[1].toSteps(rrr::degToRad(250.0)), 0};
    auto why = softLimitViolation(motors, t);
    ASSERT_TRUE(why);
    EXPECT_TRUE(why->contains("M2")) << why->toStdString();
    EXPECT_TRUE(why->contains("above")) << why->toStdString();
    EXPECT_TRUE(why->contains("200.00")) << why->toStdString();
    t[1] = motors[1].toSteps(rrr::degToRad(-20.0));
    why = softLimitViolation(motors, t);
    ASSERT_TRUE(why);
    EXPECT_TRUE(why->contains("below"));
    motors[1].invert = true;
    t[1] = motors[1].toSteps(rrr::degToRad(-20.0));
    why = softLimitViolation(motors, t);
    ASSERT_TRUE(why);
    EXPECT_TRUE(why->contains("below")) << why->toStdString();
    t[1] = motors[1].toSteps(rrr::degToRad(100.0));
    EXPECT_FALSE(softLimitViolation(motors, t));
    motors[1].softLimits = false;
    t[1] = motors[1].toSteps(rrr::degToRad(1000.0));
    EXPECT_FALSE(softLimitViolation(motors, t));
}

TEST(MotorSettings, ValidationNamesTheField) {
    MotorSettings m;
    m.microsteps = 0;
    ASSERT_TRUE(m.validate());
    EXPECT_TRUE(m.validate()->contains("microsteps"));
    m = {};
    m.minDeg = 10;
    m.maxDeg = 5;
    EXPECT_TRUE(m.validate()->contains("soft limits"));
    m = {};
    m.accel_deg_s2 = std::nan("");
    EXPECT_TRUE(m.validate()->contains("acceleration"));
}

TEST(MotorSettings, PersistedWithQSettings) {
    QSettings s(QSettings::IniFormat, QSettings::UserScope, "rrr-studio-tests", "motors");
    s.clear();
    MotorSet motors;
    motors[0].microsteps = 8;
    motors[2].invert = true;
    motors[1].maxDeg = 300;
    saveMotorSettings(s, motors);
    EXPECT_EQ(loadMotorSettings(s), motors);
    // A broken stored value falls back to the defaults for that motor.
    s.setValue("drive/motor1/microsteps", -3);
    EXPECT_EQ(loadMotorSettings(s)[0], MotorSettings{});
    s.clear();
}

TEST(Profile, TrapezoidReachesTheDistanceWithinLimits) {
    const auto p = MotionProfile::trapezoid(1000.0, 200.0, 400.0);
    // 0.5 s up, 0.5 s down (50 steps each), 900 steps at 200/s = 4.5 s.
    EXPECT_NEAR(p.duration(), 5.5, 1e-9);
    EXPECT_NEAR(p.distance(), 1000.0, 1e-9);
    double last = 0.0;
    for (double t = 0.0; t <= p.duration(); t += 0.01) {
        EXPECT_LE(p.velocity(t), 200.0 + 1e-9);
        EXPECT_GE(p.position(t), last - 1e-12);
        last = p.position(t);
    }
    for (double u = 0.0; u <= 1000.0; u += 3.7) {
        auto t = p.timeAt(u);
        ASSERT_TRUE(t);
        EXPECT_NEAR(p.position(*t), u, 1e-6);
    }
    EXPECT_FALSE(p.timeAt(1000.5));
}

TEST(Profile, ShortMoveIsTriangular) {
    const auto p = MotionProfile::trapezoid(10.0, 1000.0, 100.0);
    // Peak speed sqrt(a·d) = sqrt(1000) < vmax: up and straight down.
    EXPECT_NEAR(p.duration(), 2.0 * std::sqrt(10.0 / 100.0), 1e-9);
    EXPECT_NEAR(p.velocity(p.duration() / 2), std::sqrt(1000.0), 1e-6);
}

TEST(Profile, StopDeceleratesFromTheCurrentSpeed) {
    const auto p = MotionProfile::trapezoid(1000.0, 200.0, 400.0);
    const auto s = p.stoppedAt(2.0, 400.0);
    EXPECT_NEAR(s.duration(), 2.5, 1e-9);
    EXPECT_NEAR(s.distance(), p.position(2.0) + 200.0 * 200.0 / 800.0, 1e-9);
}

TEST(CoordinatedMove, AllMotorsArriveTogetherAndExactly) {
    MotorSet motors;
    const Steps start{10, -20, 5};
    const Steps target{310, 130, -95};
    CoordinatedMove mv(start, target, 50.0, motors);
    EXPECT_EQ(mv.positionAt(mv.profile().duration() + 1.0), target);
    EXPECT_EQ(mv.positionAt(0.0), start);
    // Halfway along the path every motor is halfway (within a step).
    const auto tHalf = mv.profile().timeAt(mv.leadDistance() / 2);
    ASSERT_TRUE(tHalf);
    const Steps mid = mv.positionAt(*tHalf);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(static_cast<double>(mid[i]), (start[i] + target[i]) / 2.0, 1.0);
}

TEST(CoordinatedMove, SlowestMotorLimitsTheLead) {
    MotorSet motors;
    motors[1].maxSpeed_deg_s = 5.0;  // M2 is the slow one
    const Steps target{1000, 1000, 0};
    CoordinatedMove mv({0, 0, 0}, target, 1e6, motors);
    const double vMax = 5.0 * motors[1].stepsPerDegree();
    for (double t = 0; t < mv.profile().duration(); t += 0.05) EXPECT_LE(mv.profile().velocity(t), vMax + 1e-9);
}

TEST(SimulatedMachine, MovesCancelsAndRefusesOutsideLimits) {
    MotorSet motors;
    for (auto& m : motors) {
        m.maxSpeed_deg_s = 200;
        m.accel_deg_s2 = 2000;
    }
    // On the test's clock: the simulation moves only as far as the time it is given.
    auto clock = std::make_shared<ManualClock>();
    SimulatedMachine sim(motors);
    sim.setClock(clock);
    const auto pass = [&](double s) {
        clock->advance_s(s);
        sim.advance();
    };
    EXPECT_TRUE(sim.moveTo({1, 2, 3}, 10.0));  // refused: not connected
    sim.connectMachine();
    ASSERT_EQ(sim.state(), MachineState::Idle);
    bool done = false;
    bool okResult = false;
    QObject::connect(&sim, &Machine::motionFinished, [&](const MotionOutcome& o) { done = true; okResult = o.done(); });
    const Steps target{100, -50, 25};
    EXPECT_FALSE(sim.moveTo(target, 100.0));
    const CoordinatedMove move(Steps{}, target, 100.0 * motors[0].stepsPerDegree(), motors);  // M1 leads
    pass(0.5 * move.profile().duration());
    EXPECT_FALSE(done);
    EXPECT_EQ(sim.state(), MachineState::Run);
    EXPECT_EQ(sim.position(), move.positionAt(clock->now_s()));  // it started at 0 s
    pass(0.5 * move.profile().duration() + 1e-6);
    EXPECT_TRUE(done);
    EXPECT_TRUE(okResult);
    EXPECT_EQ(sim.position(), target);

    auto refused = sim.moveTo({motors[0].toSteps(rrr::degToRad(800.0)), 0, 0}, 10.0);
    ASSERT_TRUE(refused);
    EXPECT_TRUE(refused->text.contains("soft limit"));

    done = false;
    ASSERT_FALSE(sim.jogContinuous(2, -1, 20.0));
    pass(0.2);
    EXPECT_FALSE(done);
    sim.cancelJog();
    pass(1.0);
    EXPECT_TRUE(done);
    EXPECT_LT(sim.position()[2], 25);
    EXPECT_GT(sim.position()[2], motors[2].minSteps());
    // A second later nothing has moved.
    const Steps stopped = sim.position();
    pass(1.0);
    EXPECT_EQ(sim.position(), stopped);
}

TEST(MachineController, ChoosesTheNearestTurnInsideTheLimits) {
    MachineSession session(nullptr, false);
    MachineController controller(&session, std::nullopt);
    session.machine()->connectMachine();
    MotorSet motors = session.motors();
    motors[0].minDeg = -30;
    motors[0].maxDeg = 330;
    ASSERT_FALSE(session.setMotors(motors));
    // At 0°, a model angle of 350° is −10° for the machine.
    rrr::Cranks c;
    c.theta = {rrr::degToRad(350.0), rrr::degToRad(115.0), rrr::degToRad(235.0)};
    const Steps s = stepsFor(session.motors(), controller.nearestTurn(c));
    EXPECT_EQ(s[0], motors[0].toSteps(rrr::degToRad(-10.0)));
    EXPECT_EQ(s[1], motors[1].toSteps(rrr::degToRad(115.0)));
    EXPECT_EQ(s[2], motors[2].toSteps(rrr::degToRad(-125.0)));
    auto reported = session.reportedCranks();
    ASSERT_TRUE(reported);
    EXPECT_DOUBLE_EQ(reported->theta[0], 0.0);
    MotorSet bad = motors;
    bad[2].stepsPerRev = 0;
    auto why = session.setMotors(bad);
    ASSERT_TRUE(why);
    EXPECT_TRUE(why->startsWith("M3"));
}

#include "drive/run_clock.h"

TEST(RunClock, HoldRampsToRestAndResumeRampsBack) {
    rrr::drive::RunClock clock(0.2);
    EXPECT_DOUBLE_EQ(clock.tau(0.5), 0.5);
    EXPECT_DOUBLE_EQ(*clock.wallTime(0.7), 0.7);
    clock.rampTo(1.0, 0.0);
    // Linear rate ramp 1 → 0 over 0.2 s: τ gains half of that.
    EXPECT_NEAR(clock.rate(1.1), 0.5, 1e-12);
    EXPECT_NEAR(clock.tau(1.1), 1.0 + 0.1 - 0.5 * 0.1 * 0.1 / 0.2, 1e-12);
    EXPECT_NEAR(clock.tau(5.0), 1.1, 1e-12);
    EXPECT_FALSE(clock.stopped(1.19));
    EXPECT_TRUE(clock.stopped(1.2));
    EXPECT_NEAR(*clock.wallTime(1.075), 1.1, 1e-9);
    EXPECT_FALSE(clock.wallTime(1.2));  // never reached while held
    clock.rampTo(3.0, 1.0);
    EXPECT_NEAR(clock.tau(3.2), 1.2, 1e-12);
    EXPECT_NEAR(*clock.wallTime(1.2), 3.2, 1e-9);
    EXPECT_NEAR(*clock.wallTime(2.0), 4.0, 1e-9);
    // Inverse and forward agree along a ramp.
    for (double t = 3.0; t < 3.25; t += 0.01) EXPECT_NEAR(*clock.wallTime(clock.tau(t)), t, 1e-9) << t;
}

TEST(RunClock, PauseFreezesTheTrajectoryTime) {
    rrr::drive::RunClock clock(0.1);
    clock.pause(0.5, 0.25);
    EXPECT_DOUBLE_EQ(clock.tau(0.6), 0.5);
    EXPECT_DOUBLE_EQ(clock.tau(0.75), 0.5);
    EXPECT_NEAR(clock.tau(1.0), 0.75, 1e-12);
    EXPECT_NEAR(*clock.wallTime(0.6), 0.85, 1e-12);
    EXPECT_FALSE(clock.stopped(0.6));
    // No ramp time: a hold is immediate.
    rrr::drive::RunClock instant(0.0);
    instant.rampTo(1.0, 0.0);
    EXPECT_TRUE(instant.stopped(1.0));
    EXPECT_DOUBLE_EQ(instant.tau(2.0), 1.0);
}

// The calibration collector on the simulated machine: designed poses visited with checked
// moves, a camera asked once the machine is idle at each target, failures named by pose.
#include "controller_bench.h"

#include "control/calibration_collector.h"
#include "control/calibration_plan.h"
#include "drive/grbl_machine.h"
#include "control/machine_session.h"

#include "io/robot_file.h"
#include "kinematics/forward.h"
#include "kinematics/inverse.h"
#include "motion/crank_move.h"

#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTest>
#include <QTimer>

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <memory>
#include <ostream>

using namespace rrr;
using namespace rrr::drive;
using namespace rrr::control;

namespace {

//! The collector's machine at 720 °/s and 7200 °/s², zeroed at the home cranks.
struct Bench : rrr::test::ControllerBench {
    std::unique_ptr<rrr::test::GrblEmulator> emu;
    //! The simulated machine, or GRBL on the emulator's pty when `grbl`.
    explicit Bench(bool grbl = false) : Bench(grbl ? std::make_unique<rrr::test::GrblEmulator>(rrr::test::bootedGrbl()) : nullptr) {}
    //! GRBL on `emulator` (the simulated machine when null).
    explicit Bench(std::unique_ptr<rrr::test::GrblEmulator> emulator) : ControllerBench(720, 7200), emu(std::move(emulator)) {
        if (emu) EXPECT_TRUE(connectGrbl(*emu));
        else session.machine()->connectMachine();
        EXPECT_TRUE(QTest::qWaitFor([&] { return session.machine()->isConnected(); }, 5000));
        EXPECT_TRUE(zero(MachineController::homeCranks()));
    }
};

// The physical platform: it follows the machine's cranks move by move from the assembly it
// starts in, as the real one does, whatever the collector believes. A move that would carry
// it through a singularity, out of its working mode or to another assembly is recorded.
struct Platform {
    Platform(const Bench& b, const Robot& r, const Configuration& start) : session(b.session), robot(r), truth(start) {
        QObject::connect(&b.controller, &MachineController::motionFinished, [this](const MotionOutcome&) { follow(); });
    }
    void follow() {
        const Cranks now = session.cranksFor(session.machine()->position());
        if (now.theta == truth.angles.crank) return;
        ++moves;
        const CrankMoveCheck c = checkCrankMove(robot, truth, now, CrankLimits{});
        if (c.status != MoveStatus::Ok) {
            ++unsafe;
            return;
        }
        truth = c.configuration;
        for (int i = 0; i < 3; ++i) truth.angles.crank[i] = now.theta[i];
    }
    const MachineSession& session;
    Robot robot;
    Configuration truth;
    int moves = 0, unsafe = 0;
};

// The home cranks' assemblies in working mode +++ (the machine counts turns: the cranks keep
// their commanded angles), the first as the older tests have it.
std::vector<Configuration> homeAssemblies(const Robot& robot) {
    const CrankDegrees h = MachineController::homeCranks();
    const FkResult fk = solveForward(robot, Cranks{{degToRad(h[0]), degToRad(h[1]), degToRad(h[2])}});
    std::vector<Configuration> out;
    for (const FkSolution& s : fk.solutions) {
        if (s.mode.toString() != "+++") continue;
        Configuration c{s.pose, s.angles};
        for (int i = 0; i < 3; ++i) c.angles.crank[i] = degToRad(h[static_cast<std::size_t>(i)]);
        out.push_back(c);
    }
    return out;
}

// A camera that sees the platform exactly, where it really is. It fails at pose `failAt`
// (counting measurements), and records the steps it saw.
struct ExactCamera : PoseCamera {
    explicit ExactCamera(const Platform& p) : platform(p) {}
    void measure(std::function<void(const PoseReading&)> done) override {
        PoseReading out;
        const int index = calls++;
        seenSteps.push_back(platform.session.machine()->position());
        if (index == failAt) {
            out.message = "platform markers not found: 10, 11, 12";
            return done(out);
        }
        out.ok = true;
        out.pose = platform.truth.pose;
        out.covariance = Eigen::Vector3d(0.01, 0.01, 1e-6).asDiagonal();
        done(out);
    }
    const Platform& platform;
    int calls = 0, failAt = -1;
    std::vector<Steps> seenSteps;
};

//! `count` poses planned as the studio plans them, from `from` where the machine stands.
std::vector<CalibrationPose> plannedFrom(const MachineController& controller, const Robot& robot, const Pose& from, int count) {
    std::string why;
    std::optional<CalibrationDesignOptions> o = machineDesignOptions(controller, robot, from, WorkingMode{{1, 1, 1}}, count, nullptr, &why);
    EXPECT_TRUE(o) << why;
    if (!o) return {};
    const CalibrationDesign d = designCalibrationPoses(robot, WorkingMode{{1, 1, 1}}, *o);
    EXPECT_TRUE(d.ok) << d.message;
    return d.poses;
}

//! Poses planned for a robot in one of its home assemblies.
struct Plan {
    Robot robot;
    Configuration start;
    std::vector<CalibrationPose> poses;
};

//! `count` poses of `robot` planned from its home assembly `assembly`, on a simulated bench
//! like the test's. Planned before the test's bench connects: the planning holds the event
//! loop for a while (long under the sanitizers), which a GRBL link would take for silence.
Plan planAtHome(const Robot& robot = presetRobot("thesis"), std::size_t assembly = 0, int count = 8) {
    Bench twin;
    Plan plan{robot, homeAssemblies(robot).at(assembly), {}};
    plan.poses = plannedFrom(twin.controller, robot, plan.start.pose, count);
    return plan;
}

//! A planned collection on a bench: the platform, the camera that sees it and the collector.
struct Collection {
    Collection(Bench& bench, const Plan& plan)
        : robot(plan.robot), start(plan.start), platform(bench, robot, start), camera(platform), poses(plan.poses),
          collector(&bench.controller, &camera) {}
    [[nodiscard]] Refused begin() { return collector.start(robot, WorkingMode{{1, 1, 1}}, poses, 360, start.pose); }
    Robot robot;
    Configuration start;
    Platform platform;
    ExactCamera camera;
    std::vector<CalibrationPose> poses;
    CalibrationCollector collector;
};

}  // namespace

TEST(CalibrationCollector, VisitsEveryPoseAndMeasuresAtItsTarget) {
    const Plan plan = planAtHome();
    Bench b;
    Collection c(b, plan);
    ASSERT_EQ(c.poses.size(), 8u);
    QSignalSpy done(&c.collector, &CalibrationCollector::finished);
    ASSERT_FALSE(c.begin());
    ASSERT_TRUE(QTest::qWaitFor([&] { return !done.isEmpty(); }, 20000));
    const auto outcome = done[0][0].value<CollectOutcome>();
    EXPECT_EQ(outcome.end, CollectEnd::Done) << outcome.detail;
    EXPECT_EQ(c.platform.unsafe, 0) << "a move carried the platform through a singularity or to another assembly";
    ASSERT_EQ(c.collector.samples().size(), c.poses.size());
    for (std::size_t k = 0; k < c.poses.size(); ++k) {
        const CollectedSample& s = c.collector.samples()[k];
        const CalibrationPose& p = c.poses[k];
        EXPECT_EQ(s.pose, static_cast<int>(k));
        // Measured where the machine stood when idle at the target steps.
        EXPECT_EQ(s.steps, c.camera.seenSteps[k]);
        EXPECT_EQ(s.steps, stepsFor(b.session.motors(), s.commanded));
        const CalibrationSample cs = s.sample();
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(wrapPi(cs.commanded.theta[i] - p.cranks.theta[i]), 0.0, degToRad(0.2));
        // The platform stands at the designed pose, up to the motors' step rounding (0.3° of
        // crank at most, some units of platform motion near the edge of the workspace).
        EXPECT_NEAR(s.reading.pose.x, p.pose.x, 0.01 * c.robot.size());
        EXPECT_NEAR(s.reading.pose.y, p.pose.y, 0.01 * c.robot.size());
        EXPECT_NEAR(wrapPi(s.reading.pose.phi - p.pose.phi), 0.0, degToRad(1.0));
    }
}

// The home cranks assemble both robots twice in +++. Whichever assembly the machine stands
// in, each move is checked from there. The assembly nearest the next target may be the other:
// with the prototype it is, once in these 12 poses, and checked from it the move there and
// the way round by the start both come within the type II threshold.
TEST(CalibrationCollector, ChecksEachMoveFromTheAssemblyTheMachineIsIn) {
    for (const char* name : {"prototype", "thesis"}) {
        const Robot robot = presetRobot(name);
        ASSERT_EQ(homeAssemblies(robot).size(), 2u) << name;
        for (std::size_t assembly = 0; assembly < 2; ++assembly) {
            SCOPED_TRACE(std::string(name) + " assembly " + std::to_string(assembly));
            const Plan plan = planAtHome(robot, assembly, 12);
            Bench b;
            Collection c(b, plan);
            ASSERT_EQ(c.poses.size(), 12u);
            QSignalSpy done(&c.collector, &CalibrationCollector::finished);
            ASSERT_FALSE(c.begin());
            ASSERT_TRUE(QTest::qWaitFor([&] { return !done.isEmpty(); }, 30000));
            const auto outcome = done[0][0].value<CollectOutcome>();
            EXPECT_EQ(outcome.end, CollectEnd::Done) << outcome.detail;
            EXPECT_EQ(c.platform.unsafe, 0);
            ASSERT_EQ(c.collector.samples().size(), c.poses.size());
            for (std::size_t k = 0; k < c.poses.size(); ++k) {
                const Pose& seen = c.collector.samples()[k].reading.pose;
                EXPECT_NEAR(std::hypot(seen.x - c.poses[k].pose.x, seen.y - c.poses[k].pose.y), 0.0, 0.01 * robot.size()) << k;
                EXPECT_NEAR(wrapPi(seen.phi - c.poses[k].pose.phi), 0.0, degToRad(1.0)) << k;
            }
            // Every pose reached straight from the one before: none of these moves is refused
            // when checked from where the platform is.
            EXPECT_EQ(c.platform.moves, 12);
        }
    }
}

TEST(CalibrationCollector, AFailedMeasurementStopsAtItsPose) {
    const Plan plan = planAtHome();
    Bench b;
    Collection c(b, plan);
    c.camera.failAt = 3;
    QSignalSpy done(&c.collector, &CalibrationCollector::finished);
    ASSERT_FALSE(c.begin());
    ASSERT_TRUE(QTest::qWaitFor([&] { return !done.isEmpty(); }, 20000));
    const auto outcome = done[0][0].value<CollectOutcome>();
    EXPECT_EQ(outcome.end, CollectEnd::MeasureFailed);
    EXPECT_EQ(outcome.pose, 3);
    EXPECT_EQ(outcome.detail, "no measurement: platform markers not found: 10, 11, 12");
    EXPECT_EQ(c.collector.samples().size(), 3u);
    EXPECT_FALSE(c.collector.running());
    EXPECT_FALSE(b.controller.busy());
}

TEST(CalibrationCollector, ALostMachineStopsAtItsPose) {
    const Plan plan = planAtHome();
    Bench b;
    Collection c(b, plan);
    QObject::connect(&c.collector, &CalibrationCollector::progress, [&](int pose, int) {
        if (pose == 1) b.session.machine()->disconnectMachine();
    });
    QSignalSpy done(&c.collector, &CalibrationCollector::finished);
    ASSERT_FALSE(c.begin());
    ASSERT_TRUE(QTest::qWaitFor([&] { return !done.isEmpty(); }, 20000));
    const auto outcome = done[0][0].value<CollectOutcome>();
    EXPECT_TRUE(outcome.end == CollectEnd::MachineLost || outcome.end == CollectEnd::MoveRefused) << outcome.detail;
    EXPECT_EQ(outcome.pose, 2);
    EXPECT_EQ(c.collector.samples().size(), 2u);
}

TEST(CalibrationCollector, RunsOnTheGrblEmulator) {
    const Plan plan = planAtHome();
    Bench b(true);
    ASSERT_TRUE(b.session.machine()->isConnected());
    Collection c(b, plan);
    QSignalSpy done(&c.collector, &CalibrationCollector::finished);
    ASSERT_FALSE(c.begin());
    ASSERT_TRUE(QTest::qWaitFor([&] { return !done.isEmpty(); }, 60000));
    auto outcome = done[0][0].value<CollectOutcome>();
    EXPECT_EQ(outcome.end, CollectEnd::Done) << outcome.detail;
    EXPECT_EQ(c.platform.unsafe, 0);
    ASSERT_EQ(c.collector.samples().size(), c.poses.size());
    for (std::size_t k = 0; k < c.poses.size(); ++k) {
        EXPECT_EQ(c.collector.samples()[k].steps, c.camera.seenSteps[k]);
        const Pose& seen = c.collector.samples()[k].reading.pose;
        EXPECT_NEAR(std::hypot(seen.x - c.poses[k].pose.x, seen.y - c.poses[k].pose.y), 0.0, 0.01 * c.robot.size()) << k;
    }
}

TEST(CalibrationCollector, StopsWhenGrblIsUnplugged) {
    const Plan plan = planAtHome();
    Bench b(true);
    ASSERT_TRUE(b.session.machine()->isConnected());
    Collection c(b, plan);
    // The cable is pulled during the third move.
    QObject::connect(&c.collector, &CalibrationCollector::progress, [&](int pose, int) {
        if (pose == 1) QTimer::singleShot(20, [&] { b.emu->unplug(); });
    });
    QSignalSpy done(&c.collector, &CalibrationCollector::finished);
    ASSERT_FALSE(c.begin());
    ASSERT_TRUE(QTest::qWaitFor([&] { return !done.isEmpty(); }, 60000));
    const auto outcome = done[0][0].value<CollectOutcome>();
    EXPECT_EQ(outcome.end, CollectEnd::MachineLost) << outcome.detail;
    EXPECT_EQ(outcome.pose, 2);
    EXPECT_EQ(c.collector.samples().size(), 2u);
}

TEST(CalibrationCollector, RefusesWhenTheCranksDoNotAssemble) {
    const Plan plan = planAtHome();
    Bench b;
    Collection c(b, plan);
    ASSERT_EQ(c.poses.size(), 8u);
    QSignalSpy zero(&b.controller, &MachineController::zeroFinished);
    ASSERT_FALSE(b.controller.setZero({0, 0, 0}));
    ASSERT_TRUE(zero.size() == 1 || zero.wait(2000));
    const auto r = c.begin();
    ASSERT_TRUE(r);
    EXPECT_EQ(r->text.toStdString(), "the machine's cranks do not assemble the robot in working mode +++ (set zero first)");
    EXPECT_FALSE(c.collector.start(c.robot, WorkingMode{{1, 1, 1}}, {}, 360, c.start.pose) == std::nullopt);
}

// Hostile controllers during an automatic collection on the GRBL emulator: the controller
// starts misbehaving as the move to the third pose begins. The collection ends once, at that
// pose, saying why; the two samples measured before are kept, and no measurement is taken
// at a pose the machine did not reach.
namespace {

using F = rrr::test::GrblEmulator::Fault;

struct CollectFault {
    const char* name;
    rrr::test::GrblEmulator::Options options;
    //! What happens as the move to the third pose is sent.
    std::function<void(rrr::test::GrblEmulator&)> misbehave;
    CollectEnd end;
    std::vector<std::string> said;  //!< one of these is in the outcome's detail
    bool connected;                 //!< still connected afterwards
};

void PrintTo(const CollectFault& f, std::ostream* os) { *os << f.name; }

rrr::test::GrblEmulator::Options hugeStatus(const std::string& number) {
    rrr::test::GrblEmulator::Options o = rrr::test::bootedGrbl();
    o.hugeNumber = number;
    return o;
}

rrr::test::GrblEmulator::Options garbageWithoutLineEnds() {
    rrr::test::GrblEmulator::Options o = rrr::test::bootedGrbl();
    o.garbageNewlines = false;
    return o;
}

//! Now, for a fault that lasts.
std::function<void(rrr::test::GrblEmulator&)> from(F fault) {
    return [fault](rrr::test::GrblEmulator& emu) { emu.setFault(fault); };
}
//! In the middle of the move, for one that acts once.
std::function<void(rrr::test::GrblEmulator&)> midMove(F fault) {
    return [fault](rrr::test::GrblEmulator& emu) { emu.armFault(fault, 20); };
}

class CollectorHostile : public ::testing::TestWithParam<CollectFault> {};

}  // namespace

TEST_P(CollectorHostile, EndsAtThePoseKeepingTheSamplesBefore) {
    const CollectFault& c = GetParam();
    const Plan plan = planAtHome();
    Bench b(std::make_unique<rrr::test::GrblEmulator>(c.options));
    ASSERT_TRUE(b.session.machine()->isConnected());
    Collection run(b, plan);
    CalibrationCollector& collector = run.collector;
    ExactCamera& cam = run.camera;
    QObject::connect(&collector, &CalibrationCollector::progress, [&](int pose, int) {
        if (pose == 1) c.misbehave(*b.emu);
    });
    QSignalSpy done(&collector, &CalibrationCollector::finished);
    QElapsedTimer clock;
    clock.start();
    ASSERT_FALSE(run.begin());
    ASSERT_TRUE(QTest::qWaitFor([&] { return !done.isEmpty(); }, 15000)) << c.name;
    EXPECT_LT(clock.elapsed(), 10000) << c.name;
    b.passTime(4.0);  // longer than any wait of the drive: a second end would come in it
    ASSERT_EQ(done.size(), 1) << "the collection ended more than once";
    const auto outcome = done[0][0].value<CollectOutcome>();
    EXPECT_EQ(outcome.end, c.end) << outcome.detail;
    EXPECT_EQ(outcome.pose, 2) << outcome.detail;
    bool named = false;
    for (const std::string& s : c.said) named |= outcome.detail.find(s) != std::string::npos;
    EXPECT_TRUE(named) << outcome.detail;
    // The two poses measured before are kept, as measured; nothing was measured after.
    ASSERT_EQ(collector.samples().size(), 2u);
    EXPECT_EQ(cam.calls, 2) << "a measurement at a pose the machine did not reach";
    for (std::size_t k = 0; k < 2; ++k) {
        EXPECT_EQ(collector.samples()[k].pose, static_cast<int>(k));
        EXPECT_EQ(collector.samples()[k].steps, cam.seenSteps[k]);
        EXPECT_TRUE(collector.samples()[k].reading.ok);
    }
    EXPECT_FALSE(collector.running());
    EXPECT_FALSE(b.controller.busy());
    EXPECT_EQ(b.session.machine()->isConnected(), c.connected) << c.name;
    if (c.end == CollectEnd::MachineLost && c.connected) {
        EXPECT_FALSE(b.controller.zeroed()) << "the position should be declared unknown";
    }
    if (c.end == CollectEnd::MoveFailed) {
        // Still where the machine reports it, and that is known.
        EXPECT_TRUE(b.controller.zeroed());
        EXPECT_EQ(b.controller.commandedSteps(), b.session.machine()->position());
    }
}

INSTANTIATE_TEST_SUITE_P(
    Grbl, CollectorHostile,
    ::testing::Values(
        CollectFault{"ack_without_motion", rrr::test::bootedGrbl(), from(F::AckWithoutMotion), CollectEnd::MoveFailed,
                     {"did not move there"}, true},
        CollectFault{"garbage_lines", rrr::test::bootedGrbl(), from(F::Garbage), CollectEnd::MachineLost,
                     {"not GRBL", "no valid answer"}, false},
        CollectFault{"garbage_without_line_ends", garbageWithoutLineEnds(), from(F::Garbage), CollectEnd::MachineLost,
                     {"without line ends", "no valid answer"}, false},
        CollectFault{"malformed_status", rrr::test::bootedGrbl(), from(F::MalformedStatus), CollectEnd::MachineLost,
                     {"unreadable status reports"}, false},
        CollectFault{"huge_1e300", hugeStatus("1e300"), from(F::HugeStatus), CollectEnd::MachineLost, {"unreadable status reports"}, false},
        CollectFault{"nan", hugeStatus("nan"), from(F::HugeStatus), CollectEnd::MachineLost, {"unreadable status reports"}, false},
        CollectFault{"huge_99999999999", hugeStatus("99999999999"), from(F::HugeStatus), CollectEnd::MachineLost,
                     {"unreadable status reports"}, false},
        CollectFault{"alarm", rrr::test::bootedGrbl(), midMove(F::Alarm), CollectEnd::MachineLost, {"Alarm 1: hard limit"}, true},
        CollectFault{"silent", rrr::test::bootedGrbl(), midMove(F::Silent), CollectEnd::MachineLost, {"no answer"}, false},
        CollectFault{"reset_banner", rrr::test::bootedGrbl(), midMove(F::Reboot), CollectEnd::MachineLost, {"restarted"}, true},
        CollectFault{"cable_pulled", rrr::test::bootedGrbl(), midMove(F::Unplug), CollectEnd::MachineLost, {"cable pulled"}, false}),
    [](const ::testing::TestParamInfo<CollectFault>& info) { return std::string(info.param.name); });


// The calibration collector on the simulated machine: designed poses visited with checked
// moves, a camera asked once the machine is idle at each target, failures named by pose.
#include "controller_bench.h"

#include "drive/calibration_collector.h"
#include "drive/grbl_machine.h"
#include "drive/machine_session.h"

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

// A camera that sees the robot exactly: the assembly nearest `hint` at the reported cranks.
// It fails at pose `failAt` (counting measurements), and records the steps it saw.
struct ExactCamera : PoseCamera {
    ExactCamera(const MachineSession& s, const Robot& r) : session(s), robot(r) {}
    void measure(std::function<void(const PoseReading&)> done) override {
        PoseReading out;
        const int index = calls++;
        seenSteps.push_back(session.machine()->position());
        if (index == failAt) {
            out.message = "platform markers not found: 10, 11, 12";
            return done(out);
        }
        const FkResult fk = solveForward(robot, session.cranksFor(session.machine()->position()));
        double best = 1e300;
        for (const FkSolution& sol : fk.solutions) {
            const double d = std::hypot(sol.pose.x - hint.x, sol.pose.y - hint.y) + robot.size() * std::abs(wrapPi(sol.pose.phi - hint.phi));
            if (d < best) {
                best = d;
                out.pose = sol.pose;
            }
        }
        out.ok = !fk.solutions.empty();
        out.covariance = Eigen::Vector3d(0.01, 0.01, 1e-6).asDiagonal();
        done(out);
    }
    const MachineSession& session;
    Robot robot;
    Pose hint;
    int calls = 0, failAt = -1;
    std::vector<Steps> seenSteps;
};

std::vector<CalibrationPose> someDesign(const Robot& robot, int count) {
    CalibrationDesignOptions o;
    o.count = count;
    o.gridXY = 9;
    o.gridPhi = 8;
    o.phiMin = degToRad(90);
    o.phiMax = degToRad(210);
    // Only poses a checked move reaches from the home cranks, where the machine starts.
    const auto home = solveForward(robot, Cranks{{degToRad(9), degToRad(115), degToRad(235)}});
    auto plus = std::find_if(home.solutions.begin(), home.solutions.end(), [](const FkSolution& s) { return s.mode.toString() == "+++"; });
    EXPECT_NE(plus, home.solutions.end());
    const Configuration start{plus->pose, plus->angles};
    o.admissible = [&](const Pose& p) {
        const IkModeResult ik = solveInverse(robot, p, WorkingMode{{1, 1, 1}});
        Cranks to;
        for (int i = 0; i < 3; ++i) to.theta[i] = start.angles.crank[i] + wrapPi(ik.solution.angles.crank[i] - start.angles.crank[i]);
        return checkCrankMove(robot, start, to, CrankLimits{}).status == MoveStatus::Ok;
    };
    const CalibrationDesign d = designCalibrationPoses(robot, WorkingMode{{1, 1, 1}}, o);
    EXPECT_TRUE(d.ok) << d.message;
    return d.poses;
}

}  // namespace

TEST(CalibrationCollector, VisitsEveryPoseAndMeasuresAtItsTarget) {
    Bench b;
    const Robot robot = presetRobot("thesis");
    const auto poses = someDesign(robot, 8);
    ASSERT_EQ(poses.size(), 8u);
    ExactCamera cam(b.session, robot);
    CalibrationCollector collector(&b.controller, &cam);
    // The camera's hint follows the pose being visited.
    QObject::connect(&collector, &CalibrationCollector::progress, [&](int pose, int) {
        if (pose + 1 < static_cast<int>(poses.size())) cam.hint = poses[static_cast<std::size_t>(pose + 1)].pose;
    });
    cam.hint = poses[0].pose;
    QSignalSpy done(&collector, &CalibrationCollector::finished);
    ASSERT_FALSE(collector.start(robot, WorkingMode{{1, 1, 1}}, poses, 360));
    ASSERT_TRUE(QTest::qWaitFor([&] { return !done.isEmpty(); }, 20000));
    const auto outcome = done[0][0].value<CollectOutcome>();
    EXPECT_EQ(outcome.end, CollectEnd::Done) << outcome.detail;
    ASSERT_EQ(collector.samples().size(), poses.size());
    for (std::size_t k = 0; k < poses.size(); ++k) {
        const CollectedSample& s = collector.samples()[k];
        EXPECT_EQ(s.pose, static_cast<int>(k));
        // Measured where the machine stood when idle at the target steps.
        EXPECT_EQ(s.steps, cam.seenSteps[k]);
        EXPECT_EQ(s.steps, stepsFor(b.session.motors(), s.commanded));
        const CalibrationSample cs = s.sample();
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(wrapPi(cs.commanded.theta[i] - poses[k].cranks.theta[i]), 0.0, degToRad(0.2));
        // The exact camera sees the designed pose, up to the motors' step rounding (0.3° of
        // crank at most, some units of platform motion near the edge of the workspace).
        EXPECT_NEAR(s.reading.pose.x, poses[k].pose.x, 0.01 * robot.size());
        EXPECT_NEAR(s.reading.pose.y, poses[k].pose.y, 0.01 * robot.size());
        EXPECT_NEAR(wrapPi(s.reading.pose.phi - poses[k].pose.phi), 0.0, degToRad(1.0));
    }
}

TEST(CalibrationCollector, AFailedMeasurementStopsAtItsPose) {
    Bench b;
    const Robot robot = presetRobot("thesis");
    const auto poses = someDesign(robot, 8);
    ExactCamera cam(b.session, robot);
    cam.hint = poses[0].pose;
    cam.failAt = 3;
    CalibrationCollector collector(&b.controller, &cam);
    QSignalSpy done(&collector, &CalibrationCollector::finished);
    ASSERT_FALSE(collector.start(robot, WorkingMode{{1, 1, 1}}, poses, 360));
    ASSERT_TRUE(QTest::qWaitFor([&] { return !done.isEmpty(); }, 20000));
    const auto outcome = done[0][0].value<CollectOutcome>();
    EXPECT_EQ(outcome.end, CollectEnd::MeasureFailed);
    EXPECT_EQ(outcome.pose, 3);
    EXPECT_EQ(outcome.detail, "no measurement: platform markers not found: 10, 11, 12");
    EXPECT_EQ(collector.samples().size(), 3u);
    EXPECT_FALSE(collector.running());
    EXPECT_FALSE(b.controller.busy());
}

TEST(CalibrationCollector, ALostMachineStopsAtItsPose) {
    Bench b;
    const Robot robot = presetRobot("thesis");
    const auto poses = someDesign(robot, 8);
    ExactCamera cam(b.session, robot);
    cam.hint = poses[0].pose;
    CalibrationCollector collector(&b.controller, &cam);
    QObject::connect(&collector, &CalibrationCollector::progress, [&](int pose, int) {
        if (pose == 1) b.session.machine()->disconnectMachine();
    });
    QSignalSpy done(&collector, &CalibrationCollector::finished);
    ASSERT_FALSE(collector.start(robot, WorkingMode{{1, 1, 1}}, poses, 360));
    ASSERT_TRUE(QTest::qWaitFor([&] { return !done.isEmpty(); }, 20000));
    const auto outcome = done[0][0].value<CollectOutcome>();
    EXPECT_TRUE(outcome.end == CollectEnd::MachineLost || outcome.end == CollectEnd::MoveRefused) << outcome.detail;
    EXPECT_EQ(outcome.pose, 2);
    EXPECT_EQ(collector.samples().size(), 2u);
}

TEST(CalibrationCollector, RunsOnTheGrblEmulator) {
    Bench b(true);
    ASSERT_TRUE(b.session.machine()->isConnected());
    const Robot robot = presetRobot("thesis");
    const auto poses = someDesign(robot, 8);
    ExactCamera cam(b.session, robot);
    cam.hint = poses[0].pose;
    CalibrationCollector collector(&b.controller, &cam);
    QObject::connect(&collector, &CalibrationCollector::progress, [&](int pose, int) {
        if (pose + 1 < static_cast<int>(poses.size())) cam.hint = poses[static_cast<std::size_t>(pose + 1)].pose;
    });
    QSignalSpy done(&collector, &CalibrationCollector::finished);
    ASSERT_FALSE(collector.start(robot, WorkingMode{{1, 1, 1}}, poses, 360));
    ASSERT_TRUE(QTest::qWaitFor([&] { return !done.isEmpty(); }, 60000));
    auto outcome = done[0][0].value<CollectOutcome>();
    EXPECT_EQ(outcome.end, CollectEnd::Done) << outcome.detail;
    ASSERT_EQ(collector.samples().size(), poses.size());
    for (std::size_t k = 0; k < poses.size(); ++k) EXPECT_EQ(collector.samples()[k].steps, cam.seenSteps[k]);

}

TEST(CalibrationCollector, StopsWhenGrblIsUnplugged) {
    Bench b(true);
    ASSERT_TRUE(b.session.machine()->isConnected());
    const Robot robot = presetRobot("thesis");
    const auto poses = someDesign(robot, 8);
    ExactCamera cam(b.session, robot);
    cam.hint = poses[0].pose;
    CalibrationCollector collector(&b.controller, &cam);
    // The cable is pulled during the third move.
    QObject::connect(&collector, &CalibrationCollector::progress, [&](int pose, int) {
        if (pose == 1) QTimer::singleShot(20, [&] { b.emu->unplug(); });
    });
    QSignalSpy done(&collector, &CalibrationCollector::finished);
    ASSERT_FALSE(collector.start(robot, WorkingMode{{1, 1, 1}}, poses, 360));
    ASSERT_TRUE(QTest::qWaitFor([&] { return !done.isEmpty(); }, 60000));
    const auto outcome = done[0][0].value<CollectOutcome>();
    EXPECT_EQ(outcome.end, CollectEnd::MachineLost) << outcome.detail;
    EXPECT_EQ(outcome.pose, 2);
    EXPECT_EQ(collector.samples().size(), 2u);
}

TEST(CalibrationCollector, RefusesWhenTheCranksDoNotAssemble) {
    Bench b;
    QSignalSpy zero(&b.controller, &MachineController::zeroFinished);
    ASSERT_FALSE(b.controller.setZero({0, 0, 0}));
    ASSERT_TRUE(zero.size() == 1 || zero.wait(2000));
    const Robot robot = presetRobot("thesis");
    ExactCamera cam(b.session, robot);
    CalibrationCollector collector(&b.controller, &cam);
    const auto r = collector.start(robot, WorkingMode{{1, 1, 1}}, someDesign(robot, 8), 360);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->text.toStdString(), "the machine's cranks do not assemble the robot in working mode +++ (set zero first)");
    EXPECT_FALSE(collector.start(robot, WorkingMode{{1, 1, 1}}, {}, 360) == std::nullopt);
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
    Bench b(std::make_unique<rrr::test::GrblEmulator>(c.options));
    ASSERT_TRUE(b.session.machine()->isConnected());
    const Robot robot = presetRobot("thesis");
    const auto poses = someDesign(robot, 8);
    ExactCamera cam(b.session, robot);
    cam.hint = poses[0].pose;
    CalibrationCollector collector(&b.controller, &cam);
    QObject::connect(&collector, &CalibrationCollector::progress, [&](int pose, int) {
        if (pose + 1 < static_cast<int>(poses.size())) cam.hint = poses[static_cast<std::size_t>(pose + 1)].pose;
        if (pose == 1) c.misbehave(*b.emu);
    });
    QSignalSpy done(&collector, &CalibrationCollector::finished);
    QElapsedTimer clock;
    clock.start();
    ASSERT_FALSE(collector.start(robot, WorkingMode{{1, 1, 1}}, poses, 360));
    ASSERT_TRUE(QTest::qWaitFor([&] { return !done.isEmpty(); }, 15000)) << c.name;
    EXPECT_LT(clock.elapsed(), 10000) << c.name;
    QTest::qWait(300);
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

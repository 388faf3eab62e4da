// The machine controller on the simulated machine: commanded positions, the E-stop latch,
// the zero guard and what is remembered between runs.
#include "control/machine_controller.h"
#include "control/machine_memory.h"
#include "control/machine_session.h"

#include "controller_bench.h"
#include "skipped_time.h"

#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <gtest/gtest.h>

using namespace rrr::drive;
using namespace rrr::control;

namespace {

//! The simulated machine at 360 °/s and 3600 °/s², connected, on time the test can skip.
struct Bench : rrr::test::ControllerBench {
    rrr::test::SkippedTime time{session};
    Bench() : ControllerBench(360, 3600) { session.machine()->connectMachine(); }
    bool idle() {
        return QTest::qWaitFor([&] { return !controller.busy(); }, 5000);
    }
};

}  // namespace

TEST(MachineController, QuickStepJogsAllCount) {
    Bench b;
    QSignalSpy ends(&b.controller, &MachineController::motionFinished);
    // Ten clicks without waiting: the ones that come while moving join the jog in progress.
    for (int i = 0; i < 10; ++i) ASSERT_FALSE(b.controller.jogBy(0, 1.0, 100.0)) << i;
    ASSERT_TRUE(b.idle());
    const MotorSettings m = b.session.motors()[0];
    EXPECT_DOUBLE_EQ(b.controller.commanded()[0], 10.0);
    EXPECT_EQ(b.session.machine()->position()[0], m.stepsForDegrees(10.0));
    EXPECT_EQ(b.session.machine()->position()[0], 24);
    // Tenths of a degree: some clicks move nothing yet, but none is lost.
    for (int i = 0; i < 10; ++i) {
        ASSERT_FALSE(b.controller.jogBy(0, 0.1, 100.0)) << i;
        ASSERT_TRUE(b.idle());
    }
    EXPECT_NEAR(b.controller.commanded()[0], 11.0, 1e-12);
    EXPECT_EQ(b.session.machine()->position()[0], m.stepsForDegrees(11.0));
    for (int i = 0; i < ends.size(); ++i) EXPECT_TRUE(ends[i][0].value<MotionOutcome>().done());
    // One step is one step.
    ASSERT_FALSE(b.controller.jogOneStep(1, -1, 100.0));
    ASSERT_TRUE(b.idle());
    EXPECT_EQ(b.session.machine()->position()[1], -1);
}

TEST(MachineController, EstopRefusesEveryMotionUntilCleared) {
    Bench b;
    b.controller.setFollow(true);
    ASSERT_FALSE(b.controller.startHeldJog(2, +1, 50.0));
    b.time.pass(0.1);
    ASSERT_GT(b.session.machine()->position()[2], 0);
    b.controller.emergencyStop();
    EXPECT_TRUE(b.controller.estopLatched());
    EXPECT_FALSE(b.controller.following());
    EXPECT_FALSE(b.session.machine()->isMoving());
    const Steps stopped = b.session.machine()->position();
    b.time.pass(1.0);
    EXPECT_EQ(b.session.machine()->position(), stopped);
    using R = Refusal::Reason;
    EXPECT_EQ(b.controller.jogBy(0, 1.0, 10.0)->reason, R::Estop);
    EXPECT_EQ(b.controller.jogOneStep(0, 1, 10.0)->reason, R::Estop);
    EXPECT_EQ(b.controller.startHeldJog(0, 1, 10.0)->reason, R::Estop);
    EXPECT_EQ(b.controller.moveTo({1, 2, 3}, 10.0)->reason, R::Estop);
    EXPECT_EQ(b.controller.moveBy({1, 2, 3}, 10.0)->reason, R::Estop);
    // Reconnecting does not clear it.
    b.session.machine()->disconnectMachine();
    b.session.machine()->connectMachine();
    EXPECT_TRUE(b.controller.estopLatched());
    EXPECT_EQ(b.controller.jogBy(0, 1.0, 10.0)->reason, R::Estop);
    b.controller.clearEstop();
    // The commanded angles are where the machine stopped, not where the jog was heading.
    EXPECT_EQ(b.controller.commandedSteps(), b.session.machine()->position());
    EXPECT_FALSE(b.controller.jogBy(0, 1.0, 10.0));
}

TEST(MachineController, NotZeroedRefusesAbsoluteMovesOnly) {
    Bench b;
    emit b.session.machine()->positionLost(QStringLiteral("test"));
    EXPECT_FALSE(b.controller.zeroed());
    EXPECT_EQ(b.controller.moveTo({10, 0, 0}, 50.0)->reason, Refusal::Reason::NotZeroed);
    EXPECT_FALSE(b.controller.moveBy({10, 0, 0}, 50.0));
    ASSERT_TRUE(b.idle());
    QSignalSpy zero(&b.controller, &MachineController::zeroFinished);
    ASSERT_FALSE(b.controller.setZero(MachineController::homeCranks()));
    ASSERT_TRUE(zero.size() == 1 || zero.wait(1000));
    EXPECT_TRUE(zero[0][0].value<RequestOutcome>().confirmed());
    EXPECT_TRUE(b.controller.zeroed());
    EXPECT_EQ(b.controller.commanded(), MachineController::homeCranks());
    EXPECT_FALSE(b.controller.moveTo({10, 115, 235}, 50.0));
}

TEST(MachineMemoryStore, RoundTripsAndIgnoresBadFilesWithAReason) {
    QTemporaryDir dir;
    MachineMemoryStore store(dir.path());
    const QString key = QStringLiteral("grbl:/dev/ttyACM0");
    EXPECT_FALSE(store.load(key));
    const MachineMemory m{{0.1, -359.25, 1e6}, {1, -2, 2420635}, false, true};
    ASSERT_FALSE(store.save(key, m));
    EXPECT_EQ(store.load(key), m);
    EXPECT_TRUE(store.pathFor(key).contains(QStringLiteral("grbl__dev_ttyACM0")));
    EXPECT_NE(store.pathFor(key), store.pathFor(QStringLiteral("grbl:/dev/ttyACM1")));
    for (const char* bad : {"not json", R"({"key":"grbl:/dev/ttyACM0","commanded_deg":[0,0],"reported_steps":["0","0","0"],"zeroed":true,"estop":false})",
                            R"({"key":"other","commanded_deg":[0,0,0],"reported_steps":["0","0","0"],"zeroed":true,"estop":false})",
                            R"({"key":"grbl:/dev/ttyACM0","commanded_deg":[0,0,0],"reported_steps":["0","x","0"],"zeroed":true,"estop":false})"}) {
        QFile f(store.pathFor(key));
        ASSERT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write(bad);
        f.close();
        QString problem;
        EXPECT_FALSE(store.load(key, &problem)) << bad;
        EXPECT_TRUE(problem.contains(store.pathFor(key))) << problem.toStdString();
    }
}

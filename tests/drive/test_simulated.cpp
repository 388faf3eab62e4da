// The simulated machine behaves like a powered controller: its homing cycle runs to the home
// cranks over time, and the controller keeps it between runs (MachineMemoryStore, key
// "simulated") from a first start at the home cranks until it is started afresh. Time is the
// test's own clock: nothing here sleeps.
#include "control/machine_controller.h"
#include "control/machine_memory.h"
#include "control/machine_session.h"
#include "drive/simulated_machine.h"

#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <memory>

using namespace rrr::drive;
using namespace rrr::control;

namespace {

//! A simulated machine on the test's clock, under a controller that keeps its state in `dir`
//! (empty: nothing kept). One bench is one run of the program.
struct SimBench {
    explicit SimBench(const QString& dir = {})
        : controller(&session, dir.isEmpty() ? std::nullopt : std::optional<MachineMemoryStore>(MachineMemoryStore(dir))) {
        auto machine = std::make_unique<SimulatedMachine>(session.motors());
        machine->setClock(clock);
        sim = machine.get();
        session.useMachine(std::move(machine), Backend::Simulated);
        QObject::connect(&controller, &MachineController::notice, [this](const Notice& n) {
            notices << n.text;
            kinds.push_back(n.kind);
        });
    }
    //! The clock moves on by `s` seconds and the simulation with it.
    void pass(double s) {
        clock->advance_s(s);
        sim->advance();
    }
    bool noticed(const QString& part) const { return kindOf(part).has_value(); }
    //! The kind of the first notice that says `part`.
    std::optional<Notice::Kind> kindOf(const QString& part) const {
        for (qsizetype i = 0; i < notices.size(); ++i)
            if (notices[i].contains(part)) return kinds[static_cast<std::size_t>(i)];
        return std::nullopt;
    }
    MachineSession session{nullptr, false};
    MachineController controller;
    SimulatedMachine* sim = nullptr;
    std::shared_ptr<ManualClock> clock = std::make_shared<ManualClock>(100 * 1000000000LL);
    QStringList notices;
    std::vector<Notice::Kind> kinds;
};

Steps homeSteps(const MotorSet& motors) { return stepsFor(motors, kHomeCranks_deg); }

}  // namespace

TEST(SimulatedMachine, HomingCycleRunsToTheHomeCranksOverTime) {
    SimBench b;
    SimulatedMachine& sim = *b.sim;
    sim.connectMachine();
    ASSERT_EQ(sim.position(), Steps{});
    QSignalSpy homed(&sim, &Machine::homed);
    QSignalSpy states(&sim, &Machine::stateChanged);
    sim.home();
    EXPECT_EQ(sim.state(), MachineState::Home);
    const Steps home = homeSteps(sim.motors());
    // 235° for M3 at the 30 °/s limit: about 8 s, not a jump.
    b.pass(1.0);
    EXPECT_EQ(sim.state(), MachineState::Home);
    EXPECT_GT(sim.position()[2], 0);
    EXPECT_LT(sim.position()[2], home[2] / 4);
    EXPECT_TRUE(homed.isEmpty());
    // No motion is taken meanwhile, and a feed hold does not act on a homing cycle.
    EXPECT_EQ(sim.moveTo({0, 0, 0}, 10.0)->reason, Refusal::Reason::Busy);
    sim.hold();
    EXPECT_EQ(sim.state(), MachineState::Home);
    b.pass(4.0);
    EXPECT_LT(sim.position()[2], home[2]);
    b.pass(10.0);
    EXPECT_EQ(sim.position(), home);
    EXPECT_EQ(sim.state(), MachineState::Idle);
    EXPECT_EQ(homed.size(), 1);
    EXPECT_EQ(states.last()[0].value<MachineState>(), MachineState::Idle);
    // From there a second cycle has nothing to travel.
    sim.home();
    EXPECT_EQ(sim.position(), home);
    EXPECT_EQ(sim.state(), MachineState::Idle);
    EXPECT_EQ(homed.size(), 2);
}

TEST(SimulatedMachine, AResetDuringHomingLeavesAnAlarmAndThePositionLost) {
    SimBench b;
    SimulatedMachine& sim = *b.sim;
    sim.connectMachine();
    QSignalSpy lost(&sim, &Machine::positionLost);
    QSignalSpy homed(&sim, &Machine::homed);
    sim.home();
    b.pass(1.0);
    const Steps where = sim.position();
    sim.reset();
    EXPECT_EQ(sim.state(), MachineState::Alarm);
    ASSERT_EQ(lost.size(), 1);
    EXPECT_TRUE(lost[0][0].toString().contains("homing cycle was interrupted by a reset")) << lost[0][0].toString().toStdString();
    b.pass(20.0);
    EXPECT_EQ(sim.position(), where);
    EXPECT_TRUE(homed.isEmpty());
    // As on GRBL, homing again is the way out of that alarm.
    sim.home();
    b.pass(20.0);
    EXPECT_EQ(sim.state(), MachineState::Idle);
    EXPECT_EQ(sim.position(), homeSteps(sim.motors()));
}

TEST(SimulatedMachine, TheControllerHomesItToTheExactHomeCranks) {
    SimBench b;
    b.sim->connectMachine();
    emit b.sim->positionLost(QStringLiteral("test"));
    ASSERT_FALSE(b.controller.zeroed());
    b.controller.home();
    b.pass(20.0);
    EXPECT_TRUE(b.controller.zeroed());
    EXPECT_EQ(b.controller.commanded(), kHomeCranks_deg);
    EXPECT_EQ(b.controller.commandedSteps(), b.sim->position());
    // The E-stop stops a homing cycle like any motion, and the latch refuses the next one.
    ASSERT_FALSE(b.controller.moveBy({-30.0, 0.0, 0.0}, 30.0));
    b.pass(3.0);
    ASSERT_FALSE(b.controller.busy());
    b.controller.home();
    b.pass(0.5);
    ASSERT_EQ(b.sim->state(), MachineState::Home);
    b.controller.emergencyStop();
    EXPECT_EQ(b.sim->state(), MachineState::Alarm);
    EXPECT_FALSE(b.controller.zeroed());
    b.controller.home();
    EXPECT_EQ(b.sim->state(), MachineState::Alarm);
    EXPECT_EQ(b.kindOf("E-stop is latched"), Notice::Kind::Problem);
}

TEST(SimulatedMachine, FirstStartIsAtTheHomeCranksZeroedAndSaysSo) {
    QTemporaryDir dir;
    SimBench b(dir.path());
    b.sim->connectMachine();
    EXPECT_EQ(b.sim->position(), homeSteps(b.session.motors()));
    EXPECT_EQ(b.controller.commanded(), kHomeCranks_deg);
    EXPECT_TRUE(b.controller.zeroed());
    EXPECT_FALSE(b.controller.estopLatched());
    EXPECT_EQ(b.kindOf("first start"), Notice::Kind::Info) << b.notices.join('\n').toStdString();
    // Absolute moves are allowed at once.
    ASSERT_FALSE(b.controller.moveTo({10.0, 115.0, 235.0}, 30.0));
    b.pass(2.0);
    EXPECT_FALSE(b.controller.busy());
    EXPECT_EQ(b.sim->position(), stepsFor(b.session.motors(), {10.0, 115.0, 235.0}));
    // Without a store nothing is kept, and the simulation starts where it is made.
    SimBench unkept;
    unkept.sim->connectMachine();
    EXPECT_EQ(unkept.sim->position(), Steps{});
    EXPECT_FALSE(unkept.noticed("first start"));
}

TEST(SimulatedMachine, KeptBetweenRunsLikeAPoweredController) {
    QTemporaryDir dir;
    const CrankDegrees jogged{14.0, 115.0, 235.0};
    {
        SimBench b(dir.path());
        b.sim->connectMachine();
        ASSERT_FALSE(b.controller.jogBy(0, 5.0, 30.0));
        b.pass(2.0);
        ASSERT_FALSE(b.controller.busy());
        ASSERT_EQ(b.controller.commanded(), jogged);
        b.controller.emergencyStop();
        ASSERT_TRUE(b.controller.estopLatched());
        b.sim->disconnectMachine();
    }
    {
        SimBench b(dir.path());
        b.sim->connectMachine();
        EXPECT_FALSE(b.noticed("first start"));
        EXPECT_EQ(b.sim->position(), stepsFor(b.session.motors(), jogged));
        EXPECT_EQ(b.controller.commanded(), jogged);  // exact degrees, not the steps' rounding
        EXPECT_TRUE(b.controller.zeroed());
        EXPECT_TRUE(b.controller.estopLatched());
        EXPECT_EQ(b.controller.jogBy(0, 1.0, 30.0)->reason, Refusal::Reason::Estop);
        b.controller.clearEstop();
        // A lost position is kept too, until set zero or homing.
        emit b.sim->positionLost(QStringLiteral("test"));
        ASSERT_FALSE(b.controller.zeroed());
    }
    {
        SimBench b(dir.path());
        b.sim->connectMachine();
        EXPECT_FALSE(b.controller.estopLatched());
        EXPECT_FALSE(b.controller.zeroed());
        EXPECT_EQ(b.controller.moveTo(kHomeCranks_deg, 30.0)->reason, Refusal::Reason::NotZeroed);
    }
}

TEST(SimulatedMachine, StartAfreshForgetsWhatWasKept) {
    QTemporaryDir dir;
    const MachineMemoryStore store(dir.path());
    {
        SimBench b(dir.path());
        b.sim->connectMachine();
        ASSERT_FALSE(b.controller.moveBy({-20.0, 3.0, 0.5}, 30.0));
        b.pass(3.0);
        b.controller.emergencyStop();
        emit b.sim->positionLost(QStringLiteral("test"));
        // Not while it moves.
        b.controller.clearEstop();
        ASSERT_FALSE(b.controller.moveBy({5.0, 0.0, 0.0}, 30.0));
        EXPECT_EQ(b.controller.startAfresh()->reason, Refusal::Reason::Busy);
        b.pass(3.0);
        b.controller.emergencyStop();
        ASSERT_TRUE(b.controller.estopLatched());
        b.notices.clear();
        b.kinds.clear();
        ASSERT_FALSE(b.controller.startAfresh());
        EXPECT_FALSE(b.controller.estopLatched());
        EXPECT_TRUE(b.controller.zeroed());
        EXPECT_EQ(b.controller.commanded(), kHomeCranks_deg);
        EXPECT_EQ(b.sim->position(), homeSteps(b.session.motors()));
        EXPECT_TRUE(b.noticed("first start"));
        const std::optional<MachineMemory> kept = store.load(QStringLiteral("simulated"));
        ASSERT_TRUE(kept);
        EXPECT_EQ(kept->commanded, kHomeCranks_deg);
        EXPECT_FALSE(kept->estop);
        EXPECT_TRUE(kept->zeroed);
    }
    {
        // Disconnected: forgotten now, and the next connection is a first start.
        SimBench b(dir.path());
        ASSERT_FALSE(b.controller.startAfresh());
        EXPECT_FALSE(QFile::exists(store.pathFor(QStringLiteral("simulated"))));
        b.sim->connectMachine();
        EXPECT_TRUE(b.noticed("first start"));
        EXPECT_EQ(b.controller.commanded(), kHomeCranks_deg);
    }
}

TEST(SimulatedMachine, OnlyTheSimulationStartsAfresh) {
    MachineSession session(nullptr, false);
    MachineController controller(&session, std::nullopt);
    ParportConfig config;
    config.device = "/dev/rrr-no-such-parport";
    session.useParport(config);
    const Refused r = controller.startAfresh();
    ASSERT_TRUE(r);
    EXPECT_EQ(r->reason, Refusal::Reason::BadRequest);
    EXPECT_TRUE(r->text.contains("only the simulated machine")) << r->text.toStdString();
}

TEST(MachineController, ARefusalIsReportedOnceWithItsRequest) {
    SimBench b;
    b.sim->connectMachine();
    QSignalSpy refused(&b.controller, &MachineController::refused);
    b.controller.emergencyStop();
    EXPECT_TRUE(b.controller.moveTo({1, 2, 3}, 10.0));
    ASSERT_EQ(refused.size(), 1);
    EXPECT_EQ(refused[0][0].toString(), QStringLiteral("move"));
    EXPECT_EQ(refused[0][1].value<Refusal>().reason, Refusal::Reason::Estop);
    // moveToCranks goes through moveTo: one request, one report.
    EXPECT_TRUE(b.controller.moveToCranks(rrr::Cranks{}, 10.0));
    EXPECT_EQ(refused.size(), 2);
    EXPECT_TRUE(b.controller.jogBy(7, 1.0, 10.0));
    ASSERT_EQ(refused.size(), 3);
    EXPECT_EQ(refused[2][0].toString(), QStringLiteral("jog"));
    b.controller.clearEstop();
    EXPECT_FALSE(b.controller.jogBy(0, 1.0, 10.0));
    EXPECT_EQ(refused.size(), 3);
}

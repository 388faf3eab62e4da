// `rrr machine` and `rrr jog` against the GRBL emulator, in process (same code as the CLI).
#include "grbl_emulator.h"
#include "recording_output.h"

#include "args.h"
#include "commands.h"

#include "drive/motor_settings.h"
#include "kinematics/types.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "control/machine_memory.h"

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <cctype>
#include <chrono>
#include <functional>
#include <iostream>
#include <sstream>
#include <thread>

using rrr::cli::ArgList;
using rrr::test::GrblEmulator;

namespace {

struct Captured {
    int rc = -1;
    std::string out;
    std::string err;
};

Captured run(int (*command)(const ArgList&), const ArgList& args) {
    std::ostringstream out;
    std::ostringstream err;
    auto* oldOut = std::cout.rdbuf(out.rdbuf());
    auto* oldErr = std::cerr.rdbuf(err.rdbuf());
    Captured c;
    try {
        c.rc = command(args);
    } catch (...) {
        std::cout.rdbuf(oldOut);
        std::cerr.rdbuf(oldErr);
        throw;
    }
    std::cout.rdbuf(oldOut);
    std::cerr.rdbuf(oldErr);
    c.out = out.str();
    c.err = err.str();
    return c;
}

GrblEmulator::Options booted() {
    GrblEmulator::Options o;
    o.bannerOnStart = true;
    return o;
}

bool anyLineStarts(const GrblEmulator& emu, const std::string& prefix) {
    for (const auto& l : emu.lines())
        if (l.rfind(prefix, 0) == 0) return true;
    return false;
}

//! Every test starts with an empty state directory: what rrr remembers of a port is the
//! test's own.
class Cli : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(m_state.isValid());
        qputenv("XDG_STATE_HOME", m_state.path().toLocal8Bit());
    }
    //! Declares the emulator's present position (it has just booted: not zeroed).
    void zero(const GrblEmulator& emu, const std::string& angles = "0,0,0") {
        const Captured c = run(rrr::cli::runMachine, {"--port", emu.slavePath(), "--set-zero", angles});
        ASSERT_EQ(c.rc, 0) << c.err;
    }
    QTemporaryDir m_state;
};
using CliMachine = Cli;
using CliJog = Cli;

double degreesOf(std::int64_t steps) { return rrr::drive::MotorSettings{}.toDegrees(steps); }
double halfStep() { return 0.5 / rrr::drive::MotorSettings{}.stepsPerDegree(); }

}  // namespace

TEST_F(CliMachine, StatusAsJson) {
    GrblEmulator emu(booted());
    const Captured c = run(rrr::cli::runMachine, {"--port", emu.slavePath(), "--status", "--json"});
    ASSERT_EQ(c.rc, 0) << c.err;
    const auto j = nlohmann::json::parse(c.out);
    EXPECT_EQ(j["state"], "Idle");
    EXPECT_EQ(j["backend"], "grbl");
    ASSERT_EQ(j["motors"].size(), 3u);
    EXPECT_EQ(j["motors"][2]["motor"], 3);
    EXPECT_EQ(j["motors"][2]["steps"], 0);
}

TEST_F(CliMachine, ConfigureWritesTheMotorSettings) {
    GrblEmulator::Options o = booted();
    o.stepsPerDegree = 80.0;  // a controller set up for something else
    GrblEmulator emu(o);
    const Captured c = run(rrr::cli::runMachine, {"--port", emu.slavePath(), "--configure"});
    ASSERT_EQ(c.rc, 0) << c.err;
    EXPECT_NE(c.out.find("configured"), std::string::npos);
    EXPECT_NEAR(emu.setting(100), rrr::drive::MotorSettings{}.stepsPerDegree(), 1e-5);
    EXPECT_NEAR(emu.setting(112), 30.0 * 60.0, 1e-6);
}

TEST_F(CliJog, MoveWaitsAndPrintsTheFinalPosition) {
    GrblEmulator emu(booted());
    zero(emu);
    const Captured c = run(rrr::cli::runJog, {"--port", emu.slavePath(), "--move", "10,-5,2", "--speed", "30", "--json"});
    ASSERT_EQ(c.rc, 0) << c.err;
    const rrr::drive::MotorSettings m;
    const rrr::drive::Steps want{m.toSteps(rrr::degToRad(10)), m.toSteps(rrr::degToRad(-5)), m.toSteps(rrr::degToRad(2))};
    EXPECT_EQ(emu.positionSteps(), want);
    EXPECT_EQ(emu.stateName(), "Idle");
    const auto j = nlohmann::json::parse(c.out);
    EXPECT_EQ(j["ok"], true);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(j["motors"][i]["steps"], want[i]);
}

TEST_F(CliJog, PoseGoesThroughTheInverseKinematics) {
    GrblEmulator emu(booted());
    // The machine stands at the thesis's direct-form home cranks.
    zero(emu, "home");
    const Captured c = run(rrr::cli::runJog, {"--port", emu.slavePath(), "--pose", "0,1000,150", "--mode", "+++", "--speed", "90", "--json"});
    ASSERT_EQ(c.rc, 0) << c.err;
    // The thesis home pose in +++ has the cranks 9.602°, 115.369°, 235.772° (rrr ik), each
    // on the turn nearest the present one.
    const auto j = nlohmann::json::parse(c.out);
    EXPECT_NEAR(j["commanded_deg"][0].get<double>(), 9.602, 1e-3);
    EXPECT_NEAR(j["commanded_deg"][1].get<double>(), 115.369, 1e-3);
    EXPECT_NEAR(j["commanded_deg"][2].get<double>(), 235.772, 1e-3);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(j["motors"][i]["degrees"].get<double>(), j["commanded_deg"][i].get<double>(), halfStep());
}

TEST_F(CliJog, PoseMoveIsCheckedAlongTheCrankPath) {
    GrblEmulator emu(booted());
    // All three cranks at zero do not assemble the thesis robot: no platform move from here.
    zero(emu);
    Captured c = run(rrr::cli::runJog, {"--port", emu.slavePath(), "--pose", "0,1000,150"});
    EXPECT_EQ(c.rc, 3) << c.err;
    EXPECT_NE(c.err.find("do not assemble"), std::string::npos) << c.err;
    // From home, a pose in another working mode is not a jog: the machine is in +++.
    zero(emu, "home");
    c = run(rrr::cli::runJog, {"--port", emu.slavePath(), "--pose", "0,1000,150", "--mode", "-++"});
    EXPECT_EQ(c.rc, 3) << c.err;
    EXPECT_NE(c.err.find("working mode -++"), std::string::npos) << c.err;
    EXPECT_FALSE(anyLineStarts(emu, "G90 G1"));
}

TEST_F(CliJog, RefusalsExitThree) {
    GrblEmulator emu(booted());
    zero(emu);
    Captured c = run(rrr::cli::runJog, {"--port", emu.slavePath(), "--move", "1000,0,0"});
    EXPECT_EQ(c.rc, 3);
    EXPECT_NE(c.err.find("soft limit"), std::string::npos) << c.err;
    c = run(rrr::cli::runJog, {"--port", emu.slavePath(), "--pose", "0,5000,150", "--json"});
    EXPECT_EQ(c.rc, 3);
    EXPECT_NE(c.err.find("unreachable"), std::string::npos) << c.err;
    EXPECT_EQ(nlohmann::json::parse(c.out)["ok"], false);
    EXPECT_FALSE(anyLineStarts(emu, "G90 G1"));
    emu.raiseAlarm(1);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    c = run(rrr::cli::runJog, {"--port", emu.slavePath(), "--move", "1,1,1"});
    EXPECT_EQ(c.rc, 3);
    EXPECT_NE(c.err.find("alarm"), std::string::npos) << c.err;
}

TEST_F(CliJog, LostMachineExitsFour) {
    GrblEmulator emu(booted());
    zero(emu);
    // Pulled once the move is under way (the jog call blocks this thread).
    std::thread pull([&] {
        const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
        while (std::abs(emu.positionSteps()[0]) < 5 && std::chrono::steady_clock::now() < until)
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
        emu.unplug();
    });
    const auto t0 = std::chrono::steady_clock::now();
    const Captured c = run(rrr::cli::runJog, {"--port", emu.slavePath(), "--move", "200,0,0", "--speed", "10"});
    pull.join();
    EXPECT_EQ(c.rc, 4) << c.err;
    EXPECT_NE(c.err.find("lost"), std::string::npos) << c.err;
    // Named as what happened, not as the last ioctl's error.
    EXPECT_NE(c.err.find("cable pulled"), std::string::npos) << c.err;
    EXPECT_EQ(c.err.find("Inappropriate ioctl"), std::string::npos) << c.err;
    EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));
}

TEST_F(CliJog, SilentDeviceExitsFourWithoutHanging) {
    GrblEmulator::Options o;
    o.mute = true;
    GrblEmulator emu(o);
    const auto t0 = std::chrono::steady_clock::now();
    const Captured c = run(rrr::cli::runMachine, {"--port", emu.slavePath(), "--status"});
    EXPECT_EQ(c.rc, 4);
    EXPECT_NE(c.err.find("no GRBL banner"), std::string::npos) << c.err;
    EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(10));
}

TEST_F(CliJog, SimulatedAndMissingParport) {
    Captured c = run(rrr::cli::runJog, {"--simulated", "--move", "5,5,5", "--relative", "--speed", "60", "--json"});
    ASSERT_EQ(c.rc, 0) << c.err;
    EXPECT_EQ(nlohmann::json::parse(c.out)["state"], "Idle");
    c = run(rrr::cli::runJog, {"--parport", "/dev/rrr-no-such-parport", "--move", "1,1,1"});
    EXPECT_EQ(c.rc, 4);
    EXPECT_NE(c.err.find("no such device"), std::string::npos) << c.err;
}

TEST_F(CliJog, BadInputIsAUsageError) {
    using rrr::cli::UsageError;
    EXPECT_THROW(run(rrr::cli::runJog, {"--port", "/dev/x", "--move", "1,2"}), UsageError);
    EXPECT_THROW(run(rrr::cli::runJog, {"--move", "1,2,3"}), UsageError);
    EXPECT_THROW(run(rrr::cli::runJog, {"--simulated", "--port", "/dev/x", "--move", "1,2,3"}), UsageError);
    EXPECT_THROW(run(rrr::cli::runJog, {"--simulated", "--move", "1,2,3", "--pose", "0,0,0"}), UsageError);
    EXPECT_THROW(run(rrr::cli::runJog, {"--simulated", "--move", "1,2,3", "--speed", "-4"}), UsageError);
    EXPECT_THROW(run(rrr::cli::runJog, {"--simulated", "--pose", "0,1000,150", "--mode", "++"}), UsageError);
    EXPECT_THROW(run(rrr::cli::runMachine, {"--port", "/dev/x", "--baud", "12", "--status"}), UsageError);
    EXPECT_THROW(run(rrr::cli::runMachine, {"--port", "/dev/x"}), UsageError);
    try {
        run(rrr::cli::runJog, {"--simulated", "--move", "1,nan,3"});
        ADD_FAILURE() << "NaN accepted";
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("--move"), std::string::npos) << e.what();
    }
}

TEST_F(CliJog, RelativeJogsAccumulateAcrossCalls) {
    GrblEmulator emu(booted());
    // Not zeroed after the boot, but relative jogs are allowed: they bring it to a known pose.
    for (int i = 0; i < 10; ++i) {
        const Captured c = run(rrr::cli::runJog, {"--port", emu.slavePath(), "--move", "1,0,0", "--relative", "--speed", "60"});
        ASSERT_EQ(c.rc, 0) << "call " << i << ": " << c.err;
    }
    // 24 steps (9.92°), not the 20 of ten separately rounded degrees.
    EXPECT_NEAR(degreesOf(emu.positionSteps()[0]), 10.0, halfStep());
    for (int i = 0; i < 10; ++i) {
        const Captured c = run(rrr::cli::runJog, {"--port", emu.slavePath(), "--move", "0.1,0,0", "--relative", "--speed", "60"});
        ASSERT_EQ(c.rc, 0) << "call " << i << ": " << c.err;
    }
    EXPECT_NEAR(degreesOf(emu.positionSteps()[0]), 11.0, halfStep());
    const Captured c = run(rrr::cli::runMachine, {"--port", emu.slavePath(), "--status", "--json"});
    ASSERT_EQ(c.rc, 0) << c.err;
    EXPECT_NEAR(nlohmann::json::parse(c.out)["commanded_deg"][0].get<double>(), 11.0, 1e-9);
}

TEST_F(CliJog, CommandedAnglesAreDroppedWhenTheMachineMovedMeanwhile) {
    GrblEmulator emu(booted());
    ASSERT_EQ(run(rrr::cli::runJog, {"--port", emu.slavePath(), "--move", "0.3,0,0", "--relative"}).rc, 0);
    {
        rrr::control::MachineMemoryStore store;
        const QString key = QStringLiteral("grbl:") + QString::fromStdString(emu.slavePath());
        auto saved = store.load(key);
        ASSERT_TRUE(saved);
        EXPECT_NEAR(saved->commanded[0], 0.3, 1e-12);
        // The machine now reports something else (moved by another program, or by hand).
        saved->reported[0] += 5;
        ASSERT_FALSE(store.save(key, *saved));
    }
    const Captured c = run(rrr::cli::runMachine, {"--port", emu.slavePath(), "--status", "--json"});
    ASSERT_EQ(c.rc, 0) << c.err;
    EXPECT_NEAR(nlohmann::json::parse(c.out)["commanded_deg"][0].get<double>(), degreesOf(emu.positionSteps()[0]), 1e-9);
}

TEST_F(CliJog, AFreshBootRefusesAbsoluteMovesUntilZeroed) {
    GrblEmulator emu(booted());
    Captured c = run(rrr::cli::runJog, {"--port", emu.slavePath(), "--move", "1,1,1", "--json"});
    EXPECT_EQ(c.rc, 3);
    EXPECT_NE(c.err.find("just started"), std::string::npos) << c.err;
    EXPECT_NE(c.err.find("set zero or home"), std::string::npos) << c.err;
    EXPECT_FALSE(anyLineStarts(emu, "G90 G1"));
    c = run(rrr::cli::runMachine, {"--port", emu.slavePath(), "--status", "--json"});
    EXPECT_EQ(nlohmann::json::parse(c.out)["zeroed"], false);
    zero(emu, "home");
    c = run(rrr::cli::runJog, {"--port", emu.slavePath(), "--move", "10,115,235", "--json"});
    ASSERT_EQ(c.rc, 0) << c.err;
    const auto j = nlohmann::json::parse(c.out);
    EXPECT_EQ(j["zeroed"], true);
    EXPECT_NEAR(j["motors"][0]["degrees"].get<double>(), 10.0, halfStep());
    // One degree from the declared 9°: about 2.4 steps of real motion.
    EXPECT_EQ(emu.positionSteps()[0], rrr::drive::MotorSettings{}.stepsForDegrees(10.0) - rrr::drive::MotorSettings{}.stepsForDegrees(9.0));
}

TEST_F(CliMachine, SimulatedMachineKeepsItsStateBetweenCalls) {
    // First start: at the home cranks, zeroed, and it says so.
    Captured c = run(rrr::cli::runMachine, {"--simulated", "--status", "--json"});
    ASSERT_EQ(c.rc, 0) << c.err;
    EXPECT_NE(c.err.find("first start"), std::string::npos) << c.err;
    auto j = nlohmann::json::parse(c.out);
    EXPECT_EQ(j["zeroed"], true);
    EXPECT_EQ(j["estop"], false);
    EXPECT_EQ(j["commanded_deg"], nlohmann::json::array({9.0, 115.0, 235.0}));
    // A jog in one call is where the next one starts.
    ASSERT_EQ(run(rrr::cli::runJog, {"--simulated", "--move", "1.5,0,0", "--relative"}).rc, 0);
    c = run(rrr::cli::runMachine, {"--simulated", "--status", "--json"});
    EXPECT_EQ(c.err.find("first start"), std::string::npos) << c.err;
    j = nlohmann::json::parse(c.out);
    EXPECT_DOUBLE_EQ(j["commanded_deg"][0].get<double>(), 10.5);
    // The E-stop latch holds across calls until cleared.
    c = run(rrr::cli::runMachine, {"--simulated", "--estop"});
    ASSERT_EQ(c.rc, 0) << c.err;
    c = run(rrr::cli::runMachine, {"--simulated", "--status"});
    ASSERT_EQ(c.rc, 0) << c.err;
    EXPECT_NE(c.out.find("E-STOP latched"), std::string::npos) << c.out;
    c = run(rrr::cli::runJog, {"--simulated", "--move", "1,0,0", "--relative"});
    EXPECT_EQ(c.rc, 3);
    EXPECT_NE(c.err.find("E-stop is latched"), std::string::npos) << c.err;
    // --reset starts it afresh: home cranks, zeroed, no latch.
    c = run(rrr::cli::runMachine, {"--simulated", "--reset", "--json"});
    ASSERT_EQ(c.rc, 0) << c.err;
    j = nlohmann::json::parse(c.out);
    EXPECT_EQ(j["reset"], true);
    EXPECT_EQ(j["estop"], false);
    EXPECT_EQ(j["zeroed"], true);
    EXPECT_EQ(j["commanded_deg"], nlohmann::json::array({9.0, 115.0, 235.0}));
    EXPECT_EQ(j["motors"][0]["steps"], rrr::drive::MotorSettings{}.stepsForDegrees(9.0));
    EXPECT_THROW(run(rrr::cli::runMachine, {"--port", "/dev/x", "--reset"}), rrr::cli::UsageError);
    EXPECT_THROW(run(rrr::cli::runMachine, {"--simulated", "--reset", "--estop"}), rrr::cli::UsageError);
}

TEST_F(CliMachine, EveryCallAppendsToTheMachineLog) {
    GrblEmulator emu(booted());
    zero(emu);
    ASSERT_EQ(run(rrr::cli::runJog, {"--port", emu.slavePath(), "--move", "2,0,0", "--relative"}).rc, 0);
    ASSERT_EQ(run(rrr::cli::runJog, {"--simulated", "--move", "1000,0,0"}).rc, 3);
    QFile f(m_state.filePath(QStringLiteral("rrr-studio/machine.log")));
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const std::string log = f.readAll().toStdString();
    const std::string port = emu.slavePath();
    EXPECT_NE(log.find(" grbl " + port + " connection connecting to GRBL on " + port), std::string::npos) << log;
    EXPECT_NE(log.find(" grbl " + port + " sent G10 L20 P1 X0 Y0 Z0"), std::string::npos) << log;
    EXPECT_NE(log.find(" grbl " + port + " sent G90 G1 X2"), std::string::npos) << log;
    EXPECT_NE(log.find(" grbl " + port + " received ok"), std::string::npos) << log;
    EXPECT_NE(log.find(" grbl " + port + " outcome motion done"), std::string::npos) << log;
    EXPECT_NE(log.find(" grbl " + port + " connection disconnected"), std::string::npos) << log;
    EXPECT_NE(log.find(" simulated - refusal move refused: M1: "), std::string::npos) << log;
}

TEST_F(CliMachine, AnUnwritableLogIsAWarningOnceAndTheMoveGoesOn) {
    ASSERT_TRUE(QDir().mkpath(m_state.filePath(QStringLiteral("rrr-studio/machine.log"))));
    const Captured c = run(rrr::cli::runJog, {"--simulated", "--move", "2,0,0", "--relative", "--json"});
    ASSERT_EQ(c.rc, 0) << c.err;
    EXPECT_EQ(nlohmann::json::parse(c.out)["ok"], true);
    const std::string warning = "warning: cannot write the machine log";
    const auto first = c.err.find(warning);
    ASSERT_NE(first, std::string::npos) << c.err;
    EXPECT_EQ(c.err.find(warning, first + 1), std::string::npos) << c.err;
}

TEST_F(CliMachine, KeepDtrClearsHupcl) {
    GrblEmulator emu(booted());
    const Captured c = run(rrr::cli::runMachine, {"--port", emu.slavePath(), "--status", "--keep-dtr"});
    ASSERT_EQ(c.rc, 0) << c.err;
    const int fd = ::open(emu.slavePath().c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    ASSERT_GE(fd, 0);
    termios t{};
    ASSERT_EQ(tcgetattr(fd, &t), 0);
    ::close(fd);
    EXPECT_EQ(t.c_cflag & HUPCL, 0u);
}

TEST_F(CliMachine, EstopLatchesUntilCleared) {
    GrblEmulator emu(booted());
    zero(emu);
    Captured c = run(rrr::cli::runMachine, {"--port", emu.slavePath(), "--estop", "--json"});
    ASSERT_EQ(c.rc, 0) << c.err;
    auto j = nlohmann::json::parse(c.out);
    EXPECT_EQ(j["estop_confirmed"], true);
    EXPECT_EQ(j["estop"], true);
    // Jog cancel, feed hold, then the soft reset that drops anything queued.
    EXPECT_GE(emu.realtimeCount(0x85), 1);
    EXPECT_GE(emu.realtimeCount('!'), 1);
    EXPECT_GE(emu.realtimeCount(0x18), 1);
    // Latched for every later caller.
    c = run(rrr::cli::runJog, {"--port", emu.slavePath(), "--move", "1,0,0", "--relative"});
    EXPECT_EQ(c.rc, 3);
    EXPECT_NE(c.err.find("E-stop is latched"), std::string::npos) << c.err;
    c = run(rrr::cli::runMachine, {"--port", emu.slavePath(), "--clear-estop", "--json"});
    ASSERT_EQ(c.rc, 0) << c.err;
    EXPECT_EQ(nlohmann::json::parse(c.out)["estop"], false);
    c = run(rrr::cli::runJog, {"--port", emu.slavePath(), "--move", "1,0,0", "--relative"});
    EXPECT_EQ(c.rc, 0) << c.err;
}

TEST_F(CliJog, SpeedAndMoveAreBounded) {
    using rrr::cli::UsageError;
    for (const char* speed : {"1e300", "1e-300", "0.05", "20000", "0"}) {
        try {
            run(rrr::cli::runJog, {"--simulated", "--move", "1,0,0", "--relative", "--speed", speed});
            ADD_FAILURE() << "--speed " << speed << " accepted";
        } catch (const UsageError& e) {
            EXPECT_NE(std::string(e.what()).find("0.1 to 10000"), std::string::npos) << e.what();
        }
    }
    try {
        run(rrr::cli::runJog, {"--simulated", "--move", "1e300,0,0"});
        ADD_FAILURE() << "--move 1e300 accepted";
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("1e6"), std::string::npos) << e.what();
    }
}

// `rrr jog` against controllers that misbehave: each ends with the right exit status, a
// message that names what happened, and well before the move's deadline (about 17 s for
// this move) wherever the answer is known sooner.
struct Hostile {
    const char* name;
    std::function<void(GrblEmulator::Options&)> setup;
    int rc;
    double maxSeconds;
    std::vector<std::string> message;  //!< one of these must be in stderr
    double minSeconds = 0.0;
};

class CliHostile : public Cli, public ::testing::WithParamInterface<Hostile> {};

TEST_P(CliHostile, EndsWithTheRightStatusAndReason) {
    const Hostile& h = GetParam();
    GrblEmulator::Options o = booted();
    h.setup(o);
    GrblEmulator emu(o);
    const auto t0 = std::chrono::steady_clock::now();
    // Relative: allowed on a machine that has just booted; 20° at 30°/s takes about 1 s.
    const Captured c = run(rrr::cli::runJog, {"--port", emu.slavePath(), "--move", "20,0,0", "--relative", "--speed", "30"});
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cout << "  [" << h.name << "] exit " << c.rc << " after " << seconds << " s: " << c.err;
    EXPECT_EQ(c.rc, h.rc) << c.err;
    EXPECT_LT(seconds, h.maxSeconds);
    EXPECT_GE(seconds, h.minSeconds);
    bool named = false;
    for (const std::string& m : h.message) named |= c.err.find(m) != std::string::npos;
    EXPECT_TRUE(named) << c.err;
    if (h.rc == 0) {
        EXPECT_EQ(emu.positionSteps()[0], rrr::drive::MotorSettings{}.stepsForDegrees(20.0));
        EXPECT_EQ(emu.stateName(), "Idle");
    }
    // Never a position made of an unreadable number.
    EXPECT_EQ(c.err.find("e+18"), std::string::npos) << c.err;
}

using F = GrblEmulator::Fault;
INSTANTIATE_TEST_SUITE_P(
    Controllers, CliHostile,
    ::testing::Values(
        Hostile{"polite", [](GrblEmulator::Options&) {}, 0, 4.0, {""}},
        Hostile{"silent from the start", [](GrblEmulator::Options& o) { o.fault = F::Silent; o.bannerOnStart = false; }, 4, 6.0,
                {"no GRBL banner"}, 4.0},
        Hostile{"silent mid-move", [](GrblEmulator::Options& o) { o.fault = F::Silent; o.faultAfterMotion_ms = 300; }, 4, 3.5,
                {"no answer for 2000 ms"}, 2.0},
        Hostile{"garbage lines mid-move", [](GrblEmulator::Options& o) { o.fault = F::Garbage; o.faultAfterMotion_ms = 300; }, 4,
                3.5, {"not GRBL", "no valid answer"}},
        Hostile{"garbage without line ends mid-move",
                [](GrblEmulator::Options& o) { o.fault = F::Garbage; o.garbageNewlines = false; o.faultAfterMotion_ms = 300; }, 4,
                3.5, {"without line ends", "no valid answer"}},
        Hostile{"malformed status mid-move", [](GrblEmulator::Options& o) { o.fault = F::MalformedStatus; o.faultAfterMotion_ms = 300; },
                4, 2.0, {"unreadable status reports"}},
        Hostile{"huge MPos 1e23 mid-move",
                [](GrblEmulator::Options& o) { o.fault = F::HugeStatus; o.hugeNumber = "1e23"; o.faultAfterMotion_ms = 300; }, 4, 2.0,
                {"unreadable status reports"}},
        Hostile{"huge WCO from the start",
                [](GrblEmulator::Options& o) {
                    o.fault = F::HugeStatus;
                    o.hugeNumber = "-999999999999999999999.000";
                    o.hugeField = GrblEmulator::HugeField::WCO;
                },
                4, 2.0, {"unreadable status reports"}},
        Hostile{"error on motion", [](GrblEmulator::Options& o) { o.fault = F::ErrorOnMotion; o.motionErrorCode = 15; }, 3, 1.0,
                {"GRBL error 15: jog target exceeds machine travel"}},
        Hostile{"alarm mid-move", [](GrblEmulator::Options& o) { o.fault = F::Alarm; o.faultAfterMotion_ms = 300; }, 3, 1.5,
                {"Alarm 1: hard limit"}},
        Hostile{"reset mid-move", [](GrblEmulator::Options& o) { o.fault = F::Reboot; o.faultAfterMotion_ms = 300; }, 4, 1.5,
                {"the position is lost; set zero or home"}},
        Hostile{"ack without motion", [](GrblEmulator::Options& o) { o.fault = F::AckWithoutMotion; }, 3, 1.0,
                {"did not move there"}},
        Hostile{"stuck in Run", [](GrblEmulator::Options& o) { o.fault = F::Stuck; o.faultAfterMotion_ms = 300; }, 3, 5.0,
                {"no progress for 3.0 s"}, 3.0},
        Hostile{"stuck at the target",
                [](GrblEmulator::Options& o) { o.fault = F::Stuck; o.stuckReachesTarget = true; o.faultAfterMotion_ms = 300; }, 3, 5.0,
                {"at the target but never finishes"}, 3.0},
        Hostile{"stuck with the dwell acknowledged",
                [](GrblEmulator::Options& o) { o.fault = F::Stuck; o.stuckAcksDwell = true; o.faultAfterMotion_ms = 300; }, 3, 5.0,
                {"no progress"}, 3.0},
        Hostile{"unsolicited oks", [](GrblEmulator::Options& o) { o.fault = F::UnsolicitedOk; o.faultAfterMotion_ms = 300; }, 4, 1.5,
                {"acknowledges lines it was never sent"}},
        Hostile{"slow link, 1000 B/s", [](GrblEmulator::Options& o) { o.linkRate_Bps = 1000; }, 0, 5.0, {""}},
        Hostile{"cable pulled mid-move", [](GrblEmulator::Options& o) { o.fault = F::Unplug; o.faultAfterMotion_ms = 300; }, 4, 1.5,
                {"cable pulled"}}),
    [](const ::testing::TestParamInfo<Hostile>& info) {
        std::string n;
        for (const char* p = info.param.name; *p; ++p) n += std::isalnum(static_cast<unsigned char>(*p)) ? *p : '_';
        return n;
    });

TEST_F(CliJog, ArduinoAutoResetOnOpenIsAFreshBoot) {
    GrblEmulator::Options o;
    o.autoResetOnOpen = true;
    o.bootDelay_ms = 400;
    GrblEmulator emu(o);
    Captured c = run(rrr::cli::runJog, {"--port", emu.slavePath(), "--move", "5,0,0", "--relative", "--json"});
    ASSERT_EQ(c.rc, 0) << c.err;
    c = run(rrr::cli::runMachine, {"--port", emu.slavePath(), "--set-zero", "home"});
    ASSERT_EQ(c.rc, 0) << c.err;
    // Every open reboots the board: the position and the zero are gone again.
    c = run(rrr::cli::runJog, {"--port", emu.slavePath(), "--move", "10,115,235"});
    EXPECT_EQ(c.rc, 3) << c.err;
    EXPECT_NE(c.err.find("just started"), std::string::npos) << c.err;
    EXPECT_GE(emu.boots(), 3);
}

namespace {

using CliRun = Cli;

//! Writes `text` to `name` in the test's state directory; returns its path.
std::string writeFile(const QTemporaryDir& dir, const std::string& name, const std::string& text) {
    const std::string file = dir.path().toStdString() + "/" + name;
    FILE* f = std::fopen(file.c_str(), "wb");
    if (!f) return {};
    std::fwrite(text.data(), 1, text.size(), f);
    std::fclose(f);
    return file;
}

// From the thesis home pose (cranks 9.602°, 115.369°, 235.772° in +++), lines 2 and 3.
const char* kSquare = "G0 X0 Y1000 A150\nG1 X40 F6000\nG1 Y1040\n";
// The prototype's tool near its pose at the home cranks (9°, 115°, 235°), in the assembly
// the platform takes there.
const char* kPrototypeSquare = "G0 X-15.7 Y245.4 A112.8\nG1 X-5.7 F600\nG1 Y255.4\n";
// The same at 10 units/s: about 8 s, long enough to misbehave in the middle.
const char* kSlowSquare = "G0 X0 Y1000 A150\nG1 X40 F600\nG1 Y1040\n";
// Line 2 takes 30 s over 24 run segments (three steps or more each): its lines still stream
// long after the start, GRBL's planner and receive buffer holding 18 of them ahead.
const char* kSlowLongLine = "G0 X-150 Y1000 A150\nG1 X150 F600\nG1 Y1040\n";

}  // namespace

TEST_F(CliRun, RunsThePathAndEndsIdleAtItsLastPoint) {
    GrblEmulator emu(booted());
    zero(emu, "home");
    const std::string file = writeFile(m_state, "square.gcode", kSquare);
    const Captured c = run(rrr::cli::runRun, {"--port", emu.slavePath(), "--file", file, "--json"});
    ASSERT_EQ(c.rc, 0) << c.err;
    const auto j = nlohmann::json::parse(c.out);
    EXPECT_EQ(j["ok"], true);
    EXPECT_EQ(j["outcome"], "done");
    EXPECT_EQ(j["state"], "Idle");
    // Reported in work coordinates (the emulator keeps machine ones: home was set by G10).
    rrr::drive::Steps pos{};
    for (int i = 0; i < 3; ++i) {
        pos[i] = j["motors"][i]["steps"];
        EXPECT_EQ(j["target_steps"][i], pos[i]) << i;
    }
    EXPECT_EQ(j["reached_segment"], j["run_segments"]);
    EXPECT_EQ(j["line"], 3);
    EXPECT_GT(j["duration"].get<double>(), 0.5);
    EXPECT_EQ(emu.stateName(), "Idle");
    EXPECT_EQ(emu.plannerStarvations(), 0);
    EXPECT_NE(c.err.find("moving to the path's start"), std::string::npos) << c.err;
    // The last cranks are remembered for the port: a jog of 0 from there does not move.
    const Captured s = run(rrr::cli::runMachine, {"--port", emu.slavePath(), "--status", "--json"});
    ASSERT_EQ(s.rc, 0) << s.err;
    const auto st = nlohmann::json::parse(s.out);
    const auto last = rrr::drive::degreesOf(rrr::drive::MotorSet{}, pos);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(st["commanded_deg"][i].get<double>(), last[i], halfStep()) << i;
}

TEST_F(CliRun, AProgramPauseIsWarnedAndRunThrough) {
    GrblEmulator emu(booted());
    zero(emu, "home");
    // The square with an M0 between its sides: the studio pauses there, rrr run does not.
    const std::string file = writeFile(m_state, "paused.gcode", "G0 X0 Y1000 A150\nG1 X40 F6000\nM0\nG1 Y1040\n");
    const Captured c = run(rrr::cli::runRun, {"--port", emu.slavePath(), "--file", file, "--json"});
    ASSERT_EQ(c.rc, 0) << c.err;
    const auto j = nlohmann::json::parse(c.out);
    EXPECT_EQ(j["outcome"], "done");
    EXPECT_EQ(j["reached_segment"], j["run_segments"]);
    EXPECT_EQ(j["line"], 4);
    bool warned = false;
    for (const auto& w : j["warnings"]) warned = warned || (w["word"] == "M0" && w["line"] == 3);
    EXPECT_TRUE(warned) << c.out;
    EXPECT_NE(c.err.find("warning: M0 (line 3"), std::string::npos) << c.err;
    EXPECT_NE(c.err.find("without waiting"), std::string::npos) << c.err;
    EXPECT_EQ(emu.stateName(), "Idle");
}

TEST_F(CliRun, RefusedWhenNotZeroedLatchedOrFailingItsCheck) {
    GrblEmulator emu(booted());
    const std::string file = writeFile(m_state, "square.gcode", kSquare);
    // Fresh boot: not zeroed, so no absolute motion.
    GrblEmulator::Options o;
    o.autoResetOnOpen = true;
    GrblEmulator fresh(o);
    Captured c = run(rrr::cli::runRun, {"--port", fresh.slavePath(), "--file", file});
    EXPECT_EQ(c.rc, 3) << c.err;
    EXPECT_NE(c.err.find("set zero or home"), std::string::npos) << c.err;
    EXPECT_EQ(fresh.motionLineCount(), 0);
    // E-stop latched.
    zero(emu, "home");
    ASSERT_EQ(run(rrr::cli::runMachine, {"--port", emu.slavePath(), "--estop"}).rc, 0);
    c = run(rrr::cli::runRun, {"--port", emu.slavePath(), "--file", file, "--json"});
    EXPECT_EQ(c.rc, 3) << c.err;
    EXPECT_NE(c.err.find("E-stop is latched"), std::string::npos) << c.err;
    ASSERT_EQ(run(rrr::cli::runMachine, {"--port", emu.slavePath(), "--clear-estop"}).rc, 0);
    // A path out of reach fails its check before anything moves.
    const std::string far = writeFile(m_state, "far.gcode", "G0 X0 Y1000 A150\nG1 Y5000 F600\n");
    c = run(rrr::cli::runRun, {"--port", emu.slavePath(), "--file", far, "--json"});
    EXPECT_EQ(c.rc, 3) << c.err;
    const auto j = nlohmann::json::parse(c.out);
    EXPECT_EQ(j["ok"], false);
    EXPECT_EQ(j["failure"]["line"], 2);
    EXPECT_FALSE(j["failure"]["message"].get<std::string>().empty());
    EXPECT_EQ(emu.motionLineCount(), 0);
    // Bad arguments are exit 2.
    EXPECT_THROW(run(rrr::cli::runRun, {"--simulated", "--file", file, "--speed-scale", "2"}), rrr::cli::UsageError);
    EXPECT_THROW(run(rrr::cli::runRun, {"--simulated"}), rrr::cli::UsageError);
}

TEST_F(CliRun, SimulatedMachineRunsAPathFromItsFirstStart) {
    // Its first start is at the home cranks, zeroed: a path near the home pose runs at once.
    const std::string file = writeFile(m_state, "square.gcode", kSquare);
    const Captured c = run(rrr::cli::runRun, {"--simulated", "--file", file, "--json"});
    ASSERT_EQ(c.rc, 0) << c.err;
    EXPECT_NE(c.err.find("first start"), std::string::npos) << c.err;
    const auto j = nlohmann::json::parse(c.out);
    EXPECT_EQ(j["ok"], true);
    EXPECT_EQ(j["backend"], "simulated");
    EXPECT_EQ(j["reached_segment"], j["run_segments"]);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(j["target_steps"][i], j["motors"][i]["steps"]) << i;
}

TEST_F(CliRun, SimulatedPrototypeRunsAfterSetZeroHomeInAnEarlierCall) {
    // Moved away in one call, zeroed at home in the next, run in a third: each call is a new
    // machine link, and what the simulation is comes from the state directory.
    ASSERT_EQ(run(rrr::cli::runJog, {"--simulated", "--move", "30,-20,10", "--relative"}).rc, 0);
    Captured c = run(rrr::cli::runMachine, {"--simulated", "--set-zero", "home"});
    ASSERT_EQ(c.rc, 0) << c.err;
    const std::string file = writeFile(m_state, "proto.gcode", kPrototypeSquare);
    c = run(rrr::cli::runRun, {"--simulated", "--robot", "prototype", "--file", file, "--json"});
    ASSERT_EQ(c.rc, 0) << c.err;
    const auto j = nlohmann::json::parse(c.out);
    EXPECT_EQ(j["outcome"], "done");
    EXPECT_EQ(j["robot"], "prototype");
    // The last cranks are kept for the next call.
    c = run(rrr::cli::runMachine, {"--simulated", "--status", "--json"});
    ASSERT_EQ(c.rc, 0) << c.err;
    const auto s = nlohmann::json::parse(c.out);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(s["motors"][i]["steps"], j["target_steps"][i]) << i;
}

TEST_F(CliRun, RefusedLineMidRunNamesTheGcodeLine) {
    GrblEmulator::Options o = booted();
    o.fault = GrblEmulator::Fault::ErrorOnMotion;
    o.faultAfterMotion_ms = 1500;  // after the move to the start, inside line 2's 30 s
    GrblEmulator emu(o);
    zero(emu, "home");
    const std::string file = writeFile(m_state, "slow.gcode", kSlowLongLine);
    const auto t0 = std::chrono::steady_clock::now();
    const Captured c = run(rrr::cli::runRun, {"--port", emu.slavePath(), "--file", file, "--json"});
    const double took_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(c.rc, 3) << c.err;
    const auto j = nlohmann::json::parse(c.out);
    EXPECT_EQ(j["outcome"], "aborted");
    // The refused line was streamed ahead of the motion (GRBL's planner holds 15 blocks):
    // it belongs to line 2 or 3, and the message names that one.
    ASSERT_TRUE(j["line"].is_number()) << j.dump();
    const int line = j["line"];
    EXPECT_TRUE(line == 2 || line == 3) << line;
    const std::string reason = j["reason"];
    EXPECT_NE(reason.find("refused run segment"), std::string::npos) << reason;
    EXPECT_NE(reason.find("line " + std::to_string(line)), std::string::npos) << reason;
    EXPECT_LT(took_s, 5.0);  // stopped there, not at the end of the path
    EXPECT_EQ(emu.stateName(), "Idle");
}

TEST_F(CliRun, UnplugMidRunIsExitFour) {
    GrblEmulator::Options o = booted();
    o.fault = GrblEmulator::Fault::Unplug;
    o.faultAfterMotion_ms = 1500;
    GrblEmulator emu(o);
    zero(emu, "home");
    const std::string file = writeFile(m_state, "slow.gcode", kSlowSquare);
    const Captured c = run(rrr::cli::runRun, {"--port", emu.slavePath(), "--file", file, "--json"});
    EXPECT_EQ(c.rc, 4) << c.err;
    const auto j = nlohmann::json::parse(c.out);
    EXPECT_EQ(j["outcome"], "lost");
}

TEST_F(CliRun, SlowLinkStillRunsToTheEnd) {
    // 2 400 bytes/s each way: about a line every 17 ms, barely above the 20 ms segments'
    // need; the run still ends Done where it should (timing may stretch, never the result).
    GrblEmulator::Options o = booted();
    o.linkRate_Bps = 2400;
    o.throttleInput = true;
    GrblEmulator emu(o);
    zero(emu, "home");
    const std::string file = writeFile(m_state, "square.gcode", kSquare);
    const Captured c = run(rrr::cli::runRun, {"--port", emu.slavePath(), "--file", file, "--json"});
    ASSERT_EQ(c.rc, 0) << c.err;
    const auto j = nlohmann::json::parse(c.out);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(j["target_steps"][i], j["motors"][i]["steps"]) << i;
    EXPECT_EQ(emu.stateName(), "Idle");
    EXPECT_FALSE(emu.rxOverrun());
}

TEST_F(CliRun, ParportRunsThePathAndEndsAtItsLastCranks) {
    // A recording port stands in for ppdev; the steps it counts are remembered for the
    // port between the two commands, as on real hardware.
    auto log = std::make_shared<rrr::test::RecordingOutput::Log>();
    rrr::drive::setParportOutputFactory([log] { return std::make_unique<rrr::test::RecordingOutput>(log); });
    struct Restore {
        ~Restore() { rrr::drive::setParportOutputFactory({}); }
    } restore;
    const std::string dev = "/dev/rrr-test-parport";
    Captured c = run(rrr::cli::runMachine, {"--parport", dev, "--set-zero", "home"});
    ASSERT_EQ(c.rc, 0) << c.err;
    const std::string file = writeFile(m_state, "square.gcode", kSquare);
    c = run(rrr::cli::runRun, {"--parport", dev, "--file", file, "--json"});
    ASSERT_EQ(c.rc, 0) << c.err;
    EXPECT_EQ(log->openedDevice, dev);
    const auto j = nlohmann::json::parse(c.out);
    EXPECT_EQ(j["ok"], true);
    EXPECT_EQ(j["backend"], "parport");
    EXPECT_EQ(j["outcome"], "done");
    EXPECT_EQ(j["state"], "Idle");
    EXPECT_EQ(j["reached_segment"], j["run_segments"]);
    EXPECT_NE(c.err.find("moving to the path's start"), std::string::npos) << c.err;
    // The pulses on the port, counted from home, end at the steps reported and targeted.
    rrr::drive::ParportConfig cfg;  // the default pins (the test's configuration is empty)
    const rrr::test::Decoded d = rrr::test::decodeStepDir(log->snapshot(), cfg);
    EXPECT_TRUE(d.violations.empty()) << d.violations.front();
    const rrr::drive::Steps home = rrr::drive::stepsFor(rrr::drive::MotorSet{}, {9.0, 115.0, 235.0});
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(j["target_steps"][i], j["motors"][i]["steps"]) << i;
        EXPECT_EQ(j["target_steps"][i].get<std::int64_t>(), home[i] + d.steps[i]) << i;
    }
}

int main(int argc, char** argv) {
    // Motor settings come from QSettings: a fresh, empty configuration directory.
    QTemporaryDir config;
    qputenv("XDG_CONFIG_HOME", config.path().toLocal8Bit());
    QCoreApplication app(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}

// `rrr machine` and `rrr jog` against the GRBL emulator, in process (same code as the CLI).
#include "grbl_emulator.h"

#include "args.h"
#include "commands.h"

#include "drive/motor_settings.h"
#include "kinematics/types.h"

#include <QCoreApplication>
#include <QTemporaryDir>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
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

}  // namespace

TEST(CliMachine, StatusAsJson) {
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

TEST(CliMachine, ConfigureWritesTheMotorSettings) {
    GrblEmulator::Options o = booted();
    o.stepsPerDegree = 80.0;  // a controller set up for something else
    GrblEmulator emu(o);
    const Captured c = run(rrr::cli::runMachine, {"--port", emu.slavePath(), "--configure"});
    ASSERT_EQ(c.rc, 0) << c.err;
    EXPECT_NE(c.out.find("configured"), std::string::npos);
    EXPECT_NEAR(emu.setting(100), rrr::drive::MotorSettings{}.stepsPerDegree(), 1e-5);
    EXPECT_NEAR(emu.setting(112), 30.0 * 60.0, 1e-6);
}

TEST(CliJog, MoveWaitsAndPrintsTheFinalPosition) {
    GrblEmulator emu(booted());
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

TEST(CliJog, PoseGoesThroughTheInverseKinematics) {
    GrblEmulator emu(booted());
    const Captured c = run(rrr::cli::runJog, {"--port", emu.slavePath(), "--pose", "0,1000,150", "--mode", "+++", "--speed", "90"});
    ASSERT_EQ(c.rc, 0) << c.err;
    // The thesis home pose in +++ is its home cranks, about (9°, 115°, 235°); the third is
    // reached the short way round, at −125°.
    const auto p = emu.positionSteps();
    const rrr::drive::MotorSettings m;
    EXPECT_NEAR(m.toDegrees(p[0]), 9.0, 1.0);
    EXPECT_NEAR(m.toDegrees(p[1]), 115.0, 1.0);
    EXPECT_NEAR(m.toDegrees(p[2]), 235.0 - 360.0, 1.0);
}

TEST(CliJog, RefusalsExitThree) {
    GrblEmulator emu(booted());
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

TEST(CliJog, LostMachineExitsFour) {
    GrblEmulator emu(booted());
    std::thread pull([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(600));
        emu.unplug();
    });
    const auto t0 = std::chrono::steady_clock::now();
    const Captured c = run(rrr::cli::runJog, {"--port", emu.slavePath(), "--move", "200,0,0", "--speed", "10"});
    pull.join();
    EXPECT_EQ(c.rc, 4) << c.err;
    EXPECT_NE(c.err.find("lost"), std::string::npos) << c.err;
    EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));
}

TEST(CliJog, SilentDeviceExitsFourWithoutHanging) {
    GrblEmulator::Options o;
    o.mute = true;
    GrblEmulator emu(o);
    const auto t0 = std::chrono::steady_clock::now();
    const Captured c = run(rrr::cli::runMachine, {"--port", emu.slavePath(), "--status"});
    EXPECT_EQ(c.rc, 4);
    EXPECT_NE(c.err.find("no GRBL banner"), std::string::npos) << c.err;
    EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(10));
}

TEST(CliJog, SimulatedAndMissingParport) {
    Captured c = run(rrr::cli::runJog, {"--simulated", "--move", "5,5,5", "--relative", "--speed", "60", "--json"});
    ASSERT_EQ(c.rc, 0) << c.err;
    EXPECT_EQ(nlohmann::json::parse(c.out)["state"], "Idle");
    c = run(rrr::cli::runJog, {"--parport", "/dev/rrr-no-such-parport", "--move", "1,1,1"});
    EXPECT_EQ(c.rc, 4);
    EXPECT_NE(c.err.find("no such device"), std::string::npos) << c.err;
}

TEST(CliJog, BadInputIsAUsageError) {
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

int main(int argc, char** argv) {
    // Motor settings come from QSettings: a fresh, empty configuration directory.
    QTemporaryDir config;
    qputenv("XDG_CONFIG_HOME", config.path().toLocal8Bit());
    QCoreApplication app(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}

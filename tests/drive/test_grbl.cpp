// The GRBL driver against the emulator on a pty, through a real QSerialPort.
#include "grbl_emulator.h"
#include "grbl_rig.h"
#include "status_polls.h"

#include "drive/clock.h"
#include "drive/grbl_machine.h"
#include "drive/grbl_protocol.h"
#include "kinematics/types.h"

#include <QCoreApplication>
#include <QSignalSpy>
#include <QTest>

#include <gtest/gtest.h>

#include <chrono>
#include <random>

using namespace rrr::drive;
using rrr::test::GrblEmulator;
using rrr::test::GrblRig;
using rrr::test::quickGrbl;
using rrr::test::afterStatusPolls;

namespace {

MotorSet fastMotors() {
    MotorSet motors;
    for (auto& m : motors) {
        m.maxSpeed_deg_s = 90;
        m.accel_deg_s2 = 900;
    }
    return motors;
}

}  // namespace

TEST(GrblProtocol, ParsesStatusReports) {
    auto r = grbl::parseStatus("<Idle|MPos:1.000,-2.500,3.250|FS:0,0|WCO:0.500,0.000,-1.000>");
    ASSERT_TRUE(r);
    EXPECT_EQ(r->state, MachineState::Idle);
    ASSERT_TRUE(r->mpos);
    EXPECT_DOUBLE_EQ((*r->mpos)[1], -2.5);
    ASSERT_TRUE(r->wco);
    EXPECT_DOUBLE_EQ((*r->wco)[2], -1.0);
    r = grbl::parseStatus("<Hold:1|WPos:0.000,0.000,0.000,5.000|Bf:15,128>");
    ASSERT_TRUE(r);
    EXPECT_EQ(r->state, MachineState::Hold);
    EXPECT_EQ(r->subState, 1);
    EXPECT_TRUE(r->wpos);
    EXPECT_EQ(grbl::parseStatus("<Door:2|MPos:0,0,0>")->state, MachineState::Door);
    // Coordinates far beyond any soft limit are an unreadable report, not a position.
    EXPECT_TRUE(grbl::parseStatus("<Idle|MPos:999999.000,0,0>"));
    for (const char* bad : {"<Idle>", "<Flying|MPos:0,0,0>", "<Idle|MPos:1,2>", "<Idle|MPos:1,x,3>",
                            "Idle|MPos:0,0,0", "<Hold:a|MPos:0,0,0>", "<Idle|MPos:nan,0,0>",
                            "<Idle|MPos:1e23,0,0>", "<Idle|MPos:0,1e300,0>", "<Idle|WPos:0,0,-1000000.5>",
                            "<Idle|MPos:0,0,0|WCO:-999999999999999999999.000,0,0>"})
        EXPECT_FALSE(grbl::parseStatus(bad)) << bad;
}

TEST(GrblProtocol, ParsesOffsetsAndPrintsControllerTextSafely) {
    auto o = grbl::parseOffset("[G54:1.500,-2.000,3.000]");
    ASSERT_TRUE(o);
    EXPECT_EQ(o->name, "G54");
    EXPECT_DOUBLE_EQ(o->value[0], 1.5);
    EXPECT_FALSE(grbl::parseOffset("[MSG:Caution: Unlocked]"));
    EXPECT_FALSE(grbl::parseOffset("[G54:1,2]"));
    EXPECT_FALSE(grbl::parseOffset("[G92:1,2,1e9]"));
    EXPECT_EQ(grbl::printable(QByteArray("ok\x1b[31m\r")), QString("ok?[31m?"));
    EXPECT_EQ(grbl::printable(QByteArray(100, 'x')).size(), 61);
}

TEST(GrblProtocol, CodesHaveMeanings) {
    EXPECT_TRUE(grbl::alarmText(1).contains("hard limit"));
    EXPECT_TRUE(grbl::alarmText(3).contains("reset while in motion"));
    EXPECT_TRUE(grbl::errorText(22).contains("feed rate"));
    EXPECT_TRUE(grbl::errorText(9).contains("locked"));
    EXPECT_TRUE(grbl::errorText(999).contains("unknown"));
    EXPECT_EQ(grbl::number(2.4206349206, 4), "2.4206");
    EXPECT_EQ(grbl::number(-0.00001, 3), "0");
    EXPECT_EQ(grbl::number(90.0, 3), "90");
}

TEST(GrblMachine, ConnectsToARunningBoardWithoutResettingIt) {
    GrblRig rig({}, fastMotors());
    const auto t0 = std::chrono::steady_clock::now();
    ASSERT_TRUE(rig.connect()) << rig.errors.join("; ").toStdString();
    // No banner: the board answers '?' at once, so it is running and keeps its position;
    // no reset, no banner wait.
    EXPECT_EQ(rig.emu.realtimeCount(0x18), 0);
    EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(quickGrbl().bannerWait_ms));
    EXPECT_FALSE(rig.grbl.startedFresh());
    EXPECT_TRUE(rig.errors.isEmpty());
}

TEST(GrblMachine, ReadsTheWorkOffsetsBeforeReportingAPosition) {
    GrblRig rig({}, fastMotors());
    ASSERT_TRUE(rig.connect());
    const Steps declared{100, -200, 300};
    QSignalSpy zeroed(&rig.grbl, &Machine::zeroFinished);
    rig.grbl.setZero(declared);
    ASSERT_TRUE(zeroed.wait(2000));
    EXPECT_TRUE(zeroed[0][0].value<RequestOutcome>().confirmed()) << zeroed[0][0].value<RequestOutcome>().detail.toStdString();
    rig.grbl.disconnectMachine();
    // A second connection: the first report may not carry WCO; MPos alone is not the position.
    GrblMachine again(QString::fromStdString(rig.emu.slavePath()), quickGrbl(), fastMotors());
    QList<Steps> seen;
    QObject::connect(&again, &Machine::positionChanged, [&](const Steps& s) { seen << s; });
    again.connectMachine();
    ASSERT_TRUE(QTest::qWaitFor([&] { return again.state() == MachineState::Idle; }, 3000));
    EXPECT_EQ(again.position(), declared);
    for (const Steps& s : seen) EXPECT_EQ(s, declared);
}

TEST(GrblMachine, ConnectsOnTheBannerOfARebootingBoard) {
    GrblEmulator::Options eo;
    eo.bannerOnStart = true;
    // The driver's time stands still unless the test moves it: the connection needs none
    // (the booted board answers the first status query at once).
    auto clock = std::make_shared<ManualClock>();
    GrblRig rig(eo, fastMotors(), quickGrbl(), clock);
    ASSERT_TRUE(rig.connect());
    EXPECT_EQ(rig.emu.realtimeCount(0x18), 0);
    // Polled at 5 Hz, GRBL's recommended most: one query at each 200 ms of the driver's
    // time, and a second of it holds five.
    const int before = rig.emu.realtimeCount('?');
    for (int k = 1; k <= 5; ++k) {
        clock->advance(199 * 1000000LL);
        QCoreApplication::processEvents();
        clock->advance(1 * 1000000LL);
        ASSERT_TRUE(QTest::qWaitFor([&] { return rig.emu.realtimeCount('?') - before >= k; }, 3000)) << "poll " << k;
        EXPECT_EQ(rig.emu.realtimeCount('?') - before, k);
    }
    EXPECT_EQ(rig.grbl.state(), MachineState::Idle) << rig.errors.join("; ").toStdString();
}

TEST(GrblMachine, SilentDeviceIsReported) {
    GrblEmulator::Options eo;
    eo.mute = true;
    GrblRig rig(eo, fastMotors());
    rig.grbl.connectMachine();
    EXPECT_TRUE(QTest::qWaitFor([&] { return rig.hasError("no GRBL banner"); }, 4000)) << rig.errors.join("; ").toStdString();
    EXPECT_EQ(rig.grbl.state(), MachineState::Disconnected);
}

TEST(GrblMachine, MissingPortIsReported) {
    GrblMachine grbl("/dev/does-not-exist-rrr", quickGrbl(), fastMotors());
    QSignalSpy errors(&grbl, &Machine::error);
    grbl.connectMachine();
    ASSERT_EQ(errors.count(), 1);
    EXPECT_TRUE(errors[0][0].toString().contains("/dev/does-not-exist-rrr"));
    EXPECT_EQ(grbl.state(), MachineState::Disconnected);
}

TEST(GrblMachine, ConfigureWritesSettingsOneAtATime) {
    MotorSet motors = fastMotors();
    motors[0].microsteps = 8;
    motors[1].maxSpeed_deg_s = 45;
    motors[2].accel_deg_s2 = 120;
    motors[2].minDeg = -90;
    motors[2].maxDeg = 270;
    GrblRig rig({}, motors);
    QSignalSpy done(&rig.grbl, &Machine::configured);
    // Not connected: refused at once, nothing written.
    rig.grbl.configure();
    ASSERT_EQ(done.size(), 1);
    EXPECT_EQ(done[0][0].value<RequestOutcome>().end, RequestOutcome::End::Refused);
    EXPECT_TRUE(done[0][0].value<RequestOutcome>().detail.contains("not connected"));
    done.clear();
    ASSERT_TRUE(rig.connect());
    rig.grbl.configure();
    ASSERT_TRUE(done.wait(3000));
    EXPECT_EQ(done[0][0].value<RequestOutcome>().end, RequestOutcome::End::Confirmed) << done[0][0].value<RequestOutcome>().detail.toStdString();
    EXPECT_NEAR(rig.emu.setting(100), motors[0].stepsPerDegree(), 1e-6);
    EXPECT_NEAR(rig.emu.setting(101), motors[1].stepsPerDegree(), 1e-6);
    EXPECT_NEAR(rig.emu.setting(111), 45 * 60.0, 1e-6);
    EXPECT_NEAR(rig.emu.setting(122), 120.0, 1e-6);
    EXPECT_NEAR(rig.emu.setting(132), 360.0, 1e-6);
    // Send-response: never more than one settings line in GRBL's buffer.
    EXPECT_LE(rig.emu.maxRxFill(), 16);
    int settingLines = 0;
    for (const auto& l : rig.emu.lines()) settingLines += l.rfind("$1", 0) == 0;
    EXPECT_EQ(settingLines, 12);
}

TEST(GrblMachine, JogReportsTheTargetPosition) {
    GrblRig rig({}, fastMotors());
    ASSERT_TRUE(rig.connect());
    const Steps target{120, -75, 33};
    ASSERT_FALSE(rig.grbl.jogTo(target, 60.0));
    ASSERT_TRUE(rig.waitFinished(1));
    EXPECT_TRUE(rig.last().done()) << rig.last().detail.toStdString();
    EXPECT_EQ(rig.grbl.position(), target);
    const auto emu = rig.emu.positionSteps();
    EXPECT_EQ(emu, target);
    ASSERT_FALSE(rig.emu.lines().empty());
    EXPECT_EQ(rig.emu.lines().back().rfind("$J=G90 X", 0), 0u) << rig.emu.lines().back();
}

TEST(GrblMachine, MoveIsCoordinatedAndWaitsForTheEnd) {
    GrblRig rig({}, fastMotors());
    ASSERT_TRUE(rig.connect());
    const Steps target{200, 100, -50};
    ASSERT_FALSE(rig.grbl.moveTo(target, 90.0));
    ASSERT_TRUE(rig.waitFinished(1));
    EXPECT_TRUE(rig.last().done());
    EXPECT_EQ(rig.grbl.position(), target);
    bool sawG1 = false;
    for (const auto& l : rig.emu.lines()) sawG1 |= l.rfind("G90 G1 X", 0) == 0;
    EXPECT_TRUE(sawG1);
}

TEST(GrblMachine, ContinuousJogStopsOnCancel) {
    GrblRig rig({}, fastMotors());
    ASSERT_TRUE(rig.connect());
    ASSERT_FALSE(rig.grbl.jogContinuous(1, +1, 20.0));
    ASSERT_TRUE(QTest::qWaitFor([&] { return rig.emu.positionSteps()[1] >= 8; }, 3000));
    EXPECT_EQ(rig.emu.stateName(), "Jog");
    rig.grbl.cancelJog();
    ASSERT_TRUE(rig.waitFinished(1));
    EXPECT_EQ(rig.emu.realtimeCount(0x85), 1);
    EXPECT_EQ(rig.emu.stateName(), "Idle");
    const auto stopped = rig.emu.positionSteps();
    // Stopped soon after the 8th step (20°/s ≈ 48 steps/s); far from the +720° limit.
    EXPECT_GT(stopped[1], 5);
    EXPECT_LT(stopped[1], 200);
    ASSERT_TRUE(afterStatusPolls(rig.emu));
    EXPECT_EQ(rig.emu.positionSteps()[1], stopped[1]);
    EXPECT_EQ(rig.grbl.position()[1], stopped[1]);
    EXPECT_EQ(rig.emu.lines().back().rfind("$J=G91", 0), 0u);
}

TEST(GrblMachine, CancelBeforeTheJogStartsStillStopsIt) {
    GrblRig rig({}, fastMotors());
    ASSERT_TRUE(rig.connect());
    ASSERT_FALSE(rig.grbl.jogContinuous(0, -1, 20.0));
    rig.grbl.cancelJog();  // the jog line has not been acknowledged yet
    ASSERT_TRUE(rig.waitFinished(1));
    ASSERT_TRUE(afterStatusPolls(rig.emu));
    EXPECT_EQ(rig.emu.stateName(), "Idle");
    EXPECT_GT(rig.emu.positionSteps()[0], -20);
}

TEST(GrblMachine, HoldAndResume) {
    GrblRig rig({}, fastMotors());
    ASSERT_TRUE(rig.connect());
    const Steps target{0, 0, 100};
    ASSERT_FALSE(rig.grbl.moveTo(target, 40.0));
    ASSERT_TRUE(QTest::qWaitFor([&] { return rig.emu.positionSteps()[2] >= 10; }, 3000));
    rig.grbl.hold();
    ASSERT_TRUE(QTest::qWaitFor([&] { return rig.grbl.state() == MachineState::Hold; }, 2000));
    const auto held = rig.emu.positionSteps()[2];
    EXPECT_GT(held, 0);
    EXPECT_LT(held, 100);
    ASSERT_TRUE(afterStatusPolls(rig.emu));
    EXPECT_EQ(rig.emu.positionSteps()[2], held);
    EXPECT_EQ(rig.finished(), 0);
    rig.grbl.resume();
    ASSERT_TRUE(rig.waitFinished(1));
    EXPECT_TRUE(rig.last().done());
    EXPECT_EQ(rig.grbl.position(), target);
}

TEST(GrblMachine, AlarmStopsAndLocksUntilUnlocked) {
    GrblRig rig({}, fastMotors());
    ASSERT_TRUE(rig.connect());
    ASSERT_FALSE(rig.grbl.moveTo({0, 300, 0}, 30.0));
    ASSERT_TRUE(QTest::qWaitFor([&] { return rig.emu.positionSteps()[1] > 0; }, 3000));
    rig.emu.raiseAlarm(1);
    ASSERT_TRUE(rig.waitFinished(1));
    EXPECT_FALSE(rig.last().done());
    EXPECT_TRUE(rig.last().detail.contains("hard limit")) << rig.last().detail.toStdString();
    EXPECT_TRUE(rig.hasError("Alarm 1: hard limit"));
    EXPECT_TRUE(QTest::qWaitFor([&] { return rig.grbl.state() == MachineState::Alarm; }, 1000));
    auto refused = rig.grbl.jogTo({0, 0, 0}, 10.0);
    ASSERT_TRUE(refused);
    EXPECT_TRUE(refused->text.contains("alarm"));
    rig.grbl.unlock();
    EXPECT_TRUE(QTest::qWaitFor([&] { return rig.grbl.state() == MachineState::Idle; }, 2000));
}

TEST(GrblMachine, ErrorsAreExplained) {
    GrblRig rig({}, fastMotors());
    ASSERT_TRUE(rig.connect());
    rig.grbl.sendCommand("$J=G91 X1");  // no feed rate
    EXPECT_TRUE(QTest::qWaitFor([&] { return rig.hasError("error 22"); }, 2000)) << rig.errors.join("; ").toStdString();
    EXPECT_TRUE(rig.hasError("feed rate has not yet been set"));
    rig.grbl.sendCommand("$J=G91 X1 F100 M3");
    EXPECT_TRUE(QTest::qWaitFor([&] { return rig.hasError("prohibited"); }, 2000));
    rig.grbl.sendCommand("$777=1");
    EXPECT_TRUE(QTest::qWaitFor([&] { return rig.hasError("not recognized"); }, 2000));
    // The connection survives errors.
    EXPECT_EQ(rig.grbl.state(), MachineState::Idle);
}

TEST(GrblMachine, SoftLimitRefusedBeforeAnythingIsSent) {
    GrblRig rig({}, fastMotors());
    ASSERT_TRUE(rig.connect());
    const auto before = rig.emu.lines().size();
    const MotorSettings m;
    auto refused = rig.grbl.jogTo({m.toSteps(rrr::degToRad(721.0)), 0, 0}, 10.0);
    ASSERT_TRUE(refused);
    EXPECT_TRUE(refused->text.contains("M1"));
    ASSERT_TRUE(afterStatusPolls(rig.emu));
    EXPECT_EQ(rig.emu.lines().size(), before);
}

TEST(GrblMachine, SetZeroUsesWorkCoordinates) {
    GrblRig rig({}, fastMotors());
    ASSERT_TRUE(rig.connect());
    const MotorSettings m;
    const Steps home{m.toSteps(rrr::degToRad(9.0)), m.toSteps(rrr::degToRad(115.0)), m.toSteps(rrr::degToRad(235.0))};
    rig.grbl.setZero(home);
    ASSERT_TRUE(QTest::qWaitFor([&] { return rig.grbl.position() == home; }, 2000));
    bool sawG10 = false;
    for (const auto& l : rig.emu.lines()) sawG10 |= l.rfind("G10 L20 P1 X9", 0) == 0;
    EXPECT_TRUE(sawG10);
    // Machine coordinates stay at zero; the next move is in crank angles.
    EXPECT_EQ(rig.emu.positionSteps()[0], 0);
    const Steps target{home[0] + 10, home[1] - 10, home[2]};
    ASSERT_FALSE(rig.grbl.jogTo(target, 30.0));
    ASSERT_TRUE(rig.waitFinished(1));
    EXPECT_EQ(rig.grbl.position(), target);
    EXPECT_EQ(rig.emu.positionSteps()[0], 10);
}

TEST(GrblMachine, UnplugDuringJogDisconnectsAndSendsNothingMore) {
    auto clock = std::make_shared<SteadyClock>();
    GrblRig rig({}, fastMotors(), quickGrbl(), clock);
    ASSERT_TRUE(rig.connect());
    QSignalSpy states(&rig.grbl, &Machine::stateChanged);
    ASSERT_FALSE(rig.grbl.jogContinuous(0, +1, 10.0));
    ASSERT_TRUE(QTest::qWaitFor([&] { return rig.emu.positionSteps()[0] > 0; }, 3000));
    rig.emu.unplug();
    ASSERT_TRUE(QTest::qWaitFor([&] { return rig.grbl.state() == MachineState::Disconnected; }, 3000));
    EXPECT_TRUE(rig.hasError("Machine lost")) << rig.errors.join("; ").toStdString();
    ASSERT_TRUE(rig.waitFinished(1, 100));
    EXPECT_FALSE(rig.last().done());
    const qint64 sent = rig.grbl.bytesSent();
    // Key presses after the loss are refused and nothing is written.
    EXPECT_TRUE(rig.grbl.jogContinuous(0, +1, 10.0));
    rig.grbl.cancelJog();
    rig.grbl.emergencyStop();
    // Ten seconds of the driver's time: every poll, hold, reset and answer wait it could
    // have left running fires inside the skips, and none writes.
    for (int i = 0; i < 10; ++i) clock->skip(1000 * 1000000LL);
    QCoreApplication::processEvents();
    EXPECT_EQ(rig.grbl.bytesSent(), sent);
}

TEST(GrblMachine, CharacterCountingNeverOverrunsTheRxBuffer) {
    GrblEmulator::Options eo;
    eo.plannerBlocks = 4;  // a small planner keeps lines waiting in the RX buffer
    GrblRig rig(eo, fastMotors());
    ASSERT_TRUE(rig.connect());
    for (int i = 0; i < 60; ++i) rig.grbl.sendCommand("$J=G91 X0.5 Y-0.25 Z0.125 F3000");
    EXPECT_LE(rig.grbl.bufferedBytes(), grbl::kRxBufferSize - 1);
    ASSERT_TRUE(QTest::qWaitFor([&] { return rig.grbl.bufferedBytes() == 0; }, 15000));
    EXPECT_FALSE(rig.emu.rxOverrun());
    EXPECT_LE(rig.emu.maxRxFill(), grbl::kRxBufferSize);
    // Streaming, not send-response: the buffer really held several lines at once.
    EXPECT_GT(rig.emu.maxRxFill(), 64);
    int jogs = 0;
    for (const auto& l : rig.emu.lines()) jogs += l.rfind("$J=", 0) == 0;
    EXPECT_EQ(jogs, 60);
}

TEST(GrblMachine, TenThousandJogsEndExactlyInSteps) {
    GrblEmulator::Options eo;
    eo.timeScale = 1e5;  // fast mode: motion takes no time
    GrblRig rig(eo, fastMotors());
    ASSERT_TRUE(rig.connect());
    std::mt19937 rng(20041);
    std::uniform_int_distribution<int> delta(-40, 40);
    Steps expected{};
    for (int i = 0; i < 10000; ++i) {
        for (auto& e : expected) {
            const int d = delta(rng);
            // Mean-reverting walk: stays well inside the ±360° soft limits.
            e += e > 400 ? -std::abs(d) : e < -400 ? std::abs(d) : d;
        }
        ASSERT_FALSE(rig.grbl.jogTo(expected, 90.0)) << "jog " << i;
        ASSERT_TRUE(rig.waitFinished(i + 1, 3000)) << "jog " << i;
        ASSERT_TRUE(rig.last().done()) << rig.last().detail.toStdString();
    }
    EXPECT_EQ(rig.grbl.position(), expected);
    const auto emu = rig.emu.positionSteps();
    EXPECT_EQ(emu, expected);
    EXPECT_FALSE(rig.emu.rxOverrun());
}

TEST(GrblMachine, EmergencyStopDropsTheHeldMoveSoResumeCannotContinueIt) {
    GrblRig rig({}, fastMotors());
    ASSERT_TRUE(rig.connect());
    QSignalSpy stopped(&rig.grbl, &Machine::emergencyStopFinished);
    const Steps target{0, 0, 300};
    ASSERT_FALSE(rig.grbl.moveTo(target, 40.0));
    ASSERT_TRUE(QTest::qWaitFor([&] { return rig.emu.positionSteps()[2] >= 10; }, 3000));
    rig.grbl.emergencyStop();
    ASSERT_TRUE(rig.waitFinished(1));
    EXPECT_EQ(rig.last().end, MotionEnd::Stopped);
    // Jog cancel and feed hold at once, then the soft reset once the hold has stopped.
    ASSERT_TRUE(stopped.wait(3000));
    EXPECT_EQ(stopped[0][0].value<RequestOutcome>().end, RequestOutcome::End::Confirmed) << stopped[0][0].value<RequestOutcome>().detail.toStdString();
    EXPECT_EQ(rig.emu.realtimeCount(0x85), 1);
    EXPECT_EQ(rig.emu.realtimeCount('!'), 1);
    EXPECT_EQ(rig.emu.realtimeCount(0x18), 1);
    ASSERT_TRUE(QTest::qWaitFor([&] { return rig.grbl.state() == MachineState::Idle; }, 2000));
    const auto at = rig.emu.positionSteps();
    EXPECT_LT(at[2], 300);
    // Resume after the E-stop: nothing is left to resume.
    rig.grbl.resume();
    ASSERT_TRUE(afterStatusPolls(rig.emu));
    EXPECT_EQ(rig.emu.positionSteps(), at);
    EXPECT_EQ(rig.emu.stateName(), "Idle");
    // The position survived (the hold stopped the motors before the reset).
    EXPECT_EQ(rig.grbl.position(), at);
}

// Configure's `$$` read answers exactly once whatever the controller does meanwhile: polite,
// garbage between the lines, silence, a pulled cable, a reboot. Never a partial list called read.
TEST(GrblMachine, ReadingTheSettingsAnswersOnceAgainstAHostileController) {
    qRegisterMetaType<ControllerSettings>();
    for (const GrblEmulator::Fault fault : {GrblEmulator::Fault::None, GrblEmulator::Fault::Garbage, GrblEmulator::Fault::Silent,
                                            GrblEmulator::Fault::Unplug, GrblEmulator::Fault::Reboot}) {
        SCOPED_TRACE(static_cast<int>(fault));
        GrblRig rig({}, fastMotors());
        ASSERT_TRUE(rig.connect());
        QSignalSpy read(&rig.grbl, &Machine::settingsRead);
        rig.emu.setFault(fault);
        rig.grbl.readSettings();
        ASSERT_TRUE(read.size() == 1 || read.wait(8000));
        QTest::qWait(50);  // a late second answer would arrive on the next turns of the loop
        ASSERT_EQ(read.size(), 1);
        const auto s = read.at(0).at(0).value<ControllerSettings>();
        if (s.status == ControllerSettings::Status::Read) {
            for (int n : {100, 101, 102, 110, 111, 112, 120, 121, 122, 130, 131, 132}) EXPECT_EQ(s.values.count(n), 1u) << n;
        } else {
            EXPECT_EQ(s.status, ControllerSettings::Status::Refused);
            EXPECT_FALSE(s.detail.isEmpty());
        }
        if (fault == GrblEmulator::Fault::None) {
            EXPECT_EQ(s.status, ControllerSettings::Status::Read);
        }
        if (fault == GrblEmulator::Fault::Silent || fault == GrblEmulator::Fault::Unplug) {
            EXPECT_EQ(s.status, ControllerSettings::Status::Refused);
        }
    }
}

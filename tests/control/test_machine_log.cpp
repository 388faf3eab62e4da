// The machine log: one line per event of every kind, with its time, backend and port; the
// GRBL traffic; rotation at the size limit; a log that cannot be written never stops the
// machine and says so once.
#include "controller_bench.h"

#include "control/machine_log.h"
#include "control/machine_controller.h"
#include "control/machine_session.h"
#include "drive/simulated_machine.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <memory>

using namespace rrr::drive;
using namespace rrr::control;
using rrr::control::LogEntry;
using rrr::control::LogKind;
using rrr::control::MachineLog;

namespace {

//! The lines of a file.
QStringList linesOf(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return {};
    QStringList lines = QString::fromUtf8(f.readAll()).split('\n');
    if (!lines.isEmpty() && lines.back().isEmpty()) lines.removeLast();
    return lines;
}

//! A simulated machine on the test's clock under a controller, logged to `path`; every
//! entry one millisecond after the last.
struct LoggedSim {
    explicit LoggedSim(const QString& path) : log(path) {
        auto machine = std::make_unique<SimulatedMachine>(session.motors());
        machine->setClock(clock);
        sim = machine.get();
        session.useMachine(std::move(machine), Backend::Simulated);
        log.setClock([this] { return start.addMSecs(++ticks); });
        log.attach(&controller);
    }
    void pass(double s) {
        clock->advance_s(s);
        sim->advance();
    }
    MachineLog log;
    MachineSession session{nullptr, false};
    MachineController controller{&session, std::nullopt};
    SimulatedMachine* sim = nullptr;
    std::shared_ptr<ManualClock> clock = std::make_shared<ManualClock>();
    QDateTime start = QDateTime(QDate(2026, 12, 25), QTime(7, 0), Qt::OffsetFromUTC, 3600);
    qint64 ticks = 0;
};

//! The lines of `kind` (its word) in `lines`.
QStringList ofKind(const QStringList& lines, const QString& kind) {
    QStringList out;
    for (const QString& l : lines)
        if (l.section(' ', 3, 3) == kind) out << l;
    return out;
}

bool anyContains(const QStringList& lines, const QString& part) {
    for (const QString& l : lines)
        if (l.contains(part)) return true;
    return false;
}

}  // namespace

TEST(MachineLog, EveryKindOfEventIsOneLineWithItsTimeAndBackend) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("state/rrr-studio/machine.log"));
    {
        LoggedSim b(path);
        b.sim->connectMachine();
        ASSERT_FALSE(b.controller.jogBy(0, 2.0, 30.0));
        b.pass(1.0);
        EXPECT_TRUE(b.controller.jogBy(5, 1.0, 30.0));  // no such motor: a refusal
        ASSERT_FALSE(b.controller.moveBy({40.0, 0.0, 0.0}, 30.0));
        b.pass(0.2);
        b.controller.emergencyStop();  // ends the move: an abort with its cause
        b.controller.clearEstop();
        b.controller.home();
        b.pass(30.0);
        b.controller.unlock();
        b.sim->disconnectMachine();
    }
    const QStringList lines = linesOf(path);
    ASSERT_FALSE(lines.isEmpty());
    const QRegularExpression shape(QStringLiteral(
        R"(^2026-12-25T07:00:00\.\d{3}\+01:00 simulated - (connection|sent|received|state|refusal|estop|clear|abort|outcome|message|error) \S.*$)"));
    for (const QString& l : lines) EXPECT_TRUE(shape.match(l).hasMatch()) << l.toStdString();
    // In time order, a millisecond apart as the clock said.
    EXPECT_TRUE(lines.front().startsWith(QStringLiteral("2026-12-25T07:00:00.001+01:00"))) << lines.front().toStdString();
    const QString all = lines.join('\n');
    EXPECT_TRUE(anyContains(ofKind(lines, "connection"), "connected to Simulated machine (Idle)")) << all.toStdString();
    EXPECT_TRUE(anyContains(ofKind(lines, "connection"), "disconnected from Simulated machine")) << all.toStdString();
    EXPECT_TRUE(anyContains(ofKind(lines, "state"), "Idle -> Jog")) << all.toStdString();
    EXPECT_TRUE(anyContains(ofKind(lines, "state"), "Idle -> Home")) << all.toStdString();
    EXPECT_TRUE(anyContains(ofKind(lines, "refusal"), "jog refused: no such motor: 6")) << all.toStdString();
    EXPECT_TRUE(anyContains(ofKind(lines, "estop"), "E-stop latched")) << all.toStdString();
    EXPECT_TRUE(anyContains(ofKind(lines, "estop"), "E-stop confirmed: simulated motors stopped")) << all.toStdString();
    EXPECT_TRUE(anyContains(ofKind(lines, "clear"), "E-stop cleared")) << all.toStdString();
    EXPECT_TRUE(anyContains(ofKind(lines, "abort"), "motion stopped: emergency stop")) << all.toStdString();
    EXPECT_TRUE(anyContains(ofKind(lines, "outcome"), "motion done")) << all.toStdString();
    EXPECT_TRUE(anyContains(ofKind(lines, "outcome"), "homing cycle done")) << all.toStdString();
    EXPECT_TRUE(anyContains(ofKind(lines, "message"), "Not in alarm: nothing to unlock")) << all.toStdString();
}

TEST(MachineLog, ErrorsAndLinesWithLineBreaksStayOneLine) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("machine.log"));
    LoggedSim b(path);
    emit b.sim->error(QStringLiteral("two\nlines\tand a \\ backslash"));
    b.log.record(LogKind::Message, QStringLiteral("bell \a"));
    const QStringList lines = linesOf(path);
    ASSERT_EQ(lines.size(), 2);
    EXPECT_TRUE(lines[0].endsWith(QStringLiteral(" error two\\nlines\\tand a \\\\ backslash"))) << lines[0].toStdString();
    EXPECT_TRUE(lines[1].endsWith(QStringLiteral(" message bell \\x07"))) << lines[1].toStdString();
    ASSERT_EQ(b.log.entries().size(), 2u);
    EXPECT_EQ(b.log.entries().front().kind, LogKind::Error);
}

TEST(MachineLog, GrblLinesSentAndReceivedWithThePort) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("machine.log"));
    rrr::test::GrblEmulator emu(rrr::test::bootedGrbl());
    rrr::test::ControllerBench bench(90.0, 900.0);
    MachineLog log(path);
    log.attach(&bench.controller);
    ASSERT_TRUE(bench.connectGrbl(emu));
    ASSERT_TRUE(bench.zero({0.0, 0.0, 0.0}));
    QSignalSpy ends(&bench.controller, &MachineController::motionFinished);
    ASSERT_FALSE(bench.controller.jogBy(0, 5.0, 90.0));
    ASSERT_TRUE(ends.wait(5000));
    bench.machine()->disconnectMachine();
    const QStringList lines = linesOf(path);
    const QString port = QString::fromStdString(emu.slavePath());
    const QString all = lines.join('\n');
    for (const QString& l : lines) {
        EXPECT_EQ(l.section(' ', 1, 1), QStringLiteral("grbl")) << l.toStdString();
        EXPECT_EQ(l.section(' ', 2, 2), port) << l.toStdString();
    }
    const QStringList sent = ofKind(lines, "sent");
    const QStringList received = ofKind(lines, "received");
    EXPECT_TRUE(anyContains(sent, "G10 L20 P1 X0 Y0 Z0")) << all.toStdString();
    EXPECT_TRUE(anyContains(sent, "$J=G90 X4.9574 Y0 Z0 F")) << all.toStdString();
    EXPECT_TRUE(anyContains(received, " received ok")) << all.toStdString();
    EXPECT_TRUE(anyContains(received, "<Idle|")) << all.toStdString();
    EXPECT_TRUE(anyContains(received, "<Jog|")) << all.toStdString();
    EXPECT_TRUE(anyContains(ofKind(lines, "connection"), "connecting to GRBL on " + port)) << all.toStdString();
    EXPECT_TRUE(anyContains(ofKind(lines, "outcome"), "motion done")) << all.toStdString();
    // The status query itself is not logged, and an unchanged report only once in a row.
    EXPECT_FALSE(anyContains(sent, "status query")) << all.toStdString();
    for (int i = 1; i < received.size(); ++i) {
        if (received[i].section(' ', 4).startsWith('<')) {
            EXPECT_NE(received[i].section(' ', 4), received[i - 1].section(' ', 4));
        }
    }
}

TEST(MachineLog, RotatesAtTheLimitKeepingOneOlderFile) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("machine.log"));
    MachineLog log(path);
    log.setRotateAt(2000);
    QStringList written;
    for (int i = 0; i < 200; ++i) {
        const QString text = QStringLiteral("event %1 ").arg(i, 4, 10, QChar('0')) + QString(30, 'x');
        log.record(LogKind::Message, text);
        written << text;
    }
    EXPECT_TRUE(QFileInfo::exists(path + ".1"));
    EXPECT_FALSE(QFileInfo::exists(path + ".2"));
    EXPECT_LE(QFileInfo(path).size(), 2000);
    EXPECT_LE(QFileInfo(path + ".1").size(), 2000);
    EXPECT_GT(QFileInfo(path + ".1").size(), 1500);  // rotated when full, not on every line
    // The two files hold the last events, in order, none lost between them.
    const QStringList kept = linesOf(path + ".1") + linesOf(path);
    ASSERT_GT(kept.size(), 20);
    for (int i = 0; i < kept.size(); ++i) {
        const QString want = written[written.size() - kept.size() + i];
        EXPECT_TRUE(kept[i].endsWith(" message " + want)) << kept[i].toStdString() << " vs " << want.toStdString();
    }
    EXPECT_EQ(log.writeFailure(), std::nullopt);
}

TEST(MachineLog, AnUnwritableLogNeverStopsTheMachineAndSaysSoOnce) {
    QTemporaryDir dir;
    // The log's folder cannot be made: a file is in its way (as root too).
    QFile blocker(dir.filePath(QStringLiteral("state")));
    ASSERT_TRUE(blocker.open(QIODevice::WriteOnly));
    blocker.close();
    const QString path = dir.filePath(QStringLiteral("state/rrr-studio/machine.log"));
    LoggedSim b(path);
    QSignalSpy failed(&b.log, &MachineLog::writeFailed);
    QSignalSpy ends(&b.controller, &MachineController::motionFinished);
    b.sim->connectMachine();
    for (int i = 0; i < 5; ++i) {
        ASSERT_FALSE(b.controller.jogBy(1, 1.0, 30.0)) << i;
        b.pass(1.0);
    }
    EXPECT_EQ(ends.size(), 5);
    EXPECT_EQ(b.controller.commanded()[1], 5.0);
    ASSERT_EQ(failed.size(), 1);
    EXPECT_TRUE(failed[0][0].toString().contains(path)) << failed[0][0].toString().toStdString();
    EXPECT_TRUE(failed[0][0].toString().contains("the machine goes on")) << failed[0][0].toString().toStdString();
    ASSERT_TRUE(b.log.writeFailure());
    // The entries are still kept (for the console), the failure among them once.
    int errors = 0;
    for (const LogEntry& e : b.log.entries()) errors += e.kind == LogKind::Error && e.text.contains(path) ? 1 : 0;
    EXPECT_EQ(errors, 1);
    EXPECT_GT(b.log.entries().size(), 10u);
    EXPECT_FALSE(QFileInfo::exists(path));
}

TEST(MachineLog, ALogFileThatIsAFolderIsAFailureToo) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("machine.log"));
    ASSERT_TRUE(QDir().mkpath(path));
    MachineLog log(path);
    QSignalSpy failed(&log, &MachineLog::writeFailed);
    log.record(LogKind::Message, QStringLiteral("one"));
    log.record(LogKind::Message, QStringLiteral("two"));
    EXPECT_EQ(failed.size(), 1);
    // Writable again: the failure is over, and a new one would be said again.
    ASSERT_TRUE(QDir(path).removeRecursively());
    log.record(LogKind::Message, QStringLiteral("three"));
    EXPECT_FALSE(log.writeFailure());
    EXPECT_EQ(linesOf(path).size(), 1);
    EXPECT_EQ(failed.size(), 1);
}

// The Machine panel's Console tab over the machine log, and its Start afresh button for the
// simulated machine, offscreen.
#include "machine_console.h"
#include "machine_panel.h"
#include "robot_model.h"

#include "control/machine_log.h"
#include "control/machine_controller.h"
#include "control/machine_memory.h"
#include "control/machine_session.h"

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QComboBox>
#include <QFile>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>

using namespace rrr;
using control::LogKind;

class TestMachineConsole : public QObject {
    Q_OBJECT

private:
    //! A panel with a console over a log in `logPath`; the controller keeps the simulated
    //! machine in `stateDir` when given.
    struct Fixture {
        explicit Fixture(const QString& logPath, const QString& stateDir = {})
            : log(logPath),
              controller(&session, stateDir.isEmpty() ? std::nullopt
                                                      : std::optional<control::MachineMemoryStore>(control::MachineMemoryStore(stateDir))) {
            drive::MotorSet motors = session.motors();
            for (auto& m : motors) {
                m.maxSpeed_deg_s = 180;
                m.accel_deg_s2 = 1800;
            }
            (void)session.setMotors(motors);
            log.attach(&controller);
            panel = std::make_unique<MachinePanel>(&model, &controller, &log);
            panel->show();
        }
        bool connectSimulated() {
            panel->backendBox()->setCurrentIndex(0);
            panel->connectButton()->click();
            return session.machine()->state() == drive::MachineState::Idle;
        }
        bool idle() const { return !controller.busy() && session.machine()->state() == drive::MachineState::Idle; }
        control::MachineLog log;
        RobotModel model;
        control::MachineSession session{nullptr, false};
        control::MachineController controller;
        std::unique_ptr<MachinePanel> panel;
    };

private slots:
    void theConsoleTabShowsTheLogFilteredAndCopyable() {
        QTemporaryDir dir;
        Fixture f(dir.filePath(QStringLiteral("machine.log")));
        MachineConsole* console = f.panel->console();
        QVERIFY(console);
        auto* tabs = f.panel->findChild<QTabWidget*>(QStringLiteral("machineTabs"));
        QVERIFY(tabs);
        QCOMPARE(tabs->count(), 2);
        QCOMPARE(tabs->tabText(1), QStringLiteral("Console"));
        QVERIFY(console->view()->isReadOnly());
        QCOMPARE(console->view()->maximumBlockCount(), MachineConsole::kMaxLines);
        QVERIFY(console->fileLabel()->text().contains(dir.filePath(QStringLiteral("machine.log"))));

        QVERIFY(f.connectSimulated());
        QVERIFY(!f.controller.jogBy(0, 5.0, 90.0));
        QTRY_VERIFY_WITH_TIMEOUT(f.idle(), 3000);
        QVERIFY(f.controller.jogBy(9, 1.0, 90.0));
        const QString shown = console->shownText();
        QVERIFY2(shown.contains(QStringLiteral(" simulated - connection connected to Simulated machine (Idle)")), qPrintable(shown));
        QVERIFY2(shown.contains(QStringLiteral(" simulated - state Idle -> Jog")), qPrintable(shown));
        QVERIFY2(shown.contains(QStringLiteral(" simulated - outcome motion done")), qPrintable(shown));
        QVERIFY2(shown.contains(QStringLiteral(" simulated - refusal jog refused: no such motor: 10")), qPrintable(shown));
        // The view shows the time of day; a copy has the full lines, as in the file.
        QVERIFY(!shown.contains(QDate::currentDate().toString(Qt::ISODate)));
        console->copyButton()->click();
        const QString copied = QApplication::clipboard()->text();
        QFile file(f.log.path());
        QVERIFY(file.open(QIODevice::ReadOnly));
        QCOMPARE(copied, QString::fromUtf8(file.readAll()));

        // Filtered by kind: state changes and outcomes off, the rest stays.
        console->kindAction(LogKind::State)->setChecked(false);
        console->kindAction(LogKind::Outcome)->setChecked(false);
        QVERIFY(!console->shownText().contains(QStringLiteral(" state ")));
        QVERIFY(!console->shownText().contains(QStringLiteral(" outcome ")));
        QVERIFY(console->shownText().contains(QStringLiteral(" refusal ")));
        QVERIFY(!console->fullText().contains(QStringLiteral(" state ")));
        // New entries of a hidden kind stay hidden; shown again, all of them are back.
        QVERIFY(!f.controller.jogBy(0, 1.0, 90.0));
        QTRY_VERIFY_WITH_TIMEOUT(f.idle(), 3000);
        QVERIFY(!console->shownText().contains(QStringLiteral(" state ")));
        console->kindAction(LogKind::State)->setChecked(true);
        QCOMPARE(console->shownText().count(QStringLiteral("state Idle -> Jog")), 2);

        // Bounded: the oldest lines go.
        for (int i = 0; i < MachineConsole::kMaxLines + 100; ++i) f.log.record(LogKind::Message, QStringLiteral("line %1").arg(i));
        QCOMPARE(console->view()->blockCount(), MachineConsole::kMaxLines);
        QVERIFY(console->shownText().endsWith(QStringLiteral("message line %1").arg(MachineConsole::kMaxLines + 99)));
    }

    void anUnwritableLogIsShownOnceAndTheMachineGoesOn() {
        QTemporaryDir dir;
        QFile blocker(dir.filePath(QStringLiteral("state")));
        QVERIFY(blocker.open(QIODevice::WriteOnly));
        blocker.close();
        Fixture f(dir.filePath(QStringLiteral("state/rrr-studio/machine.log")));
        QSignalSpy failed(&f.log, &control::MachineLog::writeFailed);
        QVERIFY(f.connectSimulated());
        QCOMPARE(failed.size(), 1);
        for (int i = 0; i < 3; ++i) {
            QVERIFY(!f.controller.jogBy(1, 1.0, 90.0));
            QTRY_VERIFY_WITH_TIMEOUT(f.idle(), 3000);
        }
        QCOMPARE(f.controller.commanded()[1], 3.0);
        QCOMPARE(f.panel->console()->shownText().count(QStringLiteral("cannot write the machine log")), 1);
        QVERIFY(f.panel->console()->fileLabel()->text().contains(QStringLiteral("cannot be written")));
        QVERIFY(f.panel->console()->shownText().contains(QStringLiteral("outcome motion done")));
        QCOMPARE(failed.size(), 1);
    }

    void startAfreshPutsTheSimulationBackAtHome() {
        QTemporaryDir dir;
        Fixture f(dir.filePath(QStringLiteral("machine.log")), dir.filePath(QStringLiteral("state")));
        QPushButton* afresh = f.panel->startAfreshButton();
        QVERIFY(afresh->isVisible());
        f.panel->backendBox()->setCurrentIndex(1);
        QVERIFY(!afresh->isVisible());
        QVERIFY(f.connectSimulated());
        QVERIFY(afresh->isVisible());
        QCOMPARE(f.controller.commanded(), drive::kHomeCranks_deg);
        QVERIFY(!f.controller.jogBy(2, -10.0, 90.0));
        QTRY_VERIFY_WITH_TIMEOUT(f.idle(), 3000);
        f.panel->estopButton()->click();
        QVERIFY(f.controller.estopLatched());
        afresh->click();
        QVERIFY(!f.controller.estopLatched());
        QVERIFY(f.controller.zeroed());
        QCOMPARE(f.controller.commanded(), drive::kHomeCranks_deg);
        QCOMPARE(f.session.machine()->position(), drive::stepsFor(f.session.motors(), drive::kHomeCranks_deg));
        QVERIFY2(f.panel->messageLabel()->text().contains(QStringLiteral("first start")), qPrintable(f.panel->messageLabel()->text()));
        QVERIFY(f.panel->jogButton(0, +1)->isEnabled());
    }
};

int main(int argc, char** argv) {
    QTemporaryDir home;
    qputenv("XDG_CONFIG_HOME", (home.path() + "/config").toLocal8Bit());
    qputenv("XDG_STATE_HOME", (home.path() + "/state").toLocal8Bit());
    QApplication app(argc, argv);
    TestMachineConsole tests;
    return QTest::qExec(&tests, argc, argv);
}
#include "test_machine_console.moc"

// The studio's E-stop from every state of the window, offscreen: with the simulated machine
// moving (a held jog, or a calibration collection), one Esc to the widget that has the focus
// latches the E-stop and stops the motors whether the Machine panel is in view, behind the
// Path tab, floating in a window of its own (focus in either window), under a modal dialog,
// in the collection dialog, with a menu open or in an item editor. While nothing moves, Esc
// keeps its ordinary meaning there. The toolbar's E-STOP never goes into the overflow, and
// every dialog carries an E-STOP of its own while a machine is connected.
#include "main_window.h"
#include "studio.h"
#include "test_studio.h"

#include "emergency_stop.h"
#include "machine_panel.h"
#include "named_poses.h"
#include "named_poses_panel.h"
#include "path_model.h"
#include "path_player.h"
#include "robot_calibration_dialog.h"
#include "robot_calibrator.h"
#include "robot_model.h"
#include "robot_view.h"

#include "control/calibration_collector.h"
#include "control/machine_controller.h"
#include "control/machine_session.h"
#include "io/robot_file.h"
#include "kinematics/forward.h"

#include <QAction>
#include <QApplication>
#include <QDialog>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QTemporaryDir>
#include <QFile>
#include "path_run_panel.h"
#include "paused_run.h"
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStatusBar>
#include <QTest>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>
#include <QTranslator>

#include <memory>

using namespace rrr;
using rrr::studio::MainWindow;

namespace {

// A camera that sees the nominal prototype exactly where the commanded cranks put it (in
// working mode +++), answering a little later as a camera would.
class ExactCamera : public control::PoseCamera {
public:
    explicit ExactCamera(const control::MachineController& c) : m_controller(c) {}
    void measure(std::function<void(const control::PoseReading&)> done) override {
        control::PoseReading r;
        Cranks commanded;
        for (int i = 0; i < 3; ++i) commanded.theta[i] = degToRad(m_controller.commanded()[static_cast<std::size_t>(i)]);
        for (const FkSolution& s : solveForward(m_robot, commanded).solutions)
            if (s.mode.toString() == "+++") {
                r.ok = true;
                r.pose = s.pose;
                r.covariance = Eigen::Matrix3d::Identity() * 1e-6;
            }
        if (!r.ok) r.message = "the prototype does not assemble there";
        QTimer::singleShot(5, [done = std::move(done), r] { done(r); });
    }

private:
    const control::MachineController& m_controller;
    Robot m_robot = presetRobot("prototype");
};

// The studio as main() wires it (tests/support/test_studio.h), with the window over it.
struct Studio : test::TestStudio {
    studio::Studio& wiring = studio;
    control::MachineSession& session = wiring.session();
    control::MachineController& controller = wiring.controller();
    EmergencyStop& estop = wiring.emergencyStop();
    PathModel& path = wiring.path();
    PathPlayer& player = wiring.player();
    NamedPoseList& poses = wiring.poses();
    MainWindow* window = nullptr;

    Studio() {
        window = wiring.openWindow(QStringLiteral("en"));
        window->resize(1400, 900);
    }
    ~Studio() {
        // A failed check may leave a dialog or menu open: none outlives the test.
        for (QWidget* w : QApplication::topLevelWidgets())
            if (w != window && w->isVisible() && (qobject_cast<QDialog*>(w) || qobject_cast<QMenu*>(w))) w->close();
        controller.releaseHeldJog();
    }
    drive::Machine* machine() const { return session.machine(); }
    QDockWidget* dock(const char* name) const { return window->findChild<QDockWidget*>(QLatin1String(name)); }
    MachinePanel* machinePanel() const { return window->findChild<MachinePanel*>(); }

    bool show() {
        window->show();
        QApplication::setActiveWindow(window);
        return QTest::qWaitForWindowExposed(window);
    }
    bool connect() {
        session.useSimulated();
        machine()->connectMachine();
        return QTest::qWaitFor([&] { return machine()->state() == drive::MachineState::Idle; }, 5000);
    }
    // The prototype shown, the machine connected and zeroed at the home cranks (they assemble
    // it in +++), the window on screen: ready for a collection.
    bool zeroAtHomeOnThePrototype() {
        if (model.loadRobot(QStringLiteral("prototype")) || !show() || !connect()) return false;
        QSignalSpy zero(&controller, &control::MachineController::zeroFinished);
        if (controller.setZero(control::MachineController::homeCranks())) return false;
        return zero.size() == 1 || zero.wait(2000);
    }
    // The Machine dock in a window of its own.
    QDockWidget* floatMachineDock() const {
        QDockWidget* d = dock("machineDock");
        d->setFloating(true);
        d->show();
        return d;
    }
    // A held jog of M1: it runs until released (or stopped).
    bool startJog() {
        if (controller.startHeldJog(0, +1, 30.0)) return false;
        return QTest::qWaitFor([&] { return machine()->isMoving() && machine()->position()[0] > 0; }, 2000);
    }
};

// Under a real X server (tests/widgets/estop_under_xvfb.sh), Esc is pressed by xdotool: a
// real key event to whichever window has the X input focus, through the X server and Qt's
// xcb platform, as a person's key press would come.
bool realKeys() { return qEnvironmentVariableIsSet("RRR_TEST_XDOTOOL"); }

// Gives `target`'s window the input focus, and `target` the focus within it.
void focusOn(QWidget* target) {
    QWidget* top = target->window();
    if (top->windowType() != Qt::Popup) {
        top->activateWindow();
        if (!QTest::qWaitFor([top] { return QApplication::activeWindow() == top; }, 2000))
            qWarning("focusOn: the window did not become active");
        target->setFocus();
    }
    if (!QTest::qWaitFor([target] { return target->hasFocus() || target->windowType() == Qt::Popup; }, 1000))
        qWarning("focusOn: the widget did not get the focus");
}

// When the first Esc reached the application, as its first event filter sees it (installed
// last, so called first; it takes nothing away).
class KeyArrival : public QObject {
public:
    explicit KeyArrival(const QElapsedTimer& clock) : m_clock(clock) { qApp->installEventFilter(this); }
    ~KeyArrival() override { qApp->removeEventFilter(this); }
    qint64 at_ms = -1;

protected:
    bool eventFilter(QObject*, QEvent* e) override {
        if (at_ms < 0 && (e->type() == QEvent::KeyPress || e->type() == QEvent::ShortcutOverride) &&
            static_cast<QKeyEvent*>(e)->key() == Qt::Key_Escape)
            at_ms = m_clock.elapsed();
        return false;
    }

private:
    const QElapsedTimer& m_clock;
};

// Esc once to `target`, as the keyboard sends it to the widget with the focus; then how long
// (real time; the simulated motors run on it) from the key's arrival until the motors stood,
// or -1 if they did not within 2 s (or the key never came).
qint64 escapeAndTimeTheStop(QWidget* target, const drive::Machine* m) {
    if (realKeys()) focusOn(target);
    QElapsedTimer t;
    t.start();
    KeyArrival arrival(t);
    if (realKeys()) QProcess::execute(QStringLiteral("xdotool"), {QStringLiteral("key"), QStringLiteral("Escape")});
    else QTest::keyClick(target, Qt::Key_Escape);
    if (!QTest::qWaitFor([m] { return !m->isMoving(); }, 2000) || arrival.at_ms < 0) return -1;
    return t.elapsed() - arrival.at_ms;
}

// The machine stays where it stopped: its reported steps do not change over 40 ms of ticks.
bool staysStopped(const drive::Machine* m) {
    const drive::Steps at = m->position();
    QTest::qWait(40);
    return !m->isMoving() && m->position() == at;
}

// Runs `check` from inside the modal loop that `open` starts (QDialog::exec and the like),
// and returns once that loop has ended.
void whileModal(const std::function<void()>& open, const std::function<void(QWidget* modal)>& check) {
    QTimer::singleShot(0, [check] {
        QWidget* modal = nullptr;
        if (!QTest::qWaitFor([&] { return (modal = QApplication::activeModalWidget()) != nullptr; }, 2000)) return;
        check(modal);
        if (QWidget* still = QApplication::activeModalWidget()) still->close();
    });
    open();
}

QAction* findAction(const QWidget* w, const QString& name) {
    for (QAction* a : w->findChildren<QAction*>())
        if (a->objectName() == name) return a;
    return nullptr;
}

constexpr qint64 kStopWithin_ms = 100;

}  // namespace

class TestEstopEverywhere : public QObject {
    Q_OBJECT
private slots:
    void escWithTheMachinePanelInView();
    void escWithThePathTabInFrontShowsTheLatchEverywhere();
    void escWithTheMachineDockFloatingAndFocusInTheMainWindow();
    void escWhenTheFloatingMachineDockHasTheFocus();
    void escUnderAModalDialogStopsAndKeepsTheDialog();
    void everyDialogCarriesItsOwnEstopWhileConnected();
    void escInTheCollectionDialogStopsAtOnce();
    void closingTheCollectionDialogStopsTheMoveAtOnce();
    void escWithAMenuOpen();
    void escInAnItemEditor();
    void escKeepsItsMeaningWhileNothingMoves();
    void theKeyHeldAfterTheStopDoesNotCloseTheDialog();
    void toolbarEstopNeverGoesIntoTheOverflow();
    void runEndReachesTheStatusBar();
    void escEndsARunPausedAtM0();
    void escInADialogEndsARunPausedAtM0();
    void escStopsTheResumedRunFromADialogWithThePathTabHidden();
};

void TestEstopEverywhere::escWithTheMachinePanelInView() {
    Studio s;
    QVERIFY(s.show());
    QVERIFY(s.connect());
    s.dock("machineDock")->raise();
    QVERIFY(s.startJog());
    s.machinePanel()->setFocus();
    const qint64 ms = escapeAndTimeTheStop(QApplication::focusWidget() ? QApplication::focusWidget() : s.machinePanel(), s.machine());
    qInfo("machine panel in view: stopped %lld ms after Esc", ms);
    QVERIFY(ms >= 0 && ms <= kStopWithin_ms);
    QVERIFY(s.controller.estopLatched());
    QVERIFY(staysStopped(s.machine()));
}

void TestEstopEverywhere::escWithThePathTabInFrontShowsTheLatchEverywhere() {
    Studio s;
    QVERIFY(s.show());
    QVERIFY(s.connect());
    s.dock("pathDock")->raise();
    QTRY_VERIFY(s.machinePanel()->visibleRegion().isEmpty());
    auto* stop = s.window->findChild<QToolButton*>(QStringLiteral("toolbarEstop"));
    QVERIFY(stop && stop->isVisible() && stop->isEnabled());
    QVERIFY(!stop->text().contains(QStringLiteral("latched")));
    QVERIFY(!s.window->estopLabel()->isVisible());
    QVERIFY(s.startJog());
    // The focus in the Path dock, whose panel is in front.
    QWidget* inPath = s.dock("pathDock")->widget();
    inPath->setFocus();
    const qint64 ms = escapeAndTimeTheStop(QApplication::focusWidget() ? QApplication::focusWidget() : inPath, s.machine());
    qInfo("path tab in front: stopped %lld ms after Esc", ms);
    QVERIFY(ms >= 0 && ms <= kStopWithin_ms);
    QVERIFY(s.controller.estopLatched());
    QVERIFY(staysStopped(s.machine()));
    // The latch shows outside the Machine tab: the toolbar and the status bar say so.
    QVERIFY2(stop->text().contains(QStringLiteral("latched")), qPrintable(stop->text()));
    QVERIFY(stop->styleSheet().contains(QStringLiteral("#ff0000")));
    QVERIFY(s.window->estopLabel()->isVisible());
    QCOMPARE(s.window->estopLabel()->text(), QStringLiteral("E-stop latched"));
    // Cleared: both go back.
    s.controller.clearEstop();
    QVERIFY(!stop->text().contains(QStringLiteral("latched")));
    QVERIFY(!s.window->estopLabel()->isVisible());
}

void TestEstopEverywhere::escWithTheMachineDockFloatingAndFocusInTheMainWindow() {
    Studio s;
    QVERIFY(s.show());
    QVERIFY(s.connect());
    QDockWidget* machineDock = s.floatMachineDock();
    QVERIFY(QTest::qWaitForWindowExposed(machineDock));
    QVERIFY(s.startJog());
    QApplication::setActiveWindow(s.window);
    s.window->view()->setFocus();
    QVERIFY(s.machinePanel()->window() != s.window);
    const qint64 ms = escapeAndTimeTheStop(s.window->view(), s.machine());
    qInfo("machine dock floating, focus in the main window: stopped %lld ms after Esc", ms);
    QVERIFY(ms >= 0 && ms <= kStopWithin_ms);
    QVERIFY(s.controller.estopLatched());
    QVERIFY(staysStopped(s.machine()));
}

void TestEstopEverywhere::escWhenTheFloatingMachineDockHasTheFocus() {
    Studio s;
    QVERIFY(s.show());
    QVERIFY(s.connect());
    QDockWidget* machineDock = s.floatMachineDock();
    QVERIFY(QTest::qWaitForWindowExposed(machineDock));
    QVERIFY(s.startJog());
    QApplication::setActiveWindow(machineDock);
    s.machinePanel()->setFocus();
    const qint64 ms = escapeAndTimeTheStop(s.machinePanel(), s.machine());
    qInfo("floating machine dock has the focus: stopped %lld ms after Esc", ms);
    QVERIFY(ms >= 0 && ms <= kStopWithin_ms);
    QVERIFY(s.controller.estopLatched());
}

void TestEstopEverywhere::escUnderAModalDialogStopsAndKeepsTheDialog() {
    Studio s;
    QVERIFY(s.show());
    QVERIFY(s.connect());
    QAction* exportImage = findAction(s.window, QStringLiteral("exportImageAction"));
    QVERIFY(exportImage);
    QVERIFY(s.startJog());
    qint64 ms = -2;
    bool stillOpen = false, hadButton = false, wasModal = false;
    whileModal([&] { exportImage->trigger(); },
               [&](QWidget* modal) {
                   if (!modal) return;
                   wasModal = modal->isModal();
                   hadButton = EmergencyStop::dialogButton(qobject_cast<QDialog*>(modal)) &&
                               EmergencyStop::dialogButton(qobject_cast<QDialog*>(modal))->isVisible();
                   QWidget* focus = modal->focusWidget() ? modal->focusWidget() : modal;
                   ms = escapeAndTimeTheStop(focus, s.machine());
                   stillOpen = modal->isVisible();
               });
    qInfo("modal Export image dialog: stopped %lld ms after Esc", ms);
    QVERIFY(wasModal);
    QVERIFY(hadButton);
    QVERIFY(ms >= 0 && ms <= kStopWithin_ms);
    QVERIFY(s.controller.estopLatched());
    QVERIFY(stillOpen);  // the first Esc is the E-stop's, not the dialog's
    QVERIFY(staysStopped(s.machine()));
}

void TestEstopEverywhere::everyDialogCarriesItsOwnEstopWhileConnected() {
    Studio s;
    QVERIFY(s.show());
    // Disconnected: a dialog has no E-STOP (nothing to stop).
    {
        QDialog idle(s.window);
        idle.show();
        QVERIFY(QTest::qWaitForWindowExposed(&idle));
        QPushButton* b = EmergencyStop::dialogButton(&idle);
        QVERIFY(b);
        QVERIFY(!b->isVisible());
    }
    QVERIFY(s.connect());
    QVERIFY(s.startJog());
    bool clicked = false;
    // A modal message box: the toolbar cannot be clicked, its own button can.
    whileModal([&] { QMessageBox::information(s.window, QStringLiteral("A question"), QStringLiteral("Modal")); },
               [&](QWidget* modal) {
                   QPushButton* b = EmergencyStop::dialogButton(qobject_cast<QDialog*>(modal));
                   if (!b || !b->isVisible()) return;
                   // Above the dialog's own contents, not over them.
                   const QRect contents = modal->contentsRect();
                   if (b->geometry().bottom() >= contents.top()) return;
                   QTest::mouseClick(b, Qt::LeftButton);
                   clicked = !s.machine()->isMoving();
                   if (b->text() != QStringLiteral("E-STOP latched")) clicked = false;
               });
    QVERIFY(clicked);
    QVERIFY(s.controller.estopLatched());
}

void TestEstopEverywhere::escInTheCollectionDialogStopsAtOnce() {
    Studio s;
    QVERIFY(s.zeroAtHomeOnThePrototype());
    ExactCamera camera(s.controller);
    RobotCalibrationDialog dialog(&s.model, &s.controller, nullptr, &camera, s.window);
    dialog.posesSpin()->setValue(12);
    dialog.speedSpin()->setValue(5);  // slow: each move takes seconds
    dialog.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dialog));
    QSignalSpy finished(dialog.calibrator(), &RobotCalibrator::collectionFinished);
    QCOMPARE(dialog.collect(), std::nullopt);
    QVERIFY(QTest::qWaitFor([&] { return s.machine()->isMoving(); }, 60000));
    QVERIFY(s.controller.driving());
    QWidget* focus = dialog.focusWidget() ? dialog.focusWidget() : &dialog;
    const qint64 ms = escapeAndTimeTheStop(focus, s.machine());
    qInfo("collection dialog: stopped %lld ms after Esc", ms);
    QVERIFY(ms >= 0 && ms <= kStopWithin_ms);
    QVERIFY(s.controller.estopLatched());
    QVERIFY(dialog.isVisible());  // the dialog stays, with its samples and its message
    QVERIFY(finished.size() == 1 || finished.wait(2000));
    QVERIFY(!s.controller.driving());
    QVERIFY(staysStopped(s.machine()));
}

void TestEstopEverywhere::closingTheCollectionDialogStopsTheMoveAtOnce() {
    Studio s;
    QVERIFY(s.zeroAtHomeOnThePrototype());
    ExactCamera camera(s.controller);
    RobotCalibrationDialog dialog(&s.model, &s.controller, nullptr, &camera, s.window);
    dialog.posesSpin()->setValue(12);
    dialog.speedSpin()->setValue(5);
    dialog.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dialog));
    QSignalSpy finished(dialog.calibrator(), &RobotCalibrator::collectionFinished);
    QCOMPARE(dialog.collect(), std::nullopt);
    QVERIFY(QTest::qWaitFor([&] { return s.machine()->isMoving(); }, 60000));
    QElapsedTimer t;
    t.start();
    dialog.close();
    QVERIFY(QTest::qWaitFor([&] { return !s.machine()->isMoving(); }, 2000));
    qInfo("collection dialog closed: stopped %lld ms after the close", t.elapsed());
    QVERIFY(t.elapsed() <= kStopWithin_ms);
    QVERIFY(finished.size() == 1 || finished.wait(2000));
    QCOMPARE(finished.at(0).at(0).value<control::CollectOutcome>().end, control::CollectEnd::Cancelled);
    QVERIFY(s.controller.estopLatched());
    QVERIFY(!s.controller.driving());
    QVERIFY(staysStopped(s.machine()));
}

void TestEstopEverywhere::escWithAMenuOpen() {
    Studio s;
    QVERIFY(s.show());
    QVERIFY(s.connect());
    QVERIFY(s.startJog());
    QMenu* file = s.window->menuBar()->actions().front()->menu();
    QVERIFY(file);
    file->popup(s.window->mapToGlobal(QPoint(10, 30)));
    QVERIFY(QTest::qWaitForWindowExposed(file));
    const qint64 ms = escapeAndTimeTheStop(file, s.machine());
    qInfo("menu open: stopped %lld ms after Esc", ms);
    QVERIFY(ms >= 0 && ms <= kStopWithin_ms);
    QVERIFY(s.controller.estopLatched());
    file->close();
}

void TestEstopEverywhere::escInAnItemEditor() {
    Studio s;
    QVERIFY(s.show());
    QVERIFY(s.connect());
    QDockWidget* posesDock = s.dock("posesDock");
    QVERIFY(posesDock);
    posesDock->raise();
    NamedPosesPanel* poses = s.window->namedPosesPanel();
    QTRY_VERIFY(poses->isVisible());
    poses->storeButton()->click();  // stores "Pose 1" and opens its name's editor
    QLineEdit* editor = nullptr;
    QTRY_VERIFY((editor = poses->list()->findChild<QLineEdit*>()) != nullptr && editor->isVisible());
    QVERIFY(s.startJog());
    editor->setFocus();
    const qint64 ms = escapeAndTimeTheStop(editor, s.machine());
    qInfo("item editor: stopped %lld ms after Esc", ms);
    QVERIFY(ms >= 0 && ms <= kStopWithin_ms);
    QVERIFY(s.controller.estopLatched());
}

void TestEstopEverywhere::escKeepsItsMeaningWhileNothingMoves() {
    Studio s;
    QVERIFY(s.show());
    QVERIFY(s.connect());
    QVERIFY(!s.controller.driving());
    // A dialog closes.
    QDialog dialog(s.window);
    auto* field = new QLineEdit(&dialog);
    dialog.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dialog));
    field->setFocus();
    QTest::keyClick(field, Qt::Key_Escape);
    QVERIFY(!dialog.isVisible());
    QVERIFY(!s.controller.estopLatched());
    // An item editor closes, the name unchanged.
    s.dock("posesDock")->raise();
    NamedPosesPanel* poses = s.window->namedPosesPanel();
    QTRY_VERIFY(poses->isVisible());
    poses->storeButton()->click();
    QLineEdit* editor = nullptr;
    QTRY_VERIFY((editor = poses->list()->findChild<QLineEdit*>()) != nullptr && editor->isVisible());
    QTest::keyClicks(editor, QStringLiteral("renamed"));
    QTest::keyClick(editor, Qt::Key_Escape);
    QTRY_VERIFY(!editor || !editor->isVisible());
    QCOMPARE(poses->list()->item(0)->text(), QStringLiteral("Pose 1"));
    QVERIFY(!s.controller.estopLatched());
    // In the main window itself Esc is still the E-stop, as it always was.
    s.window->view()->setFocus();
    QTest::keyClick(s.window->view(), Qt::Key_Escape);
    QVERIFY(s.controller.estopLatched());
}

void TestEstopEverywhere::theKeyHeldAfterTheStopDoesNotCloseTheDialog() {
    Studio s;
    QVERIFY(s.show());
    QVERIFY(s.connect());
    QVERIFY(s.startJog());
    QDialog dialog(s.window);
    dialog.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dialog));
    QTest::keyPress(&dialog, Qt::Key_Escape);
    QVERIFY(s.controller.estopLatched());
    QVERIFY(!s.machine()->isMoving());
    // The keyboard's auto-repeat while the key is still down.
    for (int i = 0; i < 3; ++i) {
        QKeyEvent repeat(QEvent::KeyPress, Qt::Key_Escape, Qt::NoModifier, QString(), true);
        QApplication::sendEvent(&dialog, &repeat);
    }
    QVERIFY(dialog.isVisible());
    QTest::keyRelease(&dialog, Qt::Key_Escape);
    // Released and idle now: the next Esc is the dialog's again.
    QTest::keyClick(&dialog, Qt::Key_Escape);
    QVERIFY(!dialog.isVisible());
}

void TestEstopEverywhere::toolbarEstopNeverGoesIntoTheOverflow() {
    for (const QString& language : {QStringLiteral("en"), QStringLiteral("es")}) {
        QTranslator translator;
        if (language != QLatin1String("en")) {
            QVERIFY(translator.load(QStringLiteral(":/i18n/rrr_studio_%1.qm").arg(language)));
            QCoreApplication::installTranslator(&translator);
        }
        Studio s;
        s.estop.retranslate();
        QVERIFY(s.show());
        QVERIFY(s.connect());
        auto* stop = s.window->findChild<QToolButton*>(QStringLiteral("toolbarEstop"));
        QVERIFY(stop);
        if (language == QLatin1String("es")) QVERIFY2(stop->text().contains(QStringLiteral("PARO")), qPrintable(stop->text()));
        for (const int width : {1600, 1400, 1024, 800, 640}) {
            s.window->resize(width, 800);
            QTRY_COMPARE(s.window->width(), std::max(width, s.window->minimumSizeHint().width()));
            QApplication::processEvents();
            auto* bar = qobject_cast<QToolBar*>(stop->parentWidget());
            QVERIFY(bar);
            QVERIFY2(stop->isVisible(), qPrintable(QStringLiteral("%1 at %2 px: E-STOP in the overflow").arg(language).arg(width)));
            QVERIFY(bar->rect().contains(stop->geometry()));
            // To look at: RRR_TEST_SHOTS=DIR keeps a picture of each width, latched.
            if (const QString dir = qEnvironmentVariable("RRR_TEST_SHOTS"); !dir.isEmpty()) {
                s.controller.emergencyStop();
                QCoreApplication::processEvents();
                s.window->grab().save(QStringLiteral("%1/estop_%2_%3.png").arg(dir, language).arg(width));
                s.controller.clearEstop();
            }
        }
        QCoreApplication::removeTranslator(&translator);
    }
}

void TestEstopEverywhere::runEndReachesTheStatusBar() {
    Studio s;
    drive::MotorSet motors = s.session.motors();
    for (auto& m : motors) {
        m.maxSpeed_deg_s = 30.0;
        m.accel_deg_s2 = 300.0;
    }
    QVERIFY(!s.session.setMotors(motors));
    // A square of 40 units from the thesis home pose.
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("square.gcode"));
    {
        QFile f(file);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("G0 X0 Y1000 A150\nG1 X40 F6000\nG1 Y1040\nG1 X0\nG1 Y1000\n");
    }
    s.path.setFile(file);
    QCOMPARE(s.path.state(), PathState::Ok);
    QVERIFY(s.show());
    QVERIFY(s.connect());
    QSignalSpy zero(&s.controller, &control::MachineController::zeroFinished);
    QVERIFY(!s.controller.setZero(control::MachineController::homeCranks()));
    QVERIFY(zero.size() == 1 || zero.wait(2000));
    // The run started from the Path dock, then the Camera tab in front of it.
    s.dock("pathDock")->raise();
    PathRunPanel* run = s.window->pathRunPanel();
    QVERIFY(run);
    QTRY_VERIFY(run->runButton()->isEnabled());
    run->runButton()->click();
    QTRY_VERIFY_WITH_TIMEOUT(s.controller.running() && s.machine()->isMoving(), 10000);
    s.dock("cameraDock")->raise();
    s.window->view()->setFocus();
    const qint64 ms = escapeAndTimeTheStop(s.window->view(), s.machine());
    qInfo("path run, camera tab in front: stopped %lld ms after Esc", ms);
    QVERIFY(ms >= 0 && ms <= kStopWithin_ms);
    QTRY_VERIFY(!s.controller.running());
    // The run's end, as its panel says it, is in the status bar too.
    QVERIFY2(s.window->statusBar()->currentMessage().startsWith(QStringLiteral("Run stopped")),
             qPrintable(s.window->statusBar()->currentMessage()));
    QCOMPARE(s.window->statusBar()->currentMessage(), run->messageLabel()->text());
    QVERIFY(s.window->estopLabel()->isVisible());
}

// The square from the home pose, paused by an M0 on line 4 after its second side: run from
// the Path dock until it holds there. Null when it did not.
PathRunPanel* runToThePause(Studio& s, const QTemporaryDir& dir) {
    const QString file = dir.filePath(QStringLiteral("paused.gcode"));
    {
        QFile f(file);
        if (!f.open(QIODevice::WriteOnly)) return nullptr;
        f.write("G0 X0 Y1000 A150\nG1 X40 F6000\nG1 Y1040\nM0\nG1 X0\nG1 Y1000\n");
    }
    s.path.setFile(file);
    if (s.path.state() != PathState::Ok || !s.show() || !s.connect()) return nullptr;
    QSignalSpy zero(&s.controller, &control::MachineController::zeroFinished);
    if (s.controller.setZero(control::MachineController::homeCranks())) return nullptr;
    if (zero.size() != 1 && !zero.wait(2000)) return nullptr;
    s.dock("pathDock")->raise();
    PathRunPanel* run = s.window->pathRunPanel();
    if (!run || !QTest::qWaitFor([run] { return run->runButton()->isEnabled(); }, 2000)) return nullptr;
    QSignalSpy paused(run->pausedRun(), &PausedRun::paused);
    run->runButton()->click();
    return paused.wait(20000) ? run : nullptr;
}

void TestEstopEverywhere::escEndsARunPausedAtM0() {
    Studio s;
    QTemporaryDir dir;
    PathRunPanel* run = runToThePause(s, dir);
    QVERIFY(run);
    // Paused: nothing moves, Resume waits for the user.
    QVERIFY(!s.controller.driving());
    QVERIFY(run->resumeButton()->isEnabled());
    // One Esc to the view, as from anywhere in the main window.
    s.window->view()->setFocus();
    if (realKeys()) focusOn(s.window->view());
    if (realKeys()) QProcess::execute(QStringLiteral("xdotool"), {QStringLiteral("key"), QStringLiteral("Escape")});
    else QTest::keyClick(s.window->view(), Qt::Key_Escape);
    QTRY_VERIFY_WITH_TIMEOUT(s.controller.estopLatched(), 2000);
    QCOMPARE(run->pausedRun()->phase(), PausedRun::Phase::Idle);
    QVERIFY2(run->messageLabel()->text().startsWith(QStringLiteral("Run stopped")), qPrintable(run->messageLabel()->text()));
    QVERIFY(!run->resumeButton()->isEnabled());
    QVERIFY(!run->runButton()->isEnabled());
    QVERIFY(staysStopped(s.machine()));
    QCOMPARE(s.window->statusBar()->currentMessage(), run->messageLabel()->text());
    QVERIFY(s.window->estopLabel()->isVisible());
}

void TestEstopEverywhere::escInADialogEndsARunPausedAtM0() {
    Studio s;
    QTemporaryDir dir;
    PathRunPanel* run = runToThePause(s, dir);
    QVERIFY(run);
    QVERIFY(!s.controller.driving());
    // Nothing moves, but the run is not over: in a dialog Esc is the E-stop, not "close".
    QDialog dialog(s.window);
    auto* field = new QLineEdit(&dialog);
    dialog.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dialog));
    field->setFocus();
    if (realKeys()) {
        focusOn(field);
        QProcess::execute(QStringLiteral("xdotool"), {QStringLiteral("key"), QStringLiteral("Escape")});
    } else {
        QTest::keyClick(field, Qt::Key_Escape);
    }
    QTRY_VERIFY_WITH_TIMEOUT(s.controller.estopLatched(), 2000);
    QVERIFY(dialog.isVisible());
    QCOMPARE(run->pausedRun()->phase(), PausedRun::Phase::Idle);
    QVERIFY2(run->messageLabel()->text().startsWith(QStringLiteral("Run stopped")), qPrintable(run->messageLabel()->text()));
    // Once the run is over, Esc closes the dialog again.
    s.controller.clearEstop();
    QTest::keyClick(field, Qt::Key_Escape);
    QVERIFY(!dialog.isVisible());
    QVERIFY(!s.controller.estopLatched());
}

// Resume starts the motion again: the rest of the square runs while the Path tab is behind the
// Camera tab and the user is in a dialog. One Esc there stops it and keeps the dialog.
void TestEstopEverywhere::escStopsTheResumedRunFromADialogWithThePathTabHidden() {
    Studio s;
    QTemporaryDir dir;
    PathRunPanel* run = runToThePause(s, dir);
    QVERIFY(run);
    QVERIFY(run->resumeButton()->isEnabled());
    run->resumeButton()->click();
    QTRY_VERIFY_WITH_TIMEOUT(s.controller.driving() && s.machine()->isMoving(), 10000);
    s.dock("cameraDock")->raise();
    QTRY_VERIFY(s.dock("pathDock")->visibleRegion().isEmpty());
    QDialog dialog(s.window);
    auto* field = new QLineEdit(&dialog);
    dialog.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dialog));
    field->setFocus();
    QVERIFY(s.machine()->isMoving());
    const qint64 ms = escapeAndTimeTheStop(field, s.machine());
    qInfo("resumed run, path tab hidden, dialog focused: stopped %lld ms after Esc", ms);
    QVERIFY(ms >= 0 && ms <= kStopWithin_ms);
    QVERIFY(s.controller.estopLatched());
    QVERIFY(dialog.isVisible());
    QVERIFY(staysStopped(s.machine()));
    QTRY_COMPARE(run->pausedRun()->phase(), PausedRun::Phase::Idle);
}

QTEST_MAIN(TestEstopEverywhere)
#include "test_estop_everywhere.moc"

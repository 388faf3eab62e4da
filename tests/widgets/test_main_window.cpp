// The main window: docks, actions, robot chooser, language switch request, and what is
// remembered for the next start.

#include "main_window.h"
#include "machine_panel.h"
#include "paused_run.h"
#include "control/machine_controller.h"
#include "session_settings.h"

#include "direct_panel.h"
#include "inverse_panel.h"
#include "panel_util.h"
#include "path_panel.h"
#include "path_player.h"
#include "path_plots.h"
#include "path_run_panel.h"
#include "path_timeline.h"
#include "robot_model.h"
#include "robot_view.h"

#include "io/robot_file.h"

#include <QAction>
#include <QFile>
#include <QTemporaryDir>
#include <QTranslator>
#include <QApplication>
#include <QClipboard>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTest>
#include <QToolButton>
#include <QTranslator>

using namespace rrr;
using rrr::studio::MainWindow;

class TestMainWindow : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void docksAndActions();
    void overlayActionsDriveTheView();
    void robotChooserAndBadFile();
    void statusBarShowsPoseAndMode();
    void languageSwitchIsRequested();
    void sessionIsRestored();
    void robotFileIsRestored();
    void machinePanelIsDocked();
    void runOnMachineSitsInThePathDock();
    void estopStaysInViewBehindThePathDock();
    void pathDocksAnimateWithTrace();
    void copyImageToClipboard();
    void errorsWrapAndStayInView();
    void startupErrorIsShown();
    void startupRefusalIsShown();
    void robotFileProblemsAreTranslated();
    void spanishNamesTheUnitsAndTheMachine();
};

void TestMainWindow::initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QSettings().clear();
}

void TestMainWindow::docksAndActions() {
    RobotModel model;
    MainWindow w(&model, QStringLiteral("en"));
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.findChild<QDockWidget*>(QStringLiteral("inverseDock")));
    QVERIFY(w.findChild<QDockWidget*>(QStringLiteral("directDock")));
    QVERIFY(!w.findChild<QDockWidget*>(QStringLiteral("machineDock")));
    QStringList menus;
    for (QAction* a : w.menuBar()->actions()) menus << a->text();
    QCOMPARE(menus, (QStringList{"&File", "&Edit", "&Robot", "&View", "&Tools", "&Language", "&Help"}));
    // Shortcuts exist for the main commands.
    int withShortcut = 0;
    for (QAction* a : w.findChildren<QAction*>()) withShortcut += !a->shortcut().isEmpty();
    QVERIFY(withShortcut >= 10);
}

void TestMainWindow::overlayActionsDriveTheView() {
    RobotModel model;
    MainWindow w(&model, QStringLiteral("en"));
    auto* workspace = w.findChild<QAction*>(QStringLiteral("showWorkspace"));
    QVERIFY(workspace);
    QVERIFY(!w.view()->scene().options().workspace);
    workspace->trigger();
    QVERIFY(w.view()->scene().options().workspace);
    w.findChild<QAction*>(QStringLiteral("showGhosts"))->trigger();
    QVERIFY(!w.view()->scene().options().ghosts);
}

void TestMainWindow::robotChooserAndBadFile() {
    RobotModel model;
    MainWindow w(&model, QStringLiteral("en"));
    auto* chooser = w.findChild<QComboBox*>(QStringLiteral("robotChooser"));
    QVERIFY(chooser);
    QCOMPARE(chooser->currentText(), QStringLiteral("thesis"));
    QVERIFY(!w.loadRobot(QStringLiteral("prototype")));
    QCOMPARE(QString::fromStdString(model.robot().name()), QStringLiteral("prototype"));
    QCOMPARE(chooser->currentText(), QStringLiteral("prototype"));
    // The panels follow the new robot's units and home.
    QVERIFY(w.inversePanel()->xSpin()->suffix().contains(QStringLiteral("mm")));
    QCOMPARE(w.inversePanel()->ySpin()->value(), 250.0);
    const auto error = w.loadRobot(QStringLiteral("/nonexistent/robot.json"));
    QVERIFY(error);
    QVERIFY2(error->contains(QStringLiteral("robot.json")), qPrintable(*error));
    QCOMPARE(QString::fromStdString(model.robot().name()), QStringLiteral("prototype"));
}

void TestMainWindow::statusBarShowsPoseAndMode() {
    RobotModel model;
    MainWindow w(&model, QStringLiteral("en"));
    QString text;
    for (QLabel* l : w.statusBar()->findChildren<QLabel*>()) text += l->text() + QLatin1Char('\n');
    QVERIFY2(text.contains(QStringLiteral("P = (0.00, 1000.00)")), qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral("Working mode +++")), qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral("type II")), qPrintable(text));
    QVERIFY(model.setWorkingMode(*WorkingMode::parse("-++")));
    text.clear();
    for (QLabel* l : w.statusBar()->findChildren<QLabel*>()) text += l->text() + QLatin1Char('\n');
    QVERIFY2(text.contains(QStringLiteral("Working mode -++")), qPrintable(text));
}

void TestMainWindow::languageSwitchIsRequested() {
    RobotModel model;
    MainWindow w(&model, QStringLiteral("en"));
    QSignalSpy spy(&w, &MainWindow::languageRequested);
    QAction* spanish = nullptr;
    for (QAction* a : w.findChildren<QAction*>()) {
        if (a->text() == QStringLiteral("Español")) spanish = a;
    }
    QVERIFY(spanish);
    spanish->trigger();
    QCOMPARE(spy.count(), 1);
    QCOMPARE(spy.at(0).at(0).toString(), QStringLiteral("es"));
}

void TestMainWindow::sessionIsRestored() {
    QSettings().clear();
    {
        RobotModel model;
        MainWindow w(&model, QStringLiteral("en"));
        w.show();
        QVERIFY(!w.loadRobot(QStringLiteral("prototype")));
        QVERIFY(model.setWorkingMode(*WorkingMode::parse("+-+")));
        QVERIFY(model.setPose(Pose{12.5, 240.0, degToRad(140.0)}));
        w.close();  // saves the layout and the session
    }
    QSettings settings;
    RobotModel restored;
    rrr::studio::restoreSession(settings, restored);
    QCOMPARE(restored.source(), RobotSource::preset(QStringLiteral("prototype")));
    QCOMPARE(QString::fromStdString(restored.robot().name()), QStringLiteral("prototype"));
    QCOMPARE(restored.pose().x, 12.5);
    QCOMPARE(restored.pose().y, 240.0);
    QVERIFY(std::abs(restored.pose().phi - degToRad(140.0)) < 1e-12);
    QCOMPARE(restored.workingMode().toString(), std::string("+-+"));
    QVERIFY(settings.contains(QStringLiteral("window/state")));
    // A remembered robot file that has gone: the thesis robot, no failure.
    settings.setValue(QStringLiteral("robot/source"), QStringLiteral("/gone/robot.json"));
    RobotModel fallback;
    QVERIFY(!fallback.loadRobot(QStringLiteral("prototype")));
    rrr::studio::restoreSession(settings, fallback);
    QCOMPARE(fallback.source(), RobotSource::preset(QStringLiteral("thesis")));
    QCOMPARE(QString::fromStdString(fallback.robot().name()), QStringLiteral("thesis"));
}

void TestMainWindow::robotFileIsRestored() {
    QSettings().clear();
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    // A file whose robot calls itself "prototype": the chooser must not claim the preset.
    const QString path = dir.filePath(QStringLiteral("copy.json"));
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    const std::string json = robotToJson(presetRobot("prototype"));
    QVERIFY(f.write(json.data(), static_cast<qint64>(json.size())) == static_cast<qint64>(json.size()));
    f.close();
    RobotModel model;
    {
        MainWindow w(&model, QStringLiteral("en"));
        QVERIFY(!w.loadRobot(path));
        QCOMPARE(model.source(), RobotSource::file(path));
        auto* chooser = w.findChild<QComboBox*>(QStringLiteral("robotChooser"));
        QVERIFY(chooser);
        // Its own entry, naming the robot and the file, after the presets.
        const int presets = static_cast<int>(presetNames().size());
        QCOMPARE(chooser->currentIndex(), presets);
        QCOMPARE(chooser->currentText(), QStringLiteral("prototype (copy.json)"));
        QVERIFY(w.windowTitle().contains(QStringLiteral("prototype")));
        // A refused robot leaves the file in place, in the model and in the chooser.
        QVERIFY(w.loadRobot(QStringLiteral("/nonexistent/robot.json")));
        QCOMPARE(model.source(), RobotSource::file(path));
        QCOMPARE(chooser->currentIndex(), presets);
        // Choosing a preset drops the file's entry; choosing the entry reopens the file.
        QVERIFY(!w.loadRobot(QStringLiteral("thesis")));
        QCOMPARE(chooser->count(), presets);
        QCOMPARE(chooser->currentText(), QStringLiteral("thesis"));
        QVERIFY(w.windowTitle().contains(QStringLiteral("thesis")));
        QVERIFY(!w.loadRobot(path));
        const int generation = model.robotGeneration();
        emit chooser->activated(presets);
        QCOMPARE(model.robotGeneration(), generation + 1);
        QCOMPARE(model.source(), RobotSource::file(path));
    }
    QVERIFY(model.setPose(Pose{5.0, 245.0, degToRad(150.0)}));
    {
        // A window built later (as after a language switch) saves the robot loaded through the
        // first one: the source is the model's, not the window's.
        MainWindow later(&model, QStringLiteral("es"));
        QCOMPARE(later.findChild<QComboBox*>(QStringLiteral("robotChooser"))->currentText(),
                 QStringLiteral("prototype (copy.json)"));
        later.close();
    }
    QSettings settings;
    QCOMPARE(settings.value(QStringLiteral("robot/source")).toString(), path);
    RobotModel restored;
    rrr::studio::restoreSession(settings, restored);
    QCOMPARE(restored.source(), RobotSource::file(path));
    QCOMPARE(QString::fromStdString(restored.robot().name()), QStringLiteral("prototype"));
    QCOMPARE(restored.pose().x, 5.0);
    QCOMPARE(restored.pose().y, 245.0);
}

void TestMainWindow::pathDocksAnimateWithTrace() {
    RobotModel model;
    PathModel path(&model);
    PathPlayer player(&path);
    MainWindow w(&model, QStringLiteral("en"), {.path = &path, .player = &player});
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.findChild<QDockWidget*>(QStringLiteral("pathDock")));
    QVERIFY(w.findChild<QDockWidget*>(QStringLiteral("timelineDock")));
    QVERIFY(w.pathPanel() && w.pathTimeline() && w.pathPlots());
    QCOMPARE(w.view()->scene().pathModel(), &path);
    auto* showPath = w.findChild<QAction*>(QStringLiteral("showPath"));
    QVERIFY(showPath && showPath->isChecked());
    showPath->setChecked(false);
    QVERIFY(!w.view()->scene().options().path);
    w.pathPanel()->createShape();
    QCOMPARE(path.state(), PathState::Ok);
    auto* trace = w.findChild<QAction*>(QStringLiteral("showTrace"));
    trace->setChecked(false);
    player.play();
    // Playing shows the trace, which starts afresh along the path.
    QVERIFY(trace->isChecked());
    QVERIFY(w.view()->scene().options().trace);
    QTRY_VERIFY_WITH_TIMEOUT(model.trace().size() > 5, 10000);
    player.pause();
    const Vec2 first = model.trace().front();
    QVERIFY(std::abs(first.x() - path.samples().front().pose.x) < 1e-9);
    // Without a path document there are no path docks.
    MainWindow plain(&model, QStringLiteral("en"));
    QVERIFY(!plain.findChild<QDockWidget*>(QStringLiteral("pathDock")));
    QVERIFY(!plain.pathPanel());
}

void TestMainWindow::machinePanelIsDocked() {
    RobotModel model;
    {
        MainWindow bare(&model, QStringLiteral("en"));
        QVERIFY(!bare.findChild<QDockWidget*>(QStringLiteral("machineDock")));  // nothing to drive
    }
    control::MachineSession session(nullptr, false);
    control::MachineController controller(&session, std::nullopt);
    MainWindow w(&model, QStringLiteral("en"), {}, {.controller = &controller});
    auto* dock = w.findChild<QDockWidget*>(QStringLiteral("machineDock"));
    QVERIFY(dock);
    auto* panel = w.findChild<MachinePanel*>();
    QVERIFY(panel);
    QVERIFY(dock->isAncestorOf(panel));
    QCOMPARE(panel->controller(), &controller);
    // Without an E-stop of the studio's the window makes its own, over the same controller.
    QVERIFY(w.emergencyStop());
}

void TestMainWindow::estopStaysInViewBehindThePathDock() {
    RobotModel model;
    control::MachineSession session(nullptr, false);
    control::MachineController controller(&session, std::nullopt);
    PathModel path(&model);
    PathPlayer player(&path);
    PausedRun pausedRun(&controller);
    MainWindow w(&model, QStringLiteral("en"), {.path = &path, .player = &player}, {.controller = &controller, .run = &pausedRun});
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    auto* stop = w.findChild<QToolButton*>(QStringLiteral("toolbarEstop"));
    QVERIFY(stop);
    QVERIFY(!stop->isEnabled());  // nothing to stop while disconnected
    session.machine()->connectMachine();
    QVERIFY(stop->isEnabled());
    // With the Path dock in front of the machine panel, the toolbar's E-stop is still there.
    w.findChild<QDockWidget*>(QStringLiteral("pathDock"))->raise();
    QTRY_VERIFY(w.findChild<MachinePanel*>()->estopButton()->visibleRegion().isEmpty());
    QVERIFY(stop->isVisible() && !stop->visibleRegion().isEmpty());
    QVERIFY(!controller.startHeldJog(0, +1, 20.0));
    stop->click();
    QVERIFY(controller.estopLatched());
    QVERIFY(!session.machine()->isMoving());
}

void TestMainWindow::runOnMachineSitsInThePathDock() {
    RobotModel model;
    control::MachineSession session(nullptr, false);
    control::MachineController controller(&session, std::nullopt);
    PathModel path(&model);
    PathPlayer player(&path);
    {
        MainWindow bare(&model, QStringLiteral("en"), {.path = &path, .player = &player});
        QVERIFY(!bare.pathRunPanel());  // no machine, nothing to run on
    }
    PausedRun pausedRun(&controller);
    MainWindow w(&model, QStringLiteral("en"), {.path = &path, .player = &player}, {.controller = &controller, .run = &pausedRun});
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    PathRunPanel* run = w.pathRunPanel();
    QVERIFY(run);
    QVERIFY(w.findChild<QDockWidget*>(QStringLiteral("pathDock"))->isAncestorOf(run));
    const Pose home = RobotModel::homePose(model.robot());
    path.setWaypoints({home, Pose{home.x + 30.0, home.y, home.phi}});
    QCOMPARE(path.state(), PathState::Ok);
    QVERIFY(!run->runButton()->isEnabled());
    // The Machine dock's controller: connected and zeroed there, the run may start here.
    session.machine()->connectMachine();
    QVERIFY(!controller.setZero(control::MachineController::homeCranks()));
    QTRY_VERIFY(run->runButton()->isEnabled());
    auto* trace = w.findChild<QAction*>(QStringLiteral("showTrace"));
    trace->setChecked(false);
    run->runButton()->click();
    QVERIFY(controller.running());
    QVERIFY(trace->isChecked());  // the robot's trace is drawn along the run
    QTRY_VERIFY_WITH_TIMEOUT(!controller.running(), 20000);
    QVERIFY2(run->messageLabel()->text().startsWith(QStringLiteral("Run done")), qPrintable(run->messageLabel()->text()));
    QCOMPARE(session.machine()->position(), controller.commandedSteps());
}

void TestMainWindow::copyImageToClipboard() {
    RobotModel model;
    MainWindow w(&model, QStringLiteral("en"));
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QApplication::clipboard()->clear();
    QAction* copy = nullptr;
    for (QAction* a : w.findChildren<QAction*>()) {
        if (a->text() == QStringLiteral("&Copy image")) copy = a;
    }
    QVERIFY(copy);
    copy->trigger();
    const QImage image = QApplication::clipboard()->image();
    QVERIFY(!image.isNull());
    QCOMPARE(image.size(), w.view()->size() * w.view()->devicePixelRatio());
}

void TestMainWindow::errorsWrapAndStayInView() {
    RobotModel model;
    MainWindow w(&model, QStringLiteral("en"));
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    const auto scrollOf = [&w](const char* dock) {
        return qobject_cast<QScrollArea*>(w.findChild<QDockWidget*>(QLatin1String(dock))->widget());
    };
    QScrollArea* inverseScroll = scrollOf("inverseDock");
    QScrollArea* directScroll = scrollOf("directDock");
    QVERIFY(inverseScroll && directScroll);

    // All three chains fail: a long message, wrapped inside the dock, never a horizontal scroll.
    w.inversePanel()->xSpin()->setValue(3000.0);
    QLabel* message = w.inversePanel()->messageLabel();
    QTRY_VERIFY(message->isVisible());
    QVERIFY(message->text().contains(QStringLiteral("chain 3")));
    QCoreApplication::processEvents();
    QVERIFY(!inverseScroll->horizontalScrollBar()->isVisible());
    const QRect inViewport(message->mapTo(inverseScroll->viewport(), QPoint(0, 0)), message->size());
    QVERIFY2(inViewport.right() <= inverseScroll->viewport()->width(),
             qPrintable(QStringLiteral("%1 > %2").arg(inViewport.right()).arg(inverseScroll->viewport()->width())));
    QVERIFY(message->height() > 2 * message->fontMetrics().height());  // wrapped, not one cut line

    // No assembly: the message sits right under the inputs, visible without scrolling, and the
    // previous solution stays shown but greyed.
    DirectPanel* direct = w.directPanel();
    const QString before = direct->xLabel()->text();
    QVERIFY(!direct->showsKeptSolution());
    QVERIFY(direct->xLabel()->isEnabled());
    direct->crankSpin(0)->setValue(270.0);
    QLabel* directMessage = direct->messageLabel();
    QTRY_VERIFY(directMessage->isVisible());
    QCoreApplication::processEvents();
    QVERIFY(direct->showsKeptSolution());
    QCOMPARE(direct->xLabel()->text(), before);
    QVERIFY(!direct->xLabel()->isEnabled());
    QVERIFY(!direct->assemblyList()->isEnabled());
    QVERIFY(directMessage->text().contains(QStringLiteral("previous solution")));
    QVERIFY(directMessage->mapTo(direct, QPoint(0, 0)).y() < direct->xLabel()->mapTo(direct, QPoint(0, 0)).y());
    const int top = directMessage->mapTo(directScroll->viewport(), QPoint(0, 0)).y();
    QVERIFY2(top >= 0 && top + directMessage->height() <= directScroll->viewport()->height(),
             qPrintable(QStringLiteral("message at %1..%2, viewport %3")
                            .arg(top)
                            .arg(top + directMessage->height())
                            .arg(directScroll->viewport()->height())));
    QVERIFY(!directScroll->horizontalScrollBar()->isVisible());
    // A good entry brings the outputs back.
    direct->crankSpin(0)->setValue(9.6);
    QVERIFY(!direct->showsKeptSolution());
    QVERIFY(direct->xLabel()->isEnabled());
    QVERIFY(!directMessage->isVisible());

    // The assembly-mode list shows its rows whole at the default size.
    QListWidget* list = direct->assemblyList();
    QVERIFY(list->count() >= 2);
    for (int row = 0; row < list->count(); ++row) {
        const QRect r = list->visualItemRect(list->item(row));
        QVERIFY2(r.bottom() <= list->viewport()->height(), qPrintable(QString::number(row)));
        QVERIFY(list->fontMetrics().horizontalAdvance(list->item(row)->text()) <= list->viewport()->width());
    }
}

void TestMainWindow::startupErrorIsShown() {
    RobotModel model;
    MainWindow w(&model, QStringLiteral("en"));
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    const QString why = QStringLiteral("cannot use the robot “/tmp/bad.json”: missing field \"base\"");
    w.showStartupError(why);
    auto* box = w.findChild<QMessageBox*>(QStringLiteral("startupError"));
    QVERIFY(box);
    QTRY_VERIFY(box->isVisible());
    QVERIFY(box->text().contains(why.mid(1)));
    QVERIFY(box->text().startsWith(QStringLiteral("Cannot use")));
    QVERIFY(box->text().contains(QStringLiteral("thesis")));
    QVERIFY(!w.statusBar()->currentMessage().isEmpty());
    box->accept();
}

void TestMainWindow::startupRefusalIsShown() {
    RobotModel model;
    MainWindow w(&model, QStringLiteral("en"));
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    const Pose before = model.configuration().pose;
    QVERIFY(!model.setPose({0, -3000, 0}));
    const QString why = model.issue()->text;
    w.showStartupRefusal(why);
    auto* box = w.findChild<QMessageBox*>(QStringLiteral("startupRefusal"));
    QVERIFY(box);
    QTRY_VERIFY(box->isVisible());
    QVERIFY(box->text().contains(why));
    QVERIFY(!w.statusBar()->currentMessage().isEmpty());
    QCOMPARE(model.configuration().pose.y, before.y);
    box->accept();
}

void TestMainWindow::robotFileProblemsAreTranslated() {
    QTranslator spanish;
    QVERIFY(spanish.load(QStringLiteral(":/i18n/rrr_studio_es.qm")));
    const auto inSpanish = [&spanish](const RobotError& e) {
        QCoreApplication::installTranslator(&spanish);
        const QString text = panel::robotErrorText(e);
        QCoreApplication::removeTranslator(&spanish);
        return text;
    };
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    // A path with a % in it, which must come out as it is.
    const QString path = dir.filePath(QStringLiteral("bad %2 robot.json"));
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(R"({"base": [[0, 0], [800, 1385.6], [-800, 1385.6]], "crank": [800, -5, 800], "link": [800, 800, 800],
               "platform": [[-400, 0], [292.8, -400], [292.8, 400]]})");
    f.close();
    try {
        loadRobotFile(path.toStdString());
        QFAIL("a negative crank was accepted");
    } catch (const RobotError& e) {
        // English: the core's own text.
        QCOMPARE(panel::robotErrorText(e), QString::fromUtf8(e.what()));
        QVERIFY(QString::fromUtf8(e.what()).contains(QStringLiteral("crank[1]: must be positive (in ") + path + ")"));
        QCOMPARE(inSpanish(e), QStringLiteral("crank[1]: debe ser positivo (en ") + path + ")");
    }
    // With arguments: the count and the size of a wrong array.
    try {
        parseRobot(R"({"base": [[0, 0], [1, 1]], "crank": [1, 1, 1], "link": [1, 1, 1], "platform": [[0, 0], [1, 0], [0, 1]]})");
        QFAIL("two bases were accepted");
    } catch (const RobotError& e) {
        QCOMPARE(inSpanish(e), QStringLiteral("base: debe tener 3 elementos, tiene 2"));
    }
    // Anything else keeps its own text.
    QCOMPARE(panel::robotErrorText(std::runtime_error("disk on fire")), QStringLiteral("disk on fire"));
}

void TestMainWindow::spanishNamesTheUnitsAndTheMachine() {
    QTranslator spanish;
    QVERIFY(spanish.load(QStringLiteral(":/i18n/rrr_studio_es.qm")));
    QCoreApplication::installTranslator(&spanish);
    const QString units = panel::unitsName(Robot::thesis());
    // The drive's class contexts are qualified at run time; the catalogue must match them.
    const QString machine = QCoreApplication::translate("rrr::drive::SimulatedMachine", "Simulated machine");
    const QString mm = panel::unitsName(resolveRobot("prototype"));
    QCoreApplication::removeTranslator(&spanish);
    QCOMPARE(units, QStringLiteral("unidades del programa"));
    QCOMPARE(machine, QStringLiteral("Máquina simulada"));
    QCOMPARE(mm, QStringLiteral("mm"));
    QCOMPARE(panel::unitsName(Robot::thesis()), QStringLiteral("program units"));
}

QTEST_MAIN(TestMainWindow)
#include "test_main_window.moc"

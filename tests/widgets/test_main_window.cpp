// The main window: docks, actions, robot chooser, language switch request, and what is
// remembered for the next start.

#include "main_window.h"
#include "session_settings.h"

#include "direct_panel.h"
#include "inverse_panel.h"
#include "robot_model.h"
#include "robot_view.h"

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QMenuBar>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTest>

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
    void machinePanelIsDocked();
    void copyImageToClipboard();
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
    QCOMPARE(menus, (QStringList{"&File", "&Edit", "&Robot", "&View", "&Language", "&Help"}));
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
    const QString source = rrr::studio::restoreSession(settings, restored);
    QCOMPARE(source, QStringLiteral("prototype"));
    QCOMPARE(QString::fromStdString(restored.robot().name()), QStringLiteral("prototype"));
    QCOMPARE(restored.pose().x, 12.5);
    QCOMPARE(restored.pose().y, 240.0);
    QVERIFY(std::abs(restored.pose().phi - degToRad(140.0)) < 1e-12);
    QCOMPARE(restored.workingMode().toString(), std::string("+-+"));
    QVERIFY(settings.contains(QStringLiteral("window/state")));
    // A remembered robot file that has gone: the thesis robot, no failure.
    settings.setValue(QStringLiteral("robot/source"), QStringLiteral("/gone/robot.json"));
    RobotModel fallback;
    QCOMPARE(rrr::studio::restoreSession(settings, fallback), QStringLiteral("thesis"));
    QCOMPARE(QString::fromStdString(fallback.robot().name()), QStringLiteral("thesis"));
}

void TestMainWindow::machinePanelIsDocked() {
    RobotModel model;
    QPointer<QLabel> panel;
    MainWindow w(&model, QStringLiteral("en"), [&panel](QWidget* parent) {
        panel = new QLabel(QStringLiteral("machine"), parent);
        return panel.data();
    });
    QVERIFY(w.findChild<QDockWidget*>(QStringLiteral("machineDock")));
    QVERIFY(panel);
    QVERIFY(w.isAncestorOf(panel));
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

QTEST_MAIN(TestMainWindow)
#include "test_main_window.moc"

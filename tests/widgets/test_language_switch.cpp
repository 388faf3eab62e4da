// What follows the interface language: the undo history's
// steps already made, and the manual's safety chapter, which names the Machine panel's
// buttons as the window shows them in each language.
#include "main_window.h"
#include "studio.h"

#include "document_history.h"
#include "emergency_stop.h"
#include "help_window.h"
#include "machine_panel.h"
#include "named_poses.h"
#include "path_model.h"
#include "path_player.h"
#include "robot_model.h"

#include "control/machine_controller.h"
#include "control/machine_session.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QPushButton>
#include <QMenuBar>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBrowser>
#include <QToolButton>
#include <QTranslator>
#include <QUndoStack>

#include <cstdlib>
#include <memory>

using namespace rrr;
using rrr::studio::MainWindow;

class TestLanguageSwitch : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void historyStepsFollowTheLanguage() {
        RobotModel model;
        PathModel path(&model);
        DocumentHistory history(&model, &path);
        qApp->installEventFilter(&history);
        QVERIFY(model.setToolPose(Pose{10.0, 1000.0, degToRad(150.0)}));
        history.endGesture();
        QCOMPARE(history.stack()->count(), 1);
        QCOMPARE(history.stack()->text(0), QStringLiteral("Move platform"));
        {
            QTranslator spanish;
            QVERIFY(spanish.load(QStringLiteral(":/i18n/rrr_studio_es.qm")));
            QCoreApplication::installTranslator(&spanish);
            const QString es = history.stack()->text(0);
            QVERIFY2(es != QStringLiteral("Move platform") && !es.isEmpty(), qPrintable(es));
            QCOMPARE(es, DocumentHistory::label(DocumentEdit::Pose));
            QCoreApplication::removeTranslator(&spanish);
        }
        QCOMPARE(history.stack()->text(0), QStringLiteral("Move platform"));
        qApp->removeEventFilter(&history);
    }

    // The studio as main() wires it: switching the language from the window's menu builds a
    // new window in it over the same documents and the same connected machine, whose E-stop
    // still answers Esc in the new window.
    void aSwitchKeepsTheDocumentsAndTheMachine() {
        QTemporaryDir logDir;
        QVERIFY(logDir.isValid());
        RobotModel model;
        QStringList installed;
        studio::Studio::Options options;
        options.machineLog = logDir.filePath(QStringLiteral("machine.log"));
        options.persistSession = false;
        options.memory = std::nullopt;
        QTranslator spanish;
        QVERIFY(spanish.load(QStringLiteral(":/i18n/rrr_studio_es.qm")));
        options.installLanguage = [&installed, &spanish](const QString& lang) {
            installed << lang;
            QCoreApplication::removeTranslator(&spanish);
            if (lang == QLatin1String("es")) QCoreApplication::installTranslator(&spanish);
        };
        {
            studio::Studio s(&model, std::move(options));
            QPointer<MainWindow> first = s.openWindow(QStringLiteral("en"));
            first->show();
            QVERIFY(QTest::qWaitForWindowExposed(first));
            QVERIFY(model.setToolPose(Pose{10.0, 1000.0, degToRad(150.0)}));
            s.path().setShape(PathShape{});
            QVERIFY(s.path().hasTrajectory());
            s.session().useSimulated();
            s.session().machine()->connectMachine();
            QTRY_COMPARE(s.session().machine()->state(), drive::MachineState::Idle);
            // Language → Español, as a user picks it.
            QAction* es = nullptr;
            for (QAction* a : first->menuBar()->findChildren<QAction*>())
                if (a->text() == QStringLiteral("Español")) es = a;
            QVERIFY(es);
            es->trigger();
            QCOMPARE(installed, (QStringList{QStringLiteral("en"), QStringLiteral("es")}));
            MainWindow* second = s.window();
            QVERIFY(second && second != first.data());
            QTRY_VERIFY(first.isNull());  // the old window goes once the event loop runs
            QVERIFY(second->isVisible());
            QVERIFY(!second->menuBar()->actions().isEmpty());
            QCOMPARE(second->menuBar()->actions().first()->text(), QStringLiteral("&Archivo"));
            // The same documents and machine, seen by the new window.
            QCOMPARE(model.pose().x, 10.0);
            QVERIFY(s.path().hasTrajectory());
            QCOMPARE(s.session().machine()->state(), drive::MachineState::Idle);
            auto* panel = second->findChild<MachinePanel*>();
            QVERIFY(panel);
            // A jog, stopped by Esc in the new window.
            QVERIFY(!s.controller().startHeldJog(0, +1, 30.0));
            QTRY_VERIFY(s.session().machine()->isMoving());
            QApplication::setActiveWindow(second);
            QTest::keyClick(second, Qt::Key_Escape);
            QVERIFY(s.controller().estopLatched());
            QTRY_VERIFY(!s.session().machine()->isMoving());
        }
        QCoreApplication::removeTranslator(&spanish);
    }

    // The chapter "Driving the prototype safely" cites the Machine panel's labels: renaming
    // one without the manual fails here, in either language.
    void safetyChapterNamesTheMachinePanelsLabels() {
        for (const QString& lang : {QStringLiteral("en"), QStringLiteral("es")}) {
            QTranslator translator;
            if (lang != QLatin1String("en")) {
                QVERIFY(translator.load(QStringLiteral(":/i18n/rrr_studio_%1.qm").arg(lang)));
                QCoreApplication::installTranslator(&translator);
            }
            const QString text = ManualWindow(lang).browser()->toPlainText();
            RobotModel model;
            PathModel path(&model);
            PathPlayer player(&path);
            NamedPoseList poses;
            control::MachineSession session(nullptr, false);
            control::MachineController controller(&session, std::nullopt);
            EmergencyStop estop(&controller);
            MainWindow w(&model, lang, {.path = &path, .player = &player, .poses = &poses},
                         {.controller = &controller, .emergencyStop = &estop});
            auto* panel = w.findChild<MachinePanel*>();
            QVERIFY(panel);
            QStringList labels;
            for (QAbstractButton* b : std::initializer_list<QAbstractButton*>{
                     panel->connectButton(), panel->keepDtrCheck(), panel->configureButton(), panel->motorSettingsButton(),
                     panel->zeroHomeButton(), panel->zeroModelButton(), panel->clearEstopButton(), panel->unlockButton(),
                     panel->homeButton(), panel->goToModelButton()})
                labels << b->text().remove(QLatin1Char('&'));
            // "E-STOP" as the toolbar's button says it, without its "(Esc)".
            auto* stop = w.findChild<QToolButton*>(QStringLiteral("toolbarEstop"));
            QVERIFY(stop);
            labels << stop->text().section(QLatin1String(" ("), 0, 0);
            QVERIFY(text.contains(QLatin1String("dialout")) && text.contains(QLatin1String("$100..$102")) &&
                    text.contains(QLatin1String("machine.log")));
            QCoreApplication::removeTranslator(&translator);
            for (const QString& l : labels) {
                QVERIFY2(!l.isEmpty(), qPrintable(lang + ": a label is missing"));
                QVERIFY2(text.contains(l), qPrintable(lang + ": the manual does not say “" + l + "”"));
            }
        }
    }
};

QTEST_MAIN(TestLanguageSwitch)
#include "test_language_switch.moc"

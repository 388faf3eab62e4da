// Edits a user can trust, in the main window with real key events: geometry fields that take a
// value only when it is accepted (one undo step each, never a number the robot does not have),
// Ctrl+Z and Ctrl+Shift+Z as the document's undo and redo from any field, unsaved work kept
// (the quit question, the title's mark, named poses and saving a robot in the history), a path
// in the robot's present mode that follows that mode (and reads back from a session sample by
// sample), and errors said where the eye is.

#include "main_window.h"
#include "test_studio.h"

#include "map_panel.h"
#include "path_plots.h"

#include "document_history.h"
#include "geometry_panel.h"
#include "inverse_panel.h"
#include "named_poses.h"
#include "named_poses_panel.h"
#include "path_model.h"
#include "path_panel.h"
#include "path_player.h"
#include "robot_model.h"
#include "robot_view.h"
#include "video_export_dialog.h"

#include "io/robot_file.h"

#include <QAbstractButton>
#include <QAction>
#include <QCheckBox>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QFileInfo>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMessageBox>
#include <QLineSeries>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QSpinBox>
#include <QScrollArea>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QUndoStack>
#include <QChartView>
#include <QGraphicsTextItem>
#include <QGraphicsSimpleTextItem>
#include <QTabWidget>
#include <QTranslator>

using namespace rrr;
using rrr::studio::MainWindow;

namespace {

// The studio as main() wires it (tests/support/test_studio.h): the documents a window
// works on, the history watching every click and key, the machine and the camera.
struct Documents : test::TestStudio {
    PathModel& path = studio.path();
    PathPlayer& player = studio.player();
    NamedPoseList& poses = studio.poses();
    DocumentHistory& history = studio.history();
};

std::unique_ptr<MainWindow> activeWindow(Documents& d) {
    auto w = std::make_unique<MainWindow>(&d.model, QStringLiteral("en"), d.studio.documents(), d.studio.machine());
    w->show();
    QApplication::setActiveWindow(w.get());
    if (!QTest::qWaitForWindowActive(w.get())) qWarning("the window did not become active");
    return w;
}

// The field's line edit text, as the user sees it.
QString shownText(QDoubleSpinBox* spin) { return spin->findChild<QLineEdit*>()->text(); }

// Focuses a field and types over its text, without accepting it.
void typeOver(QWidget* field, const QString& text) {
    field->setFocus();
    if (auto* spin = qobject_cast<QDoubleSpinBox*>(field)) spin->selectAll();
    if (auto* edit = qobject_cast<QLineEdit*>(field)) edit->selectAll();
    QTest::keyClicks(field, text);
}

void raiseDock(MainWindow& w, const char* name) {
    auto* dock = w.findChild<QDockWidget*>(QLatin1String(name));
    if (!dock) qWarning("no dock %s", name);
    else dock->raise();
}

// Answers the next modal question with `button` once it shows (from the event loop, as the
// question runs its own).
void answerNextQuestion(QMessageBox::StandardButton button, QString* text = nullptr) {
    QTimer::singleShot(0, [button, text] {
        auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
        if (!box) return;
        if (text) *text = box->text();
        box->button(button)->click();
    });
}

void press(QWidget* focus, Qt::Key key, Qt::KeyboardModifiers mods) { QTest::keyClick(focus, key, mods); }

}  // namespace

class TestEdits : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QSettings().clear();
    }

    // 1 ------------------------------------------------------------------------------------
    void aTypedLengthIsTakenOnEnterAsOneUndoStep() {
        Documents d;
        auto w = activeWindow(d);
        raiseDock(*w, "geometryDock");
        QDoubleSpinBox* crank = w->geometryPanel()->crankSpin(0);
        QCOMPARE(d.model.robot().crank(0), 800.0);
        typeOver(crank, QStringLiteral("900"));
        // Typed, not accepted: the robot has not taken 9 or 90 on the way.
        QCOMPARE(d.model.robot().crank(0), 800.0);
        QCOMPARE(d.history.stack()->count(), 0);
        press(crank, Qt::Key_Return, Qt::NoModifier);
        QCOMPARE(d.model.robot().crank(0), 900.0);
        QCOMPARE(d.history.stack()->count(), 1);
        QCOMPARE(d.history.stack()->undoText(), DocumentHistory::label(DocumentEdit::Geometry));
        // A second accepted value in the same field is a step of its own.
        typeOver(crank, QStringLiteral("910"));
        press(crank, Qt::Key_Return, Qt::NoModifier);
        QCOMPARE(d.history.stack()->count(), 2);
        d.history.stack()->undo();
        QCOMPARE(d.model.robot().crank(0), 900.0);
        d.history.stack()->undo();
        QCOMPARE(d.model.robot().crank(0), 800.0);
        QCOMPARE(crank->value(), 800.0);
        // The focus leaving a field accepts it too.
        typeOver(crank, QStringLiteral("805"));
        QCOMPARE(d.model.robot().crank(0), 800.0);
        w->geometryPanel()->linkSpin(2)->setFocus();
        QCOMPARE(d.model.robot().crank(0), 805.0);
    }

    void aShortPauseTakesAValidValue() {
        Documents d;
        auto w = activeWindow(d);
        raiseDock(*w, "geometryDock");
        QDoubleSpinBox* link = w->geometryPanel()->linkSpin(1);
        auto* pause = link->findChild<QTimer*>(QStringLiteral("pause"));
        QVERIFY2(pause, "the field has no pause timer");
        QVERIFY(pause->interval() > 0 && pause->interval() <= 1500);
        typeOver(link, QStringLiteral("8"));
        QVERIFY(pause->isActive());
        QTest::keyClicks(link, QStringLiteral("20"));
        QCOMPARE(d.model.robot().link(1), 800.0);
        // The pause ends (its timeout, without waiting for it): the typed 820 is taken as it is.
        pause->stop();
        QVERIFY(QMetaObject::invokeMethod(pause, "timeout"));
        QCOMPARE(d.model.robot().link(1), 820.0);
        QCOMPARE(d.history.stack()->count(), 1);
        // Enter afterwards changes nothing more.
        press(link, Qt::Key_Return, Qt::NoModifier);
        QCOMPARE(d.history.stack()->count(), 1);
        // A pause on text that is no valid value takes nothing.
        typeOver(link, QStringLiteral("-"));
        pause->stop();
        QVERIFY(QMetaObject::invokeMethod(pause, "timeout"));
        QCOMPARE(d.model.robot().link(1), 820.0);
        QCOMPARE(d.history.stack()->count(), 1);
    }

    void anOutOfRangeNumberIsRefusedAndTheFieldShowsTheRobot() {
        QTemporaryDir dir;
        Documents d;
        auto w = activeWindow(d);
        raiseDock(*w, "geometryDock");
        GeometryPanel* g = w->geometryPanel();
        QDoubleSpinBox* crank = g->crankSpin(1);
        typeOver(crank, QStringLiteral("99999999999999999999"));
        // Kept as typed until accepted, then refused with a message naming the field and number.
        QVERIFY2(shownText(crank).startsWith(QStringLiteral("99999999999999999999")), qPrintable(shownText(crank)));
        press(crank, Qt::Key_Return, Qt::NoModifier);
        QCOMPARE(d.model.robot().crank(1), 800.0);
        QCOMPARE(crank->value(), 800.0);
        QCOMPARE(crank->valueFromText(shownText(crank)), 800.0);
        QVERIFY(g->messageLabel()->isVisible());
        const QString message = g->messageLabel()->text();
        QVERIFY2(message.contains(QStringLiteral("Chain 2 crank")) && message.contains(QStringLiteral("out of range")) &&
                     message.contains(QStringLiteral("99999999999999999999")),
                 qPrintable(message));
        QCOMPARE(w->statusBar()->currentMessage(), message);
        QCOMPARE(d.history.stack()->count(), 0);
        // What is saved is what is shown.
        const QString file = dir.filePath(QStringLiteral("robot.json"));
        QCOMPARE(w->saveRobotFile(file), std::nullopt);
        QCOMPARE(loadRobotFile(file.toStdString()).crank(1), 800.0);
    }

    // 2 ------------------------------------------------------------------------------------
    void ctrlZInAGeometryFieldUndoesTheDocument() {
        Documents d;
        auto w = activeWindow(d);
        raiseDock(*w, "geometryDock");
        QDoubleSpinBox* crank = w->geometryPanel()->crankSpin(1);
        typeOver(crank, QStringLiteral("900"));
        press(crank, Qt::Key_Return, Qt::NoModifier);
        QCOMPARE(d.model.robot().crank(1), 900.0);
        QVERIFY(crank->hasFocus());
        // The field holds its value: the keys are the document's, and make no new step.
        press(crank, Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(d.model.robot().crank(1), 800.0);
        QCOMPARE(crank->value(), 800.0);
        QCOMPARE(d.history.stack()->count(), 1);
        QCOMPARE(d.history.stack()->index(), 0);
        press(crank, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
        QCOMPARE(d.model.robot().crank(1), 900.0);
        QCOMPARE(crank->value(), 900.0);
        QCOMPARE(d.history.stack()->index(), 1);
    }

    void ctrlZWhileTypingUndoesTheTypingThenTheDocument() {
        Documents d;
        auto w = activeWindow(d);
        raiseDock(*w, "geometryDock");
        const Pose start = d.model.pose();
        QVERIFY(d.model.setPose(Pose{start.x + 20, start.y, start.phi}));
        QCOMPARE(d.history.stack()->count(), 1);
        QDoubleSpinBox* link = w->geometryPanel()->linkSpin(0);
        const QString held = shownText(link);
        typeOver(link, QStringLiteral("850"));
        // First press: the typing goes, as in any line edit; the document is untouched.
        press(link, Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(shownText(link), held);
        QCOMPARE(d.model.pose().x, start.x + 20);
        QCOMPARE(d.model.robot().link(0), 800.0);
        // Second press: nothing typed is left, so it goes on to the document's history.
        press(link, Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(d.model.pose().x, start.x);
        QCOMPARE(d.history.stack()->count(), 1);
        QCOMPARE(d.history.stack()->index(), 0);
    }

    void ctrlZInTheInversePanelUndoesTheDocument() {
        Documents d;
        auto w = activeWindow(d);
        const Pose start = d.model.pose();
        QVERIFY(d.model.setPose(Pose{start.x + 25, start.y, start.phi}));
        QDoubleSpinBox* y = w->inversePanel()->ySpin();
        y->setFocus();
        QVERIFY(y->hasFocus());
        press(y, Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(d.model.pose().x, start.x);
        press(y, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
        QCOMPARE(d.model.pose().x, start.x + 25);
    }

    // 4 ------------------------------------------------------------------------------------
    void quittingWithUnsavedChangesAsks() {
        QTemporaryDir dir;
        const QString file = dir.filePath(QStringLiteral("work.rrr"));
        Documents d;
        auto w = activeWindow(d);
        QVERIFY(w->windowTitle().contains(QStringLiteral("[*]")));
        QVERIFY(!w->isWindowModified());
        QCOMPARE(w->saveSessionFile(file), std::nullopt);
        const Pose start = d.model.pose();
        QVERIFY(d.model.setPose(Pose{start.x + 30, start.y, start.phi}));
        QVERIFY(w->isWindowModified());
        // Ctrl+Q, then Cancel: the window stays, the change too.
        QString asked;
        answerNextQuestion(QMessageBox::Cancel, &asked);
        press(w.get(), Qt::Key_Q, Qt::ControlModifier);
        QVERIFY2(asked.contains(QStringLiteral("not saved")), qPrintable(asked));
        QVERIFY(w->isVisible());
        // Closing the window, then Save: saved to the session's file, and closed.
        answerNextQuestion(QMessageBox::Save);
        QVERIFY(w->close());
        QVERIFY(!w->isVisible());
        QVERIFY(!w->isWindowModified());
        Documents back;
        auto again = activeWindow(back);
        QCOMPARE(again->openSessionFile(file), std::nullopt);
        QCOMPARE(back.model.pose().x, start.x + 30);
        // Discard closes without saving; with nothing changed nothing is asked.
        QVERIFY(back.model.setPose(Pose{start.x, start.y, start.phi}));
        asked.clear();
        answerNextQuestion(QMessageBox::Discard, &asked);
        QVERIFY(again->close());
        QVERIFY(!asked.isEmpty());
        auto third = activeWindow(back);
        QVERIFY(third->isWindowModified());  // the documents still have the unsaved change
        QCOMPARE(third->openSessionFile(file), std::nullopt);
        QVERIFY(!third->isWindowModified());
        asked.clear();
        answerNextQuestion(QMessageBox::Cancel, &asked);
        QVERIFY(third->close());
        QVERIFY(asked.isEmpty());
    }

    void deletingANamedPoseIsAnUndoStep() {
        Documents d;
        auto w = activeWindow(d);
        raiseDock(*w, "posesDock");
        NamedPosesPanel* p = w->namedPosesPanel();
        QCOMPARE(d.poses.store(QStringLiteral("reach"), d.model), std::nullopt);
        d.history.stack()->clear();
        d.history.clear();
        p->list()->setCurrentRow(0);
        QTest::mouseClick(p->deleteButton(), Qt::LeftButton);
        QCOMPARE(d.poses.count(), 0);
        QCOMPARE(d.history.stack()->count(), 1);
        QVERIFY(w->isWindowModified());
        p->list()->setFocus();
        press(p->list(), Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(d.poses.count(), 1);
        QCOMPARE(d.poses.poses()[0].name, std::string("reach"));
        press(p->list(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
        QCOMPARE(d.poses.count(), 0);
    }

    void savingTheRobotAddsNoHistoryStep() {
        QTemporaryDir dir;
        Documents d;
        auto w = activeWindow(d);
        raiseDock(*w, "geometryDock");
        QDoubleSpinBox* link = w->geometryPanel()->linkSpin(2);
        typeOver(link, QStringLiteral("810"));
        press(link, Qt::Key_Return, Qt::NoModifier);
        QCOMPARE(d.history.stack()->count(), 1);
        const QString file = dir.filePath(QStringLiteral("mine.json"));
        QCOMPARE(w->saveRobotFile(file), std::nullopt);
        QVERIFY(d.model.source() == RobotSource::file(file));
        QCOMPARE(d.history.stack()->count(), 1);
        QCOMPARE(loadRobotFile(file.toStdString()).link(2), 810.0);
    }

    // 3 ------------------------------------------------------------------------------------
    void aPathInThePresentModeFollowsTheWorkingMode() {
        Documents d;
        auto w = activeWindow(d);
        d.path.setShape(PathShape{});
        QVERIFY(d.path.path());
        const WorkingMode first = d.model.workingMode();
        QCOMPARE(d.path.path()->mode(), first);
        QComboBox* box = w->pathPanel()->modeBox();
        QVERIFY(box->itemText(0).contains(QString::fromStdString(first.toString())));
        // Another working mode the present pose is reached in.
        std::optional<WorkingMode> other;
        for (int i = 0; i < 8 && !other; ++i)
            if (d.model.reachableModes()[static_cast<std::size_t>(i)] && WorkingMode::fromIndex(i) != first)
                other = WorkingMode::fromIndex(i);
        QVERIFY(other);
        QVERIFY(d.model.setWorkingMode(*other));
        QCOMPARE(d.path.path()->mode(), *other);
        QVERIFY2(box->itemText(0).contains(QString::fromStdString(other->toString())), qPrintable(box->itemText(0)));
        // A chosen mode stays chosen.
        d.path.setMode(first);
        QVERIFY(d.model.setWorkingMode(first));
        QVERIFY(d.model.setWorkingMode(*other));
        QCOMPARE(d.path.path()->mode(), first);
    }

    void aReopenedSessionGivesTheSameTrajectorySampleBySample() {
        QTemporaryDir dir;
        const QString file = dir.filePath(QStringLiteral("path.rrr"));
        std::vector<TrajectorySample> shown;
        WorkingMode mode;
        {
            Documents d;
            auto w = activeWindow(d);
            PathShape small;
            small.radius = 60.0;
            d.path.setShape(small);
            // A mode other than the one the window starts in, in which the path is followed.
            for (int i = 0; i < 8; ++i) {
                const WorkingMode m = WorkingMode::fromIndex(i);
                if (m == d.model.workingMode() || !d.model.reachableModes()[static_cast<std::size_t>(i)]) continue;
                if (!d.model.setWorkingMode(m)) continue;
                if (d.path.state() == PathState::Ok) break;
            }
            QCOMPARE(d.path.state(), PathState::Ok);
            QVERIFY(d.model.workingMode() != WorkingMode::fromIndex(0));
            QCOMPARE(d.path.path()->mode(), d.model.workingMode());
            mode = d.model.workingMode();
            shown = d.path.samples();
            QCOMPARE(w->saveSessionFile(file), std::nullopt);
        }
        Documents d;
        auto w = activeWindow(d);
        QCOMPARE(w->openSessionFile(file), std::nullopt);
        QCOMPARE(d.model.workingMode(), mode);
        const std::vector<TrajectorySample>& back = d.path.samples();
        QCOMPARE(back.size(), shown.size());
        for (std::size_t k = 0; k < back.size(); ++k) {
            QCOMPARE(back[k].t, shown[k].t);
            QCOMPARE(back[k].pose.x, shown[k].pose.x);
            QCOMPARE(back[k].pose.y, shown[k].pose.y);
            QCOMPARE(back[k].pose.phi, shown[k].pose.phi);
            for (int i = 0; i < 3; ++i) QCOMPARE(back[k].angles.crank[i], shown[k].angles.crank[i]);
        }
    }

    // 5 ------------------------------------------------------------------------------------
    void aGeometryErrorIsInSightNumberedAsThePanelDoes() {
        Documents d;
        auto w = activeWindow(d);
        w->resize(1024, 700);
        raiseDock(*w, "geometryDock");
        QTest::qWait(0);
        GeometryPanel* g = w->geometryPanel();
        QDoubleSpinBox* link = g->linkSpin(2);
        typeOver(link, QStringLiteral("0"));
        press(link, Qt::Key_Return, Qt::NoModifier);
        const QString message = g->messageLabel()->text();
        QVERIFY2(message.startsWith(QStringLiteral("Chain 3 link")), qPrintable(message));
        QVERIFY2(!message.contains(QStringLiteral("[2]")), qPrintable(message));
        QCOMPARE(w->statusBar()->currentMessage(), message);
        // Right under the chains, inside the part of the dock on screen.
        auto* scroll = qobject_cast<QScrollArea*>(g->parentWidget()->parentWidget());
        QVERIFY(scroll);
        QApplication::processEvents();
        const QRect onScreen(g->messageLabel()->mapTo(scroll->viewport(), QPoint(0, 0)), g->messageLabel()->size());
        if (const QByteArray dir = qgetenv("RRR_SCREENSHOT_DIR"); !dir.isEmpty())
            w->grab().save(QStringLiteral("%1/geometry_error_1024x700.png").arg(QString::fromLocal8Bit(dir)));
        QVERIFY2(onScreen.top() >= 0 && onScreen.bottom() <= scroll->viewport()->height() && onScreen.left() < scroll->viewport()->width() &&
                     onScreen.right() > 0,
                 qPrintable(QStringLiteral("message at %1,%2 %3×%4, dock %5 high")
                                .arg(onScreen.x()).arg(onScreen.y()).arg(onScreen.width()).arg(onScreen.height())
                                .arg(scroll->viewport()->height())));
        const QWidget* chains = link->parentWidget();
        QVERIFY(g->messageLabel()->y() >= chains->geometry().bottom());
        QVERIFY(g->messageLabel()->y() - chains->geometry().bottom() < 30);
    }

    // 7 ------------------------------------------------------------------------------------
    void cranksAndLinksHaveColoursOfTheirOwnInThePlots() {
        Documents d;
        auto w = activeWindow(d);
        d.path.setShape(PathShape{});
        QVERIFY(d.path.hasTrajectory());
        for (PathPlots::Plot plot : {PathPlots::Angles, PathPlots::Rates, PathPlots::Accelerations}) {
            QStringList colours;
            for (int k = 1; k <= 6; ++k) {
                QLineSeries* s = w->pathPlots()->series(plot, QStringLiteral("θ%1").arg(k));
                QVERIFY(s);
                colours << s->pen().color().name();
            }
            colours.removeDuplicates();
            QVERIFY2(colours.size() == 6, qPrintable(colours.join(QLatin1Char(' '))));
        }
    }

    // Every text a plot draws (axis labels and titles, legend), read back from its scene: Qt
    // Charts puts "..." in a text that has no room.
    void plotLabelsAreWhole_data() {
        QTest::addColumn<QSize>("size");
        QTest::addColumn<QString>("language");
        for (const char* language : {"en", "es"}) {
            QTest::addRow("1024x700 %s", language) << QSize(1024, 700) << QString::fromLatin1(language);
            QTest::addRow("1600x1000 %s", language) << QSize(1600, 1000) << QString::fromLatin1(language);
        }
    }

    void plotLabelsAreWhole() {
        QFETCH(QSize, size);
        QFETCH(QString, language);
        QTranslator translator;
        if (language != QLatin1String("en")) {
            QVERIFY(translator.load(QStringLiteral(":/i18n/rrr_studio_%1.qm").arg(language)));
            QCoreApplication::installTranslator(&translator);
        }
        QStringList cut;
        {
            Documents d;
            auto w = activeWindow(d);
            w->resize(size);
            QTRY_COMPARE(w->size(), size);
            d.path.setShape(PathShape{});
            QVERIFY(d.path.hasTrajectory());
            auto* tabs = w->pathPlots()->findChild<QTabWidget*>(QStringLiteral("plotTabs"));
            QVERIFY(tabs);
            for (int p = 0; p < PathPlots::PlotCount; ++p) {
                tabs->setCurrentIndex(p);
                auto* view = qobject_cast<QChartView*>(tabs->currentWidget());
                QVERIFY(view);
                QTRY_VERIFY(view->isVisible() && view->height() > 0);
                // (The chart lays itself out again a little after its view was resized.)
                const auto texts = [view] {
                    QStringList out;
                    for (QGraphicsItem* item : view->scene()->items()) {
                        auto* text = dynamic_cast<QGraphicsTextItem*>(item);
                        if (text && text->isVisible() && !text->toPlainText().isEmpty()) out << text->toPlainText();
                    }
                    return out;
                };
                const auto elided = [&texts] {
                    QStringList out;
                    for (const QString& t : texts())
                        if (t.contains(QStringLiteral("...")) || t.contains(QChar(0x2026))) out << t;
                    return out;
                };
                if (!QTest::qWaitFor([&elided] { return elided().isEmpty(); }, 2000))
                    for (const QString& t : elided()) cut << QStringLiteral("%1: “%2”").arg(tabs->tabText(p), t);
                const qsizetype labels = texts().size();
                // The axis titles, at least three labels on each axis and the legend.
                QVERIFY2(labels >= 8, qPrintable(QStringLiteral("%1: %2 texts").arg(tabs->tabText(p)).arg(labels)));
            }
        }
        QCoreApplication::removeTranslator(&translator);
        QVERIFY2(cut.isEmpty(), qPrintable(cut.join(QStringLiteral(", "))));
    }

    void aCancelledMapKeepsTheMapShownAndNothingIsSaidBeforeAMap() {
        Documents d;
        auto w = activeWindow(d);
        auto* maps = w->findChild<MapPanel*>();
        QVERIFY(maps);
        // A robot edit before any map: there is nothing to compute again.
        raiseDock(*w, "geometryDock");
        QDoubleSpinBox* crank = w->geometryPanel()->crankSpin(0);
        typeOver(crank, QStringLiteral("810"));
        press(crank, Qt::Key_Return, Qt::NoModifier);
        QCOMPARE(d.model.robot().crank(0), 810.0);
        QVERIFY2(maps->statusLabel()->text().isEmpty(), qPrintable(maps->statusLabel()->text()));
        maps->resolutionSpin()->setValue(40);
        QSignalSpy finished(&maps->job(), &MapJob::finished);
        maps->compute();
        QVERIFY(finished.wait(60000));
        QCOMPARE(maps->job().phase(), MapJob::Phase::Done);
        QVERIFY(!maps->layer().empty());
        // A finer one, cancelled: the one before stays on the view.
        maps->resolutionSpin()->setValue(2048);
        maps->compute();
        QTest::mouseClick(maps->cancelButton(), Qt::LeftButton);
        QVERIFY(finished.wait(60000));
        QCOMPARE(maps->job().phase(), MapJob::Phase::Cancelled);
        QVERIFY(!maps->layer().empty());
        QVERIFY(maps->statusLabel()->text().contains(QStringLiteral("before")));
    }

    void theDexterityMapsBarShowsTheMapsRange() {
        Documents d;
        auto w = activeWindow(d);
        auto* maps = w->findChild<MapPanel*>();
        QVERIFY(maps);
        const int dexterity = maps->kindBox()->findData(int(analysis::MapKind::Dexterity));
        QVERIFY(dexterity >= 0);
        maps->kindBox()->setCurrentIndex(dexterity);
        maps->resolutionSpin()->setValue(40);
        QSignalSpy finished(&maps->job(), &MapJob::finished);
        maps->compute();
        QVERIFY(finished.wait(60000));
        QCOMPARE(maps->job().phase(), MapJob::Phase::Done);
        const analysis::ScaleLegend& legend = maps->layer().legend();
        QVERIFY(legend.dataRange);
        QVERIFY2(legend.high < 0.5, qPrintable(QString::number(legend.high)));
        // The bar says so, and its ends are the range's.
        const MapLayer::BarText bar = maps->layer().barText();
        QCOMPARE(bar.range, QStringLiteral("scale: this map's range"));
        QCOMPARE(bar.high, QString::number(legend.high, 'g', 4));
        QCOMPARE(bar.low, QString::number(legend.low, 'g', 4));
        if (const QByteArray dir = qgetenv("RRR_SCREENSHOT_DIR"); !dir.isEmpty())
            QVERIFY(w->view()->grab().save(QString::fromLocal8Bit(dir) + QStringLiteral("/dexterity_map.png")));
        // A closeness map keeps its fixed 0…1 and says nothing of it.
        maps->kindBox()->setCurrentIndex(maps->kindBox()->findData(int(analysis::MapKind::Singularity)));
        maps->compute();
        QVERIFY(finished.wait(60000));
        QCOMPARE(maps->job().phase(), MapJob::Phase::Done);
        QVERIFY(maps->layer().barText().range.isEmpty());
        QCOMPARE(maps->layer().barText().high, QStringLiteral("1"));
    }

    // 8 ------------------------------------------------------------------------------------
    void anEditedRobotIsListedAsEdited() {
        Documents d;
        auto w = activeWindow(d);
        raiseDock(*w, "geometryDock");
        QDoubleSpinBox* crank = w->geometryPanel()->crankSpin(2);
        typeOver(crank, QStringLiteral("805"));
        press(crank, Qt::Key_Return, Qt::NoModifier);
        auto* chooser = w->findChild<QComboBox*>(QStringLiteral("robotChooser"));
        QVERIFY(chooser);
        QCOMPARE(chooser->currentText(), QStringLiteral("thesis (edited)"));
    }

    void theVideoDialogShowsTheFullPathSaysEvenSidesAndOffersInk() {
        VideoOptions initial;
        VideoExportDialog dialog(initial, QStringLiteral("path.mp4"), 2.0);
        auto* file = dialog.findChild<QLineEdit*>(QStringLiteral("videoFile"));
        QVERIFY(file);
        // Not the program's start folder: the user's videos folder, shown in full.
        QVERIFY2(QFileInfo(file->text()).isAbsolute(), qPrintable(file->text()));
        const QString videos = QStandardPaths::writableLocation(QStandardPaths::MoviesLocation);
        QCOMPARE(QFileInfo(file->text()).absolutePath(), QFileInfo(videos.isEmpty() ? QDir::homePath() : videos).absoluteFilePath());
        QCOMPARE(dialog.file(), file->text());
        // An odd width typed in is said to become the even one below.
        dialog.show();
        auto* width = dialog.findChild<QSpinBox*>(QStringLiteral("videoWidth"));
        width->setFocus();
        width->selectAll();
        QTest::keyClicks(width, QStringLiteral("321"));
        press(width, Qt::Key_Return, Qt::NoModifier);
        QCOMPARE(width->value(), 321);
        const QString summary = dialog.findChild<QLabel*>(QStringLiteral("videoSummary"))->text();
        QVERIFY2(summary.contains(QStringLiteral("320 × ")), qPrintable(summary));
        QCOMPARE(dialog.options().size.width(), 320);
        // The ink is a layer of the video too.
        auto* ink = dialog.findChild<QCheckBox*>(QStringLiteral("videoInk"));
        QVERIFY(ink);
        ink->setChecked(true);
        QVERIFY(dialog.options().scene.ink);
        ink->setChecked(false);
        QVERIFY(!dialog.options().scene.ink);
    }

    void aRefusedRenameSaysWhyAndPrintsNoWarnings() {
        Documents d;
        auto w = activeWindow(d);
        raiseDock(*w, "posesDock");
        NamedPosesPanel* poses = w->namedPosesPanel();
        QTRY_VERIFY(poses->isVisible());
        // Two poses; the second renamed to the first's name, then to nothing, in the item editor.
        poses->storeButton()->click();
        // (A QPointer: the list deletes its editor once the edit is committed.)
        QPointer<QLineEdit> editor;
        QTRY_VERIFY((editor = poses->list()->findChild<QLineEdit*>()) && editor->isVisible());
        QTest::keyClick(editor, Qt::Key_Return);
        QTRY_VERIFY(editor.isNull() || !editor->isVisible());
        poses->storeButton()->click();
        QTRY_COMPARE(poses->list()->count(), 2);
        // Any warning from here on (Qt's "editing failed", an editor closed twice) fails the test.
        QTest::failOnWarning(QRegularExpression(QStringLiteral(".*")));
        for (const QString& name : {QStringLiteral("Pose 1"), QString()}) {
            QTRY_VERIFY((editor = poses->list()->findChild<QLineEdit*>()) && editor->isVisible());
            editor->selectAll();
            if (!name.isEmpty()) QTest::keyClicks(editor, name);
            else QTest::keyClick(editor, Qt::Key_Delete);
            QTest::keyClick(editor, Qt::Key_Return);
            QTRY_VERIFY(editor.isNull() || !editor->isVisible());
            QCoreApplication::processEvents();
            QCOMPARE(poses->list()->count(), 2);
            QCOMPARE(poses->list()->item(1)->text(), QStringLiteral("Pose 2"));
            QCOMPARE(d.poses.poses()[1].name, std::string("Pose 2"));
            QVERIFY2(!poses->messageLabel()->text().isEmpty(), qPrintable(name));
            QVERIFY(poses->messageLabel()->isVisible());
            // The editor opens again for another try.
            poses->list()->setCurrentRow(1);
            poses->renameButton()->click();
        }
    }

    void chainFieldsAreNamedFromOne() {
        QCOMPARE(GeometryPanel::fieldLabel("crank[0]"), QStringLiteral("Chain 1 crank"));
        QCOMPARE(GeometryPanel::fieldLabel("link[2]"), QStringLiteral("Chain 3 link"));
        QCOMPARE(GeometryPanel::fieldLabel("base[1]"), QStringLiteral("A2"));
        QCOMPARE(GeometryPanel::fieldLabel("platform[2]"), QStringLiteral("b3"));
        QCOMPARE(GeometryPanel::fieldLabel("crank[7]"), QStringLiteral("crank[7]"));
        QCOMPARE(GeometryPanel::fieldLabel("tools"), QStringLiteral("tools"));
    }
};

QTEST_MAIN(TestEdits)
#include "test_edits.moc"

// The designer in the main window: the Geometry panel validated as it is typed, the base joints
// dragged in the view, named poses, sessions saved and opened (and refused), undo and redo from
// the Edit menu, the manual in both languages (its contents and links, and the camera chapter
// naming the window's own labels), the shortcuts and the view's hint.

#include "main_window.h"
#include "test_studio.h"

#include "base_joint_drag.h"
#include "camera_panel.h"
#include "document_history.h"
#include "geometry_panel.h"
#include "help_window.h"
#include "machine_panel.h"
#include "named_poses.h"
#include "named_poses_panel.h"
#include "path_model.h"
#include "path_player.h"
#include "robot_model.h"
#include "robot_view.h"
#include "session_document.h"
#include "view_hint.h"

#include "control/machine_controller.h"
#include "io/robot_file.h"
#include "io/session_file.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenu>
#include <QMenuBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBlock>
#include <QTextBrowser>
#include <QTranslator>
#include <QUndoStack>
#include <QUndoView>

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

std::unique_ptr<MainWindow> window(Documents& d, const QString& lang = QStringLiteral("en")) {
    auto w = std::make_unique<MainWindow>(&d.model, lang, d.studio.documents(), d.studio.machine());
    w->show();
    return w;
}

// Types a value and accepts it with Enter, as a user does.
void typeInto(QDoubleSpinBox* spin, const QString& text) {
    spin->setFocus();
    spin->selectAll();
    QTest::keyClicks(spin, text);
    QTest::keyClick(spin, Qt::Key_Return);
}

QAction* action(QWidget& w, const char* name) {
    auto* a = w.findChild<QAction*>(QLatin1String(name));
    if (!a) qWarning("no action %s", name);
    return a;
}

// The manual's HTML as bundled.
QString manualHtml(const QString& lang) {
    QFile f(ManualWindow::manualResource(lang));
    if (!f.open(QIODevice::ReadOnly)) return {};
    return QString::fromUtf8(f.readAll());
}

// What `pattern`'s first group matches in `text`, in order.
QStringList captures(const QString& text, const QString& pattern) {
    QStringList out;
    const QRegularExpression re(pattern);
    for (auto it = re.globalMatch(text); it.hasNext();) out << it.next().captured(1);
    return out;
}

// The anchors and the in-page links of a document as the browser holds it.
struct DocumentLinks {
    QStringList anchors;
    QStringList links;
};

DocumentLinks documentLinks(const QTextDocument& doc) {
    DocumentLinks out;
    for (QTextBlock b = doc.begin(); b.isValid(); b = b.next()) {
        for (auto it = b.begin(); !it.atEnd(); ++it) {
            const QTextCharFormat f = it.fragment().charFormat();
            out.anchors << f.anchorNames();
            if (f.isAnchor() && f.anchorHref().startsWith(QLatin1Char('#'))) out.links << f.anchorHref().mid(1);
        }
    }
    return out;
}

// A label as the manual writes it: without its mnemonic.
QString shown(QString text) { return text.remove(QLatin1Char('&')); }

// The label of `field` in its form.
QString formLabel(QWidget* field) {
    auto* form = field && field->parentWidget() ? field->parentWidget()->findChild<QFormLayout*>() : nullptr;
    auto* label = form ? qobject_cast<QLabel*>(form->labelForField(field)) : nullptr;
    return label ? label->text() : QString();
}

// Every label of the first form in `w` ("Setup:", "Source:", …), and the words between the
// fields of a ChArUco board ("squares of", "marker").
QStringList formLabels(QWidget* w) {
    QStringList out;
    auto* form = w->findChild<QFormLayout*>();
    if (!form) return out;
    for (int r = 0; r < form->rowCount(); ++r) {
        QLayoutItem* item = form->itemAt(r, QFormLayout::LabelRole);
        if (auto* l = item ? qobject_cast<QLabel*>(item->widget()) : nullptr; l && !l->text().isEmpty()) out << l->text();
        QLayoutItem* field = form->itemAt(r, QFormLayout::FieldRole);
        if (auto* board = field && field->widget() && field->widget()->findChild<QSpinBox*>() ? field->widget() : nullptr) {
            for (auto* l : board->findChildren<QLabel*>())
                if (l->text().size() > 1) out << l->text();  // not the "×"
        }
    }
    return out;
}

}  // namespace

class TestDesigner : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QSettings().clear();
        QApplication::setApplicationVersion(QStringLiteral(RRR_VERSION));
    }

    void geometryIsValidatedWhenAccepted() {
        Documents d;
        auto w = window(d);
        QVERIFY(QTest::qWaitForWindowExposed(w.get()));
        GeometryPanel* g = w->geometryPanel();
        QVERIFY(g);
        QCOMPARE(g->crankSpin(1)->value(), 800.0);
        const Pose before = d.model.pose();
        // A negative length: the robot file's message, inline, naming the field as the panel
        // does (chains from 1); nothing changes and the field shows the robot's value again.
        typeInto(g->crankSpin(1), QStringLiteral("-5"));
        QVERIFY(g->messageLabel()->isVisible());
        QVERIFY2(g->messageLabel()->text().contains(QStringLiteral("Chain 2 crank = -5")), qPrintable(g->messageLabel()->text()));
        QVERIFY(g->messageLabel()->text().contains(QStringLiteral("positive")));
        QVERIFY(!g->crankSpin(1)->styleSheet().isEmpty());
        QCOMPARE(d.model.robot().crank(1), 800.0);
        QCOMPARE(g->crankSpin(1)->value(), 800.0);
        // A valid length is applied at once, keeping the pose, and the message goes.
        typeInto(g->crankSpin(1), QStringLiteral("820"));
        QCOMPARE(d.model.robot().crank(1), 820.0);
        QVERIFY(!g->messageLabel()->isVisible());
        QVERIFY(g->crankSpin(1)->styleSheet().isEmpty());
        QCOMPARE(d.model.pose().x, before.x);
        QCOMPARE(d.model.pose().y, before.y);
        // The untouched fields kept every digit of the preset.
        QCOMPARE(d.model.robot().base(1).y(), Robot::thesis().base(1).y());
        // Coincident ground joints, by typing A2 onto A1.
        typeInto(g->baseSpin(1, 0), QStringLiteral("0"));
        typeInto(g->baseSpin(1, 1), QStringLiteral("0"));
        QVERIFY2(g->messageLabel()->text().contains(QStringLiteral("Ground joints")) ||
                     g->messageLabel()->text().contains(QStringLiteral("A2")),
                 qPrintable(g->messageLabel()->text()));
        QVERIFY(d.model.robot().base(1).norm() > 1.0);
        // A valid robot that does not reach the present pose: said, and offered at its home pose.
        typeInto(g->baseSpin(1, 0), QStringLiteral("800"));
        typeInto(g->baseSpin(1, 1), QStringLiteral("1385.6406"));
        QVERIFY2(!g->messageLabel()->isVisible(), qPrintable(g->messageLabel()->text()));
        const Pose kept = d.model.pose();
        typeInto(g->linkSpin(0), QStringLiteral("10"));
        QCOMPARE(d.model.robot().link(0), 800.0);
        QVERIFY2(g->messageLabel()->text().contains(QStringLiteral("present pose")), qPrintable(g->messageLabel()->text()));
        QVERIFY(g->useAtHomeButton()->isVisible());
        QCOMPARE(d.model.pose().x, kept.x);
        typeInto(g->linkSpin(0), QStringLiteral("800"));
        QVERIFY(!g->useAtHomeButton()->isVisible());
        // Name and units.
        g->nameEdit()->setFocus();
        g->nameEdit()->selectAll();
        QTest::keyClicks(g->nameEdit(), QStringLiteral("mine"));
        QCOMPARE(d.model.robot().name(), std::string("thesis"));  // not before it is accepted
        QTest::keyClick(g->nameEdit(), Qt::Key_Return);
        QCOMPARE(d.model.robot().name(), std::string("mine"));
        // An edited robot is no preset: the chooser shows none.
        QVERIFY(d.model.source().nameOrPath.isEmpty());
        // Every geometry edit is undoable.
        QVERIFY(d.history.stack()->count() >= 1);
        while (d.history.stack()->canUndo()) d.history.stack()->undo();
        QCOMPARE(d.model.robot().crank(1), 800.0);
        QCOMPARE(d.model.robot().name(), std::string("thesis"));
        QCOMPARE(g->crankSpin(1)->value(), 800.0);
    }

    void equilateralPlatformHelper() {
        for (bool atVertex : {false, true}) {
            const std::array<Vec2, 3> b = GeometryPanel::equilateralPlatform(300.0, atVertex);
            QVERIFY(std::abs((b[0] - b[1]).norm() - 300.0) < 1e-9);
            QVERIFY(std::abs((b[1] - b[2]).norm() - 300.0) < 1e-9);
            QVERIFY(std::abs((b[2] - b[0]).norm() - 300.0) < 1e-9);
            const Vec2 centroid = (b[0] + b[1] + b[2]) / 3.0;
            if (atVertex) QCOMPARE(b[0].norm(), 0.0);
            else QVERIFY(centroid.norm() < 1e-9);
        }
        Documents d;
        auto w = window(d);
        GeometryPanel* g = w->geometryPanel();
        g->sideSpin()->setValue(600);
        g->pointAtBox()->setCurrentIndex(0);
        QTest::mouseClick(g->equilateralButton(), Qt::LeftButton);
        QVERIFY2(!g->messageLabel()->isVisible(), qPrintable(g->messageLabel()->text()));
        const Robot& r = d.model.robot();
        QVERIFY(std::abs((r.platform(0) - r.platform(1)).norm() - 600.0) < 1e-9);
        QVERIFY(((r.platform(0) + r.platform(1) + r.platform(2)) / 3.0).norm() < 1e-9);
        QCOMPARE(g->platformSpin(1, 1)->value(), -300.0);
    }

    void baseJointsDragInEditMode() {
        Documents d;
        auto w = window(d);
        QVERIFY(QTest::qWaitForWindowExposed(w.get()));
        RobotView* view = w->view();
        const QPointF off = view->transform().toScreen(d.model.robot().base(0));
        // Off: a press on A1 does not move it.
        QTest::mousePress(view, Qt::LeftButton, {}, off.toPoint());
        QTest::mouseMove(view, (off + QPointF(15, 0)).toPoint());
        QTest::mouseRelease(view, Qt::LeftButton, {}, (off + QPointF(15, 0)).toPoint());
        QCOMPARE(d.model.robot().base(0), Vec2(0, 0));
        d.history.clear();
        w->geometryPanel()->dragBaseCheck()->setChecked(true);
        // (The press above panned the view.)
        const QPointF a1 = view->transform().toScreen(d.model.robot().base(0)).toPoint();
        QVERIFY(w->baseJointDrag()->isEnabled());
        QCOMPARE(w->baseJointDrag()->jointAt(a1), 0);
        const double scale = view->transform().scale();
        QTest::mousePress(view, Qt::LeftButton, {}, a1.toPoint());
        for (int i = 1; i <= 5; ++i) {
            QMouseEvent move(QEvent::MouseMove, a1 + QPointF(4 * i, 0), view->mapToGlobal(a1 + QPointF(4 * i, 0)),
                             Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
            QApplication::sendEvent(view, &move);
        }
        QTest::mouseRelease(view, Qt::LeftButton, {}, (a1 + QPointF(20, 0)).toPoint());
        QVERIFY2(std::abs(d.model.robot().base(0).x() - 20.0 / scale) < 1e-6 * d.model.robot().size(), qPrintable(QStringLiteral("A1.x %1, expected %2; %3").arg(d.model.robot().base(0).x()).arg(20.0 / scale).arg(w->geometryPanel()->messageLabel()->text())));
        QCOMPARE(d.model.robot().base(0).y(), 0.0);
        // The framing stayed, and the drag is one undo step.
        QCOMPARE(view->transform().scale(), scale);
        QCOMPARE(d.history.stack()->count(), 1);
        d.history.stack()->undo();
        QCOMPARE(d.model.robot().base(0), Vec2(0, 0));
    }

    void namedPosesPanel() {
        Documents d;
        auto w = window(d);
        NamedPosesPanel* p = w->namedPosesPanel();
        QVERIFY(p);
        QVERIFY(!p->goToButton()->isEnabled());
        const Pose home = d.model.pose();
        p->storeCurrent();
        QCOMPARE(p->list()->count(), 1);
        QCOMPARE(p->list()->item(0)->text(), QStringLiteral("Pose 1"));
        QVERIFY(d.model.setPose(Pose{40, 990, degToRad(145)}));
        QTest::mouseClick(p->storeButton(), Qt::LeftButton);
        QCOMPARE(d.poses.count(), 2);
        // Rename in place; a taken name is refused and put back.
        p->list()->item(1)->setText(QStringLiteral("reach"));
        QCOMPARE(d.poses.poses()[1].name, std::string("reach"));
        p->list()->item(1)->setText(QStringLiteral("Pose 1"));
        QVERIFY(p->messageLabel()->text().contains(QStringLiteral("already")));
        QCOMPARE(p->list()->item(1)->text(), QStringLiteral("reach"));
        p->list()->setCurrentRow(0);
        QTest::mouseClick(p->goToButton(), Qt::LeftButton);
        QCOMPARE(d.model.pose().x, home.x);
        QCOMPARE(d.model.pose().y, home.y);
        QTest::mouseClick(p->deleteButton(), Qt::LeftButton);
        QCOMPARE(d.poses.count(), 1);
        QCOMPARE(p->list()->item(0)->text(), QStringLiteral("reach"));
    }

    void undoRedoFromTheEditMenu() {
        Documents d;
        auto w = window(d);
        QAction* undo = action(*w, "undo");
        QAction* redo = action(*w, "redo");
        QVERIFY(undo && redo);
        QCOMPARE(undo->shortcut(), QKeySequence(QStringLiteral("Ctrl+Z")));
        QCOMPARE(redo->shortcut(), QKeySequence(QStringLiteral("Ctrl+Shift+Z")));
        QVERIFY(!undo->isEnabled());
        const Pose start = d.model.pose();
        QVERIFY(d.model.setPose(Pose{start.x + 30, start.y, start.phi}));
        QVERIFY(undo->isEnabled());
        QVERIFY(undo->text().contains(DocumentHistory::label(DocumentEdit::Pose)));
        undo->trigger();
        QCOMPARE(d.model.pose().x, start.x);
        redo->trigger();
        QCOMPARE(d.model.pose().x, start.x + 30);
        // The history view lists the steps; clicking the first entry goes back to the start.
        auto* historyDock = w->findChild<QDockWidget*>(QStringLiteral("historyDock"));
        QVERIFY(historyDock);
        auto* view = historyDock->findChild<QUndoView*>(QStringLiteral("historyView"));
        QVERIFY(view);
        QCOMPARE(view->stack(), d.history.stack());
        QCOMPARE(view->model()->rowCount(), 2);  // the opened state and one step
        d.history.stack()->setIndex(0);
        QCOMPARE(d.model.pose().x, start.x);
    }

    void sessionSaveAndOpenRoundTrip() {
        QTemporaryDir dir;
        const QString file = dir.filePath(QStringLiteral("work.rrr"));
        {
            Documents d;
            auto w = window(d);
            QVERIFY(!d.model.loadRobot(QStringLiteral("prototype")));
            QVERIFY(d.model.setPose(Pose{3, 251, degToRad(152)}));
            QVERIFY(!d.poses.store(QStringLiteral("here"), d.model));
            PathShape shape = PathShape{}.scaled(0.25);
            d.path.setShape(shape);
            action(*w, "showWorkspace")->setChecked(true);
            action(*w, "showGhosts")->setChecked(false);
            w->view()->setView(Vec2(10, 200), 1.25);
            QVERIFY(!w->saveSessionFile(file));
            QCOMPARE(w->sessionPath(), QFileInfo(file).absoluteFilePath());
        }
        Documents d;
        auto w = window(d);
        QVERIFY(d.model.setPose(Pose{10, 1000, degToRad(150)}));
        const std::optional<QString> error = w->openSessionFile(file);
        QVERIFY2(!error, qPrintable(error.value_or(QString())));
        QCOMPARE(d.model.robot().name(), std::string("prototype"));
        QCOMPARE(d.model.pose().x, 3.0);
        QCOMPARE(d.model.pose().y, 251.0);
        QCOMPARE(d.poses.count(), 1);
        QCOMPARE(d.path.sourceKind(), PathSourceKind::Shape);
        QVERIFY(action(*w, "showWorkspace")->isChecked());
        QVERIFY(!action(*w, "showGhosts")->isChecked());
        QCOMPARE(w->view()->transform().scale(), 1.25);
        QCOMPARE(w->view()->transform().center(), Vec2(10, 200));
        // Opening starts a fresh history, and the file is among the recent ones.
        QCOMPARE(d.history.stack()->count(), 0);
        QVERIFY(w->findChild<QMenu*>(QStringLiteral("recentMenu"))->actions().size() >= 1);
    }

    void badSessionsAreRefusedWhole() {
        QTemporaryDir dir;
        Documents d;
        auto w = window(d);
        QVERIFY(d.model.setPose(Pose{12, 1000, degToRad(150)}));
        std::string text = sessionToJson(captureSession(d.model, &d.path, &d.poses));
        const auto at = text.find("\"crank\": [\n      800.0");
        QVERIFY(at != std::string::npos);
        text.replace(at, 22, "\"crank\": [\n      -800.0");
        const QString bad = dir.filePath(QStringLiteral("bad.rrr"));
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(text.data(), static_cast<qint64>(text.size()));
        f.close();
        const std::optional<QString> error = w->openSessionFile(bad);
        QVERIFY(error);
        QVERIFY2(error->contains(QStringLiteral("robot.crank[0]")), qPrintable(*error));
        QCOMPARE(d.model.pose().x, 12.0);
        QCOMPARE(d.model.robot().crank(0), 800.0);
        QVERIFY(w->sessionPath().isEmpty());
        const std::optional<QString> missing = w->openSessionFile(dir.filePath(QStringLiteral("none.rrr")));
        QVERIFY(missing);
        QVERIFY(missing->contains(QStringLiteral("none.rrr")));
    }

    void saveRobotAsReadsBack() {
        QTemporaryDir dir;
        Documents d;
        auto w = window(d);
        typeInto(w->geometryPanel()->linkSpin(2), QStringLiteral("810"));
        QCOMPARE(d.model.robot().link(2), 810.0);
        const QString file = dir.filePath(QStringLiteral("mine.json"));
        QVERIFY(!w->saveRobotFile(file));
        const Robot back = loadRobotFile(file.toStdString());
        QCOMPARE(back.link(2), 810.0);
        QVERIFY(d.model.source() == RobotSource::file(file));
        QVERIFY(!w->saveRobotFile(dir.filePath(QStringLiteral("no/such/dir/x.json"))).has_value() == false);
    }

    void manualInBothLanguages() {
        for (const QString& lang : {QStringLiteral("en"), QStringLiteral("es")}) {
            ManualWindow manual(lang);
            QCOMPARE(ManualWindow::manualResource(lang), QStringLiteral(":/manual/manual_%1.html").arg(lang));
            const QString text = manual.browser()->toPlainText();
            QVERIFY2(text.size() > 4000, qPrintable(lang));
            const QStringList must = lang == QLatin1String("en")
                                         ? QStringList{"Inverse panel", "Direct panel", "Geometry panel", "Machine panel",
                                                       "Path panel", "Named poses", "Conventions", "File formats",
                                                       "Sessions (.rrr)", "prototype", "Ctrl+Z", "Camera", "Calibrating the camera",
                                                       "The Camera dock", "Set zero from camera", "Calibrating the robot",
                                                       "Camera setup files (.json)", "Calibration samples (.csv)"}
                                         : QStringList{"Panel inverso", "Panel directo", "Panel de geometría",
                                                       "Panel de la máquina", "Panel de trayectoria", "Poses con nombre",
                                                       "Convenciones", "Formatos de archivo", "Sesiones (.rrr)",
                                                       "prototipo", "Ctrl+Z", "Cámara", "Calibrar la cámara", "El panel Cámara",
                                                       "Fijar cero desde la cámara", "Calibrar el robot",
                                                       "Archivos de configuración de cámara (.json)",
                                                       "Muestras de calibración (.csv)"};
            for (const QString& m : must) QVERIFY2(text.contains(m), qPrintable(lang + ": " + m));
        }
        QCOMPARE(ManualWindow::manualResource(QStringLiteral("fr")), QStringLiteral(":/manual/manual_en.html"));
        Documents d;
        auto w = window(d, QStringLiteral("es"));
        action(*w, "showManual")->trigger();
        auto* shown = w->findChild<ManualWindow*>();
        QVERIFY(shown);
        QVERIFY(shown->browser()->toPlainText().contains(QStringLiteral("Manual de usuario")));
    }

    // Every entry of the contents, and every other link in the text, leads to an anchor the
    // browser has; every chapter has its entry; the camera chapter is there in both languages.
    void manualLinksLeadSomewhere() {
        for (const QString& lang : {QStringLiteral("en"), QStringLiteral("es")}) {
            const QString html = manualHtml(lang);
            QVERIFY2(!html.isEmpty(), qPrintable(lang));
            const int from = html.indexOf(QStringLiteral("<h2 id=\"contents\">"));
            const int to = html.indexOf(QStringLiteral("<h2 "), from + 1);
            QVERIFY2(from >= 0 && to > from, qPrintable(lang));
            const QStringList contents = captures(html.mid(from, to - from), QStringLiteral("href=\"#([^\"]+)\""));
            QVERIFY2(contents.size() >= 20, qPrintable(lang + QStringLiteral(": %1 entries").arg(contents.size())));
            for (const QString& id : captures(html, QStringLiteral("<h[23] id=\"([^\"]+)\""))) {
                if (id == QLatin1String("contents") || id.startsWith(QLatin1String("formats-"))) continue;
                QVERIFY2(contents.contains(id), qPrintable(lang + ": no contents entry for #" + id));
            }
            ManualWindow manual(lang);
            const DocumentLinks doc = documentLinks(*manual.browser()->document());
            QVERIFY2(doc.links.size() > contents.size(), qPrintable(lang));
            for (const QString& id : contents + doc.links)
                QVERIFY2(doc.anchors.contains(id), qPrintable(lang + ": #" + id + " leads nowhere"));
            for (const char* id : {"camera", "camera-markers", "camera-sheets", "camera-calibration", "camera-dock",
                                   "camera-zero", "robot-calibration", "camera-cli", "camera-troubles",
                                   "formats-setup", "formats-samples"})
                QVERIFY2(doc.anchors.contains(QLatin1String(id)), qPrintable(lang + ": no #" + id));
            const QString text = manual.browser()->toPlainText();
            for (const char* must : {"DICT_4X4_50", "rrr camera measure --image", "rrr camera sheet --setup",
                                     "rrr camera calibrate --images", "rrr calibrate --robot", "rrr calibrate collect",
                                     "t1,t3,t5,x,y,phi", "\"platform_markers\""})
                QVERIFY2(text.contains(QLatin1String(must)), qPrintable(lang + ": " + must));
        }
    }

    // The camera chapter names the menus, buttons and fields as the window shows them in each
    // language: renaming a label without the manual fails here.
    void manualNamesTheCameraLabels() {
        for (const QString& lang : {QStringLiteral("en"), QStringLiteral("es")}) {
            QTranslator translator;
            if (lang != QLatin1String("en")) {
                QVERIFY(translator.load(QStringLiteral(":/i18n/rrr_studio_%1.qm").arg(lang)));
                QCoreApplication::installTranslator(&translator);
            }
            const QString text = ManualWindow(lang).browser()->toPlainText();
            Documents d;
            MainWindow w(&d.model, lang, d.studio.documents(), d.studio.machine());
            w.show();
            QStringList labels;
            const auto label = [&labels, &lang](const QString& l) {
                QVERIFY2(!l.isEmpty(), qPrintable(lang + ": a label is missing"));
                labels << l;
            };
            const auto button = [&label](QWidget* in, const char* name) {
                auto* b = in ? in->findChild<QAbstractButton*>(QLatin1String(name)) : nullptr;
                QVERIFY2(b, name);
                label(b->text());
            };
            const auto items = [&label](QWidget* in, const char* name) {
                auto* c = in ? in->findChild<QComboBox*>(QLatin1String(name)) : nullptr;
                QVERIFY2(c && c->count() > 1, name);
                for (int i = 0; i < c->count(); ++i) label(c->itemText(i));
                label(formLabel(c));
            };
            // The menus: "Tools → Calibrate camera…" and so on, "View → Camera: measured platform".
            const auto menuOf = [&w](QAction* a) -> QMenu* {
                for (QAction* top : w.menuBar()->actions())
                    if (top->menu() && top->menu()->actions().contains(a)) return top->menu();
                return nullptr;
            };
            auto* tools = w.findChild<QMenu*>(QStringLiteral("toolsMenu"));
            QVERIFY(tools);
            QList<QAction*> cameraActions;
            for (const char* name : {"calibrateCamera", "printMarkerSheets", "calibrateRobot"}) {
                QAction* a = action(w, name);
                QVERIFY(a && tools->actions().contains(a));
                cameraActions << a;
                label(shown(tools->title()) + QStringLiteral(" → ") + shown(a->text()));
            }
            QAction* layer = action(w, "showCamera");
            QVERIFY(layer && menuOf(layer));
            label(shown(menuOf(layer)->title()) + QStringLiteral(" → ") + shown(layer->text()));
            auto* dock = w.findChild<QDockWidget*>(QStringLiteral("cameraDock"));
            QVERIFY(dock && menuOf(dock->toggleViewAction()));
            label(shown(menuOf(dock->toggleViewAction())->title()) + QStringLiteral(" → ") + dock->toggleViewAction()->text());
            // The Camera dock.
            CameraPanel* panel = w.cameraPanel();
            QVERIFY(panel && panel->zeroButton());
            for (const char* b : {"cameraSetupChoose", "cameraStart", "cameraPause", "cameraStop", "cameraLoop",
                                  "cameraSetZero", "cameraCalibrate", "cameraSheets", "cameraCalibrateRobot"})
                button(panel, b);
            items(panel, "cameraSourceKind");
            labels << formLabels(panel);
            // The three dialogs, opened from the Tools menu.
            for (QAction* a : cameraActions) a->trigger();
            auto* lens = w.findChild<QDialog*>(QStringLiteral("cameraCalibrationDialog"));
            auto* sheets = w.findChild<QDialog*>(QStringLiteral("markerSheetDialog"));
            auto* robot = w.findChild<QDialog*>(QStringLiteral("robotCalibrationDialog"));
            QVERIFY(lens && sheets && robot);
            QVERIFY(lens->isVisible() && sheets->isVisible() && robot->isVisible());
            for (const char* b : {"calibrationBrowse", "calibrationSaveFrame", "calibrationRun", "calibrationCancel",
                                  "calibrationWrite", "calibrationReload"})
                button(lens, b);
            labels << formLabels(lens);
            button(sheets, "sheetWrite");
            items(sheets, "sheetWhat");
            items(sheets, "sheetFormat");
            labels << formLabels(sheets);
            for (const char* b : {"calibrationTake", "calibrationRemove", "calibrationLoad", "calibrationSave",
                                  "calibrationCollect", "calibrationIdentify", "calibrationSaveRobot", "calibrationUse"})
                button(robot, b);
            QCoreApplication::removeTranslator(&translator);
            QVERIFY2(labels.size() >= 35, qPrintable(lang + QStringLiteral(": %1 labels").arg(labels.size())));
            for (const QString& l : labels) QVERIFY2(text.contains(l), qPrintable(lang + ": the manual does not say “" + l + "”"));
        }
    }

    void shortcutsAndAbout() {
        Documents d;
        auto w = window(d);
        action(*w, "showShortcuts")->trigger();
        auto* keys = w->findChild<ShortcutsWindow*>();
        QVERIFY(keys);
        QStringList rows;
        for (int i = 0; i < keys->table()->rowCount(); ++i)
            rows << keys->table()->item(i, 0)->text() + QLatin1Char('=') + keys->table()->item(i, 1)->text();
        const QString all = rows.join(QLatin1Char('\n'));
        QVERIFY2(all.contains(QKeySequence(QStringLiteral("Ctrl+Z")).toString(QKeySequence::NativeText) + QStringLiteral("=Undo")), qPrintable(all));
        QVERIFY(all.contains(QStringLiteral("Esc=E-stop")));
        QVERIFY(all.contains(QStringLiteral("User manual")));
    }

    void viewHintSaysWhatCanBeDragged() {
        QSettings().remove(QStringLiteral("hints"));
        Documents d;
        auto w = window(d);
        QVERIFY(QTest::qWaitForWindowExposed(w.get()));
        auto* hint = w->view()->findChild<ViewHint*>();
        QVERIFY(hint);
        QVERIFY(hint->isVisible());
        const QString text = hint->label()->text();
        QVERIFY(text.contains(QStringLiteral("P")) && text.contains(QStringLiteral("handle")) && text.contains(QStringLiteral("crank tip")));
        QVERIFY(hint->geometry().bottom() <= w->view()->height());
        // A drag in the view: the hint goes, and stays gone.
        const QPointF p = w->view()->transform().toScreen(Vec2(d.model.pose().x, d.model.pose().y));
        QTest::mousePress(w->view(), Qt::LeftButton, {}, p.toPoint());
        QMouseEvent move(QEvent::MouseMove, p + QPointF(5, 0), w->view()->mapToGlobal(p + QPointF(5, 0)), Qt::NoButton,
                         Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(w->view(), &move);
        QTest::mouseRelease(w->view(), Qt::LeftButton, {}, (p + QPointF(5, 0)).toPoint());
        QVERIFY(!hint->isVisible());
        QVERIFY(ViewHint::dismissed());
        auto again = window(d);
        QVERIFY(!again->view()->findChild<ViewHint*>()->isVisible());
    }
};

QTEST_MAIN(TestDesigner)
#include "test_designer.moc"

// The main window as a user meets it: in every language at 1400×900 no button, label or
// group title is cut; the window keeps its place across a language switch and comes back on
// screen; the title and the robot chooser name a robot read from a file.

#include "main_window.h"
#include "test_studio.h"
#include "machine_panel.h"
#include "session_settings.h"

#include "control/machine_controller.h"
#include "io/robot_file.h"
#include "path_model.h"
#include "path_player.h"
#include "robot_model.h"
#include "robot_scene.h"
#include "robot_view.h"

#include <QAbstractButton>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QFile>
#include <QGroupBox>
#include <QImage>
#include <QLabel>
#include <QPushButton>
#include <QScopeGuard>
#include <QScreen>
#include <QScrollArea>
#include <QScrollBar>
#include <QStandardPaths>
#include <QStatusBar>
#include <QStyle>
#include <QTabBar>
#include <QStyleOptionGroupBox>
#include <QTemporaryDir>
#include <QTest>
#include <QTranslator>

using namespace rrr;
using rrr::studio::MainWindow;

namespace {

QString plain(QString text) { return text.remove(QLatin1Char('&')); }

// Every shown button, label and group title whose text does not fit its widget (scrolled out
// of view or not: a scroll area does not scroll sideways here).
QStringList cutTexts(const QWidget& root) {
    QStringList cut;
    const auto note = [&cut](const QWidget* w, const QString& text, int need, int have) {
        cut << QStringLiteral("%1 “%2”: needs %3 px, has %4").arg(w->objectName(), text).arg(need).arg(have);
    };
    for (const QAbstractButton* b : root.findChildren<QAbstractButton*>()) {
        if (!b->isVisibleTo(&root) || b->text().isEmpty()) continue;
        if (b->width() < b->sizeHint().width()) note(b, plain(b->text()), b->sizeHint().width(), b->width());
    }
    for (const QLabel* l : root.findChildren<QLabel*>()) {
        if (!l->isVisibleTo(&root) || l->text().isEmpty() || l->wordWrap()) continue;
        if (l->pixmap().isNull() && l->width() < l->sizeHint().width()) note(l, l->text(), l->sizeHint().width(), l->width());
    }
    // A tab's title shortened ("D…"): the dock tabs and the plot tabs.
    for (const QTabBar* bar : root.findChildren<QTabBar*>()) {
        if (!bar->isVisibleTo(&root)) continue;
        for (int i = 0; i < bar->count(); ++i) {
            const QString text = plain(bar->tabText(i));
            const int need = bar->fontMetrics().horizontalAdvance(text);
            // (The text's room: the tab less the style's padding on each side.)
            const int have = bar->tabRect(i).width() - 2 * bar->style()->pixelMetric(QStyle::PM_TabBarTabHSpace, nullptr, bar) / 2;
            if (need > have) note(bar, text, need, have);
        }
    }
    // Cut by a scroll area that does not scroll sideways: a widget reaching past its right edge.
    for (const QScrollArea* area : root.findChildren<QScrollArea*>()) {
        if (!area->isVisibleTo(&root) || !area->widget() || area->horizontalScrollBar()->isVisible()) continue;
        const QWidget* viewport = area->viewport();
        for (const QWidget* w : area->widget()->findChildren<QWidget*>()) {
            if (!w->isVisibleTo(area->widget()) || w->findChild<QWidget*>() || w->width() <= 0) continue;
            // (Leaves only: a container may be wider than what it shows; and only those this
            // area shows, not those of a scroll area inside it.)
            const QWidget* up = w->parentWidget();
            while (up && !qobject_cast<const QScrollArea*>(up)) up = up->parentWidget();
            if (up != area) continue;
            const int right = w->mapTo(viewport, QPoint(w->width(), 0)).x();
            if (right > viewport->width() + 1)
                cut << QStringLiteral("%1 %2 in %3: reaches x %4 of %5").arg(QString::fromLatin1(w->metaObject()->className()), w->objectName(),
                                                                            area->objectName()).arg(right).arg(viewport->width());
        }
    }
    for (const QGroupBox* g : root.findChildren<QGroupBox*>()) {
        if (!g->isVisibleTo(&root) || g->title().isEmpty()) continue;
        QStyleOptionGroupBox option;
        option.initFrom(g);
        option.text = g->title();
        option.subControls = QStyle::SC_GroupBoxLabel;
        const QRect label = g->style()->subControlRect(QStyle::CC_GroupBox, &option, QStyle::SC_GroupBoxLabel, g);
        const int need = g->fontMetrics().horizontalAdvance(plain(g->title()));
        if (label.left() + need > g->width()) note(g, plain(g->title()), label.left() + need, g->width());
    }
    return cut;
}

// The studio's own parts (tests/support/test_studio.h), the path's left out on request.
struct Studio : test::TestStudio {
    studio::WindowDocuments documents(bool paths = true) {
        studio::WindowDocuments d = studio.documents();
        if (!paths) d.path = nullptr, d.player = nullptr, d.ink = nullptr;
        return d;
    }
    studio::WindowMachine machine() { return studio.machine(); }
};

}  // namespace

class TestWindowFit : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void noTextIsCutInAnyLanguage_data();
    void noTextIsCutInAnyLanguage();
    void scaleBarShowsTheWholeUnitsName();
    void languageSwitchKeepsThePlace();
    void restoredWindowIsOnScreen();
    void titleAndChooserNameARobotFile();
    void theViewKeepsHalfTheWidth_data();
    void theViewKeepsHalfTheWidth();
};

void TestWindowFit::initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QSettings().clear();
}

void TestWindowFit::noTextIsCutInAnyLanguage_data() {
    QTest::addColumn<QString>("language");
    QTest::addColumn<int>("pointSize");
    QTest::addColumn<bool>("paths");
    // The offscreen default font and the larger one many desktops use; with the Path dock
    // beside the machine panel (which widens the docks) and without it.
    for (const char* language : {"en", "es"}) {
        for (int pointSize : {0, 11}) {
            QTest::addRow("%s, %d pt", language, pointSize) << QString::fromLatin1(language) << pointSize << true;
            QTest::addRow("%s, %d pt, no path dock", language, pointSize) << QString::fromLatin1(language) << pointSize << false;
        }
    }
}

void TestWindowFit::noTextIsCutInAnyLanguage() {
    QFETCH(QString, language);
    QFETCH(int, pointSize);
    QFETCH(bool, paths);
    const QFont defaultFont = QApplication::font();
    if (pointSize > 0) {
        QFont larger = defaultFont;
        larger.setPointSize(pointSize);
        QApplication::setFont(larger);
    }
    QTranslator translator;
    if (language != QLatin1String("en")) {
        QVERIFY(translator.load(QStringLiteral(":/i18n/rrr_studio_%1.qm").arg(language)));
        QCoreApplication::installTranslator(&translator);
    }
    QStringList cut;
    {
        Studio s;
        MainWindow w(&s.model, language, s.documents(paths), s.machine());
        w.resize(1400, 900);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        // Disconnected, then connected (other texts: Disconnect, Set zero, E-stop, …), and
        // each of the tabbed docks in front in turn.
        auto* panel = w.findChild<MachinePanel*>();
        QVERIFY(panel);
        for (int step = 0; step < 2 + panel->backendBox()->count(); ++step) {
            // Each backend's settings, then the simulated machine connected.
            if (step < panel->backendBox()->count()) panel->backendBox()->setCurrentIndex(step);
            if (step == panel->backendBox()->count()) panel->backendBox()->setCurrentIndex(0);
            if (step == panel->backendBox()->count() + 1) {
                s.studio.session().machine()->connectMachine();
                QTest::qWait(50);
            }
            for (const char* front : {"machineDock", "pathDock"}) {
                auto* dock = w.findChild<QDockWidget*>(QLatin1String(front));
                if (!dock) continue;
                dock->raise();
                QApplication::processEvents();
                cut << cutTexts(w);
            }
        }
    }
    QCoreApplication::removeTranslator(&translator);
    QApplication::setFont(defaultFont);
    cut.removeDuplicates();
    QVERIFY2(cut.isEmpty(), qPrintable(cut.join(QLatin1Char('\n'))));
}

void TestWindowFit::scaleBarShowsTheWholeUnitsName() {
    QTranslator spanish;
    QVERIFY(spanish.load(QStringLiteral(":/i18n/rrr_studio_es.qm")));
    QCoreApplication::installTranslator(&spanish);
    RobotModel model;
    RobotScene scene(&model);
    scene.options().legend = false;
    scene.options().ghosts = false;
    const ViewTransform t = ViewTransform::fit(scene.robotBounds(), QRectF(0, 0, 900, 700), 24);
    QImage image(900, 700, QImage::Format_RGB32);
    {
        QPainter p(&image);
        scene.paint(p, t);
    }
    const QString text = QStringLiteral("%1 %2").arg(200).arg(QStringLiteral("unidades del programa"));
    QCoreApplication::removeTranslator(&spanish);
    // The label's ink in the bottom right corner (dark pixels, the grid and robot are lighter):
    // at least as wide as the units name alone.
    int left = image.width();
    for (int y = image.height() - 60; y < image.height() - 20; ++y)
        for (int x = image.width() / 2; x < image.width(); ++x)
            if (qGray(image.pixel(x, y)) < 80) left = std::min(left, x);
    QFont font;
    const int need = QFontMetrics(font).horizontalAdvance(QStringLiteral("unidades del programa"));
    QVERIFY2(image.width() - 14 - left >= need * 0.8,
             qPrintable(QStringLiteral("label ink from x %1, needs %2 px (%3)").arg(left).arg(need).arg(text)));
}

void TestWindowFit::languageSwitchKeepsThePlace() {
    Studio s;
    auto* first = new MainWindow(&s.model, QStringLiteral("en"), s.documents(), s.machine());
    const QRect area = QGuiApplication::primaryScreen()->availableGeometry();
    first->setGeometry(area.left() + 30, area.top() + 50, area.width() * 3 / 4, area.height() * 3 / 4);
    first->show();
    QVERIFY(QTest::qWaitForWindowExposed(first));
    const QRect placed = first->geometry();
    // What the program does on a switch: the old window's layout saved, a new one restored.
    for (const char* language : {"es", "en", "es"}) {
        QSettings settings;
        settings.setValue(QStringLiteral("window/geometry"), first->saveGeometry());
        settings.setValue(QStringLiteral("window/state"), first->saveState());
        auto* next = new MainWindow(&s.model, QLatin1String(language), s.documents(), s.machine());
        next->restoreLayout();
        rrr::studio::placeLike(*next, *first);
        delete first;
        next->show();
        QVERIFY(QTest::qWaitForWindowExposed(next));
        QCOMPARE(next->geometry(), placed);
        first = next;
    }
    delete first;
}

void TestWindowFit::restoredWindowIsOnScreen() {
    const QRect area = QGuiApplication::primaryScreen()->availableGeometry();
    {
        // Left on a taller screen, low down: most of it below this screen's bottom.
        MainWindow w(new RobotModel(qApp), QStringLiteral("en"));
        w.setGeometry(area.left() + 40, area.bottom() - 120, area.width() / 2, area.height() + 300);
        QSettings().setValue(QStringLiteral("window/geometry"), w.saveGeometry());
    }
    MainWindow w(new RobotModel(qApp), QStringLiteral("en"));
    w.restoreLayout();
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    const QRect bar(w.statusBar()->mapToGlobal(QPoint(0, 0)), w.statusBar()->size());
    QVERIFY2(area.contains(bar), qPrintable(QStringLiteral("status bar at y %1..%2, screen %3..%4")
                                                .arg(bar.top()).arg(bar.bottom()).arg(area.top()).arg(area.bottom())));
    QVERIFY(area.contains(w.geometry()));
}

void TestWindowFit::titleAndChooserNameARobotFile() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString file = dir.filePath(QStringLiteral("wide.json"));
    QFile f(file);
    QVERIFY(f.open(QIODevice::WriteOnly));
    const Robot thesis = Robot::thesis();
    const std::string json = robotToJson(Robot("wide base", "mm", {Vec2(0, 0), Vec2(900, 1558.85), Vec2(-900, 1558.85)},
                                               {700, 700, 700}, {900, 900, 900},
                                               {thesis.platform(0), thesis.platform(1), thesis.platform(2)}));
    QVERIFY(f.write(json.data(), qint64(json.size())) == qint64(json.size()));
    f.close();
    RobotModel model;
    MainWindow w(&model, QStringLiteral("en"));
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.windowTitle().contains(QStringLiteral("thesis")));
    QVERIFY(!w.loadRobot(file));
    QVERIFY2(w.windowTitle().contains(QStringLiteral("wide base")), qPrintable(w.windowTitle()));
    auto* chooser = w.findChild<QComboBox*>(QStringLiteral("robotChooser"));
    QVERIFY(chooser);
    QVERIFY(chooser->currentText().contains(QStringLiteral("wide base")));
    QVERIFY(chooser->currentText().contains(QStringLiteral("wide.json")));
    QTRY_VERIFY(chooser->width() >= chooser->sizeHint().width());
}

void TestWindowFit::theViewKeepsHalfTheWidth_data() {
    QTest::addColumn<QSize>("size");
    QTest::addColumn<QString>("language");
    for (const char* language : {"en", "es"}) {
        QTest::addRow("1024x700 %s", language) << QSize(1024, 700) << QString::fromLatin1(language);
        QTest::addRow("1600x1000 %s", language) << QSize(1600, 1000) << QString::fromLatin1(language);
    }
}

void TestWindowFit::theViewKeepsHalfTheWidth() {
    QFETCH(QSize, size);
    QFETCH(QString, language);
    QTranslator translator;
    if (language != QLatin1String("en")) {
        QVERIFY(translator.load(QStringLiteral(":/i18n/rrr_studio_%1.qm").arg(language)));
        QCoreApplication::installTranslator(&translator);
    }
    const auto removeTranslator = qScopeGuard([&translator] { QCoreApplication::removeTranslator(&translator); });
    Studio s;
    MainWindow w(&s.model, language, s.documents(), s.machine());
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.resize(size);
    QTRY_COMPARE(w.size(), size);
    // The docks give way (after the layout has placed them for the new size).
    const auto docks = [&w] {
        QStringList out;
        for (const QDockWidget* d : w.findChildren<QDockWidget*>())
            if (d->isVisible()) out << QStringLiteral("%1 %2 (min %3)").arg(d->objectName()).arg(d->width()).arg(d->minimumSizeHint().width());
        return out.join(QStringLiteral(", "));
    };
    QTRY_VERIFY2(w.view()->width() >= size.width() / 2,
                 qPrintable(QStringLiteral("view %1 px of %2; %3").arg(w.view()->width()).arg(size.width()).arg(docks())));
    QVERIFY2(w.view()->height() >= size.height() / 3, qPrintable(QStringLiteral("view %1 px high").arg(w.view()->height())));
    // Nothing is cut: a narrowed dock scrolls instead.
    const QStringList cut = cutTexts(w);
    QVERIFY2(cut.isEmpty(), qPrintable(cut.join(QLatin1Char('\n'))));
    // The picture, for a look (RRR_SCREENSHOT_DIR), and its size read back.
    const QImage shot = w.grab().toImage();
    QCOMPARE(shot.size() / shot.devicePixelRatio(), size);
    if (const QByteArray dir = qgetenv("RRR_SCREENSHOT_DIR"); !dir.isEmpty())
        QVERIFY(shot.save(QStringLiteral("%1/window_%2x%3_%4.png").arg(QString::fromLocal8Bit(dir)).arg(size.width()).arg(size.height()).arg(language)));
}

QTEST_MAIN(TestWindowFit)
#include "test_window_fit.moc"

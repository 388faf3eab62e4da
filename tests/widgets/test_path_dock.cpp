// The Path dock, the timeline bar and the plots, driven as a user would (clicks, choices),
// checked against the path model they lay out, and the path drawn in the view.

#include "path_panel.h"
#include "path_plots.h"
#include "path_timeline.h"
#include "robot_view.h"

#include <QChart>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QLineSeries>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>
#include <QValueAxis>

#include <cmath>

using namespace rrr;

class TestPathDock : public QObject {
    Q_OBJECT
private slots:
    void init();
    void cleanup();
    void createCircle();
    void shapeRowsFollowTheKind();
    void waypointTable();
    void waypointDragMovesThePath();
    void importGcodeFromTempDir();
    void importBadFileShowsLineAndColumn();
    void modeAndTimingSwitch();
    void failingPathIsDrawnInRed();
    void csvExportReadsBack();
    void timelinePlaysPausesAndScrubs();
    void timelineSpeedAndLoop();
    void plotsHaveTheirSeries();
    void plotCursorFollowsTheTimeline();
    void decimationKeepsPeaks();

private:
    void click(const char* name);

    RobotModel* m_robot = nullptr;
    PathModel* m_path = nullptr;
    PathPlayer* m_player = nullptr;
    QWidget* m_window = nullptr;
    PathPanel* m_panel = nullptr;
    PathTimeline* m_timeline = nullptr;
    PathPlots* m_plots = nullptr;
};

void TestPathDock::init() {
    m_robot = new RobotModel;
    m_path = new PathModel(m_robot);
    m_player = new PathPlayer(m_path);
    m_window = new QWidget;
    m_panel = new PathPanel(m_path, m_window);
    m_timeline = new PathTimeline(m_player, m_path, m_window);
    m_timeline->setGeometry(0, 1000, 900, 40);
    m_plots = new PathPlots(m_path, m_player, m_window);
    m_plots->setGeometry(400, 0, 800, 400);
    m_panel->setGeometry(0, 0, 380, 1000);
    m_window->resize(1200, 1100);
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window));
}

void TestPathDock::cleanup() {
    delete m_window;
    delete m_player;
    delete m_path;
    delete m_robot;
}

void TestPathDock::click(const char* name) {
    auto* button = m_panel->findChild<QPushButton*>(QLatin1String(name));
    QVERIFY2(button, name);
    QTest::mouseClick(button, Qt::LeftButton);
}

void TestPathDock::createCircle() {
    QCOMPARE(m_path->state(), PathState::Empty);
    QVERIFY(!m_timeline->playButton()->isEnabled());
    m_panel->shapeBox()->setCurrentIndex(static_cast<int>(PathShape::Kind::Circle));
    auto* radius = m_panel->findChild<QDoubleSpinBox*>(QStringLiteral("radius"));
    radius->setValue(120.0);
    click("createShape");
    QCOMPARE(m_path->state(), PathState::Ok);
    QCOMPARE(m_path->shape().kind, PathShape::Kind::Circle);
    QCOMPARE(m_path->shape().radius, 120.0);
    QVERIFY(std::abs(m_path->path()->length() - 2 * kPi * 120.0) < 1e-6);
    auto* duration = m_panel->findChild<QLabel*>(QStringLiteral("pathDuration"));
    QCOMPARE(duration->text(), QStringLiteral("%1 s").arg(QString::number(m_path->duration(), 'f', 3)));
    auto* samples = m_panel->findChild<QLabel*>(QStringLiteral("pathSamples"));
    QVERIFY(samples->text().startsWith(QString::number(m_path->samples().size()) + QStringLiteral(" at 1000 Hz")));
    QVERIFY(m_panel->statusLabel()->text().contains(QStringLiteral("can follow this path")));
    QVERIFY(m_timeline->playButton()->isEnabled());
    QCOMPARE(m_timeline->slider()->maximum(), static_cast<int>(std::lround(m_path->duration() * 1000.0)));
}

void TestPathDock::shapeRowsFollowTheKind() {
    auto* sides = m_panel->findChild<QWidget*>(QStringLiteral("sides"));
    auto* width = m_panel->findChild<QWidget*>(QStringLiteral("width"));
    auto* fromX = m_panel->findChild<QWidget*>(QStringLiteral("fromX"));
    m_panel->shapeBox()->setCurrentIndex(static_cast<int>(PathShape::Kind::Polygon));
    QVERIFY(sides->isVisible());
    QVERIFY(!width->isVisible());
    m_panel->shapeBox()->setCurrentIndex(static_cast<int>(PathShape::Kind::Rectangle));
    QVERIFY(width->isVisible());
    QVERIFY(!sides->isVisible());
    m_panel->shapeBox()->setCurrentIndex(static_cast<int>(PathShape::Kind::Line));
    QVERIFY(fromX->isVisible());
    // φ interpolated along a polygon.
    m_panel->shapeBox()->setCurrentIndex(static_cast<int>(PathShape::Kind::Polygon));
    m_panel->findChild<QCheckBox*>(QStringLiteral("interpolatePhi"))->setChecked(true);
    m_panel->findChild<QDoubleSpinBox*>(QStringLiteral("phiEnd"))->setValue(140.0);
    click("createShape");
    QCOMPARE(m_path->path()->segments().size(), std::size_t(6));
    QVERIFY(std::abs(m_path->path()->endPose().phi - degToRad(140.0)) < 1e-12);
}

void TestPathDock::waypointTable() {
    m_panel->sourceBox()->setCurrentIndex(1);
    QTableWidget* table = m_panel->waypointTable();
    QVERIFY(table->isVisible());
    click("addWaypoint");
    click("addWaypoint");
    click("addWaypoint");
    QCOMPARE(table->rowCount(), 3);
    table->setCurrentCell(2, 0);
    click("removeWaypoint");
    QCOMPARE(table->rowCount(), 2);
    table->item(1, 1)->setText(QStringLiteral("1100"));
    click("useWaypoints");
    QCOMPARE(m_path->sourceKind(), PathSourceKind::Waypoints);
    QCOMPARE(m_path->waypoints().size(), std::size_t(2));
    QCOMPARE(m_path->waypoints()[1].y, 1100.0);
    QCOMPARE(m_path->state(), PathState::Ok);
    table->item(0, 0)->setText(QStringLiteral("abc"));
    click("useWaypoints");
    QCOMPARE(m_panel->messageLabel()->text(), QStringLiteral("Waypoint row 1, column 1: not a number."));
}

void TestPathDock::waypointDragMovesThePath() {
    m_panel->sourceBox()->setCurrentIndex(1);
    QTableWidget* table = m_panel->waypointTable();
    for (int k = 0; k < 3; ++k) click("addWaypoint");
    const double rows[3][2] = {{-100.0, 1000.0}, {0.0, 1060.0}, {100.0, 1000.0}};
    for (int r = 0; r < 3; ++r) {
        table->item(r, 0)->setText(QString::number(rows[r][0]));
        table->item(r, 1)->setText(QString::number(rows[r][1]));
    }
    click("useWaypoints");
    QVERIFY2(m_path->state() == PathState::Ok, qPrintable(m_path->error() + m_path->failureText()));
    const double lengthBefore = m_path->path()->length();
    const double durationBefore = m_path->duration();
    const double phi = m_path->waypoints()[1].phi;
    const Pose pose = m_robot->pose();

    RobotView view(m_robot);
    view.setPathModel(m_path);
    view.resize(800, 600);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.fitToRobot();
    const QPoint from = view.transform().toScreen(Vec2(0.0, 1060.0)).toPoint();
    QCOMPARE(view.scene().waypointAt(from, view.transform()), 1);
    const QPoint to = from + QPoint(30, -40);
    QSignalSpy changed(m_path, &PathModel::changed);
    QTest::mousePress(&view, Qt::LeftButton, {}, from);
    for (int k = 1; k <= 6; ++k) QTest::mouseMove(&view, from + (to - from) * k / 6);
    // The waypoint and the table follow the mouse at once; the path at most every interval.
    const Vec2 target = view.transform().toWorld(to) + (Vec2(0.0, 1060.0) - view.transform().toWorld(from));
    QVERIFY(std::abs(m_path->waypoints()[1].x - target.x()) < 1e-6);
    QCOMPARE(table->item(1, 0)->text(), QString::number(m_path->waypoints()[1].x, 'f', 2));
    QCOMPARE(table->item(1, 1)->text(), QString::number(m_path->waypoints()[1].y, 'f', 2));
    QTest::mouseRelease(&view, Qt::LeftButton, {}, to);
    QVERIFY(!m_path->editPending());
    QVERIFY(changed.count() >= 1);
    const Pose& moved = m_path->waypoints()[1];
    QVERIFY2(std::abs(moved.x - target.x()) < 1e-6 && std::abs(moved.y - target.y()) < 1e-6,
             qPrintable(QStringLiteral("%1, %2").arg(moved.x).arg(moved.y)));
    QVERIFY(moved.x > 0.0 && moved.y > 1060.0);
    QCOMPARE(moved.phi, phi);
    // Re-timed and re-checked: the path passes through the moved waypoint.
    QVERIFY2(m_path->state() == PathState::Ok, qPrintable(m_path->error() + m_path->failureText()));
    QVERIFY(m_path->path()->length() > lengthBefore);
    QVERIFY(m_path->duration() != durationBefore);
    const Pose corner = m_path->path()->at(m_path->path()->segments()[0].length).pose;
    QVERIFY(std::abs(corner.x - moved.x) < 1e-9 && std::abs(corner.y - moved.y) < 1e-9);
    QVERIFY(std::abs(m_path->samples().back().pose.x - 100.0) < 1e-9);
    QCOMPARE(table->item(1, 0)->text(), QString::number(moved.x, 'f', 2));
    QCOMPARE(table->item(1, 1)->text(), QString::number(moved.y, 'f', 2));
    // The robot itself did not move: the drag took the waypoint, not P.
    QCOMPARE(m_robot->pose().x, pose.x);
    QCOMPARE(m_robot->pose().y, pose.y);

    // Outside a drag a move waits for the interval, then the path follows.
    changed.clear();
    QVERIFY(m_path->moveWaypoint(2, 120.0, 1000.0));
    QVERIFY(m_path->editPending());
    QVERIFY(std::abs(m_path->samples().back().pose.x - 100.0) < 1e-9);
    QTRY_VERIFY_WITH_TIMEOUT(!m_path->editPending(), 1000);
    QCOMPARE(changed.count(), 1);
    QVERIFY(std::abs(m_path->samples().back().pose.x - 120.0) < 1e-9);
    // Refused: not a waypoint, not a number, not a path of waypoints.
    QVERIFY(!m_path->moveWaypoint(3, 0.0, 1000.0));
    QVERIFY(!m_path->moveWaypoint(0, std::nan(""), 1000.0));
    m_panel->sourceBox()->setCurrentIndex(0);
    click("createShape");
    QCOMPARE(m_path->sourceKind(), PathSourceKind::Shape);
    QVERIFY(!m_path->moveWaypoint(0, 0.0, 1000.0));
    QCOMPARE(view.scene().waypointAt(from, view.transform()), -1);
}

void TestPathDock::importGcodeFromTempDir() {
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("pen.ngc"));
    QFile f(file);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("(a square and an arc)\nG0 X0 Y1000 A150\nG1 X100 F900\nG1 Y1100\nG3 X0 Y1100 I-50 J0\nM30\n");
    f.close();
    m_panel->importFile(file);
    QCOMPARE(m_panel->sourceBox()->currentIndex(), 2);
    QCOMPARE(m_path->sourceKind(), PathSourceKind::File);
    QVERIFY2(m_path->state() == PathState::Ok, qPrintable(m_path->error() + m_path->failureText()));
    QCOMPARE(m_path->path()->segments().size(), std::size_t(3));
    QCOMPARE(m_path->path()->segments()[2].kind, SegmentKind::Arc);
    QCOMPARE(m_panel->findChild<QLabel*>(QStringLiteral("fileName"))->text(), QStringLiteral("pen.ngc"));
    QVERIFY(!m_panel->messageLabel()->isVisible());
}

void TestPathDock::importBadFileShowsLineAndColumn() {
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("bad.gcode"));
    QFile f(file);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("G0 X0 Y1000\nG1 X10\nG5 X3\n");
    f.close();
    m_panel->importFile(file);
    QCOMPARE(m_path->state(), PathState::Invalid);
    QVERIFY(m_panel->messageLabel()->isVisible());
    QVERIFY2(m_panel->messageLabel()->text().contains(QStringLiteral("line 3, column 1")),
             qPrintable(m_panel->messageLabel()->text()));
    QVERIFY(!m_timeline->playButton()->isEnabled());
}

void TestPathDock::modeAndTimingSwitch() {
    m_panel->shapeBox()->setCurrentIndex(static_cast<int>(PathShape::Kind::Line));
    click("createShape");
    QCOMPARE(m_path->state(), PathState::Ok);
    QVERIFY(m_panel->modeBox()->currentText().startsWith(QStringLiteral("Robot's present mode (+++)")));
    // Another working mode, chosen in the box.
    const int other = WorkingMode::parse("+-+")->index() + 1;
    m_panel->modeBox()->setCurrentIndex(other);
    emit m_panel->modeBox()->activated(other);
    QCOMPARE(m_path->chosenMode(), WorkingMode::parse("+-+"));
    QCOMPARE(m_path->path()->mode(), *WorkingMode::parse("+-+"));
    // With chain 2's elbow the other way the platform starts near a type II singularity.
    QCOMPARE(m_path->state(), PathState::Fails);
    QVERIFY2(m_panel->statusLabel()->text().startsWith(QStringLiteral("Fails at 0.00 program units along the path")),
             qPrintable(m_panel->statusLabel()->text()));
    QVERIFY(m_panel->statusLabel()->text().contains(QStringLiteral("type II singularity")));
    m_panel->modeBox()->setCurrentIndex(0);
    emit m_panel->modeBox()->activated(0);
    QCOMPARE(m_path->chosenMode(), std::nullopt);
    // Constant feed without a feed is refused in words; with one it takes length / feed.
    m_panel->timingBox()->setCurrentIndex(1);
    emit m_panel->timingBox()->activated(1);
    QCOMPARE(m_path->timing(), PathTimingKind::Feed);
    QCOMPARE(m_path->state(), PathState::Invalid);
    QVERIFY(m_panel->messageLabel()->text().contains(QStringLiteral("no feed")));
    m_panel->feedSpin()->setValue(600.0);
    QCOMPARE(m_path->feed(), std::optional<double>(600.0));
    QCOMPARE(m_path->state(), PathState::Ok);
    QVERIFY(std::abs(m_path->duration() - 30.0) < 1e-9);
    // Tighter crank limits slow the optimal timing down.
    m_panel->timingBox()->setCurrentIndex(0);
    emit m_panel->timingBox()->activated(0);
    m_panel->feedSpin()->setValue(0.0);
    const double fast = m_path->duration();
    m_panel->findChild<QDoubleSpinBox*>(QStringLiteral("maxSpeed"))->setValue(10.0);
    QCOMPARE(m_path->rateLimits().speed[2], degToRad(10.0));
    QVERIFY(m_path->duration() > fast);
}

void TestPathDock::failingPathIsDrawnInRed() {
    RobotView view(m_robot);
    view.setPathModel(m_path);
    view.resize(800, 600);
    view.scene().options().legend = false;
    view.scene().options().ghosts = false;
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    PathShape big;
    big.radius = 900.0;
    m_path->setShape(big);
    QCOMPARE(m_path->state(), PathState::Fails);
    QVERIFY(m_panel->statusLabel()->text().startsWith(QStringLiteral("Fails at")));
    view.fitToRobot();
    const QImage image = view.grab().toImage();
    // Some pixel on a failing stretch is the failure red.
    int red = 0;
    for (const auto& stretch : m_path->failingOutlines()) {
        for (const Vec2& q : stretch) {
            const QPoint at = view.transform().toScreen(q).toPoint();
            if (!image.rect().contains(at)) continue;
            const QColor c = image.pixelColor(at);
            red += c.red() > 180 && c.green() < 90 && c.blue() < 90;
        }
    }
    QVERIFY(red > 10);
    // Without the path layer it is gone.
    view.setShowPath(false);
    const QImage without = view.grab().toImage();
    QVERIFY(without != image);
}

void TestPathDock::csvExportReadsBack() {
    QSignalSpy exported(m_panel, &PathPanel::exported);
    QVERIFY(m_panel->exportCsv(QStringLiteral("/nonexistent/x.csv")).has_value());  // nothing to export yet
    click("createShape");
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("circle.csv"));
    QCOMPARE(m_panel->exportCsv(file), std::nullopt);
    QCOMPARE(exported.count(), 1);
    QCOMPARE(exported[0][1].toInt(), static_cast<int>(m_path->samples().size()));
    QFile f(file);
    QVERIFY(f.open(QIODevice::ReadOnly));
    int lines = 0;
    while (!f.atEnd()) lines += !f.readLine().trimmed().isEmpty();
    QCOMPARE(lines, static_cast<int>(m_path->samples().size()) + 1);
}

void TestPathDock::timelinePlaysPausesAndScrubs() {
    click("createShape");
    m_timeline->speedBox()->setCurrentIndex(m_timeline->speedBox()->findText(QStringLiteral("×2")));
    QCOMPARE(m_player->speed(), 2.0);
    QTest::mouseClick(m_timeline->playButton(), Qt::LeftButton);
    QCOMPARE(m_player->phase(), PathPlayer::Phase::Playing);
    QTRY_VERIFY_WITH_TIMEOUT(m_timeline->slider()->value() > 100, 10000);
    QTest::mouseClick(m_timeline->playButton(), Qt::LeftButton);
    QCOMPARE(m_player->phase(), PathPlayer::Phase::Paused);
    const int held = m_timeline->slider()->value();
    QCOMPARE(held, static_cast<int>(std::lround(m_player->time() * 1000.0)));
    QVERIFY(m_timeline->timeLabel()->text().startsWith(QString::number(m_player->time(), 'f', 3)));
    // Scrub: the robot shows the sample at the slider's time.
    m_timeline->slider()->setValue(1500);
    QCOMPARE(m_player->time(), 1.5);
    const TrajectorySample& s = m_path->samples()[m_path->sampleAt(1.5)];
    QVERIFY(std::abs(m_robot->pose().x - s.pose.x) < 1e-9 && std::abs(m_robot->pose().y - s.pose.y) < 1e-9);
    QTest::mouseClick(m_timeline->stepButton(), Qt::LeftButton);
    QVERIFY(std::abs(m_player->time() - (1.5 + PathPlayer::kStep_s)) < 1e-12);
    QTest::mouseClick(m_timeline->stopButton(), Qt::LeftButton);
    QCOMPARE(m_player->time(), 0.0);
    QCOMPARE(m_timeline->slider()->value(), 0);
}

void TestPathDock::timelineSpeedAndLoop() {
    click("createShape");
    QCOMPARE(m_timeline->speedBox()->count(), static_cast<int>(PathTimeline::kSpeeds.size()));
    QCOMPARE(m_timeline->speedBox()->itemData(0).toDouble(), 0.1);
    QCOMPARE(m_timeline->speedBox()->itemData(m_timeline->speedBox()->count() - 1).toDouble(), 10.0);
    m_timeline->loopCheck()->setChecked(true);
    QVERIFY(m_player->loop());
    m_timeline->speedBox()->setCurrentIndex(m_timeline->speedBox()->count() - 1);
    QCOMPARE(m_player->speed(), 10.0);
    m_player->seek(m_path->duration() - 0.2);
    bool wrapped = false;
    connect(m_player, &PathPlayer::timeChanged, this, [&](double t) { wrapped = wrapped || t < 1.0; });
    QTest::mouseClick(m_timeline->playButton(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(wrapped, 10000);
    QCOMPARE(m_player->phase(), PathPlayer::Phase::Playing);
    m_player->pause();
}

void TestPathDock::plotsHaveTheirSeries() {
    // Without a trajectory the charts say so.
    QVERIFY(!m_plots->chart(PathPlots::Angles)->title().isEmpty());
    click("createShape");
    QVERIFY(m_plots->chart(PathPlots::Angles)->title().isEmpty());
    const std::size_t n = m_path->samples().size();
    QVERIFY(n > static_cast<std::size_t>(PathPlots::kMaxPoints));  // decimation is exercised
    for (const auto plot : {PathPlots::Angles, PathPlots::Rates, PathPlots::Accelerations}) {
        for (int k = 1; k <= 6; ++k) {
            QLineSeries* s = m_plots->series(plot, QStringLiteral("θ%1").arg(k));
            QVERIFY2(s, qPrintable(QStringLiteral("plot %1 θ%2").arg(plot).arg(k)));
            QVERIFY(s->count() <= PathPlots::kMaxPoints);
            QVERIFY(s->count() >= PathPlots::kMaxPoints - 2);
            QCOMPARE(s->at(0).x(), 0.0);
            QCOMPARE(s->at(s->count() - 1).x(), m_path->duration());
        }
    }
    const QLineSeries* theta1 = m_plots->series(PathPlots::Angles, QStringLiteral("θ1"));
    QVERIFY(std::abs(theta1->at(0).y() - radToDeg(m_path->samples().front().angles.crank[0])) < 1e-9);
    // The limits as horizontal lines.
    const QLineSeries* speed = m_plots->series(PathPlots::Rates, QStringLiteral("+speed limit"));
    QVERIFY(speed && speed->count() == 2);
    QVERIFY(std::abs(speed->at(0).y() - 30.0) < 1e-9);
    QVERIFY(std::abs(m_plots->series(PathPlots::Rates, QStringLiteral("−speed limit"))->at(1).y() + 30.0) < 1e-9);
    QVERIFY(std::abs(m_plots->series(PathPlots::Accelerations, QStringLiteral("+acceleration limit"))->at(0).y() - 90.0) <
            1e-9);
    const QLineSeries* threshold = m_plots->series(PathPlots::Closeness, QStringLiteral("threshold 0.02"));
    QVERIFY(threshold && std::abs(threshold->at(0).y() - 0.02) < 1e-12);
    QVERIFY(m_plots->series(PathPlots::Closeness, QStringLiteral("type I")));
    QVERIFY(m_plots->series(PathPlots::Closeness, QStringLiteral("type II")));
    // The limits are inside the rate axis, so they are seen.
    const auto* y = qobject_cast<QValueAxis*>(m_plots->chart(PathPlots::Rates)->axes(Qt::Vertical).value(0));
    QVERIFY(y->min() <= -30.0 && y->max() >= 30.0);
}

void TestPathDock::plotCursorFollowsTheTimeline() {
    click("createShape");
    m_player->seek(1.25);
    QCOMPARE(m_plots->cursorTime(), 1.25);
    for (int p = 0; p < PathPlots::PlotCount; ++p) {
        const QLineSeries* cursor = m_plots->series(static_cast<PathPlots::Plot>(p), QStringLiteral("cursor"));
        QVERIFY(cursor && cursor->count() == 2);
        QCOMPARE(cursor->at(0).x(), 1.25);
        QCOMPARE(cursor->at(1).x(), 1.25);
        QVERIFY(cursor->at(0).y() < cursor->at(1).y());
    }
    m_player->play();
    QTRY_VERIFY_WITH_TIMEOUT(m_plots->cursorTime() > 1.35, 10000);
    m_player->pause();
    QCOMPARE(m_plots->series(PathPlots::Rates, QStringLiteral("cursor"))->at(0).x(), m_player->time());
}

void TestPathDock::decimationKeepsPeaks() {
    std::vector<TrajectorySample> samples(100000);
    for (std::size_t k = 0; k < samples.size(); ++k) {
        samples[k].t = k * 1e-3;
        samples[k].s = k == 54321 ? 7.0 : std::sin(k * 1e-3);  // one spike
    }
    const auto points = decimateSeries(samples, [](const TrajectorySample& s) { return s.s; }, 2000);
    QVERIFY(points.size() <= 2000);
    QCOMPARE(points.front().x(), 0.0);
    QCOMPARE(points.back().x(), samples.back().t);
    bool spike = false;
    for (int i = 1; i < points.size(); ++i) {
        QVERIFY(points[i].x() > points[i - 1].x());
        spike = spike || points[i].y() == 7.0;
    }
    QVERIFY(spike);
    QCOMPARE(decimateSeries(std::vector<TrajectorySample>(10), [](const TrajectorySample&) { return 1.0; }, 2000).size(),
             10);
}

QTEST_MAIN(TestPathDock)
#include "test_path_dock.moc"

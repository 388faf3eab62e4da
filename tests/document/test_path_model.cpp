// The path model and its timeline without any widget: shapes to timed trajectories, file
// errors, recomputation on a robot change, playback on the robot model, CSV export.

#include "io/robot_file.h"
#include "kinematics/tool_point.h"
#include "path_csv.h"
#include "path_model.h"
#include "path_player.h"

#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace rrr;

namespace {

bool samePose(const Pose& a, const Pose& b) {
    return std::abs(a.x - b.x) < 1e-9 && std::abs(a.y - b.y) < 1e-9 && std::abs(wrapPi(a.phi - b.phi)) < 1e-12;
}

bool samplePoseNear(const Pose& a, const Pose& b) {
    return std::abs(a.x - b.x) < 1e-6 && std::abs(a.y - b.y) < 1e-6 && std::abs(wrapPi(a.phi - b.phi)) < 1e-9;
}

void writeFile(const QString& file, const QByteArray& text) {
    QFile f(file);
    QVERIFY(f.open(QIODevice::WriteOnly));
    QCOMPARE(f.write(text), text.size());
}

}  // namespace

class TestPathModel : public QObject {
    Q_OBJECT
private slots:
    void init();
    void cleanup();
    void startsEmptyWithMotorDefaults();
    void circleGivesTimedTrajectory();
    void everyShapeKind();
    void badShapeIsExplained();
    void unreachableShapeFailsWithStretches();
    void waypoints();
    void gcodeFileWithLine();
    void badFileNamesLineAndColumn();
    void feedTimingNeedsFeed();
    void modeChoice();
    void robotChangeRecomputes();
    void playAdvancesMonotonically();
    void pauseHolds();
    void seekShowsTheSample();
    void stepMovesOneFrame();
    void endStopsWithoutLoop();
    void loopWraps();
    void speedIsClamped();
    void csvExportReadsBack();
    void svgDrawingFittedWithItsWarnings();

private:
    RobotModel* m_robot = nullptr;
    PathModel* m_path = nullptr;
};

void TestPathModel::init() {
    m_robot = new RobotModel;
    m_path = new PathModel(m_robot);
}

void TestPathModel::cleanup() {
    delete m_path;
    delete m_robot;
}

void TestPathModel::startsEmptyWithMotorDefaults() {
    QCOMPARE(m_path->state(), PathState::Empty);
    QVERIFY(!m_path->hasTrajectory());
    QCOMPARE(m_path->duration(), 0.0);
    for (int i = 0; i < 3; ++i) {
        QCOMPARE(m_path->rateLimits().speed[i], degToRad(30.0));
        QCOMPARE(m_path->rateLimits().accel[i], degToRad(90.0));
        QCOMPARE(m_path->crankLimits().min[i], degToRad(-360.0));
        QCOMPARE(m_path->crankLimits().max[i], degToRad(720.0));
    }
    QCOMPARE(m_path->timing(), PathTimingKind::Optimal);
}

void TestPathModel::circleGivesTimedTrajectory() {
    QSignalSpy changed(m_path, &PathModel::changed);
    PathShape circle;  // r = 150 around (0, 1000) at φ = 150°
    m_path->setShape(circle);
    QCOMPARE(changed.count(), 1);
    QVERIFY2(m_path->state() == PathState::Ok, qPrintable(m_path->error() + m_path->failureText()));
    QVERIFY(m_path->path());
    QVERIFY(std::abs(m_path->path()->length() - 2 * kPi * 150.0) < 1e-6);
    const auto& samples = m_path->samples();
    QVERIFY(samples.size() > 100);
    QCOMPARE(m_path->usedRate(), 1000.0);
    // 1 kHz: one sample per millisecond and the last at the end.
    QVERIFY(std::abs(samples.size() - (std::floor(m_path->duration() * 1000.0) + 1)) <= 1.0);
    QVERIFY(samplePoseNear(samples.front().pose, Pose{150.0, 1000.0, degToRad(150.0)}));
    QVERIFY(samplePoseNear(samples.back().pose, Pose{150.0, 1000.0, degToRad(150.0)}));
    double worst = 0.0;
    for (std::size_t k = 1; k < samples.size(); ++k) {
        QVERIFY(samples[k].t > samples[k - 1].t);
        for (int j = 0; j < 3; ++j) worst = std::max(worst, std::abs(samples[k].rates.crank[j]) / degToRad(30.0));
    }
    QVERIFY(worst <= 1.0 + 1e-6);
    QVERIFY(worst > 0.9);  // time-optimal: some crank runs at its limit
    QVERIFY(m_path->check() && m_path->check()->ok);
    QVERIFY(m_path->failureText().isEmpty());
    QVERIFY(m_path->outline().size() > 100);
    QVERIFY(m_path->failingOutlines().empty());
}

void TestPathModel::everyShapeKind() {
    for (const PathShape::Kind kind : {PathShape::Kind::Line, PathShape::Kind::Arc, PathShape::Kind::Circle,
                                       PathShape::Kind::Rectangle, PathShape::Kind::Polygon}) {
        PathShape s;
        s.kind = kind;
        s.phi1 = degToRad(160.0);  // φ interpolated along the shape
        m_path->setShape(s);
        QVERIFY2(m_path->state() == PathState::Ok, qPrintable(m_path->error() + m_path->failureText()));
        QVERIFY(std::abs(m_path->samples().front().pose.phi - degToRad(150.0)) < 1e-9);
        QVERIFY(std::abs(m_path->samples().back().pose.phi - degToRad(160.0)) < 1e-9);
    }
    PathShape polygon;
    polygon.kind = PathShape::Kind::Polygon;
    polygon.sides = 5;
    m_path->setShape(polygon);
    QCOMPARE(m_path->path()->segments().size(), std::size_t(5));
}

void TestPathModel::badShapeIsExplained() {
    PathShape s;
    s.radius = 0.0;
    m_path->setShape(s);
    QCOMPARE(m_path->state(), PathState::Invalid);
    QCOMPARE(m_path->error(), QStringLiteral("The radius must be above 0."));
    s.kind = PathShape::Kind::Polygon;
    s.radius = 100.0;
    s.sides = 2;
    m_path->setShape(s);
    QCOMPARE(m_path->error(), QStringLiteral("A polygon needs at least 3 sides."));
    s.kind = PathShape::Kind::Circle;
    s.centre.x() = std::nan("");
    m_path->setShape(s);
    QCOMPARE(m_path->error(), QStringLiteral("A value of the shape is not a number."));
    QVERIFY(!m_path->hasTrajectory());
}

void TestPathModel::unreachableShapeFailsWithStretches() {
    PathShape s;
    s.radius = 900.0;  // far beyond the chains' reach on one side
    m_path->setShape(s);
    QCOMPARE(m_path->state(), PathState::Fails);
    QVERIFY(m_path->path());
    QVERIFY(!m_path->hasTrajectory());
    QVERIFY(m_path->check() && !m_path->check()->ok);
    QVERIFY(!m_path->failingOutlines().empty());
    const QString text = m_path->failureText();
    QVERIFY2(text.startsWith(QStringLiteral("Fails at ")), qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral("along the path (segment 1)")), qPrintable(text));
    QVERIFY(m_path->outline().size() > 100);  // still drawn
}

void TestPathModel::waypoints() {
    m_path->setWaypoints({Pose{0, 1000, degToRad(150)}, Pose{100, 1000, degToRad(150)}, Pose{100, 1100, degToRad(140)}});
    QVERIFY2(m_path->state() == PathState::Ok, qPrintable(m_path->error() + m_path->failureText()));
    QCOMPARE(m_path->path()->segments().size(), std::size_t(2));
    QVERIFY(samePose(m_path->samples().back().pose, Pose{100, 1100, degToRad(140)}));
    m_path->setWaypoints({Pose{0, 1000, 0}});
    QCOMPARE(m_path->state(), PathState::Invalid);
    QCOMPARE(m_path->error(), QStringLiteral("The waypoints need at least two different points."));
}

void TestPathModel::gcodeFileWithLine() {
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("square.gcode"));
    writeFile(file, "G0 X0 Y1000 A150\nG1 X100 F600\nG1 Y1100\nG1 X0\nG1 Y1000\nM2\n");
    m_path->setFile(file);
    QVERIFY2(m_path->state() == PathState::Ok, qPrintable(m_path->error() + m_path->failureText()));
    QCOMPARE(m_path->path()->segments().size(), std::size_t(4));
    QCOMPARE(m_path->path()->segments()[1].sourceLine, 3);
    // F600 caps the path speed at 10 units/s: 400 units take at least 40 s.
    QVERIFY(m_path->duration() >= 40.0);
}

void TestPathModel::badFileNamesLineAndColumn() {
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("bad.nc"));
    writeFile(file, "G0 X0 Y1000 A150\nG1 X10 Q5\n");
    m_path->setFile(file);
    QCOMPARE(m_path->state(), PathState::Invalid);
    QVERIFY(!m_path->path());
    QVERIFY2(m_path->error().contains(QStringLiteral("line 2, column 8")), qPrintable(m_path->error()));
    QVERIFY(m_path->error().contains(file));
    const QString csv = dir.filePath(QStringLiteral("bad.csv"));
    writeFile(csv, "x,y,phi\n0,1000,150\n10,abc,150\n");
    m_path->setFile(csv);
    QVERIFY2(m_path->error().contains(QStringLiteral("line 3, column 4")), qPrintable(m_path->error()));
    m_path->setFile(dir.filePath(QStringLiteral("missing.json")));
    QCOMPARE(m_path->state(), PathState::Invalid);
    QVERIFY(m_path->error().startsWith(QStringLiteral("Cannot read the path file")));
}

void TestPathModel::feedTimingNeedsFeed() {
    PathShape line;
    line.kind = PathShape::Kind::Line;
    m_path->setShape(line);
    const double optimal = m_path->duration();
    m_path->setTiming(PathTimingKind::Feed);
    QCOMPARE(m_path->state(), PathState::Invalid);
    QCOMPARE(m_path->error(), QStringLiteral("Constant feed: segment 1 has no feed; give a feed."));
    m_path->setFeed(600.0);  // 10 units/s over 300 units
    QVERIFY2(m_path->state() == PathState::Ok, qPrintable(m_path->error() + m_path->failureText()));
    QVERIFY(std::abs(m_path->duration() - 30.0) < 1e-9);
    QVERIFY(m_path->duration() > optimal);
    // Too fast for the cranks: the check names the speed.
    m_path->setFeed(60000.0);
    QCOMPARE(m_path->state(), PathState::Fails);
    QVERIFY(m_path->hasTrajectory());
    QVERIFY2(m_path->failureText().contains(QStringLiteral("over its limit")), qPrintable(m_path->failureText()));
}

void TestPathModel::modeChoice() {
    m_path->setShape(PathShape{});
    QCOMPARE(m_path->path()->mode(), m_robot->workingMode());
    const WorkingMode other = *WorkingMode::parse("-++");
    m_path->setMode(other);
    QCOMPARE(m_path->path()->mode(), other);
    if (m_path->hasTrajectory()) QCOMPARE(workingModeOf(m_path->samples().front().angles), other);
    m_path->setMode(std::nullopt);
    QCOMPARE(m_path->path()->mode(), m_robot->workingMode());
}

void TestPathModel::robotChangeRecomputes() {
    m_path->setShape(PathShape{});
    QCOMPARE(m_path->state(), PathState::Ok);
    const double thesis = m_path->duration();
    QSignalSpy changed(m_path, &PathModel::changed);
    // The prototype seen from its "vb6" tool point (the VB6 program's P) is the thesis robot
    // at a quarter of the size (its own P is the pen hole, 15.47 mm from there).
    QVERIFY(m_robot->setRobot(robotAtTool(presetRobot("prototype"), "vb6"), RobotSource::preset(QStringLiteral("prototype"))));
    QVERIFY(changed.count() >= 1);
    QCOMPARE(m_path->path()->lengthScale(), m_robot->robot().size());
    // The thesis-sized circle is out of its reach; a quarter of it is not, and at a quarter of
    // the size its cranks make the same motion in the same time.
    QCOMPARE(m_path->state(), PathState::Fails);
    QVERIFY(!m_path->hasTrajectory());
    m_path->setShape(PathShape{}.scaled(0.25));
    QCOMPARE(m_path->state(), PathState::Ok);
    QVERIFY2(std::abs(m_path->duration() - thesis) < 1e-6 * thesis,
             qPrintable(QStringLiteral("%1 vs %2").arg(m_path->duration()).arg(thesis)));
}

void TestPathModel::playAdvancesMonotonically() {
    m_path->setShape(PathShape{});
    PathPlayer player(m_path);
    player.setSpeed(4.0);
    std::vector<long> shown;
    bool poseMatches = true;
    connect(&player, &PathPlayer::timeChanged, this, [&] {
        shown.push_back(player.sampleIndex());
        poseMatches = poseMatches && samePose(m_robot->pose(), m_path->samples()[player.sampleIndex()].pose);
    });
    player.play();
    QCOMPARE(player.phase(), PathPlayer::Phase::Playing);
    QTRY_VERIFY_WITH_TIMEOUT(shown.size() >= 10 && player.time() > 0.5, 10000);
    player.pause();
    QVERIFY(std::is_sorted(shown.begin(), shown.end()));
    QVERIFY(shown.back() > shown.front());
    QVERIFY(poseMatches);
    QCOMPARE(m_robot->workingMode(), m_path->path()->mode());
    QVERIFY(m_robot->trace().size() >= 10);  // the robot leaves its trace along the path
}

void TestPathModel::pauseHolds() {
    m_path->setShape(PathShape{});
    PathPlayer player(m_path);
    player.play();
    QVERIFY(player.ticking());
    QTRY_VERIFY_WITH_TIMEOUT(player.time() > 0.1, 10000);
    player.pause();
    QCOMPARE(player.phase(), PathPlayer::Phase::Paused);
    const double t = player.time();
    const Pose pose = m_robot->pose();
    QSignalSpy ticks(&player, &PathPlayer::timeChanged);
    // No frame timer runs, so no frame can come; and none is queued.
    QVERIFY(!player.ticking());
    QCoreApplication::processEvents();
    QCOMPARE(ticks.count(), 0);
    QCOMPARE(player.time(), t);
    QVERIFY(samePose(m_robot->pose(), pose));
    player.play();  // resumes from where it was
    QTRY_VERIFY_WITH_TIMEOUT(player.time() > t, 10000);
}

void TestPathModel::seekShowsTheSample() {
    m_path->setShape(PathShape{});
    PathPlayer player(m_path);
    const double t = 0.37 * m_path->duration();
    player.seek(t);
    QCOMPARE(player.phase(), PathPlayer::Phase::Paused);
    QCOMPARE(player.time(), t);
    const TrajectorySample& s = m_path->samples()[m_path->sampleAt(t)];
    QVERIFY(s.t <= t && t - s.t < 1e-3 + 1e-12);
    QVERIFY(samePose(m_robot->pose(), s.pose));
    QCOMPARE(m_robot->cranks().theta, s.angles.crank);
    player.seek(-5.0);
    QCOMPARE(player.time(), 0.0);
    player.seek(1e9);
    QCOMPARE(player.time(), m_path->duration());
    QVERIFY(samePose(m_robot->pose(), m_path->samples().back().pose));
}

void TestPathModel::stepMovesOneFrame() {
    m_path->setShape(PathShape{});
    PathPlayer player(m_path);
    player.seek(1.0);
    player.step();
    QVERIFY(std::abs(player.time() - (1.0 + PathPlayer::kStep_s)) < 1e-12);
    player.step(-2);
    QVERIFY(std::abs(player.time() - (1.0 - PathPlayer::kStep_s)) < 1e-12);
    QCOMPARE(player.phase(), PathPlayer::Phase::Paused);
}

void TestPathModel::endStopsWithoutLoop() {
    m_path->setShape(PathShape{});
    PathPlayer player(m_path);
    player.seek(m_path->duration() - 0.05);
    player.play();
    QTRY_COMPARE_WITH_TIMEOUT(player.phase(), PathPlayer::Phase::Paused, 10000);
    QCOMPARE(player.time(), m_path->duration());
    QVERIFY(samePose(m_robot->pose(), m_path->samples().back().pose));
    // Play at the end starts again.
    player.play();
    QVERIFY(player.time() < 0.1);
    player.pause();
}

void TestPathModel::loopWraps() {
    m_path->setShape(PathShape{});
    PathPlayer player(m_path);
    player.setLoop(true);
    player.seek(m_path->duration() - 0.05);
    bool wrapped = false;
    double last = player.time();
    connect(&player, &PathPlayer::timeChanged, this, [&](double t) {
        wrapped = wrapped || t < last;
        last = t;
    });
    player.play();
    QTRY_VERIFY_WITH_TIMEOUT(wrapped, 10000);
    QCOMPARE(player.phase(), PathPlayer::Phase::Playing);
    QVERIFY(player.time() < m_path->duration());
    player.pause();
}

void TestPathModel::speedIsClamped() {
    PathPlayer player(m_path);
    QSignalSpy spy(&player, &PathPlayer::speedChanged);
    player.setSpeed(50.0);
    QCOMPARE(player.speed(), PathPlayer::kMaxSpeed);
    player.setSpeed(0.0);
    QCOMPARE(player.speed(), PathPlayer::kMinSpeed);
    QCOMPARE(spy.count(), 2);
    // Nothing to play: play() does nothing.
    player.play();
    QCOMPARE(player.phase(), PathPlayer::Phase::Stopped);
}

void TestPathModel::csvExportReadsBack() {
    m_path->setShape(PathShape{});
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("samples.csv"));
    QCOMPARE(writeSamplesCsv(file, m_path->samples()), std::nullopt);
    QCOMPARE(countSamplesCsvRows(file), static_cast<long>(m_path->samples().size()));
    QFile f(file);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readLine().trimmed(), samplesCsvHeader().toLatin1());
    const QList<QByteArray> first = f.readLine().trimmed().split(',');
    QCOMPARE(first.size(), 25);
    QCOMPARE(first[0].toDouble(), 0.0);
    QVERIFY(std::abs(first[4].toDouble() - 150.0) < 1e-6);
    const std::optional<QString> error = writeSamplesCsv(dir.filePath(QStringLiteral("no/such/dir/x.csv")), m_path->samples());
    QVERIFY(error && error->startsWith(QStringLiteral("Cannot write")));
}

QTEST_GUILESS_MAIN(TestPathModel)
// An SVG drawing at its page's origin fails; fitted, it passes, and the skipped text is named.
void TestPathModel::svgDrawingFittedWithItsWarnings() {
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("drawing.svg"));
    writeFile(file, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"60mm\" height=\"40mm\" viewBox=\"0 0 60 40\">"
                    "<rect x=\"5\" y=\"5\" width=\"50\" height=\"30\" rx=\"5\"/><circle cx=\"30\" cy=\"20\" r=\"8\"/>"
                    "<text x=\"1\" y=\"1\">label</text></svg>");
    m_path->setFile(file);
    QCOMPARE(m_path->state(), PathState::Fails);
    QCOMPARE(m_path->warnings().size(), 1);
    QVERIFY(m_path->warnings().front().contains(QStringLiteral("text not converted to paths")));
    LayoutRequest fit;
    fit.fit = FitOptions{};
    m_path->setLayout(fit);
    QVERIFY2(m_path->state() == PathState::Ok, qPrintable(m_path->error() + m_path->failureText()));
    QVERIFY(m_path->placement().scale > 1.0);
    QVERIFY(checkPath(m_path->pathRobot(), *m_path->path(), m_path->crankLimits()).ok);
    m_path->setLayout(LayoutRequest{});
    QCOMPARE(m_path->state(), PathState::Fails);
    QCOMPARE(m_path->placement().scale, 1.0);
}

#include "test_path_model.moc"

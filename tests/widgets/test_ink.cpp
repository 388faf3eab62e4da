// The ink layer: a G-code drawing with the pen going up and down on the prototype, played to
// the end; the view's ink and its export at true scale.
#include "ink_export.h"
#include "ink_model.h"
#include "path_model.h"
#include "path_player.h"
#include "robot_scene.h"

#include "io/robot_file.h"

#include <QApplication>
#include <QFile>
#include <QImageReader>
#include <QTemporaryDir>
#include <QTest>

#include <array>
#include <cmath>

using namespace rrr;

namespace {

constexpr double kSide = 20.0;  // mm

double strokeLength(const InkStroke& s) {
    double total = 0.0;
    for (std::size_t k = 1; k < s.points.size(); ++k) total += (s.points[k] - s.points[k - 1]).norm();
    return total;
}

}  // namespace

class TestInk : public QObject {
    Q_OBJECT
private slots:
    void init();
    void cleanup();
    void playedInkIsPenDownOnly();
    void layerDrawsStrokesNotTravel();
    void pngAtTrueScale();
    void svgReadsBack();
    void nothingToExportIsExplained();

private:
    void playToEnd();

    RobotModel* m_robot = nullptr;
    PathModel* m_path = nullptr;
    PathPlayer* m_player = nullptr;
    InkModel* m_ink = nullptr;
    QTemporaryDir m_dir;
    Vec2 m_home;
};

void TestInk::init() {
    m_robot = new RobotModel;
    QVERIFY(m_robot->setRobot(presetRobot("prototype"), RobotSource::preset(QStringLiteral("prototype"))));
    const Pose home = RobotModel::homePose(m_robot->robot());
    QVERIFY(m_robot->setPose(home));
    m_home = Vec2(home.x, home.y);
    m_path = new PathModel(m_robot);
    m_player = new PathPlayer(m_path);
    m_ink = new InkModel(m_path, m_player);
}

void TestInk::cleanup() {
    delete m_ink;
    delete m_player;
    delete m_path;
    delete m_robot;
}

// Two pen-down strokes of kSide: along +x at the home's y, then back along -x kSide higher;
// between them a pen-up travel along +y.
void TestInk::playToEnd() {
    const double x0 = m_home.x(), y0 = m_home.y();
    const QString gcode = QStringLiteral("G90\nG0 X%1 Y%2\nM3\nG1 X%3 F600\nM5\nG0 Y%4\nM3\nG1 X%1\nM5\nM2\n")
                              .arg(x0, 0, 'f', 4)
                              .arg(y0, 0, 'f', 4)
                              .arg(x0 + kSide, 0, 'f', 4)
                              .arg(y0 + kSide, 0, 'f', 4);
    const QString file = m_dir.filePath(QStringLiteral("pen.gcode"));
    QFile f(file);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(gcode.toUtf8());
    f.close();
    m_path->setFile(file);
    QVERIFY2(m_path->state() == PathState::Ok, qPrintable(m_path->error() + m_path->failureText()));
    QVERIFY(m_path->hasTrajectory());
    QVERIFY(m_ink->strokes().empty());
    m_player->seek(m_player->duration());
}

void TestInk::playedInkIsPenDownOnly() {
    playToEnd();
    if (QTest::currentTestFailed()) return;
    const std::vector<InkStroke>& strokes = m_ink->strokes();
    QCOMPARE(strokes.size(), std::size_t(2));
    for (const InkStroke& s : strokes) {
        QVERIFY2(std::abs(strokeLength(s) - kSide) < 0.05, qPrintable(QString::number(strokeLength(s))));
    }
    QVERIFY(std::abs(m_ink->length() - 2 * kSide) < 0.1);
    // Every point inked lies on one of the two strokes' lines: none on the pen-up travel.
    for (const InkStroke& s : strokes) {
        for (const Vec2& p : s.points) {
            const bool onFirst = std::abs(p.y() - m_home.y()) < 1e-6;
            const bool onSecond = std::abs(p.y() - (m_home.y() + kSide)) < 1e-6;
            QVERIFY2(onFirst || onSecond, qPrintable(QStringLiteral("(%1, %2)").arg(p.x()).arg(p.y())));
        }
    }
    // Half way there is less ink; at the start none.
    m_player->seek(m_player->duration() / 2);
    QVERIFY(m_ink->length() < 2 * kSide - 1.0);
    m_player->seek(0.0);
    QVERIFY(m_ink->length() < 1e-9);
}

void TestInk::layerDrawsStrokesNotTravel() {
    playToEnd();
    if (QTest::currentTestFailed()) return;
    RobotScene scene(m_robot);
    scene.setPathModel(m_path);
    scene.setInkModel(m_ink);
    SceneOptions& o = scene.options();
    o.grid = o.legend = o.ghosts = o.trace = o.path = o.machine = o.message = false;
    const QRectF viewport(0, 0, 600, 600);
    // 10 px per mm around the drawing's centre.
    const ViewTransform t(viewport, 10.0, m_home + Vec2(kSide / 2, kSide / 2));
    const auto render = [&](bool ink) {
        o.ink = ink;
        QImage image(600, 600, QImage::Format_RGB32);
        QPainter p(&image);
        scene.paint(p, t);
        p.end();
        return image;
    };
    const QImage without = render(false);
    const QImage with = render(true);
    const auto at = [&](const Vec2& world) { return t.toScreen(world).toPoint(); };
    // The middles of the strokes are inked, dark.
    for (const Vec2& mid : std::array<Vec2, 2>{m_home + Vec2(kSide / 2, 0), m_home + Vec2(kSide / 2, kSide)}) {
        const QPoint q = at(mid);
        QVERIFY2(qGray(with.pixel(q)) < 90, qPrintable(QStringLiteral("gray %1").arg(qGray(with.pixel(q)))));
        QVERIFY(with.pixel(q) != without.pixel(q));
    }
    // The pen-up travel (the +y move at the right end) and the open left side are not.
    for (const Vec2& mid : std::array<Vec2, 2>{m_home + Vec2(kSide, kSide / 2), m_home + Vec2(0, kSide / 2)}) {
        const QPoint q = at(mid);
        QCOMPARE(with.pixel(q), without.pixel(q));
    }
}

void TestInk::pngAtTrueScale() {
    playToEnd();
    if (QTest::currentTestFailed()) return;
    for (const double dpi : {InkExport::kDefaultDpi, 600.0}) {
        const QString file = m_dir.filePath(QStringLiteral("drawing-%1.png").arg(dpi));
        const std::optional<QString> failure = InkExport::write(file, m_ink->strokes(), dpi);
        QVERIFY2(!failure, qPrintable(failure.value_or(QString())));
        QImageReader reader(file);
        const QImage back = reader.read();
        QVERIFY2(!back.isNull(), qPrintable(reader.errorString()));
        // The drawing is kSide square plus a margin of 2 stroke widths on each side.
        const double mm = kSide + 4 * InkExport::kStrokeWidth;
        const int expected = static_cast<int>(std::lround(mm * dpi / 25.4));
        QVERIFY2(std::abs(back.width() - expected) <= 1 && std::abs(back.height() - expected) <= 1,
                 qPrintable(QStringLiteral("%1×%2 for %3").arg(back.width()).arg(back.height()).arg(expected)));
        QCOMPARE(back.dotsPerMeterX(), static_cast<int>(std::lround(dpi / 0.0254)));
        QCOMPARE(back.dotsPerMeterY(), back.dotsPerMeterX());
        // Ink along the bottom stroke's middle, paper in the middle of the square.
        const double perMm = dpi / 25.4;
        const int margin = static_cast<int>(std::lround(2 * InkExport::kStrokeWidth * perMm));
        QVERIFY(qGray(back.pixel(back.width() / 2, back.height() - 1 - margin)) < 128);
        QCOMPARE(back.pixel(back.width() / 2, back.height() / 2), qRgb(255, 255, 255));
    }
    QVERIFY(InkExport::write(m_dir.filePath(QStringLiteral("bad.png")), m_ink->strokes(), 1.0e6).has_value());
}

void TestInk::svgReadsBack() {
    playToEnd();
    if (QTest::currentTestFailed()) return;
    const QString file = m_dir.filePath(QStringLiteral("drawing.svg"));
    const std::optional<QString> failure = InkExport::write(file, m_ink->strokes());
    QVERIFY2(!failure, qPrintable(failure.value_or(QString())));
    QFile f(file);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray text = f.readAll();
    QCOMPARE(text, QByteArray::fromStdString(inkSvg(m_ink->strokes(), "mm", InkExport::kStrokeWidth)));
    QVERIFY(text.contains("width=\"22mm\""));
}

void TestInk::nothingToExportIsExplained() {
    const std::optional<QString> failure = InkExport::write(m_dir.filePath(QStringLiteral("none.png")), {});
    QVERIFY(failure);
    QVERIFY2(failure->contains(QStringLiteral("no ink")), qPrintable(*failure));
    QVERIFY(!QFile::exists(m_dir.filePath(QStringLiteral("none.png"))));
}

QTEST_MAIN(TestInk)
#include "test_ink.moc"

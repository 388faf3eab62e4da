// The ink in headless output: `rrr-studio --path F --video out.mp4 --layers …,ink` and
// `--screenshot` with `--path` draw what the pen drew. The video is read back with OpenCV
// and its last frame checked along the path: ink along the pen-down stretches, none along
// the pen-up G0 between them.
#include "studio_process.h"
#include "image_export.h"
#include "path_model.h"
#include "robot_model.h"
#include "video_export.h"

#include <QFile>
#include <QImage>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <functional>

namespace {

// Two pen-down strokes (lines 3 and 7) joined by a pen-up G0 (line 5) along x = 300.
const QByteArray kTwoStrokes = "G0 X-300 Y800 A150\nM3\nG1 X300 Y800\nM5\nG0 X300 Y1200\nM3\nG1 X-300 Y1200\nM5\n";
const QSize kSize(640, 480);

int studio(const QStringList& args, const QTemporaryDir& home, QString* err) {
    const rrr::test::StudioRun run = rrr::test::runStudio(args, home);
    *err = run.err;
    return run.code;
}

//! The ink's colour (#1f2937) survives the codec as a dark grey: every channel low. The
//! robot's colours (blue cranks, light links, the orange platform, the red P) do not.
bool inkLike(QRgb c) { return std::max({qRed(c), qGreen(c), qBlue(c)}) < 110; }

//! Pixels near `at` (within `r`) that look like ink.
int inkNear(const QImage& image, QPointF at, int r) {
    int n = 0;
    const int cx = qRound(at.x()), cy = qRound(at.y());
    for (int y = cy - r; y <= cy + r; ++y)
        for (int x = cx - r; x <= cx + r; ++x)
            if (image.rect().contains(x, y) && inkLike(image.pixel(x, y))) ++n;
    return n;
}

//! Points along a segment, its ends left out (the strokes' ends meet other drawing).
std::vector<rrr::Vec2> along(rrr::Vec2 a, rrr::Vec2 b, double from, double to, int n) {
    std::vector<rrr::Vec2> out;
    for (int k = 0; k < n; ++k) out.push_back(a + (b - a) * (from + (to - from) * k / (n - 1)));
    return out;
}

QImage fromMat(const cv::Mat& bgr) {
    QImage image(bgr.cols, bgr.rows, QImage::Format_RGB32);
    for (int y = 0; y < bgr.rows; ++y)
        for (int x = 0; x < bgr.cols; ++x) {
            const cv::Vec3b p = bgr.at<cv::Vec3b>(y, x);
            image.setPixel(x, y, qRgb(p[2], p[1], p[0]));
        }
    return image;
}

}  // namespace

class TestHeadlessInk : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() {
        QVERIFY(m_home.isValid());
        m_path = m_home.filePath(QStringLiteral("strokes.gcode"));
        QFile f(m_path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(kTwoStrokes);
    }

    void videoLastFrameShowsTheDrawing() {
        const QString out = m_home.filePath(QStringLiteral("strokes.mp4"));
        QString err;
        QCOMPARE(studio({"--path", m_path, "--video", out, "--size", "640x480", "--layers", "ink"}, m_home, &err), 0);
        cv::VideoCapture capture(QFile::encodeName(out).toStdString());
        QVERIFY(capture.isOpened());
        cv::Mat frame, last;
        while (capture.read(frame)) frame.copyTo(last);
        QVERIFY(!last.empty());
        // The frame's geometry as the export computes it for the same path and layers.
        rrr::RobotModel robot;
        rrr::PathModel timed(&robot);
        timed.setFile(m_path);
        QCOMPARE(timed.state(), rrr::PathState::Ok);
        rrr::VideoOptions options;
        options.size = kSize;
        options.scene.grid = options.scene.legend = options.scene.ghosts = options.scene.workspace = false;
        options.scene.trace = options.scene.path = false;
        options.scene.ink = true;
        rrr::VideoExport video(timed, options);
        checkDrawing(fromMat(last), [&](rrr::Vec2 p) { return video.transform().toScreen(p); });

        // The first frame: nothing drawn yet.
        cv::VideoCapture again(QFile::encodeName(out).toStdString());
        QVERIFY(again.read(frame));
        const QImage first = fromMat(frame);
        for (const rrr::Vec2& p : along({-300, 800}, {300, 800}, 0.2, 0.8, 12))
            QVERIFY2(inkNear(first, video.transform().toScreen(p), 1) == 0, "ink before the pen went down");
    }

    void screenshotOfAPathShowsTheDrawing() {
        const QString out = m_home.filePath(QStringLiteral("strokes.png"));
        QString err;
        QCOMPARE(studio({"--path", m_path, "--screenshot", out, "--size", "640x480", "--layers", "ink"}, m_home, &err), 0);
        QImage shot(out);
        QVERIFY(!shot.isNull());
        // The robot at the path's end, the picture fitted to it and to the path.
        rrr::RobotModel robot;
        rrr::PathModel timed(&robot);
        timed.setFile(m_path);
        QCOMPARE(timed.state(), rrr::PathState::Ok);
        const rrr::TrajectorySample& end = timed.samples().back();
        QVERIFY(robot.setConfiguration(rrr::Configuration{end.pose, end.angles}));
        rrr::ExportOptions options;
        options.size = kSize;
        options.scene.grid = options.scene.legend = options.scene.ghosts = options.scene.workspace = false;
        options.scene.trace = options.scene.path = false;
        options.scene.ink = true;
        options.path = &timed;
        const rrr::ViewTransform t = rrr::ImageExport::transformFor(robot, options);
        checkDrawing(shot.convertToFormat(QImage::Format_RGB32), [&](rrr::Vec2 p) { return t.toScreen(p); });
    }

    void screenshotPathRefusals() {
        QString err;
        // A path file that does not parse: 2; with --pose: 2, nothing written.
        const QString bad = m_home.filePath(QStringLiteral("bad.gcode"));
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("G0 X0 Y1000\nG5 X1\n");
        f.close();
        const QString out = m_home.filePath(QStringLiteral("refused.png"));
        QCOMPARE(studio({"--path", bad, "--screenshot", out}, m_home, &err), 2);
        QVERIFY2(err.contains(QStringLiteral("line 2")), qPrintable(err));
        QCOMPARE(studio({"--path", m_path, "--screenshot", out, "--pose", "0,1000,150"}, m_home, &err), 2);
        QVERIFY2(err.contains(QStringLiteral("--pose")), qPrintable(err));
        QVERIFY(!QFile::exists(out));
    }

private:
    void checkDrawing(const QImage& image, const std::function<QPointF(rrr::Vec2)>& toScreen) {
        // Ink along both pen-down strokes (away from their ends, where the robot stands at
        // the last one and a link crosses the first).
        for (const rrr::Vec2& p : along({-300, 800}, {300, 800}, 0.15, 0.8, 16))
            QVERIFY2(inkNear(image, toScreen(p), 2) > 0, qPrintable(QStringLiteral("no ink at (%1, %2)").arg(p.x()).arg(p.y())));
        for (const rrr::Vec2& p : along({300, 1200}, {-300, 1200}, 0.15, 0.8, 16))
            QVERIFY2(inkNear(image, toScreen(p), 2) > 0, qPrintable(QStringLiteral("no ink at (%1, %2)").arg(p.x()).arg(p.y())));
        // None along the pen-up travel between them.
        for (const rrr::Vec2& p : along({300, 800}, {300, 1200}, 0.2, 0.8, 16))
            QVERIFY2(inkNear(image, toScreen(p), 1) == 0, qPrintable(QStringLiteral("ink at (%1, %2)").arg(p.x()).arg(p.y())));
    }

    QTemporaryDir m_home;
    QString m_path;
};

QTEST_MAIN(TestHeadlessInk)
#include "test_headless_ink.moc"

// rrr-studio --screenshot with --camera-image and --camera-setup, run as a program: a frame
// rendered with the platform at a known pose is measured and the camera layer drawn where
// that pose projects in the picture, over the robot at its own pose; and the bad cases.
#include "studio_process.h"
#include "camera_layer.h"
#include "image_export.h"
#include "robot_model.h"
#include "scene_video.h"

#include "vision/camera_setup.h"

#include <QImage>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <opencv2/imgcodecs.hpp>

#include <fstream>

using namespace rrr;

namespace {

// Where the platform is in the frame, and the model's pose (the prototype's home): apart by
// about 47 mm and 20.5°, so the measured outline stands clear of the model's.
const Pose kSeen{12.5, 205.0, degToRad(17.0)};
const Pose kModel{0.0, 250.0, degToRad(37.5)};
const QSize kSize(900, 700);

using Run = rrr::test::StudioRun;

Run studio(const QStringList& args, const QTemporaryDir& home) { return rrr::test::runStudio(args, home); }

bool layerColoured(const QColor& p) {
    const QColor c = measuredPlatformColour();
    return std::abs(p.red() - c.red()) < 12 && std::abs(p.green() - c.green()) < 12 && std::abs(p.blue() - c.blue()) < 12;
}

// Pixels of the layer's colour within `radius` of `at`, and in the whole image.
std::pair<int, int> layerPixels(const QImage& image, QPointF at, double radius) {
    int near = 0, all = 0;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            if (!layerColoured(image.pixelColor(x, y))) continue;
            ++all;
            near += std::hypot(x - at.x(), y - at.y()) <= radius;
        }
    }
    return {near, all};
}

std::vector<double> numbers(const QString& text) {
    std::vector<double> out;
    static const QRegularExpression number(QStringLiteral("-?\\d+\\.\\d+"));
    for (auto it = number.globalMatch(text); it.hasNext();) out.push_back(it.next().captured().toDouble());
    return out;
}

}  // namespace

class TestStudioCamera : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void drawsTheMeasuredPlatform();
    void markersNotFoundExit3();
    void badArguments_data();
    void badArguments();

private:
    QStringList base() const {
        return {"--robot", "prototype", "--pose", "0,250,37.5", "--size", QStringLiteral("%1x%2").arg(kSize.width()).arg(kSize.height())};
    }
    QTemporaryDir m_home;
    QString m_setup, m_frame, m_noPlatform, m_blank, m_small;
};

void TestStudioCamera::initTestCase() {
    QVERIFY(m_home.isValid());
    const vision::CameraSetup setup = vision::testing::sceneSetup();
    m_setup = m_home.filePath(QStringLiteral("setup.json"));
    std::ofstream(m_setup.toStdString()) << vision::setupToJson(setup);
    const vision::SyntheticCamera synth(setup.camera);
    m_frame = m_home.filePath(QStringLiteral("frame.png"));
    QVERIFY(cv::imwrite(m_frame.toStdString(), synth.render(vision::testing::videoCamera(), vision::sceneTextures(setup, kSeen))));
    // The base markers only: the platform's are not in the picture.
    vision::CameraSetup baseOnly = setup;
    baseOnly.platformMarkers.clear();
    m_noPlatform = m_home.filePath(QStringLiteral("no-platform.png"));
    QVERIFY(cv::imwrite(m_noPlatform.toStdString(),
                        synth.render(vision::testing::videoCamera(), vision::sceneTextures(baseOnly, kSeen))));
    m_blank = m_home.filePath(QStringLiteral("blank.png"));
    QVERIFY(cv::imwrite(m_blank.toStdString(), cv::Mat(setup.camera.height, setup.camera.width, CV_8UC1, cv::Scalar(128))));
    m_small = m_home.filePath(QStringLiteral("small.png"));
    QVERIFY(cv::imwrite(m_small.toStdString(), cv::Mat(480, 640, CV_8UC1, cv::Scalar(128))));
}

void TestStudioCamera::drawsTheMeasuredPlatform() {
    const QString with = m_home.filePath(QStringLiteral("with.png"));
    const QString without = m_home.filePath(QStringLiteral("without.png"));
    const Run a = studio(base() + QStringList{"--screenshot", with, "--camera-image", m_frame, "--camera-setup", m_setup}, m_home);
    QVERIFY2(a.code == 0, qPrintable(a.err));
    const Run b = studio(base() + QStringList{"--screenshot", without}, m_home);
    QVERIFY2(b.code == 0, qPrintable(b.err));

    // The measured pose and the model's minus it, printed.
    const std::vector<double> n = numbers(a.out);
    QVERIFY2(n.size() == 6, qPrintable(a.out));
    QVERIFY2(std::abs(n[0] - kSeen.x) < 0.5 && std::abs(n[1] - kSeen.y) < 0.5 && std::abs(n[2] - 17.0) < 0.2, qPrintable(a.out));
    QVERIFY2(std::abs(n[3] - (kModel.x - kSeen.x)) < 0.5 && std::abs(n[4] - (kModel.y - kSeen.y)) < 0.5 &&
                 std::abs(n[5] - 20.5) < 0.2,
             qPrintable(a.out));

    // Where the measured platform lands in the picture: the export's own transform.
    RobotModel model;
    QVERIFY(!model.loadRobot(QStringLiteral("prototype")));
    QVERIFY(model.setPose(kModel));
    ExportOptions options;
    options.size = kSize;
    options.measured = kSeen;
    const ViewTransform t = ImageExport::transformFor(model, options);
    const QImage withImage(with), withoutImage(without);
    QCOMPARE(withImage.size(), kSize);
    QCOMPARE(withoutImage.size(), kSize);
    const double side = (model.robot().platformJoint(kSeen, 0) - model.robot().platformJoint(kSeen, 1)).norm();
    const double radius = side * t.scale() * 0.8;
    const QPointF p = t.toScreen(Vec2(kSeen.x, kSeen.y));
    const auto [nearWith, allWith] = layerPixels(withImage, p, radius);
    const auto [nearWithout, allWithout] = layerPixels(withoutImage, p, radius);
    QVERIFY2(nearWith > 200 && nearWith > 0.8 * allWith,
             qPrintable(QStringLiteral("%1 of %2 near (%3, %4)").arg(nearWith).arg(allWith).arg(p.x()).arg(p.y())));
    QVERIFY2(allWithout < 10, qPrintable(QString::number(allWithout)));
    // Each corner of the measured triangle is drawn.
    for (int i = 0; i < 3; ++i) {
        const QPointF b = t.toScreen(model.robot().platformJoint(kSeen, i));
        QVERIFY2(layerPixels(withImage, b, 6).first > 3, qPrintable(QStringLiteral("B%1").arg(i + 1)));
    }
}

void TestStudioCamera::markersNotFoundExit3() {
    const QString out = m_home.filePath(QStringLiteral("never.png"));
    const Run platform = studio(base() + QStringList{"--screenshot", out, "--camera-image", m_noPlatform, "--camera-setup", m_setup}, m_home);
    QCOMPARE(platform.code, 3);
    QVERIFY2(platform.err.contains(QStringLiteral("platform markers not found: 10, 11, 12")), qPrintable(platform.err));
    const Run blank = studio(base() + QStringList{"--screenshot", out, "--camera-image", m_blank, "--camera-setup", m_setup}, m_home);
    QCOMPARE(blank.code, 3);
    QVERIFY2(blank.err.contains(QStringLiteral("base markers not found: 0, 1, 2, 3")), qPrintable(blank.err));
    QVERIFY(!QFile::exists(out));
}

void TestStudioCamera::badArguments_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("message");
    const QString out = m_home.filePath(QStringLiteral("bad.png"));
    const QString broken = m_home.filePath(QStringLiteral("broken.json"));
    std::ofstream(broken.toStdString()) << R"({"camera": {"matrix": [[1, 0, 0]]}})";
    QTest::newRow("layer without picture") << QStringList{"--screenshot", out, "--layers", "grid,camera"}
                                           << QStringLiteral("--layers camera needs --camera-image");
    QTest::newRow("picture without setup") << QStringList{"--screenshot", out, "--camera-image", m_frame}
                                           << QStringLiteral("--camera-image needs --camera-setup");
    QTest::newRow("setup without picture") << QStringList{"--screenshot", out, "--camera-setup", m_setup}
                                           << QStringLiteral("--camera-setup goes with --camera-image");
    QTest::newRow("no screenshot") << QStringList{"--camera-image", m_frame, "--camera-setup", m_setup}
                                   << QStringLiteral("--camera-image goes with --screenshot");
    QTest::newRow("layers without camera")
        << QStringList{"--screenshot", out, "--layers", "grid", "--camera-image", m_frame, "--camera-setup", m_setup}
        << QStringLiteral("add camera to --layers");
    QTest::newRow("empty picture") << QStringList{"--screenshot", out, "--camera-image=", "--camera-setup", m_setup}
                                   << QStringLiteral("--camera-image needs a picture file");
    QTest::newRow("missing picture")
        << QStringList{"--screenshot", out, "--camera-image", m_home.filePath(QStringLiteral("none.png")), "--camera-setup", m_setup}
        << QStringLiteral("none.png” is not a file");
    QTest::newRow("not a picture") << QStringList{"--screenshot", out, "--camera-image", m_setup, "--camera-setup", m_setup}
                                   << QStringLiteral("cannot be read as an image");
    QTest::newRow("wrong size") << QStringList{"--screenshot", out, "--camera-image", m_small, "--camera-setup", m_setup}
                                << QStringLiteral("640x480");
    QTest::newRow("broken setup") << QStringList{"--screenshot", out, "--camera-image", m_frame, "--camera-setup", broken}
                                  << QStringLiteral("Cannot use the camera setup");
}

void TestStudioCamera::badArguments() {
    QFETCH(QStringList, args);
    QFETCH(QString, message);
    const Run r = studio(base() + args, m_home);
    QCOMPARE(r.code, 2);
    QVERIFY2(r.err.contains(message), qPrintable(r.err));
    QVERIFY(!QFile::exists(m_home.filePath(QStringLiteral("bad.png"))));
}

QTEST_MAIN(TestStudioCamera)
#include "test_studio_camera.moc"

// Image export: PNG size and scale, SVG, caption, robot pixels where the joints are.

#include "export_dialog.h"
#include "image_export.h"

#include <QCheckBox>
#include <QComboBox>
#include <QSpinBox>

#include <QFile>
#include <QPainter>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace rrr;

namespace {

// Colours of robot_scene.cpp, with the tolerance of antialiasing.
bool near(const QColor& c, int r, int g, int b, int tol = 40) {
    return std::abs(c.red() - r) < tol && std::abs(c.green() - g) < tol && std::abs(c.blue() - b) < tol;
}
bool isCrankBlue(const QColor& c) { return near(c, 0x1d, 0x4e, 0xd8); }
bool isPointRed(const QColor& c) { return near(c, 0xdc, 0x26, 0x26); }
bool isLinkBlue(const QColor& c) { return near(c, 0x38, 0xbd, 0xf8); }

// Checks that the drawing has the robot where the transform puts it.
void checkRobotPixels(const QImage& image, const RobotModel& model, const ViewTransform& t, double ratio) {
    const Configuration& c = model.configuration();
    const auto at = [&](const Vec2& w) {
        const QPointF p = t.toScreen(w) * ratio;
        return image.pixelColor(static_cast<int>(p.x()), static_cast<int>(p.y()));
    };
    QVERIFY2(isPointRed(at(Vec2(c.pose.x, c.pose.y))), qPrintable(at(Vec2(c.pose.x, c.pose.y)).name()));
    for (int i = 0; i < 3; ++i) {
        const Vec2 a = model.robot().base(i);
        const Vec2 tip = model.robot().crankTip(i, c.angles.crank[i]);
        const Vec2 b = model.robot().platformJoint(c.pose, i);
        QVERIFY2(isCrankBlue(at((a + tip) / 2)), qPrintable(QStringLiteral("crank %1: %2").arg(i + 1).arg(at((a + tip) / 2).name())));
        QVERIFY2(isLinkBlue(at((tip + b) / 2)), qPrintable(QStringLiteral("link %1: %2").arg(i + 1).arg(at((tip + b) / 2).name())));
    }
    // And nothing robot-coloured far from it: the middle of the base edge A2–A3 lies well
    // outside every link at the home pose... unless a ghost is there, which is grey.
    const QColor empty = at((model.robot().base(1) + model.robot().base(2)) / 2 + Vec2(0, 0.25 * model.robot().size()));
    QVERIFY2(!isCrankBlue(empty) && !isPointRed(empty), qPrintable(empty.name()));
}

}  // namespace

class TestExport : public QObject {
    Q_OBJECT
private slots:
    void pngSizeAndPixels();
    void pngAtDoubleScale();
    void svgIsVectorAndRendersTheRobot();
    void captionStrip();
    void captionWrapsInANarrowImage();
    void badRequestsAreExplained();
    void machineOutlineWhenItDiffers();
    void dialogReturnsTheChosenOptions();
};

void TestExport::pngSizeAndPixels() {
    QTemporaryDir dir;
    RobotModel model;
    ExportOptions o;
    o.size = QSize(1000, 700);
    const QString path = dir.filePath(QStringLiteral("robot.png"));
    QVERIFY(!ImageExport::write(path, model, o));
    QImage image(path);
    QCOMPARE(image.size(), QSize(1000, 700));
    checkRobotPixels(image, model, ImageExport::transformFor(model, o), 1.0);
}

void TestExport::pngAtDoubleScale() {
    QTemporaryDir dir;
    RobotModel model;
    QVERIFY(model.setPose(Pose{80.0, 950.0, degToRad(160.0)}));
    ExportOptions o;
    o.size = QSize(640, 480);
    o.pixelRatio = 2.0;
    o.caption = false;
    const QString path = dir.filePath(QStringLiteral("robot@2x.png"));
    QVERIFY(!ImageExport::write(path, model, o));
    QImage image(path);
    QCOMPARE(image.size(), QSize(1280, 960));
    checkRobotPixels(image, model, ImageExport::transformFor(model, o), 2.0);
}

void TestExport::svgIsVectorAndRendersTheRobot() {
    QTemporaryDir dir;
    RobotModel model;
    ExportOptions o;
    o.size = QSize(900, 600);
    const QString path = dir.filePath(QStringLiteral("robot.svg"));
    QVERIFY(!ImageExport::write(path, model, o));
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QByteArray svg = file.readAll();
    QVERIFY(svg.contains("<svg"));
    QVERIFY(svg.contains("<path") || svg.contains("<polyline") || svg.contains("<line"));
    // Vector, not an embedded bitmap of the scene.
    QVERIFY(!svg.contains("<image"));
    QSvgRenderer renderer(path);
    QVERIFY(renderer.isValid());
    QCOMPARE(renderer.viewBox(), QRect(0, 0, 900, 600));
    // Physical size for 900 CSS pixels (96 dpi): 238.125 mm.
    QVERIFY2(svg.contains("width=\"238.125mm\""), svg.left(300).constData());
    QImage image(900, 600, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::white);
    QPainter p(&image);
    renderer.render(&p);
    p.end();
    checkRobotPixels(image, model, ImageExport::transformFor(model, o), 1.0);
}

void TestExport::captionStrip() {
    RobotModel model;
    const QString caption = ImageExport::defaultCaption(model);
    QVERIFY(caption.contains(QStringLiteral("thesis")));
    QVERIFY(caption.contains(QStringLiteral("150.00°")));
    QVERIFY(caption.contains(QStringLiteral("+++")));
    QVERIFY(caption.contains(QStringLiteral("θ6")));
    ExportOptions with;
    with.size = QSize(800, 600);
    ExportOptions without = with;
    without.caption = false;
    const QImage a = ImageExport::renderImage(model, with);
    const QImage b = ImageExport::renderImage(model, without);
    // The caption takes the bottom strip: dark text pixels there only with the caption.
    const auto darkPixels = [](const QImage& img) {
        int n = 0;
        for (int y = img.height() - 30; y < img.height(); ++y) {
            for (int x = 0; x < img.width() / 2; ++x) n += qGray(img.pixel(x, y)) < 100;
        }
        return n;
    };
    QVERIFY2(darkPixels(a) > 100, qPrintable(QString::number(darkPixels(a))));
    QVERIFY(darkPixels(a) > 3 * darkPixels(b));
    // The drawing area shrinks by the strip: the robot is mapped into less height.
    QVERIFY(ImageExport::transformFor(model, with).viewport().height() < 600);
    QCOMPARE(ImageExport::transformFor(model, without).viewport().height(), 600.0);
}

void TestExport::captionWrapsInANarrowImage() {
    RobotModel model;
    ExportOptions o;
    o.size = QSize(800, 820);
    const QImage image = ImageExport::renderImage(model, o);
    // The strip starts where the drawing area ends.
    const int top = static_cast<int>(std::ceil(ImageExport::transformFor(model, o).viewport().bottom())) + 2;
    QVERIFY(top < image.height() - 20);
    const auto inked = [&image](int y) {
        for (int x = 0; x < image.width(); ++x) {
            if (qGray(image.pixel(x, y)) < 100) return true;
        }
        return false;
    };
    int lines = 0;
    bool previous = false;
    for (int y = top; y < image.height(); ++y) {
        const bool now = inked(y);
        if (now && !previous) ++lines;
        previous = now;
    }
    // The whole caption on two or more lines, with a margin left below the last one.
    QVERIFY2(lines >= 2, qPrintable(QString::number(lines)));
    QVERIFY(!inked(image.height() - 1) && !inked(image.height() - 2));
    // Nothing is cut at the right edge either.
    for (int y = top; y < image.height(); ++y) {
        for (int x = image.width() - 8; x < image.width(); ++x) QVERIFY(qGray(image.pixel(x, y)) >= 100);
    }
}

void TestExport::badRequestsAreExplained() {
    QTemporaryDir dir;
    RobotModel model;
    ExportOptions o;
    auto error = ImageExport::write(dir.filePath(QStringLiteral("robot.jpg")), model, o);
    QVERIFY(error);
    QVERIFY2(error->contains(QStringLiteral(".png")), qPrintable(*error));
    o.size = QSize(5, 5000);
    error = ImageExport::write(dir.filePath(QStringLiteral("robot.png")), model, o);
    QVERIFY(error);
    QVERIFY2(error->contains(QStringLiteral("5×5000")), qPrintable(*error));
    o.size = QSize(800, 600);
    error = ImageExport::write(dir.filePath(QStringLiteral("no/such/dir/robot.png")), model, o);
    QVERIFY(error);
    QVERIFY2(error->contains(QStringLiteral("Cannot write")), qPrintable(*error));
    QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("robot.png"))));
}

void TestExport::machineOutlineWhenItDiffers() {
    RobotModel model;
    ExportOptions o;
    o.size = QSize(1000, 700);
    o.scene.ghosts = false;
    const auto machinePixels = [&](const Configuration& machine) {
        const QImage image = ImageExport::renderImage(model, o);
        const ViewTransform t = ImageExport::transformFor(model, o);
        int hits = 0;
        // Along the machine's crank 1, away from the joints; the outline is dash-dotted.
        const Vec2 a = model.robot().base(0);
        const Vec2 tip = model.robot().crankTip(0, machine.angles.crank[0]);
        for (int k = 20; k <= 80; ++k) {
            const QPointF p = t.toScreen(a + (tip - a) * (k / 100.0));
            hits += near(image.pixelColor(p.toPoint()), 0xa2, 0x1c, 0xaf, 50);
        }
        return hits;
    };
    Cranks c = model.cranks();
    c.theta[0] += degToRad(12.0);
    model.setMachineCranks(c);
    const auto machine = model.machineConfiguration();
    QVERIFY(machine);
    QVERIFY2(machinePixels(*machine) > 10, qPrintable(QString::number(machinePixels(*machine))));
    // At the model pose the machine outline is not drawn (it would hide under the robot).
    model.setMachineCranks(model.cranks());
    QCOMPARE(machinePixels(*model.machineConfiguration()), 0);
}

void TestExport::dialogReturnsTheChosenOptions() {
    RobotModel model;
    ExportOptions initial;
    initial.scene.workspace = true;
    ExportDialog dialog(model, initial);
    const auto spins = dialog.findChildren<QSpinBox*>();
    QCOMPARE(spins.size(), 2);
    spins[0]->setValue(1200);
    spins[1]->setValue(900);
    auto* scale = dialog.findChild<QComboBox*>();
    QVERIFY(scale);
    scale->setCurrentIndex(1);
    auto* caption = dialog.findChild<QCheckBox*>();
    QVERIFY(caption);
    caption->setChecked(false);
    const ExportOptions o = dialog.options();
    QCOMPARE(o.size, QSize(1200, 900));
    QCOMPARE(o.pixelRatio, 2.0);
    QVERIFY(!o.caption);
    QVERIFY(o.scene.workspace);  // layers are kept from the view
}

QTEST_MAIN(TestExport)
#include "test_export.moc"

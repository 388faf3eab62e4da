// The workspace overlay's region, rasterised, against the core's workspace area; and the
// robot whose overlay had inner-limit arcs (crank ≠ link) and was filled wrongly.

#include "robot_scene.h"
#include "workspace_path.h"

#include "../kinematics/random_robots.h"

#include <QTest>

using namespace rrr;

namespace {

// The transform that shows the workspace's arcs whole in a size × size image.
ViewTransform fitWorkspace(const Workspace& ws, int size) {
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    for (const Arc& a : ws.boundary) {
        // The bounding box of the whole circle holds the arc.
        x0 = std::min(x0, a.center.x() - a.radius), x1 = std::max(x1, a.center.x() + a.radius);
        y0 = std::min(y0, a.center.y() - a.radius), y1 = std::max(y1, a.center.y() + a.radius);
    }
    return ViewTransform::fit(QRectF(x0, y0, x1 - x0, y1 - y0), QRectF(0, 0, size, size), 4);
}

// Pixels filled by the overlay's region, in robot units².
double rasterArea(const Workspace& ws, const ViewTransform& t, int size) {
    QImage image(size, size, QImage::Format_RGB32);
    image.fill(Qt::white);
    QPainter p(&image);
    p.setRenderHint(QPainter::Antialiasing, false);
    p.fillPath(workspacePath(ws, t), Qt::black);
    p.end();
    long filled = 0;
    for (int y = 0; y < size; ++y) {
        const QRgb* row = reinterpret_cast<const QRgb*>(image.constScanLine(y));
        for (int x = 0; x < size; ++x) filled += qRed(row[x]) < 128;
    }
    return filled / (t.scale() * t.scale());
}

Robot trialRobot() {
    const Robot thesis = Robot::thesis();
    return Robot("trial", "units", {Vec2(0, 0), Vec2(900, 1558.85), Vec2(-900, 1558.85)}, {700, 700, 700},
                 {900, 900, 900}, {thesis.platform(0), thesis.platform(1), thesis.platform(2)});
}

}  // namespace

class TestWorkspaceOverlay : public QObject {
    Q_OBJECT
private slots:
    void rasterAreaMatchesTheCoreOnRandomRobots();
    void trialRobotIsFilledWherePStands();
};

void TestWorkspaceOverlay::rasterAreaMatchesTheCoreOnRandomRobots() {
    test::RandomRobots rnd(1107);
    int compared = 0, withInner = 0;
    for (int trial = 0; trial < 200 && compared < 20; ++trial) {
        const Robot robot = rnd.robot();
        const double phi = rnd.uniform(-kPi, kPi);
        const Workspace ws = constantOrientationWorkspace(robot, phi);
        if (ws.boundary.empty()) continue;
        const int size = 1200;
        const ViewTransform t = fitWorkspace(ws, size);
        // Too small a workspace for 1 % on this raster: its edge pixels alone would exceed it.
        if (ws.area * t.scale() * t.scale() < 40000) continue;
        const double raster = rasterArea(ws, t, size);
        QVERIFY2(std::abs(raster - ws.area) <= 0.01 * ws.area,
                 qPrintable(QStringLiteral("trial %1: raster %2, core %3").arg(trial).arg(raster).arg(ws.area)));
        ++compared;
        withInner += std::any_of(ws.boundary.begin(), ws.boundary.end(), [](const Arc& a) { return !a.outer; });
    }
    QVERIFY2(compared >= 15, qPrintable(QStringLiteral("%1 compared, %2 with inner arcs").arg(compared).arg(withInner)));
    QVERIFY(withInner >= 5);  // the case that was filled wrongly
}

void TestWorkspaceOverlay::trialRobotIsFilledWherePStands() {
    const Robot robot = trialRobot();
    const Pose pose{0, 1000, degToRad(150)};
    const Workspace ws = constantOrientationWorkspace(robot, pose.phi);
    QVERIFY(std::any_of(ws.boundary.begin(), ws.boundary.end(), [](const Arc& a) { return !a.outer; }));
    const ViewTransform t = fitWorkspace(ws, 1000);
    QVERIFY(std::abs(rasterArea(ws, t, 1000) - ws.area) <= 0.01 * ws.area);

    // The scene as the view draws it: the pixel under P is workspace green, not background.
    RobotModel model;
    QVERIFY(model.setRobot(robot, RobotSource::preset("trial")));
    QVERIFY(model.setPose(pose));
    RobotScene scene(&model);
    scene.options() = SceneOptions{};
    scene.options().grid = false;
    scene.options().legend = false;
    scene.options().ghosts = false;
    scene.options().workspace = true;
    QImage withOverlay(1000, 1000, QImage::Format_RGB32), without(1000, 1000, QImage::Format_RGB32);
    {
        QPainter p(&withOverlay);
        scene.paint(p, t);
    }
    scene.options().workspace = false;
    {
        QPainter p(&without);
        scene.paint(p, t);
    }
    // Around P, where the robot stands: the points inside the workspace are green (the robot
    // is drawn over some of them), those outside are left as they were.
    int inside = 0, green = 0, outside = 0, untouched = 0;
    for (int k = 0; k < 2000; ++k) {
        const double a = 2 * kPi * k / 2000.0, r = 0.4 * robot.size() * std::sqrt((k % 97) / 97.0);
        const Vec2 probe(pose.x + r * std::cos(a), pose.y + r * std::sin(a));
        const QPoint at = t.toScreen(probe).toPoint();
        const QColor on = withOverlay.pixelColor(at), off = without.pixelColor(at);
        const Pose there{probe.x(), probe.y(), pose.phi};
        if (inWorkspace(robot, there)) {
            ++inside;
            green += on != off && on.green() > on.red() && on.green() > on.blue();
        } else {
            ++outside;
            untouched += on == off;
        }
    }
    QVERIFY(inside > 1000);
    QVERIFY2(green > 0.7 * inside, qPrintable(QStringLiteral("%1 of %2 green").arg(green).arg(inside)));
    QVERIFY(untouched >= 0.9 * outside);
}

QTEST_MAIN(TestWorkspaceOverlay)
#include "test_workspace_overlay.moc"

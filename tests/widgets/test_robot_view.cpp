// The live view with real mouse and wheel events: dragging P, the rotation handle and a
// crank; an unreachable drag; zoom and pan.

#include "robot_scene.h"
#include "robot_view.h"

#include <QNativeGestureEvent>
#include <QPointingDevice>
#include <QTest>
#include <QWheelEvent>

using namespace rrr;

namespace {

QPoint screen(const RobotView& view, const Vec2& world) { return view.transform().toScreen(world).toPoint(); }

// A drag in several moves, as a hand does.
void drag(QWidget* w, QPoint from, QPoint to, int steps = 6) {
    QTest::mousePress(w, Qt::LeftButton, {}, from);
    for (int k = 1; k <= steps; ++k) QTest::mouseMove(w, from + (to - from) * k / steps);
    QTest::mouseRelease(w, Qt::LeftButton, {}, to);
}

void wheel(QWidget* w, QPoint at, int delta, Qt::KeyboardModifiers mods) {
    QWheelEvent e(QPointF(at), QPointF(w->mapToGlobal(at)), QPoint(), QPoint(0, delta), Qt::NoButton, mods,
                  Qt::NoScrollPhase, false);
    QApplication::sendEvent(w, &e);
}

}  // namespace

class TestRobotView : public QObject {
    Q_OBJECT
private slots:
    void init();
    void cleanup();
    void dragPointFollows();
    void dragToUnreachableKeepsPose();
    void rotationHandleTurnsPlatform();
    void shiftWheelTurnsPlatform();
    void dragCrankTurnsIt();
    void wheelZoomsAboutCursor();
    void dragEmptySpacePans();
    void pinchZooms();
    void fitShowsTheWholeRobot();
    void everyFailingChainIsDrawnRed();
    void workspaceLayerIsTheSameDirectOrCached();

private:
    RobotModel* m_model = nullptr;
    RobotView* m_view = nullptr;
};

void TestRobotView::workspaceLayerIsTheSameDirectOrCached() {
    // The workspace is painted over the cached grid on a frame whose φ is new, and from a cached
    // grid + workspace image once φ holds; all of these frames must look the same.
    RobotModel model;
    RobotScene scene(&model);
    scene.options().workspace = true;
    const ViewTransform t(QRectF(0, 0, 640, 480), 0.2, Vec2(0, 1000));
    const auto frame = [&] {
        QImage image(640, 480, QImage::Format_RGB32);
        QPainter p(&image);
        scene.paint(p, t);
        return image;
    };
    const QImage direct = frame();   // new φ: painted straight over the grid
    const QImage building = frame(); // same φ again: the cached image is made
    const QImage cached = frame();   // and then reused
    QCOMPARE(building, direct);
    QCOMPARE(cached, direct);
    const Pose turned{model.pose().x, model.pose().y, model.pose().phi + degToRad(10)};
    QVERIFY(model.setPose(turned));
    const QImage other = frame();
    QVERIFY(other != direct);
    QCOMPARE(frame(), other);
    QCOMPARE(frame(), other);
    // Without the overlay only the grid layer is drawn: the frames differ.
    scene.options().workspace = false;
    QVERIFY(frame() != other);
}

void TestRobotView::everyFailingChainIsDrawnRed() {
    // Drawn without the inline message, which may cover a crank.
    m_view->scene().options().message = false;
    const auto crankColours = [this] {
        const QImage shot = m_view->grab().toImage();
        const Configuration& c = m_model->configuration();
        std::array<QColor, 3> colours;
        for (int i = 0; i < 3; ++i) {
            // A point on the crank, clear of the joint circles at both ends.
            const Vec2 a = m_model->robot().base(i);
            const Vec2 tip = m_model->robot().crankTip(i, c.angles.crank[i]);
            colours[i] = shot.pixelColor(screen(*m_view, a + 0.5 * (tip - a)) * shot.devicePixelRatio());
        }
        return colours;
    };
    const auto red = [](const QColor& c) { return c.red() > 180 && c.green() < 90 && c.blue() < 90; };
    for (const QColor& c : crankColours()) QVERIFY2(!red(c), qPrintable(c.name()));
    // All three chains fail far to the right, and all three are marked.
    QVERIFY(!m_model->setPose(Pose{9999.0, 1000.0, degToRad(150.0)}));
    QCoreApplication::processEvents();
    const auto failing = crankColours();
    for (int i = 0; i < 3; ++i) QVERIFY2(red(failing[i]), qPrintable(QStringLiteral("chain %1: %2").arg(i + 1).arg(failing[i].name())));
}

void TestRobotView::init() {
    m_model = new RobotModel;
    m_view = new RobotView(m_model);
    m_view->resize(900, 700);
    m_view->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_view));
    m_view->fitToRobot();
}

void TestRobotView::cleanup() {
    delete m_view;
    delete m_model;
}

void TestRobotView::dragPointFollows() {
    const Pose start = m_model->pose();
    const QPoint from = screen(*m_view, Vec2(start.x, start.y));
    QCOMPARE(m_view->scene().hitTest(from, m_view->transform()), SceneHandle::Point);
    const QPoint to = from + QPoint(40, -25);
    drag(m_view, from, to);
    const Vec2 expected = m_view->transform().toWorld(to);
    const double pixel = 1.0 / m_view->transform().scale();
    QVERIFY2(std::hypot(m_model->pose().x - expected.x(), m_model->pose().y - expected.y()) < 1.5 * pixel,
             qPrintable(QStringLiteral("%1 %2 vs %3 %4").arg(m_model->pose().x).arg(m_model->pose().y).arg(expected.x()).arg(expected.y())));
    QCOMPARE(m_model->pose().phi, start.phi);
    QVERIFY(!m_model->issue());
    QVERIFY(m_model->trace().size() > 3);  // every move solved, not only the release
}

void TestRobotView::dragToUnreachableKeepsPose() {
    const Pose start = m_model->pose();
    const QPoint from = screen(*m_view, Vec2(start.x, start.y));
    // First a little way (reachable), then far below the base (unreachable).
    const QPoint near = from + QPoint(10, 10);
    const QPoint far = screen(*m_view, Vec2(start.x, start.y - 4000.0));
    QTest::mousePress(m_view, Qt::LeftButton, {}, from);
    QTest::mouseMove(m_view, near);
    const Pose lastGood = m_model->pose();
    QVERIFY(std::abs(lastGood.x - start.x) > 0.0);
    QTest::mouseMove(m_view, far);
    QVERIFY(m_model->issue());
    QVERIFY(m_model->issue()->chain >= 0);
    QVERIFY2(m_model->issue()->text.contains(QStringLiteral("chain")), qPrintable(m_model->issue()->text));
    QCOMPARE(m_model->pose().x, lastGood.x);
    QCOMPARE(m_model->pose().y, lastGood.y);
    QVERIFY(m_view->failedTarget());
    // While the button is held, the message is drawn inline in the view, in its dark red
    // text, in the lower third, clear of the corners (legend, scale bar).
    const auto messagePixels = [this] {
        const QImage shot = m_view->grab().toImage();
        int count = 0;
        for (int y = shot.height() * 2 / 3; y < shot.height(); ++y) {
            for (int x = 0; x < shot.width(); ++x) {
                const QColor c = shot.pixelColor(x, y);
                if (std::abs(c.red() - 0x99) < 30 && c.green() < 60 && c.blue() < 60) ++count;
            }
        }
        return count;
    };
    const int textPixels = messagePixels();
    {
        // Where the message is: the scene with it against the scene without it.
        SceneHighlight h;
        h.failedTarget = m_view->failedTarget();
        const auto render = [&](bool hidden) {
            QImage image(m_view->size(), QImage::Format_RGB32);
            QPainter p(&image);
            h.hideMessage = hidden;
            m_view->scene().paint(p, m_view->transform(), h);
            return image;
        };
        const QImage with = render(false), without = render(true);
        QRect box;
        for (int y = 0; y < with.height(); ++y)
            for (int x = 0; x < with.width(); ++x)
                if (with.pixel(x, y) != without.pixel(x, y)) box |= QRect(x, y, 1, 1);
        QVERIFY(!box.isEmpty());
        QVERIFY2(box.left() >= m_view->width() / 5 - 1 && box.right() <= m_view->width() * 4 / 5 + 1 &&
                     box.top() > m_view->height() / 2,
                 qPrintable(QStringLiteral("message box %1,%2 %3×%4 in a %5×%6 view")
                                .arg(box.left()).arg(box.top()).arg(box.width()).arg(box.height())
                                .arg(m_view->width()).arg(m_view->height())));
    }
    QTest::mouseRelease(m_view, Qt::LeftButton, {}, far);
    QCOMPARE(m_model->pose().y, lastGood.y);
    // Released: the robot stays at its last valid pose, the message and the dashed target go.
    QVERIFY(!m_view->failedTarget());
    QVERIFY2(messagePixels() < 10, "the message is still drawn");
    QVERIFY(m_model->issue());  // the panels still say why
    QVERIFY2(textPixels > 50, qPrintable(QString::number(textPixels)));
    // Moving back into reach clears it.
    drag(m_view, screen(*m_view, Vec2(lastGood.x, lastGood.y)), screen(*m_view, Vec2(start.x, start.y)));
    QVERIFY(!m_model->issue());
    QVERIFY(!m_view->failedTarget());
}

void TestRobotView::rotationHandleTurnsPlatform() {
    const Pose start = m_model->pose();
    const QPoint handle = m_view->scene().rotationHandle(m_view->transform()).toPoint();
    QCOMPARE(m_view->scene().hitTest(handle, m_view->transform()), SceneHandle::Rotation);
    // Move the handle to straight above P: φ = 90°.
    const QPoint p = screen(*m_view, Vec2(start.x, start.y));
    const QPoint above = p + QPoint(0, -120);
    drag(m_view, handle, above, 10);
    QVERIFY2(std::abs(wrapPi(m_model->pose().phi - degToRad(90.0))) < degToRad(0.6),
             qPrintable(QString::number(radToDeg(m_model->pose().phi))));
    QCOMPARE(m_model->pose().x, start.x);
    QCOMPARE(m_model->pose().y, start.y);
}

void TestRobotView::shiftWheelTurnsPlatform() {
    const Pose start = m_model->pose();
    const double scale = m_view->transform().scale();
    wheel(m_view, QPoint(450, 350), 240, Qt::ShiftModifier);
    QVERIFY(std::abs(wrapPi(m_model->pose().phi - start.phi - 2 * RobotView::kWheelRotation)) < 1e-12);
    QCOMPARE(m_view->transform().scale(), scale);
}

void TestRobotView::dragCrankTurnsIt() {
    const Configuration& c = m_model->configuration();
    const double start = c.angles.crank[1];
    const Vec2 base = m_model->robot().base(1);
    const Vec2 tip = m_model->robot().crankTip(1, start);
    QCOMPARE(m_view->scene().hitTest(screen(*m_view, tip), m_view->transform()), SceneHandle::Crank1);
    const double target = start + degToRad(6.0);
    const Vec2 to = base + m_model->robot().crank(1) * Vec2(std::cos(target), std::sin(target));
    drag(m_view, screen(*m_view, tip), screen(*m_view, to));
    const double pixelAngle = 1.0 / m_view->transform().toPixels(m_model->robot().crank(1));
    QVERIFY2(std::abs(wrapPi(m_model->cranks().theta[1] - target)) < 2 * pixelAngle,
             qPrintable(QString::number(radToDeg(m_model->cranks().theta[1]))));
    QVERIFY(!m_model->issue());
    // The other cranks did not move; the platform did.
    QCOMPARE(m_model->cranks().theta[0], c.angles.crank[0]);
}

void TestRobotView::wheelZoomsAboutCursor() {
    const QPoint at(300, 200);
    const Vec2 before = m_view->transform().toWorld(at);
    const double scale = m_view->transform().scale();
    const Pose pose = m_model->pose();
    wheel(m_view, at, 120, Qt::NoModifier);
    QVERIFY(m_view->transform().scale() > scale * 1.2);
    const Vec2 after = m_view->transform().toWorld(at);
    QVERIFY((after - before).norm() < 1e-9 * m_model->robot().size());
    QCOMPARE(m_model->pose().phi, pose.phi);
    wheel(m_view, at, -120, Qt::NoModifier);
    QVERIFY(std::abs(m_view->transform().scale() - scale) < 1e-12 * scale);
}

void TestRobotView::dragEmptySpacePans() {
    // A corner far from the robot.
    const QPoint from(880, 20);
    QCOMPARE(m_view->scene().hitTest(from, m_view->transform()), SceneHandle::None);
    const Vec2 centre = m_view->transform().center();
    const Pose pose = m_model->pose();
    drag(m_view, from, from + QPoint(-100, 50));
    const Vec2 moved = m_view->transform().center() - centre;
    QVERIFY(std::abs(moved.x() - 100.0 / m_view->transform().scale()) < 1e-9);
    QVERIFY(std::abs(moved.y() - 50.0 / m_view->transform().scale()) < 1e-9);
    QCOMPARE(m_model->pose().x, pose.x);
}

void TestRobotView::pinchZooms() {
    const double scale = m_view->transform().scale();
    const QPointF at(400, 300);
    const Vec2 before = m_view->transform().toWorld(at);
    QNativeGestureEvent pinch(Qt::ZoomNativeGesture, QPointingDevice::primaryPointingDevice(), 2, at, at,
                              m_view->mapToGlobal(at), 0.5, QPointF());
    QApplication::sendEvent(m_view, &pinch);
    QVERIFY(std::abs(m_view->transform().scale() - 1.5 * scale) < 1e-9 * scale);
    QVERIFY((m_view->transform().toWorld(at) - before).norm() < 1e-9 * m_model->robot().size());
}

void TestRobotView::fitShowsTheWholeRobot() {
    wheel(m_view, QPoint(100, 100), 1200, Qt::NoModifier);
    m_view->fitToRobot();
    const QRectF vp(m_view->rect());
    for (int i = 0; i < 3; ++i) {
        QVERIFY(vp.contains(m_view->transform().toScreen(m_model->robot().base(i))));
        QVERIFY(vp.contains(m_view->transform().toScreen(m_model->robot().platformJoint(m_model->pose(), i))));
    }
}

QTEST_MAIN(TestRobotView)
#include "test_robot_view.moc"

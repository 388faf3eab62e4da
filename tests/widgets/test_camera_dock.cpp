// The Camera dock in the main window, offscreen, on a video of rendered frames of a known
// platform pose: the picture with its markers, the measured pose, the camera layer in the
// robot view, the status bar's model − camera offsets, Set zero from camera on the simulated
// machine, a source that dies mid-run, and a clean stop on close.
#include "main_window.h"

#include "camera_feed.h"
#include "camera_image.h"
#include "camera_layer.h"
#include "camera_panel.h"
#include "camera_zero.h"
#include "machine_panel.h"
#include "robot_model.h"
#include "robot_view.h"
#include "scene_video.h"

#include "control/machine_controller.h"
#include "io/session_file.h"
#include "kinematics/inverse.h"

#include <QAction>
#include <QCheckBox>
#include <QDeadlineTimer>
#include <QDir>
#include <QDockWidget>
#include <QFileInfo>
#include <QLineEdit>
#include <QLabel>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>

#include <opencv2/imgcodecs.hpp>

#include <fstream>

using namespace rrr;
using rrr::studio::MainWindow;

namespace {

// The platform as the frames show it, and the model's pose: the offset the status bar must show.
const Pose kSeen{12.5, 205.0, degToRad(17.0)};
const Pose kModel{14.0, 203.0, degToRad(17.8)};

// Pixels of the camera layer's colour in an image of the view.
int layerPixels(const QImage& image) {
    const QColor c = measuredPlatformColour();
    int n = 0;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            const QColor p = image.pixelColor(x, y);
            n += std::abs(p.red() - c.red()) < 10 && std::abs(p.green() - c.green()) < 10 && std::abs(p.blue() - c.blue()) < 10;
        }
    }
    return n;
}

// The numbers of "… Δx 1.50, Δy -2.00 mm, Δφ 0.800°".
std::vector<double> numbers(const QString& text) {
    std::vector<double> out;
    static const QRegularExpression number(QStringLiteral("-?\\d+\\.\\d+"));
    for (auto it = number.globalMatch(text); it.hasNext();) out.push_back(it.next().captured().toDouble());
    return out;
}

}  // namespace

class TestCameraDock : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void measuresTheVideoAndDrawsTheLayer();
    void setZeroFromCameraOnTheSimulatedMachine();
    void refusalsAreExplained();
    void aSourceThatDiesSaysSo();
    void closingStopsTheWorker();
    void aBusyGuiDropsFramesInsteadOfQueueing();

private:
    QTemporaryDir m_dir;
    QString m_setup;
    QString m_video;
};

void TestCameraDock::initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QSettings().clear();
    QVERIFY(m_dir.isValid());
    const vision::CameraSetup setup = vision::testing::sceneSetup();
    m_setup = m_dir.filePath(QStringLiteral("setup.json"));
    std::ofstream(m_setup.toStdString()) << vision::setupToJson(setup);
    m_video = m_dir.filePath(QStringLiteral("seen.avi"));
    QVERIFY(vision::testing::writeSceneVideo(m_video.toStdString(), setup, std::vector<Pose>(4, kSeen)));
}

void TestCameraDock::measuresTheVideoAndDrawsTheLayer() {
    RobotModel model;
    QVERIFY(!model.loadRobot(QStringLiteral("prototype")));
    QVERIFY(model.setPose(kModel));
    CameraFeed feed;
    MainWindow w(&model, QStringLiteral("en"), {.camera = &feed});
    w.resize(1400, 900);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QDockWidget* dock = w.findChild<QDockWidget*>(QStringLiteral("cameraDock"));
    QVERIFY(dock);
    dock->raise();
    CameraPanel* panel = w.cameraPanel();
    QVERIFY(panel && w.cameraFeed() == &feed);
    // The View menu has the dock and the layer.
    QAction* layer = w.findChild<QAction*>(QStringLiteral("showCamera"));
    QVERIFY(layer && layer->isChecked());
    QVERIFY(!w.cameraOffsetLabel()->isVisible());

    QVERIFY(!panel->startButton()->isEnabled());  // no setup yet
    QCOMPARE(panel->openSetup(m_setup), std::nullopt);
    panel->setSource(vision::SourceKind::Video, m_video);
    panel->loopBox()->setChecked(true);
    QVERIFY(panel->startButton()->isEnabled());
    panel->startButton()->click();
    QTRY_VERIFY_WITH_TIMEOUT(feed.framesTaken() >= 6, 20000);  // looped past the end
    QCOMPARE(feed.phase(), CameraFeed::Phase::Running);
    QVERIFY(feed.measuredPose());

    // The picture with every marker outlined, base and platform apart.
    QCOMPARE(panel->imageView()->image().size(), QSize(1280, 720));
    QCOMPARE(panel->imageView()->baseMarkersShown(), 4);
    QCOMPARE(panel->imageView()->platformMarkersShown(), 3);
    QVERIFY2(panel->statusLabel()->text().contains(QStringLiteral("All markers seen")), qPrintable(panel->statusLabel()->text()));
    QVERIFY2(panel->statusLabel()->text().contains(QStringLiteral("video seen.avi")), qPrintable(panel->statusLabel()->text()));
    QVERIFY2(panel->poseLabel()->text().contains(QStringLiteral("x = 12.")), qPrintable(panel->poseLabel()->text()));
    QVERIFY(panel->errorLabel()->text().contains(QStringLiteral("px")));
    QVERIFY(panel->rateLabel()->text().contains(QStringLiteral("frames/s")));
    const Pose m = *feed.measuredPose();
    QVERIFY(std::abs(m.x - kSeen.x) < 0.3 && std::abs(m.y - kSeen.y) < 0.3 && std::abs(m.phi - kSeen.phi) < degToRad(0.15));

    // The status bar: model − measured, in mm and degrees, matching the known offset.
    QTRY_VERIFY(w.cameraOffsetLabel()->isVisible());
    const QString offset = w.cameraOffsetLabel()->text();
    QVERIFY2(offset.startsWith(QStringLiteral("Model − camera")), qPrintable(offset));
    const std::vector<double> d = numbers(offset);
    QCOMPARE(d.size(), std::size_t(3));
    QVERIFY2(std::abs(d[0] - (kModel.x - kSeen.x)) < 0.3, qPrintable(offset));
    QVERIFY2(std::abs(d[1] - (kModel.y - kSeen.y)) < 0.3, qPrintable(offset));
    QVERIFY2(std::abs(d[2] - radToDeg(kModel.phi - kSeen.phi)) < 0.15, qPrintable(offset));

    // The layer: drawn in its colour, gone when switched off; saved in the session.
    QVERIFY(w.view()->scene().measuredPose().has_value());
    const int on = layerPixels(w.view()->grab().toImage());
    QVERIFY2(on > 100, qPrintable(QString::number(on)));
    layer->trigger();
    QCOMPARE(layerPixels(w.view()->grab().toImage()), 0);
    bool saved = false, savedOn = true;
    for (const auto& [name, shown] : w.currentSession().overlays) {
        if (name == "camera") saved = true, savedOn = shown;
    }
    QVERIFY(saved && !savedOn);
    Session shown;
    shown.overlays.emplace_back("camera", true);
    w.applySessionView(shown);
    QVERIFY(layer->isChecked() && w.view()->scene().options().camera);

    // A picture of the dock, to look at.
    feed.setPaused(true);
    QCOMPARE(feed.phase(), CameraFeed::Phase::Paused);
    dock->setFloating(true);
    dock->resize(520, 720);
    QTest::qWait(50);
    const QString shot = QDir(QDir::tempPath()).filePath(QStringLiteral("rrr_camera_dock.png"));
    QVERIFY(dock->grab().save(shot));
    w.grab().save(QDir(QDir::tempPath()).filePath(QStringLiteral("rrr_camera_window.png")));
    feed.stop();
    QCOMPARE(feed.phase(), CameraFeed::Phase::Stopped);
    QVERIFY(feed.measuredPose());  // the last frame stays
}

void TestCameraDock::setZeroFromCameraOnTheSimulatedMachine() {
    RobotModel model;
    QVERIFY(!model.loadRobot(QStringLiteral("prototype")));
    QVERIFY(model.setPose(kModel));
    control::MachineSession session(nullptr, false);
    control::MachineController controller(&session, std::nullopt);
    CameraFeed feed;
    MainWindow w(&model, QStringLiteral("en"), {.camera = &feed}, {.controller = &controller});
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    CameraPanel* panel = w.cameraPanel();
    QPushButton* zero = panel->zeroButton();
    QVERIFY(zero);
    QVERIFY(!zero->isEnabled());
    QVERIFY2(zero->toolTip().contains(QStringLiteral("connect a machine")), qPrintable(zero->toolTip()));

    QCOMPARE(panel->openSetup(m_setup), std::nullopt);
    panel->setSource(vision::SourceKind::Video, m_video);
    panel->loopBox()->setChecked(true);
    QCOMPARE(panel->start(), std::nullopt);
    QTRY_VERIFY_WITH_TIMEOUT(feed.freshPose().has_value(), 20000);
    QVERIFY(!zero->isEnabled());  // measured, but no machine

    session.useSimulated();
    session.machine()->connectMachine();
    QTRY_VERIFY(session.machine()->state() == drive::MachineState::Idle);
    QTRY_VERIFY(zero->isEnabled());
    // Connected: the status bar compares the machine's pose now.
    QTRY_VERIFY(w.cameraOffsetLabel()->text().startsWith(QStringLiteral("Machine − camera")));

    // Never a single frame: right after the average starts again there is nothing to act on.
    QCOMPARE(panel->averageFramesBox()->value(), 10);
    feed.restartAverage();
    const std::optional<QString> early = panel->setZeroFromCamera();
    QVERIFY2(early && early->contains(QStringLiteral("averaged 0 of 10 frames")), qPrintable(early.value_or(QString())));
    QTRY_VERIFY_WITH_TIMEOUT(zero->isEnabled(), 20000);
    QVERIFY2(panel->averageLabel()->text().startsWith(QStringLiteral("Averaged over 10 of 10 frames")),
             qPrintable(panel->averageLabel()->text()));

    // The pose acted on is the average shown: pause (the frame in hand arrives), then set zero.
    QSignalSpy holding(&feed, &CameraFeed::holding);
    feed.setPaused(true);
    QTRY_COMPARE_WITH_TIMEOUT(holding.count(), 1, 10000);
    QVERIFY(feed.averagedPose() && feed.averagedPose()->frames == 10);
    const Pose measured = feed.averagedPose()->pose;
    QSignalSpy finished(&controller, &control::MachineController::zeroFinished);
    zero->click();
    QTRY_COMPARE(finished.count(), 1);
    QVERIFY2(finished.at(0).at(0).value<drive::RequestOutcome>().confirmed(), qPrintable(finished.at(0).at(0).value<drive::RequestOutcome>().detail));
    QVERIFY(controller.zeroed());
    QTRY_VERIFY(panel->messageLabel()->text().startsWith(QStringLiteral("Zero set from the camera")));

    // The commanded cranks are the measured pose's, in the model's working mode, first turn...
    const IkModeResult ik = solveInverse(model.robot(), measured, model.workingMode());
    QVERIFY(ik.status == Status::Ok);
    const IkModeResult truth = solveInverse(model.robot(), kSeen, model.workingMode());
    QVERIFY(truth.status == Status::Ok);
    for (int i = 0; i < 3; ++i) {
        const double commanded = controller.commanded()[i];
        QVERIFY(commanded >= 0 && commanded < 360);
        QVERIFY2(std::abs(commanded - radToDeg(wrapTwoPi(ik.solution.angles.crank[i]))) < 1e-6, qPrintable(QString::number(commanded)));
        // ...and those of the pose the frames were rendered at, within what the camera measures.
        QVERIFY2(std::abs(commanded - radToDeg(wrapTwoPi(truth.solution.angles.crank[i]))) < 0.2, qPrintable(QString::number(commanded)));
    }
    // The machine reports those cranks, rounded to its steps.
    QTRY_VERIFY(model.machineCranks().has_value());
    for (int i = 0; i < 3; ++i) {
        const double reported = radToDeg(wrapTwoPi(model.machineCranks()->theta[i]));
        const double halfStep = 0.5 / session.motors()[static_cast<std::size_t>(i)].stepsPerDegree();
        QVERIFY2(std::abs(reported - controller.commanded()[i]) <= halfStep + 1e-9, qPrintable(QString::number(reported)));
    }

    // The new zero moved the machine's reported cranks: the average started again and, the
    // feed paused, stays empty, so the button is off at once.
    QTRY_VERIFY_WITH_TIMEOUT(!zero->isEnabled(), 5000);
    QVERIFY2(zero->toolTip().contains(QStringLiteral("averaged 0 of 10 frames")), qPrintable(zero->toolTip()));
    // A paused feed goes stale too, and then says so first.
    QTRY_VERIFY_WITH_TIMEOUT(zero->toolTip().contains(QStringLiteral("older than")), 5000);
    const std::optional<QString> stale = panel->setZeroFromCamera();
    QVERIFY(stale && stale->contains(QStringLiteral("older than")));
    session.machine()->disconnectMachine();
}

void TestCameraDock::refusalsAreExplained() {
    RobotModel model;
    QVERIFY(!model.loadRobot(QStringLiteral("prototype")));
    // Out of reach: the chain and by how much.
    const auto far = CameraZero::cranksFor(model.robot(), model.workingMode(), Pose{0, 900, 0});
    const QString* why = std::get_if<QString>(&far);
    QVERIFY(why);
    QVERIFY2(why->contains(QStringLiteral("out of reach in working mode")) && why->contains(QStringLiteral("beyond the reach of chain")),
             qPrintable(*why));
    const auto near = CameraZero::cranksFor(model.robot(), model.workingMode(), kSeen);
    QVERIFY(std::holds_alternative<drive::CrankDegrees>(near));

    // No measurement, no machine.
    control::MachineSession session(nullptr, false);
    control::MachineController controller(&session, std::nullopt);
    CameraFeed feed;
    CameraPanel panel(&feed, &model, &controller);
    session.useSimulated();
    session.machine()->connectMachine();
    QTRY_VERIFY(session.machine()->state() == drive::MachineState::Idle);
    const std::optional<QString> none = panel.setZeroFromCamera();
    QVERIFY(none && none->contains(QStringLiteral("no camera measurement")));
    QVERIFY(panel.messageLabel()->text().contains(QStringLiteral("refused")));

    // The last run's setup and source came back with the new panel.
    QVERIFY(feed.hasSetup());
    QCOMPARE(feed.setupPath(), QFileInfo(m_setup).absoluteFilePath());
    QCOMPARE(panel.findChild<QLineEdit*>(QStringLiteral("cameraLocation"))->text(), m_video);
    QVERIFY(panel.loopBox()->isChecked());

    // A bad setup names the field and changes nothing.
    const QString bad = m_dir.filePath(QStringLiteral("bad_setup.json"));
    std::ofstream(bad.toStdString()) << R"({"camera": {"matrix": [[1,0,0],[0,1,0],[0,0,1]], "distortion": [0,0,0,0,0], "size": [640, 480]}, "base_markers": []})";
    const std::optional<QString> refused = panel.openSetup(bad);
    QVERIFY(refused && refused->contains(QStringLiteral("base_markers")));
    QCOMPARE(feed.setupPath(), QFileInfo(m_setup).absoluteFilePath());
    QCOMPARE(feed.setup()->baseMarkers.size(), std::size_t(4));
    session.machine()->disconnectMachine();

    // Without any setup there is no start.
    QSettings().remove(QStringLiteral("camera"));
    CameraFeed bare;
    CameraPanel fresh(&bare, &model);
    QVERIFY(!bare.hasSetup());
    QVERIFY(!fresh.startButton()->isEnabled());
    const std::optional<QString> noSetup = fresh.start();
    QVERIFY(noSetup && noSetup->contains(QStringLiteral("setup file")));
}

void TestCameraDock::aSourceThatDiesSaysSo() {
    RobotModel model;
    QVERIFY(!model.loadRobot(QStringLiteral("prototype")));
    CameraFeed feed;
    CameraPanel panel(&feed, &model);
    panel.show();
    QCOMPARE(panel.openSetup(m_setup), std::nullopt);
    // A folder whose second picture is broken: the first is measured, then the run fails naming it.
    const QString folder = m_dir.filePath(QStringLiteral("frames"));
    QVERIFY(QDir().mkpath(folder));
    const vision::CameraSetup setup = vision::testing::sceneSetup();
    const vision::SyntheticCamera synth(setup.camera);
    QVERIFY(cv::imwrite(QDir(folder).filePath(QStringLiteral("f1.png")).toStdString(),
                        synth.render(vision::testing::videoCamera(), vision::sceneTextures(setup, kSeen))));
    std::ofstream(QDir(folder).filePath(QStringLiteral("f2.png")).toStdString()) << "not a picture";
    panel.setSource(vision::SourceKind::Folder, folder);
    QCOMPARE(panel.start(), std::nullopt);
    QTRY_COMPARE_WITH_TIMEOUT(feed.phase(), CameraFeed::Phase::Failed, 20000);
    QVERIFY2(feed.message().contains(QStringLiteral("f2.png")), qPrintable(feed.message()));
    QVERIFY(panel.statusLabel()->text().startsWith(QStringLiteral("Failed: image ")));
    QVERIFY(feed.measuredPose());  // the good frame before it stays
    QVERIFY(panel.startButton()->isEnabled());

    // A source that cannot be opened fails the same way, naming it.
    panel.setSource(vision::SourceKind::Camera, QStringLiteral("/dev/video97"));
    QCOMPARE(panel.start(), std::nullopt);
    QTRY_COMPARE(feed.phase(), CameraFeed::Phase::Failed);
    QVERIFY2(panel.statusLabel()->text().contains(QStringLiteral("/dev/video97: no such device")), qPrintable(panel.statusLabel()->text()));
    // A frame of another size than the setup's camera.
    const QString small = m_dir.filePath(QStringLiteral("small"));
    QVERIFY(QDir().mkpath(small));
    QVERIFY(cv::imwrite(QDir(small).filePath(QStringLiteral("a.png")).toStdString(), cv::Mat(480, 640, CV_8UC1, cv::Scalar(128))));
    panel.setSource(vision::SourceKind::Folder, small);
    QCOMPARE(panel.start(), std::nullopt);
    QTRY_COMPARE(feed.phase(), CameraFeed::Phase::Failed);
    QVERIFY2(feed.message().contains(QStringLiteral("is 640×480 pixels; the setup's camera is calibrated at 1280×720")),
             qPrintable(feed.message()));
}

void TestCameraDock::closingStopsTheWorker() {
    RobotModel model;
    QVERIFY(!model.loadRobot(QStringLiteral("prototype")));
    CameraFeed feed;
    {
        MainWindow w(&model, QStringLiteral("en"), {.camera = &feed});
        w.show();
        QCOMPARE(w.cameraPanel()->openSetup(m_setup), std::nullopt);
        w.cameraPanel()->setSource(vision::SourceKind::Video, m_video);
        w.cameraPanel()->loopBox()->setChecked(true);
        QCOMPARE(w.cameraPanel()->start(), std::nullopt);
        QTRY_VERIFY_WITH_TIMEOUT(feed.framesTaken() >= 2, 20000);
        QVERIFY(w.close());
        QCOMPARE(feed.phase(), CameraFeed::Phase::Stopped);
        QVERIFY(!feed.active());
    }
    // A feed of its own goes with its window, worker and all.
    {
        MainWindow w(&model, QStringLiteral("en"));
        QVERIFY(w.cameraFeed());
        QCOMPARE(w.cameraPanel()->openSetup(m_setup), std::nullopt);
        w.cameraPanel()->setSource(vision::SourceKind::Video, m_video);
        w.cameraPanel()->loopBox()->setChecked(true);
        QCOMPARE(w.cameraPanel()->start(), std::nullopt);
        QTRY_VERIFY_WITH_TIMEOUT(w.cameraFeed()->framesTaken() >= 1, 20000);
    }
}

void TestCameraDock::aBusyGuiDropsFramesInsteadOfQueueing() {
    CameraWorker worker(vision::testing::sceneSetup(), {vision::SourceKind::Video, m_video.toStdString()}, true);
    QThread thread;
    worker.moveToThread(&thread);
    int ready = 0;
    QObject receiver;
    connect(&worker, &CameraWorker::frameReady, &receiver, [&ready] { ++ready; });
    connect(&thread, &QThread::started, &worker, &CameraWorker::run);
    thread.start();
    // The GUI thread busy until the worker has measured five frames: it goes on measuring,
    // keeping only the latest.
    const QDeadlineTimer deadline(20000);
    while (worker.measured() < 5 && !deadline.hasExpired()) QThread::msleep(5);
    QVERIFY(worker.measured() >= 5);
    QCoreApplication::processEvents();
    QCOMPARE(ready, 1);  // one notification waited, however many frames were measured
    std::optional<CameraFrame> frame = worker.take();
    QVERIFY(frame.has_value());
    QVERIFY2(frame->dropped >= 3, qPrintable(QString::number(frame->dropped)));
    QVERIFY(frame->index >= 0 && frame->index < 4);
    QVERIFY(frame->rate_hz > 0);
    QVERIFY(frame->measurement.status == vision::MeasureStatus::Ok);
    QVERIFY(!worker.take().has_value());  // taken once
    // Taken: the next frame notifies again.
    QTRY_VERIFY(ready >= 2);
    worker.requestStop();
    thread.quit();
    QVERIFY(thread.wait(5000));
}

QTEST_MAIN(TestCameraDock)
#include "test_camera_dock.moc"

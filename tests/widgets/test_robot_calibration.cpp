// Robot calibration in the studio, offscreen: the dialog on the simulated machine with a
// synthetic camera that sees a perturbed prototype (samples by hand, an automatic collection
// to its end, cancelled, or cut short by the camera or the machine), the identification
// against calibrateRobot's own, the calibrated robot saved, read back and used (undoably);
// the Camera dock's feed as the collector's camera on rendered videos; the window's entries.
#include "main_window.h"

#include "calibration_samples.h"
#include "camera_feed.h"
#include "camera_panel.h"
#include "document_history.h"
#include "feed_pose_camera.h"
#include "robot_calibration_dialog.h"
#include "robot_calibrator.h"
#include "robot_model.h"
#include "scene_video.h"

#include "control/machine_controller.h"
#include "control/machine_session.h"
#include "io/robot_file.h"
#include "io/samples_file.h"
#include "kinematics/forward.h"

#include <QAction>
#include <QElapsedTimer>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <fstream>
#include <random>

using namespace rrr;

namespace {

// The simulated machine, fast, zeroed at the thesis home cranks (they assemble the prototype
// in working mode +++ too).
struct Machine {
    control::MachineSession session{nullptr, false};
    control::MachineController controller{&session, std::nullopt};
    Machine() {
        drive::MotorSet motors = session.motors();
        for (auto& m : motors) {
            m.maxSpeed_deg_s = 720;
            m.accel_deg_s2 = 7200;
        }
        QVERIFY(!session.setMotors(motors));
        session.useSimulated();
        session.machine()->connectMachine();
        QVERIFY(QTest::qWaitFor([&] { return session.machine()->state() == drive::MachineState::Idle; }, 5000));
        QSignalSpy zero(&controller, &control::MachineController::zeroFinished);
        QVERIFY(!controller.setZero(control::MachineController::homeCranks()));
        QVERIFY(zero.size() == 1 || zero.wait(2000));
        QVERIFY(controller.zeroed());
    }
};

// A camera over the perturbed ("real") prototype: where it stands at the machine's commanded
// cranks (plus its crank zero offsets), with Gaussian noise of known σ, answered a little
// later as a camera would. From measurement `failAt` on (counting from 0) it sees no platform.
class SyntheticCamera : public control::PoseCamera {
public:
    SyntheticCamera(const control::MachineController& c, vision::testing::RealRobot real) : m_controller(c), m_real(std::move(real)) {}
    void measure(std::function<void(const control::PoseReading&)> done) override {
        control::PoseReading r;
        const int index = calls++;
        if (failAt >= 0 && index >= failAt) {
            r.message = "platform markers not found: 10, 11, 12";
        } else {
            Cranks commanded;
            for (int i = 0; i < 3; ++i) commanded.theta[i] = degToRad(m_controller.commanded()[static_cast<std::size_t>(i)]);
            // The nominal robot's assembly in +++ says which of the real one's is meant.
            std::optional<Pose> nominal;
            for (const FkSolution& s : solveForward(m_nominal, commanded).solutions)
                if (s.mode.toString() == "+++") nominal = s.pose;
            const std::optional<Pose> truth = nominal ? vision::testing::realPose(m_real, commanded, *nominal) : std::nullopt;
            if (!truth) {
                r.message = "the synthetic robot does not assemble there";
            } else {
                std::normal_distribution<double> mm(0.0, kSigma_mm), rad(0.0, degToRad(kSigma_deg));
                r.ok = true;
                r.pose = Pose{truth->x + mm(m_rng), truth->y + mm(m_rng), truth->phi + rad(m_rng)};
                r.covariance = Eigen::Vector3d(kSigma_mm * kSigma_mm, kSigma_mm * kSigma_mm, std::pow(degToRad(kSigma_deg), 2)).asDiagonal();
            }
        }
        QTimer::singleShot(5, [done = std::move(done), r] { done(r); });
    }
    static constexpr double kSigma_mm = 0.02, kSigma_deg = 0.01;
    int calls = 0;
    int failAt = -1;

private:
    const control::MachineController& m_controller;
    vision::testing::RealRobot m_real;
    Robot m_nominal = presetRobot("prototype");
    std::mt19937 m_rng{7};
};

vision::testing::RealRobot realRobot() {
    std::mt19937 rng(11);
    return vision::testing::perturbedPrototype(rng, 1.5, 1.0);
}


}  // namespace

class TestRobotCalibration : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void takesASampleByHand();
    void collectsIdentifiesSavesAndUses();
    void cancelMidCollectionKeepsTheSamples();
    void aCameraFailureSaysWhichPoseAndKeepsTheSamples();
    void aLostMachineSaysWhichPose();
    void badSamplesFilesAreNamed();
    void theFeedMeasuresTheNextFrame();
    void theFeedSaysWhyItCannotMeasure();
    void theWindowOpensTheDialog();

private:
    QTemporaryDir m_dir;
    QString m_setup, m_hiddenSetup, m_video;
};

void TestRobotCalibration::initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QSettings().clear();
    QVERIFY(m_dir.isValid());
    const vision::CameraSetup setup = vision::testing::sceneSetup();
    m_setup = m_dir.filePath(QStringLiteral("setup.json"));
    std::ofstream(m_setup.toStdString()) << vision::setupToJson(setup);
    // The same scene with platform markers the frames do not show.
    vision::CameraSetup hidden = setup;
    for (std::size_t k = 0; k < hidden.platformMarkers.size(); ++k) hidden.platformMarkers[k].id = 20 + static_cast<int>(k);
    m_hiddenSetup = m_dir.filePath(QStringLiteral("hidden.json"));
    std::ofstream(m_hiddenSetup.toStdString()) << vision::setupToJson(hidden);
    m_video = m_dir.filePath(QStringLiteral("seen.avi"));
    QVERIFY(vision::testing::writeSceneVideo(m_video.toStdString(), setup, std::vector<Pose>(4, Pose{12.5, 205.0, degToRad(17.0)})));
}

void TestRobotCalibration::takesASampleByHand() {
    RobotModel model;
    QVERIFY(!model.loadRobot(QStringLiteral("prototype")));
    Machine m;
    SyntheticCamera camera(m.controller, realRobot());
    RobotCalibrationDialog dialog(&model, &m.controller, nullptr, &camera);
    dialog.show();
    QVERIFY(dialog.takeButton()->isEnabled());
    QSignalSpy taken(dialog.calibrator(), &RobotCalibrator::sampleTaken);
    dialog.takeButton()->click();
    QVERIFY(taken.wait(2000));
    QCOMPARE(dialog.samplesTable()->rowCount(), 1);
    // The row holds the commanded cranks and the measured pose with its σ.
    const CalibrationEntry& e = dialog.calibrator()->entries().front();
    QCOMPARE(e.origin, CalibrationEntry::Origin::Hand);
    for (int i = 0; i < 3; ++i) QCOMPARE(radToDeg(e.sample.commanded.theta[i]), m.controller.commanded()[static_cast<std::size_t>(i)]);
    QCOMPARE(dialog.samplesTable()->item(0, 1)->text(), QString::number(m.controller.commanded()[0], 'f', 3));
    QCOMPARE(dialog.samplesTable()->item(0, 4)->text(), QString::number(e.sample.measured.x, 'f', 3));
    QCOMPARE(dialog.samplesTable()->item(0, 7)->text(), QString::number(SyntheticCamera::kSigma_mm, 'f', 4));
    QVERIFY(dialog.samplesTable()->item(0, 0)->text().contains(QStringLiteral("by hand")));

    // While the machine moves, no sample: the button says why.
    QVERIFY(!m.controller.moveBy({5.0, 0.0, 0.0}, 30.0));
    QTRY_VERIFY(!dialog.takeButton()->isEnabled());
    QVERIFY2(dialog.takeButton()->toolTip().startsWith(QStringLiteral("Not now")), qPrintable(dialog.takeButton()->toolTip()));
    QVERIFY(dialog.calibrator()->takeSample().has_value());
    QTRY_VERIFY_WITH_TIMEOUT(dialog.takeButton()->isEnabled(), 5000);
    // A second one, where the machine stands now.
    dialog.takeButton()->click();
    QVERIFY(taken.wait(2000));
    QCOMPARE(dialog.samplesTable()->rowCount(), 2);
    QVERIFY(std::abs(radToDeg(dialog.calibrator()->entries()[1].sample.commanded.theta[0]) - (9.0 + 5.0)) < 1e-9);

    // A camera that sees no platform: nothing added, the message says why.
    camera.failAt = camera.calls;
    QSignalSpy failed(dialog.calibrator(), &RobotCalibrator::failed);
    dialog.takeButton()->click();
    QVERIFY(failed.wait(2000));
    QCOMPARE(dialog.samplesTable()->rowCount(), 2);
    QVERIFY2(dialog.messageLabel()->text().contains(QStringLiteral("platform markers not found")), qPrintable(dialog.messageLabel()->text()));

    // Remove selected.
    dialog.samplesTable()->selectRow(0);
    dialog.removeButton()->click();
    QCOMPARE(dialog.samplesTable()->rowCount(), 1);
    QVERIFY(std::abs(radToDeg(dialog.calibrator()->entries()[0].sample.commanded.theta[0]) - 14.0) < 1e-9);

    // Without a connected machine there is nothing to take.
    m.session.machine()->disconnectMachine();
    QTRY_VERIFY(!dialog.takeButton()->isEnabled());
    QVERIFY(dialog.calibrator()->whyNoSample().has_value());
}

void TestRobotCalibration::collectsIdentifiesSavesAndUses() {
    RobotModel model;
    QVERIFY(!model.loadRobot(QStringLiteral("prototype")));
    DocumentHistory history(&model, nullptr);
    Machine m;
    const vision::testing::RealRobot real = realRobot();
    SyntheticCamera camera(m.controller, real);
    RobotCalibrationDialog dialog(&model, &m.controller, nullptr, &camera);
    dialog.show();
    QCOMPARE(dialog.collectionMode().toString(), std::string("+++"));
    constexpr int kPoses = 16;
    dialog.posesSpin()->setValue(kPoses);
    dialog.speedSpin()->setValue(360);
    QVERIFY(!dialog.identifyButton()->isEnabled());
    QSignalSpy finished(dialog.calibrator(), &RobotCalibrator::collectionFinished);
    QSignalSpy planned(dialog.calibrator(), &RobotCalibrator::planned);
    QElapsedTimer planning;
    planning.start();
    dialog.collectButton()->click();
    // Planning runs on a worker thread: the click returns at once.
    QCOMPARE(dialog.calibrator()->phase(), RobotCalibrator::Phase::Planning);
    QVERIFY(dialog.cancelButton()->isEnabled());
    QVERIFY(!dialog.collectButton()->isEnabled());
    QVERIFY(planned.wait(120000));
    qInfo("planning %d poses: %lld ms", kPoses, static_cast<long long>(planning.elapsed()));
    QVERIFY(finished.wait(180000));
    const auto outcome = finished.at(0).at(0).value<control::CollectOutcome>();
    QVERIFY2(outcome.end == control::CollectEnd::Done, qPrintable(finished.at(0).at(1).toString()));
    QCOMPARE(dialog.samplesTable()->rowCount(), kPoses);
    QCOMPARE(dialog.progressBar()->value(), kPoses);
    QCOMPARE(dialog.progressBar()->maximum(), kPoses);
    for (int k = 0; k < kPoses; ++k) {
        QCOMPARE(dialog.calibrator()->entries()[static_cast<std::size_t>(k)].pose, k);
        QVERIFY(dialog.samplesTable()->item(k, 0)->text().contains(QStringLiteral("pose %1").arg(k + 1)));
    }
    QVERIFY(dialog.messageLabel()->text().contains(QStringLiteral("Collected %1 samples").arg(kPoses)));

    // Identify: the same result as calibrateRobot on the same samples, near the real robot.
    QVERIFY(dialog.identifyButton()->isEnabled());
    QSignalSpy identified(dialog.calibrator(), &RobotCalibrator::identified);
    dialog.identifyButton()->click();
    QCOMPARE(dialog.calibrator()->phase(), RobotCalibrator::Phase::Identifying);
    QVERIFY(identified.wait(60000));
    qInfo("identification from %d samples: %.0f ms", kPoses, dialog.calibrator()->identifyMs());
    const RobotCalibration direct = calibrateRobot(model.robot(), dialog.calibrator()->samples());
    const RobotCalibration& got = *dialog.calibrator()->result();
    QVERIFY2(got.ok, got.message.c_str());
    QCOMPARE(got.rank, direct.rank);
    QCOMPARE(got.parameters.size(), direct.parameters.size());
    QCOMPARE(dialog.parametersTable()->rowCount(), kCalibrationParameters);
    for (std::size_t k = 0; k < got.parameters.size(); ++k) {
        QCOMPARE(got.parameters[k].calibrated, direct.parameters[k].calibrated);
        QCOMPARE(got.parameters[k].identified, direct.parameters[k].identified);
        const int row = static_cast<int>(k);
        QCOMPARE(dialog.parametersTable()->item(row, 0)->text(), QString::fromStdString(got.parameters[k].name));
        QCOMPARE(dialog.parametersTable()->item(row, 1)->text(), got.parameters[k].identified ? QStringLiteral("identified")
                                                                                           : QStringLiteral("fixed (not identifiable)"));
    }
    // The perturbation is recovered: lengths of the identified geometry within 0.1 mm of the real ones.
    const Robot& cal = *got.robot;
    for (int i = 0; i < 3; ++i) {
        QVERIFY2(std::abs(cal.crank(i) - real.robot.crank(i)) < 0.1, qPrintable(QString::number(cal.crank(i) - real.robot.crank(i))));
        QVERIFY2(std::abs(cal.link(i) - real.robot.link(i)) < 0.1, qPrintable(QString::number(cal.link(i) - real.robot.link(i))));
        QVERIFY(std::abs(wrapPi(got.crankOffsets[static_cast<std::size_t>(i)] - real.offsets[static_cast<std::size_t>(i)])) < degToRad(0.05));
    }
    QVERIFY(got.after.rmsPosition < 0.1 * got.before.rmsPosition);
    const QString report = dialog.reportLabel()->text();
    QVERIFY2(report.contains(QStringLiteral("rank %1").arg(got.rank)), qPrintable(report));
    QVERIFY(report.contains(QStringLiteral("condition")));
    QVERIFY(report.contains(QStringLiteral("Pose error before: RMS %1 mm").arg(QString::number(got.before.rmsPosition, 'f', 4))));
    QVERIFY(report.contains(QStringLiteral("Pose error after: RMS %1 mm").arg(QString::number(got.after.rmsPosition, 'f', 4))));

    // Save the samples and the calibrated robot; both read back.
    const QString samplesPath = m_dir.filePath(QStringLiteral("collected.csv"));
    QCOMPARE(dialog.saveSamples(samplesPath), std::nullopt);
    const auto back = loadSamplesFile(samplesPath.toStdString());
    QCOMPARE(back.size(), static_cast<std::size_t>(kPoses));
    QVERIFY(back[3].covariance.has_value());
    QVERIFY(std::abs(back[3].measured.x - dialog.calibrator()->entries()[3].sample.measured.x) < 1e-6);
    const QString robotPath = m_dir.filePath(QStringLiteral("calibrated.json"));
    QVERIFY(dialog.saveRobotButton()->isEnabled());
    QCOMPARE(dialog.saveRobot(robotPath), std::nullopt);
    const Robot saved = loadRobotFile(robotPath.toStdString());
    for (int i = 0; i < 3; ++i) {
        QCOMPARE(saved.crank(i), cal.crank(i));
        QCOMPARE(saved.link(i), cal.link(i));
        QCOMPARE(saved.base(i), cal.base(i));
        QCOMPARE(saved.platform(i), cal.platform(i));
    }
    // The prototype's tool point comes along.
    QCOMPARE(saved.tools().size(), model.robot().tools().size());

    // Use in the studio: the document takes it, one undo step gives the nominal robot back.
    const Robot nominal = model.robot();
    QCOMPARE(dialog.useInStudio(), std::nullopt);
    QCOMPARE(model.robot().crank(0), cal.crank(0));
    QCOMPARE(model.robot().link(2), cal.link(2));
    QVERIFY(history.stack()->canUndo());
    history.stack()->undo();
    QCOMPARE(model.robot().crank(0), nominal.crank(0));
    QCOMPARE(model.robot().link(2), nominal.link(2));

    // Loading the samples back gives the same identification.
    QCOMPARE(dialog.loadSamples(samplesPath), std::nullopt);
    QCOMPARE(dialog.samplesTable()->rowCount(), kPoses);
    QVERIFY(!dialog.calibrator()->result().has_value());
    QVERIFY(dialog.samplesTable()->item(0, 0)->text().contains(QStringLiteral("file")));
}

void TestRobotCalibration::cancelMidCollectionKeepsTheSamples() {
    RobotModel model;
    QVERIFY(!model.loadRobot(QStringLiteral("prototype")));
    Machine m;
    SyntheticCamera camera(m.controller, realRobot());
    RobotCalibrationDialog dialog(&model, &m.controller, nullptr, &camera);
    dialog.posesSpin()->setValue(12);
    dialog.speedSpin()->setValue(90);
    QSignalSpy progress(dialog.calibrator(), &RobotCalibrator::progress);
    QSignalSpy finished(dialog.calibrator(), &RobotCalibrator::collectionFinished);
    QCOMPARE(dialog.collect(), std::nullopt);
    QVERIFY(QTest::qWaitFor([&] { return dialog.calibrator()->entries().size() >= 2 && m.session.machine()->isMoving(); }, 120000));
    const int measured = static_cast<int>(dialog.calibrator()->entries().size());
    dialog.cancelButton()->click();
    // The move is cut short at once, by the E-stop, not finished first.
    QVERIFY(!m.session.machine()->isMoving());
    QVERIFY(m.controller.estopLatched());
    QVERIFY(finished.size() == 1 || finished.wait(30000));
    const auto outcome = finished.at(0).at(0).value<control::CollectOutcome>();
    QCOMPARE(outcome.end, control::CollectEnd::Cancelled);
    // What was measured stays.
    const int kept = dialog.samplesTable()->rowCount();
    QCOMPARE(kept, measured);
    QCOMPARE(static_cast<int>(dialog.calibrator()->entries().size()), kept);
    QVERIFY2(dialog.messageLabel()->text().startsWith(QStringLiteral("Cancelled at pose %1").arg(kept + 1)),
             qPrintable(dialog.messageLabel()->text()));
    QCOMPARE(m.session.machine()->state(), drive::MachineState::Idle);
    QVERIFY(!dialog.cancelButton()->isEnabled());
    // Latched: no new collection until the E-stop is cleared.
    QVERIFY(!dialog.collectButton()->isEnabled());
    m.controller.clearEstop();
    QTRY_VERIFY(dialog.collectButton()->isEnabled());
}

void TestRobotCalibration::aCameraFailureSaysWhichPoseAndKeepsTheSamples() {
    RobotModel model;
    QVERIFY(!model.loadRobot(QStringLiteral("prototype")));
    Machine m;
    SyntheticCamera camera(m.controller, realRobot());
    camera.failAt = 3;
    RobotCalibrationDialog dialog(&model, &m.controller, nullptr, &camera);
    dialog.posesSpin()->setValue(10);
    dialog.speedSpin()->setValue(360);
    QSignalSpy finished(dialog.calibrator(), &RobotCalibrator::collectionFinished);
    QCOMPARE(dialog.collect(), std::nullopt);
    QVERIFY(finished.wait(180000));
    const auto outcome = finished.at(0).at(0).value<control::CollectOutcome>();
    QCOMPARE(outcome.end, control::CollectEnd::MeasureFailed);
    QCOMPARE(outcome.pose, 3);
    QCOMPARE(dialog.samplesTable()->rowCount(), 3);
    const QString text = dialog.messageLabel()->text();
    QVERIFY2(text.startsWith(QStringLiteral("Stopped at pose 4: no measurement: platform markers not found: 10, 11, 12; samples kept: 3.")),
             qPrintable(text));
}

void TestRobotCalibration::aLostMachineSaysWhichPose() {
    RobotModel model;
    QVERIFY(!model.loadRobot(QStringLiteral("prototype")));
    Machine m;
    SyntheticCamera camera(m.controller, realRobot());
    RobotCalibrationDialog dialog(&model, &m.controller, nullptr, &camera);
    dialog.posesSpin()->setValue(10);
    dialog.speedSpin()->setValue(60);
    QSignalSpy finished(dialog.calibrator(), &RobotCalibrator::collectionFinished);
    // The link drops while the machine moves to the third pose.
    QObject::connect(dialog.calibrator(), &RobotCalibrator::progress, [&](int done, int) {
        if (done == 2) QTimer::singleShot(0, [&] { m.session.machine()->disconnectMachine(); });
    });
    QCOMPARE(dialog.collect(), std::nullopt);
    QVERIFY(finished.wait(180000));
    const auto outcome = finished.at(0).at(0).value<control::CollectOutcome>();
    QVERIFY2(outcome.end == control::CollectEnd::MachineLost || outcome.end == control::CollectEnd::MoveFailed,
             qPrintable(finished.at(0).at(1).toString()));
    QCOMPARE(outcome.pose, 2);
    QCOMPARE(dialog.samplesTable()->rowCount(), 2);
    QVERIFY2(dialog.messageLabel()->text().startsWith(QStringLiteral("Stopped at pose 3: ")), qPrintable(finished.at(0).at(1).toString() + QStringLiteral(" / ") + dialog.messageLabel()->text()));
    QVERIFY(dialog.messageLabel()->text().endsWith(QStringLiteral("samples kept: 2.")));
}

void TestRobotCalibration::badSamplesFilesAreNamed() {
    RobotModel model;
    RobotCalibrationDialog dialog(&model, nullptr, nullptr);
    const QString path = m_dir.filePath(QStringLiteral("bad.csv"));
    std::ofstream(path.toStdString()) << "t1,t3,t5,x,y,phi\n1,2,3,4,5,6\n1,2,3,4,five,6\n";
    const std::optional<QString> why = dialog.loadSamples(path);
    QVERIFY(why.has_value());
    QVERIFY2(why->contains(QStringLiteral("bad.csv: line 3 (y): expected a number, got 'five'")), qPrintable(*why));
    QCOMPARE(dialog.samplesTable()->rowCount(), 0);
    // Without a machine or a camera only files give samples.
    QVERIFY(!dialog.takeButton()->isEnabled());
    QVERIFY(!dialog.collectButton()->isEnabled());
    QVERIFY(dialog.identify().has_value());
    QVERIFY(!dialog.useButton()->isEnabled());
}

void TestRobotCalibration::theFeedMeasuresTheNextFrame() {
    CameraFeed feed;
    QCOMPARE(feed.loadSetup(m_setup), std::nullopt);
    QCOMPARE(feed.start({vision::SourceKind::Video, m_video.toStdString()}, true), std::nullopt);
    QTRY_VERIFY_WITH_TIMEOUT(feed.measuredPose().has_value(), 20000);
    FeedPoseCamera camera(&feed);
    QSignalSpy frames(&feed, &CameraFeed::frameChanged);
    std::optional<control::PoseReading> got;
    const auto asked = std::chrono::steady_clock::now();
    std::chrono::steady_clock::time_point grabbed;
    camera.measure([&](const control::PoseReading& r) {
        got = r;
        grabbed = feed.latest()->grabbed;
    });
    QCOMPARE(camera.pending(), 1);
    QTRY_VERIFY_WITH_TIMEOUT(got.has_value(), 10000);
    // Answered by a frame grabbed after the request, not the one shown when it was made.
    QVERIFY(grabbed > asked);
    QVERIFY(frames.count() >= 1);
    QVERIFY2(got->ok, got->message.c_str());
    QVERIFY(std::abs(got->pose.x - 12.5) < 0.5 && std::abs(got->pose.y - 205.0) < 0.5);
    QVERIFY(std::abs(radToDeg(wrapPi(got->pose.phi - degToRad(17.0)))) < 0.3);
    QVERIFY(got->covariance.has_value());
    QVERIFY((*got->covariance)(0, 0) > 0);
    QCOMPARE(camera.pending(), 0);
    feed.stop();
}

void TestRobotCalibration::theFeedSaysWhyItCannotMeasure() {
    CameraFeed feed;
    FeedPoseCamera camera(&feed);
    std::optional<control::PoseReading> got;
    const auto keep = [&](const control::PoseReading& r) { got = r; };
    // Not started: at once.
    camera.measure(keep);
    QVERIFY(got && !got->ok);
    QVERIFY2(QString::fromStdString(got->message).contains(QStringLiteral("not running")), got->message.c_str());

    // Running, but the frames do not show the setup's platform markers: which ones.
    QCOMPARE(feed.loadSetup(m_hiddenSetup), std::nullopt);
    QCOMPARE(feed.start({vision::SourceKind::Video, m_video.toStdString()}, true), std::nullopt);
    QTRY_VERIFY_WITH_TIMEOUT(feed.latest().has_value(), 20000);
    got.reset();
    camera.measure(keep);
    QTRY_VERIFY_WITH_TIMEOUT(got.has_value(), 10000);
    QVERIFY(!got->ok);
    QVERIFY2(QString::fromStdString(got->message).contains(QStringLiteral("20, 21, 22")), got->message.c_str());

    // Paused: no frame comes, the timeout says so.
    QSignalSpy holding(&feed, &CameraFeed::holding);
    feed.setPaused(true);
    QTRY_COMPARE_WITH_TIMEOUT(holding.count(), 1, 10000);  // what the worker had in hand has arrived
    camera.setTimeout(std::chrono::milliseconds(300));
    got.reset();
    camera.measure(keep);
    QVERIFY(!got.has_value());
    QTRY_VERIFY_WITH_TIMEOUT(got.has_value(), 5000);
    QVERIFY(!got->ok);
    QCOMPARE(QString::fromStdString(got->message), QStringLiteral("no frame from the camera in 0.3 s (it is paused)"));

    // Stopped while waiting: at once, saying so.
    QSignalSpy resumed(&feed, &CameraFeed::frameChanged);
    feed.setPaused(false);
    QTRY_VERIFY_WITH_TIMEOUT(resumed.count() >= 1, 10000);  // the worker has left its pause
    camera.setTimeout(FeedPoseCamera::kTimeout);
    got.reset();
    feed.setPaused(true);
    QTRY_COMPARE_WITH_TIMEOUT(holding.count(), 2, 10000);
    camera.measure(keep);
    feed.stop();
    QVERIFY(got.has_value());
    QVERIFY2(QString::fromStdString(got->message).contains(QStringLiteral("stopped")), got->message.c_str());
}

void TestRobotCalibration::theWindowOpensTheDialog() {
    RobotModel model;
    CameraFeed feed;
    studio::MainWindow w(&model, QStringLiteral("en"), {.camera = &feed});
    w.show();
    QAction* action = w.findChild<QAction*>(QStringLiteral("calibrateRobot"));
    QVERIFY(action);
    action->trigger();
    auto* dialog = w.findChild<RobotCalibrationDialog*>();
    QVERIFY(dialog && dialog->isVisible());
    dialog->close();
    QVERIFY(!dialog->isVisible());
    // The Camera dock's button opens the same dialog again.
    QPushButton* button = w.cameraPanel()->calibrateRobotButton();
    QVERIFY(button);
    button->click();
    QCOMPARE(w.findChildren<RobotCalibrationDialog*>().size(), qsizetype(1));
    QVERIFY(dialog->isVisible());
}

QTEST_MAIN(TestRobotCalibration)
#include "test_robot_calibration.moc"

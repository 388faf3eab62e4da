// The Camera dock's tools in the main window, offscreen: camera calibration from ChArUco
// pictures rendered here through a known camera (used and rejected pictures, the camera
// recovered, the setup file's camera section written with its markers kept, reloaded in the
// feed), bad folders and too few views, Cancel; and the marker sheets written and read back.
#include "main_window.h"

#include "camera_calibration_dialog.h"
#include "camera_feed.h"
#include "camera_panel.h"
#include "charuco_board_fields.h"
#include "charuco_images.h"
#include "marker_sheet_dialog.h"
#include "robot_model.h"
#include "scene_video.h"

#include "vision/camera_file.h"
#include "vision/markers.h"
#include "vision/sheet.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QElapsedTimer>
#include <QFile>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <fstream>
#include <iterator>

using namespace rrr;
using rrr::studio::MainWindow;

namespace {

std::string readAll(const QString& path) {
    std::ifstream in(path.toStdString(), std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

// A table row's cells by picture name.
QStringList row(const QTableWidget* table, const QString& picture) {
    for (int r = 0; r < table->rowCount(); ++r) {
        if (table->item(r, 0)->text() != picture) continue;
        QStringList cells;
        for (int c = 0; c < table->columnCount(); ++c) cells << table->item(r, c)->text();
        return cells;
    }
    return {};
}

QAction* toolsAction(MainWindow& w, const char* name) {
    for (QAction* menu : w.menuBar()->actions()) {
        if (!menu->menu() || menu->menu()->objectName() != QLatin1String("toolsMenu")) continue;
        for (QAction* a : menu->menu()->actions())
            if (a->objectName() == QLatin1String(name)) return a;
    }
    return nullptr;
}

}  // namespace

class TestCameraTools : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void calibratesAndWritesTheSetup();
    void badFoldersAndTooFewViewsSaySo();
    void cancelStopsTheRun();
    void savesFramesAndReloadsARunningFeed();
    void printsTheSetupsMarkers();
    void printsTheBoardAndRefusesBadInput();

private:
    // Sets the board and folder as a user types them, clicks Calibrate, waits for the end.
    static void calibrate(CameraCalibrationDialog* d, const QString& folder, const vision::CharucoBoardSpec& board);

    QTemporaryDir m_dir;
    QString m_shots;   // 20 views, a blank picture, a file that is no picture, a smaller picture
    QString m_few;     // 2 views and a blank one
    QString m_setup;   // the test scene's markers with a wrong camera
};

void TestCameraTools::initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QSettings().clear();
    QVERIFY(m_dir.isValid());
    const vision::CameraModel truth = vision::testing::sceneCamera();
    m_shots = m_dir.filePath(QStringLiteral("shots"));
    m_few = m_dir.filePath(QStringLiteral("few"));
    QVERIFY(QDir().mkpath(m_shots) && QDir().mkpath(m_few));
    const auto views = vision::testing::charucoViews(truth, 7, 5, 30, 22, 20);
    for (const auto& [name, image] : views) QVERIFY(cv::imwrite(QDir(m_shots).filePath(QString::fromStdString(name)).toStdString(), vision::matOf(image)));
    const cv::Mat blank(720, 1280, CV_8U, cv::Scalar(180));
    QVERIFY(cv::imwrite(QDir(m_shots).filePath(QStringLiteral("blank.png")).toStdString(), blank));
    std::ofstream(QDir(m_shots).filePath(QStringLiteral("broken.png")).toStdString()) << "not a picture";
    QVERIFY(cv::imwrite(QDir(m_shots).filePath(QStringLiteral("small.png")).toStdString(), cv::Mat(480, 640, CV_8U, cv::Scalar(90))));
    for (int i = 0; i < 2; ++i) QVERIFY(cv::imwrite(QDir(m_few).filePath(QString::fromStdString(views[static_cast<std::size_t>(i)].first)).toStdString(), vision::matOf(views[static_cast<std::size_t>(i)].second)));
    QVERIFY(cv::imwrite(QDir(m_few).filePath(QStringLiteral("blank.png")).toStdString(), blank));

    vision::CameraSetup setup = vision::testing::sceneSetup();
    setup.camera.matrix << 500, 0, 600, 0, 500, 300, 0, 0, 1;
    setup.camera.distortion = {};
    m_setup = m_dir.filePath(QStringLiteral("setup.json"));
    std::ofstream(m_setup.toStdString()) << vision::setupToJson(setup);
}

void TestCameraTools::calibrate(CameraCalibrationDialog* d, const QString& folder, const vision::CharucoBoardSpec& board) {
    d->folderEdit()->setText(folder);
    CharucoBoardFields* f = d->boardFields();
    f->colsSpin()->setValue(board.cols);
    f->rowsSpin()->setValue(board.rows);
    f->squareSpin()->setValue(board.square);
    f->markerSpin()->setValue(board.marker);
    QSignalSpy done(d->job(), &CameraCalibrationJob::finished);
    QTest::mouseClick(d->calibrateButton(), Qt::LeftButton);
    if (!d->job()->running()) return;  // refused at once: the message says why
    QVERIFY(!d->calibrateButton()->isEnabled() && d->cancelButton()->isEnabled());
    QVERIFY(done.wait(120000) || done.count() == 1);
    QVERIFY(!d->job()->running());
}

void TestCameraTools::calibratesAndWritesTheSetup() {
    RobotModel model;
    QVERIFY(!model.loadRobot(QStringLiteral("prototype")));
    CameraFeed feed;
    MainWindow w(&model, QStringLiteral("en"), {.camera = &feed});
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    CameraPanel* panel = w.cameraPanel();
    QCOMPARE(panel->openSetup(m_setup), std::nullopt);
    const std::string before = readAll(m_setup);

    // The Tools menu and the dock's button open the same dialog.
    QAction* fromMenu = toolsAction(w, "calibrateCamera");
    QVERIFY(fromMenu);
    fromMenu->trigger();
    auto* d = w.findChild<CameraCalibrationDialog*>(QStringLiteral("cameraCalibrationDialog"));
    QVERIFY(d && d->isVisible());
    d->close();
    QTest::mouseClick(panel->calibrateButton(), Qt::LeftButton);
    QVERIFY(d->isVisible());
    QCOMPARE(w.findChildren<CameraCalibrationDialog*>().size(), 1);
    // The default board is the one the sheet prints.
    const vision::CharucoBoardSpec shown = d->boardFields()->board();
    QCOMPARE(shown.cols, vision::kDefaultCharucoBoard.cols);
    QCOMPARE(shown.square, vision::kDefaultCharucoBoard.square);
    QVERIFY(!d->writeButton()->isEnabled());

    QElapsedTimer clock;
    clock.start();
    calibrate(d, m_shots, {7, 5, 30, 22});
    qInfo("23 pictures (20 views) calibrated in %lld ms", static_cast<long long>(clock.elapsed()));
    QVERIFY2(d->camera().has_value(), qPrintable(d->messageLabel()->text()));
    // Every picture is listed: used ones with their error, rejected ones with the reason.
    const QTableWidget* table = d->picturesTable();
    QCOMPARE(table->rowCount(), 23);
    QVERIFY2(row(table, QStringLiteral("view3.png")).value(3).startsWith(QStringLiteral("used, 0.")),
             qPrintable(row(table, QStringLiteral("view3.png")).join(QLatin1Char('|'))));
    QCOMPARE(row(table, QStringLiteral("view3.png")).value(1), QStringLiteral("17"));
    QCOMPARE(row(table, QStringLiteral("blank.png")).value(3), QStringLiteral("rejected: no board markers found"));
    QCOMPARE(row(table, QStringLiteral("broken.png")).value(3), QStringLiteral("rejected: cannot be read as an image"));
    QVERIFY2(row(table, QStringLiteral("small.png")).value(3).contains(QStringLiteral("640×480 px, the first picture 1280×720")),
             qPrintable(row(table, QStringLiteral("small.png")).value(3)));
    const QString result = d->resultLabel()->text();
    QVERIFY2(result.contains(QStringLiteral("px RMS over 20 of 23 pictures")), qPrintable(result));
    QVERIFY2(result.contains(QStringLiteral("Camera 1280×720 px: fx 8")), qPrintable(result));
    QVERIFY(result.contains(QStringLiteral("Distortion: k1 -0.1")));

    // The camera the pictures were rendered through, recovered. Seen here: fx and fy 0.06 %
    // off, cx and cy within 0.6 px (OpenCV's own σ of them is a few tenths of a pixel); the
    // renderer's 0.6 px blur and 2-level noise leave a small bias. The bounds, 0.5 % and 4 px,
    // are about eight times that and still a camera that measures the platform within the
    // README's 0.1 mm: the base markers fix the camera's pose, so a focal length a little off
    // moves the camera along its axis, hardly the points found on the plane.
    const vision::CameraModel truth = vision::testing::sceneCamera();
    const vision::CameraModel& cam = *d->camera();
    qInfo("fx %.2f fy %.2f cx %.2f cy %.2f (truth 820 818 645.5 356.25)", cam.matrix(0, 0), cam.matrix(1, 1), cam.matrix(0, 2),
          cam.matrix(1, 2));
    QCOMPARE(cam.width, 1280);
    QCOMPARE(cam.height, 720);
    QVERIFY(std::abs(cam.matrix(0, 0) - truth.matrix(0, 0)) < 0.005 * truth.matrix(0, 0));
    QVERIFY(std::abs(cam.matrix(1, 1) - truth.matrix(1, 1)) < 0.005 * truth.matrix(1, 1));
    QVERIFY(std::abs(cam.matrix(0, 2) - truth.matrix(0, 2)) < 4);
    QVERIFY(std::abs(cam.matrix(1, 2) - truth.matrix(1, 2)) < 4);
    // Undistortion as the true lens's over the picture (k1..k3 trade off against each other).
    const std::vector<Eigen::Vector2d> px{{150, 100}, {1130, 100}, {150, 620}, {1130, 620}, {640, 360}};
    const auto a = vision::normalisePixels(truth, px), b = vision::normalisePixels(cam, px);
    for (std::size_t i = 0; i < px.size(); ++i) {
        const double off = (a[i] - b[i]).norm() * truth.matrix(0, 0);
        qInfo("undistortion off by %.3f px at (%.0f, %.0f)", off, px[i].x(), px[i].y());
        QVERIFY2(off < 1.5, qPrintable(QString::number(off)));
    }

    // A picture of the dialog, to look at.
    d->grab().save(QDir(QDir::tempPath()).filePath(QStringLiteral("rrr_camera_calibration.png")));

    // Written into the setup: the camera replaced, the markers as they were, read back.
    QVERIFY(d->writeButton()->isEnabled());
    QVERIFY(!d->reloadButton()->isEnabled());
    QString suggested;
    d->setSetupChooser([&](const QString& s) {
        suggested = s;
        return m_setup;
    });
    QTest::mouseClick(d->writeButton(), Qt::LeftButton);
    QCOMPARE(suggested, m_setup);  // the dock's setup is offered
    QVERIFY2(d->messageLabel()->text().contains(QStringLiteral("its markers are kept")), qPrintable(d->messageLabel()->text()));
    const vision::CameraSetup written = vision::loadSetupFile(m_setup.toStdString());
    QVERIFY(vision::sameCamera(written.camera, cam));
    const auto old = nlohmann::json::parse(before), now = nlohmann::json::parse(readAll(m_setup));
    for (const char* key : {"dictionary", "base_markers", "platform_markers"}) QVERIFY2(now.at(key) == old.at(key), key);
    QVERIFY(now.at("camera") != old.at("camera"));
    // The feed still has the old camera until reloaded.
    QCOMPARE(feed.setup()->camera.matrix(0, 0), 500.0);
    QVERIFY(d->reloadButton()->isEnabled());
    QTest::mouseClick(d->reloadButton(), Qt::LeftButton);
    QVERIFY(vision::sameCamera(feed.setup()->camera, cam));
    QVERIFY2(d->messageLabel()->text().contains(QStringLiteral("measures with setup.json now")), qPrintable(d->messageLabel()->text()));

    // A new file gets the camera alone, and says it has no markers yet; nothing to reload.
    const QString fresh = m_dir.filePath(QStringLiteral("camera-only.json"));
    d->setSetupChooser([&](const QString&) { return fresh; });
    QTest::mouseClick(d->writeButton(), Qt::LeftButton);
    QVERIFY2(d->messageLabel()->text().contains(QStringLiteral("no markers yet")), qPrintable(d->messageLabel()->text()));
    QVERIFY(vision::sameCamera(vision::loadCameraFile(fresh.toStdString()), cam));
    QVERIFY(!d->reloadButton()->isEnabled());
    // A file that is not JSON is left as it was, and the message names it.
    const QString junk = m_dir.filePath(QStringLiteral("junk.json"));
    std::ofstream(junk.toStdString()) << "{ not json";
    d->setSetupChooser([&](const QString&) { return junk; });
    QTest::mouseClick(d->writeButton(), Qt::LeftButton);
    QVERIFY2(d->messageLabel()->text().startsWith(QStringLiteral("Not written:")), qPrintable(d->messageLabel()->text()));
    QVERIFY(d->messageLabel()->text().contains(QStringLiteral("junk.json")));
    QCOMPARE(readAll(junk), std::string("{ not json"));
}

void TestCameraTools::badFoldersAndTooFewViewsSaySo() {
    RobotModel model;
    CameraFeed feed;
    MainWindow w(&model, QStringLiteral("en"), {.camera = &feed});
    w.show();
    CameraCalibrationDialog* d = w.cameraPanel()->showCalibrationDialog();

    calibrate(d, m_dir.filePath(QStringLiteral("nothing")), {7, 5, 30, 22});
    QVERIFY2(d->messageLabel()->text().contains(QStringLiteral("no such folder")), qPrintable(d->messageLabel()->text()));
    const QString empty = m_dir.filePath(QStringLiteral("empty"));
    QVERIFY(QDir().mkpath(empty));
    calibrate(d, empty, {7, 5, 30, 22});
    QVERIFY2(d->messageLabel()->text().contains(QStringLiteral("no images in it")), qPrintable(d->messageLabel()->text()));
    calibrate(d, QString(), {7, 5, 30, 22});
    QVERIFY2(d->messageLabel()->text().contains(QStringLiteral("Choose the folder")), qPrintable(d->messageLabel()->text()));
    // A marker as large as its square is no board.
    calibrate(d, m_shots, {7, 5, 30, 30});
    QVERIFY2(d->messageLabel()->text().contains(QStringLiteral("marker: must be positive and smaller than the square")),
             qPrintable(d->messageLabel()->text()));

    calibrate(d, m_few, {7, 5, 30, 22});
    QVERIFY(!d->camera());
    QVERIFY2(d->messageLabel()->text().contains(QStringLiteral("Only 2 of 3 pictures show the board well enough")),
             qPrintable(d->messageLabel()->text()));
    QCOMPARE(d->picturesTable()->rowCount(), 3);
    QVERIFY(!d->writeButton()->isEnabled());
}

void TestCameraTools::cancelStopsTheRun() {
    RobotModel model;
    CameraFeed feed;
    MainWindow w(&model, QStringLiteral("en"), {.camera = &feed});
    w.show();
    CameraCalibrationDialog* d = w.cameraPanel()->showCalibrationDialog();
    d->folderEdit()->setText(m_shots);
    QSignalSpy done(d->job(), &CameraCalibrationJob::finished);
    QTest::mouseClick(d->calibrateButton(), Qt::LeftButton);
    QVERIFY(d->job()->running());
    QTest::mouseClick(d->cancelButton(), Qt::LeftButton);
    QVERIFY(done.wait(60000) || done.count() == 1);
    QVERIFY(!d->camera());
    QVERIFY2(d->messageLabel()->text().startsWith(QStringLiteral("Cancelled")), qPrintable(d->messageLabel()->text()));
    QVERIFY(d->calibrateButton()->isEnabled());
    // A run in hand when the window goes: the job waits for its thread (no crash, no leak).
    QTest::mouseClick(d->calibrateButton(), Qt::LeftButton);
    QVERIFY(d->job()->running());
}

void TestCameraTools::savesFramesAndReloadsARunningFeed() {
    const QString video = m_dir.filePath(QStringLiteral("scene.avi"));
    QVERIFY(vision::testing::writeSceneVideo(video.toStdString(), vision::testing::sceneSetup(), std::vector<Pose>(3, Pose{0, 200, 0})));
    const QString setup = m_dir.filePath(QStringLiteral("running.json"));
    QVERIFY(QFile::copy(m_setup, setup));
    RobotModel model;
    QVERIFY(!model.loadRobot(QStringLiteral("prototype")));
    CameraFeed feed;
    MainWindow w(&model, QStringLiteral("en"), {.camera = &feed});
    w.show();
    CameraPanel* panel = w.cameraPanel();
    QCOMPARE(panel->openSetup(setup), std::nullopt);
    panel->setSource(vision::SourceKind::Video, video);
    panel->loopBox()->setChecked(true);
    CameraCalibrationDialog* d = panel->showCalibrationDialog();
    const QString folder = m_dir.filePath(QStringLiteral("grabbed"));
    d->folderEdit()->setText(folder);
    QVERIFY(!d->saveFrameButton()->isEnabled());  // no frame yet
    QTest::mouseClick(panel->startButton(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(feed.latest().has_value(), 20000);
    QTRY_VERIFY(d->saveFrameButton()->isEnabled());
    QTest::mouseClick(d->saveFrameButton(), Qt::LeftButton);
    QTest::mouseClick(d->saveFrameButton(), Qt::LeftButton);
    QVERIFY2(d->messageLabel()->text().startsWith(QStringLiteral("Saved charuco-002.png (1280×720 px); 2 pictures")),
             qPrintable(d->messageLabel()->text()));
    QCOMPARE(cv::imread(QDir(folder).filePath(QStringLiteral("charuco-001.png")).toStdString()).cols, 1280);

    // Calibrated, written into the setup the running feed measures with, reloaded: the feed
    // stops for it and runs again with the new camera.
    calibrate(d, m_shots, {7, 5, 30, 22});
    QVERIFY(d->camera());
    d->setSetupChooser([&](const QString&) { return setup; });
    QTest::mouseClick(d->writeButton(), Qt::LeftButton);
    QVERIFY(feed.active());
    QTest::mouseClick(d->reloadButton(), Qt::LeftButton);
    QVERIFY2(d->messageLabel()->text().contains(QStringLiteral("measures with running.json now")), qPrintable(d->messageLabel()->text()));
    QVERIFY(vision::sameCamera(feed.setup()->camera, *d->camera()));
    QVERIFY(feed.active());
    QTRY_COMPARE_WITH_TIMEOUT(feed.phase(), CameraFeed::Phase::Running, 20000);
    feed.stop();
}

void TestCameraTools::printsTheSetupsMarkers() {
    RobotModel model;
    QVERIFY(!model.loadRobot(QStringLiteral("prototype")));
    CameraFeed feed;
    QVERIFY(!feed.loadSetup(m_setup));
    MainWindow w(&model, QStringLiteral("en"), {.camera = &feed});
    w.show();
    QAction* fromMenu = toolsAction(w, "printMarkerSheets");
    QVERIFY(fromMenu);
    fromMenu->trigger();
    auto* d = w.findChild<MarkerSheetDialog*>(QStringLiteral("markerSheetDialog"));
    QVERIFY(d && d->isVisible());
    // From the dock's setup; the prototype is in mm: one unit is 1 mm.
    QCOMPARE(d->setupEdit()->text(), m_setup);
    QVERIFY2(d->setupLabel()->text().startsWith(QStringLiteral("7 markers: base 0, 1, 2, 3; platform 10, 11, 12")),
             qPrintable(d->setupLabel()->text()));
    QCOMPARE(d->mmPerUnitSpin()->value(), 1.0);
    QCOMPARE(d->unitsHint()->text(), QStringLiteral("The robot is in mm."));

    // PDF: one A4 page holding all seven markers.
    const QString pdf = m_dir.filePath(QStringLiteral("markers.pdf"));
    d->outputEdit()->setText(pdf);
    QSignalSpy finished(d, &MarkerSheetDialog::finished);
    QTest::mouseClick(d->writeButton(), Qt::LeftButton);
    QVERIFY(finished.wait(60000) || finished.count() == 1);
    QVERIFY2(finished.at(0).at(0).value<MarkerSheetDialog::WriteEnd>() == MarkerSheetDialog::WriteEnd::Written,
             qPrintable(finished.at(0).at(1).toString()));
    QCOMPARE(d->files(), QStringList{pdf});
    d->grab().save(QDir(QDir::tempPath()).filePath(QStringLiteral("rrr_marker_sheets.png")));
    QCOMPARE(d->check()->pages, 1);
    QCOMPARE(d->check()->markers, 7);
    QVERIFY2(d->messageLabel()->text().contains(QStringLiteral("210.0 × 297.0 mm")), qPrintable(d->messageLabel()->text()));
    QVERIFY2(d->messageLabel()->text().contains(QStringLiteral("Read back: pages 1, every marker decoded (7)")),
             qPrintable(d->messageLabel()->text()));
    // A file that cannot be written (a folder has its name) ends NotWritten, saying why.
    const QString taken = m_dir.filePath(QStringLiteral("taken.pdf"));
    QVERIFY(QDir().mkpath(taken));
    d->outputEdit()->setText(taken);
    QSignalSpy failed(d, &MarkerSheetDialog::finished);
    QTest::mouseClick(d->writeButton(), Qt::LeftButton);
    QVERIFY(failed.wait(60000) || failed.count() == 1);
    QCOMPARE(failed.at(0).at(0).value<MarkerSheetDialog::WriteEnd>(), MarkerSheetDialog::WriteEnd::NotWritten);
    QVERIFY2(failed.at(0).at(1).toString().startsWith(QStringLiteral("Not written:")), qPrintable(failed.at(0).at(1).toString()));
    d->outputEdit()->setText(pdf);
    const std::string bytes = readAll(pdf);
    QVERIFY(bytes.rfind("%PDF-1.4", 0) == 0);
    QVERIFY(bytes.find("/Count 1 ") != std::string::npos);
    QVERIFY(bytes.find("595.2756 841.8898") != std::string::npos);  // A4 in points

    // PNG at 150 dpi: the picture is the page at that resolution, and the markers decode at
    // their size (40 mm base markers: 236 px).
    d->formatBox()->setCurrentIndex(d->formatBox()->findData(QStringLiteral("png")));
    QCOMPARE(d->outputEdit()->text(), m_dir.filePath(QStringLiteral("markers.png")));
    d->dpiSpin()->setValue(150);
    finished.clear();
    QTest::mouseClick(d->writeButton(), Qt::LeftButton);
    QVERIFY(finished.wait(60000) || finished.count() == 1);
    QVERIFY2(finished.at(0).at(0).value<MarkerSheetDialog::WriteEnd>() == MarkerSheetDialog::WriteEnd::Written,
             qPrintable(finished.at(0).at(1).toString()));
    const cv::Mat png = cv::imread(m_dir.filePath(QStringLiteral("markers.png")).toStdString(), cv::IMREAD_GRAYSCALE);
    QCOMPARE(png.cols, 1240);  // 210 mm at 150 dpi
    QCOMPARE(png.rows, 1754);
    const auto found = vision::detectMarkers(png);
    QCOMPARE(found.size(), std::size_t(7));
    for (const auto& m : found)
        if (m.id < 4) QVERIFY(std::abs((m.corners[1] - m.corners[0]).norm() - 40 / 25.4 * 150) < 1.0);

    // Twice the unit: markers twice the size, two pages.
    d->mmPerUnitSpin()->setValue(2.0);
    finished.clear();
    QTest::mouseClick(d->writeButton(), Qt::LeftButton);
    QVERIFY(finished.wait(60000) || finished.count() == 1);
    QVERIFY2(finished.at(0).at(0).value<MarkerSheetDialog::WriteEnd>() == MarkerSheetDialog::WriteEnd::Written,
             qPrintable(finished.at(0).at(1).toString()));
    QCOMPARE(d->files().size(), d->check()->pages);
    QVERIFY(QFileInfo::exists(d->files().value(0)));
    QCOMPARE(d->check()->markers, 7);
    // Too large for a page: refused, naming the marker.
    d->mmPerUnitSpin()->setValue(20.0);
    QVERIFY(d->write().has_value());
    QVERIFY2(d->messageLabel()->text().contains(QStringLiteral("does not fit on an A4 page")), qPrintable(d->messageLabel()->text()));
}

void TestCameraTools::printsTheBoardAndRefusesBadInput() {
    QSettings().remove(QStringLiteral("camera/setup"));  // no setup to start from
    RobotModel model;  // the thesis robot, in "program units"
    CameraFeed feed;
    MainWindow w(&model, QStringLiteral("en"), {.camera = &feed});
    w.show();
    QTest::mouseClick(w.cameraPanel()->sheetButton(), Qt::LeftButton);
    auto* d = w.findChild<MarkerSheetDialog*>(QStringLiteral("markerSheetDialog"));
    QVERIFY(d && d->isVisible());
    QVERIFY2(d->unitsHint()->text().contains(QStringLiteral("give how many millimetres")), qPrintable(d->unitsHint()->text()));
    // Another robot, other units.
    d->mmPerUnitSpin()->setValue(3.0);
    QVERIFY(!model.loadRobot(QStringLiteral("prototype")));
    QCOMPARE(d->unitsHint()->text(), QStringLiteral("The robot is in mm."));
    QCOMPARE(d->mmPerUnitSpin()->value(), 1.0);

    d->whatBox()->setCurrentIndex(d->whatBox()->findData(static_cast<int>(MarkerSheetDialog::What::Board)));
    d->boardFields()->colsSpin()->setValue(6);
    d->boardFields()->rowsSpin()->setValue(4);
    d->boardFields()->squareSpin()->setValue(25);
    d->boardFields()->markerSpin()->setValue(18);
    d->formatBox()->setCurrentIndex(d->formatBox()->findData(QStringLiteral("png")));
    d->dpiSpin()->setValue(120);
    const QString png = m_dir.filePath(QStringLiteral("board.png"));
    d->outputEdit()->setText(png);
    QSignalSpy finished(d, &MarkerSheetDialog::finished);
    QTest::mouseClick(d->writeButton(), Qt::LeftButton);
    QVERIFY(finished.wait(60000) || finished.count() == 1);
    QVERIFY2(finished.at(0).at(0).value<MarkerSheetDialog::WriteEnd>() == MarkerSheetDialog::WriteEnd::Written,
             qPrintable(finished.at(0).at(1).toString()));
    QCOMPARE(d->check()->markers, 12);  // 6 × 4 squares, half of them with a marker
    QCOMPARE(static_cast<int>(vision::detectMarkers(cv::imread(png.toStdString(), cv::IMREAD_GRAYSCALE)).size()), 12);
    QVERIFY2(d->messageLabel()->text().contains(QStringLiteral("ChArUco board 6×4")), qPrintable(d->messageLabel()->text()));
    // The calibration dialog starts from the board printed.
    const vision::CharucoBoardSpec next = w.cameraPanel()->showCalibrationDialog()->boardFields()->board();
    QCOMPARE(next.cols, 6);
    QCOMPARE(next.rows, 4);
    QCOMPARE(next.square, 25.0);
    QCOMPARE(next.marker, 18.0);

    // Refusals, each named; nothing written.
    d->boardFields()->markerSpin()->setValue(24);  // 0.96 of the square
    QVERIFY(d->write().has_value());
    QVERIFY2(d->messageLabel()->text().contains(QStringLiteral("marker: must be positive and at most 0.9 of the square")),
             qPrintable(d->messageLabel()->text()));
    d->boardFields()->markerSpin()->setValue(18);
    d->outputEdit()->setText(m_dir.filePath(QStringLiteral("no/such/folder/board.png")));
    QVERIFY(d->write().has_value());
    QVERIFY2(d->messageLabel()->text().contains(QStringLiteral("does not exist")), qPrintable(d->messageLabel()->text()));
    d->outputEdit()->setText(m_dir.filePath(QStringLiteral("board.jpg")));
    QVERIFY(d->write().has_value());
    QVERIFY(d->messageLabel()->text().contains(QStringLiteral(".pdf or .png")));
    // Markers without a setup.
    d->whatBox()->setCurrentIndex(d->whatBox()->findData(static_cast<int>(MarkerSheetDialog::What::Markers)));
    d->outputEdit()->setText(m_dir.filePath(QStringLiteral("m.pdf")));
    QVERIFY(d->write().has_value());
    QVERIFY2(d->messageLabel()->text().contains(QStringLiteral("Choose the setup file")), qPrintable(d->messageLabel()->text()));
    QCOMPARE(d->openSetup(m_dir.filePath(QStringLiteral("absent.json"))).has_value(), true);
    QVERIFY2(d->messageLabel()->text().contains(QStringLiteral("absent.json")), qPrintable(d->messageLabel()->text()));
}

QTEST_MAIN(TestCameraTools)
#include "test_camera_tools.moc"

// The camera feed's Stop against a read that really blocks: a folder whose second picture is
// a named pipe nobody writes to, so that cv::imread waits in open() for a writer. Stop must
// return at once, the stopped worker must end and go when the pipe lets it, without a word
// to the feed; a start on the same source waits for it; a feed destroyed, and a program
// ending, while the read blocks must not hang.
#include "camera_feed.h"
#include "camera_panel.h"
#include "camera_run.h"
#include "robot_model.h"
#include "scene_video.h"

#include "vision/camera_setup.h"

#include <QApplication>
#include <QCoreApplication>
#include <QDeadlineTimer>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QLabel>
#include <QProcess>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <opencv2/imgcodecs.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <fstream>
#include <memory>

using namespace rrr;

namespace {

const Pose kSeen{12.5, 205.0, degToRad(17.0)};

QString readProc(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? QString::fromLatin1(f.readAll()).trimmed() : QString();
}

// The camera threads ("camera") of this process now inside openat(): of the files they read,
// only the named pipe can keep them there.
int threadsInOpen() {
    int n = 0;
    const QDir tasks(QStringLiteral("/proc/self/task"));
    for (const QString& tid : tasks.entryList(QDir::Dirs | QDir::NoDotAndDotDot)) {
        if (readProc(tasks.filePath(tid + QStringLiteral("/comm"))) != QLatin1String("camera")) continue;
        const QString call = readProc(tasks.filePath(tid + QStringLiteral("/syscall")));
        n += call.section(QLatin1Char(' '), 0, 0) == QString::number(SYS_openat);
    }
    return n;
}

// True when `n` camera threads stay in openat() over several looks (not one passing by).
bool blockedInOpen(int n) {
    QDeadlineTimer deadline(20000);
    int seen = 0;
    while (!deadline.hasExpired() && seen < 5) {
        seen = threadsInOpen() == n ? seen + 1 : 0;
        QTest::qWait(20);
    }
    return seen >= 5;
}

// Opens the pipe for writing without waiting: that succeeds only while a reader has it open
// (one waiting in open() counts), and closing it at once hands that reader an empty file.
bool releaseReader(const QString& fifo) {
    const int fd = ::open(fifo.toLocal8Bit().constData(), O_WRONLY | O_NONBLOCK);
    if (fd < 0) return false;
    ::close(fd);
    return true;
}

struct Scene {
    QString setup;   // the setup file
    QString folder;  // a.png, a picture of the scene; b.png, a named pipe
    QString fifo;
    QString video;   // the scene, four frames
};

bool makeScene(const QTemporaryDir& dir, Scene& scene) {
    const vision::CameraSetup setup = vision::testing::sceneSetup();
    scene.setup = dir.filePath(QStringLiteral("setup.json"));
    std::ofstream(scene.setup.toStdString()) << vision::setupToJson(setup);
    scene.folder = dir.filePath(QStringLiteral("frames"));
    if (!QDir().mkpath(scene.folder)) return false;
    const vision::SyntheticCamera synth(setup.camera);
    if (!cv::imwrite(QDir(scene.folder).filePath(QStringLiteral("a.png")).toStdString(),
                     synth.render(vision::testing::videoCamera(), vision::sceneTextures(setup, kSeen))))
        return false;
    scene.fifo = QDir(scene.folder).filePath(QStringLiteral("b.png"));
    if (::mkfifo(scene.fifo.toLocal8Bit().constData(), 0600) != 0) return false;
    scene.video = dir.filePath(QStringLiteral("seen.avi"));
    return vision::testing::writeSceneVideo(scene.video.toStdString(), setup, std::vector<Pose>(4, kSeen));
}

vision::SourceSpec folderOf(const Scene& s) { return {vision::SourceKind::Folder, s.folder.toStdString()}; }

// Starts the feed on the folder and waits until its worker has measured a.png and waits on b.png.
bool startBlocked(CameraFeed& feed, const Scene& scene, int blockedBefore = 0) {
    if (feed.start(folderOf(scene))) return false;
    QDeadlineTimer deadline(20000);
    while (!deadline.hasExpired() && (feed.phase() != CameraFeed::Phase::Running || feed.framesTaken() < 1)) QTest::qWait(10);
    return feed.framesTaken() >= 1 && blockedInOpen(blockedBefore + 1);
}

}  // namespace

class TestCameraStop : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void stopReturnsWhileTheReadBlocks();
    void aStartWaitsForTheStoppedReadOfTheSameSource();
    void aStartGivesUpOnAReadThatNeverReturns();
    void destroyingTheFeedWhileTheReadBlocks();
    void theProgramEndsWhileTheReadBlocks();

private:
    QTemporaryDir m_dir;
    Scene m_scene;
};

void TestCameraStop::initTestCase() {
    QVERIFY(m_dir.isValid());
    QVERIFY(makeScene(m_dir, m_scene));
    QCOMPARE(CameraRun::alive(), 0);
}

void TestCameraStop::stopReturnsWhileTheReadBlocks() {
    CameraFeed feed;
    QCOMPARE(feed.loadSetup(m_scene.setup), std::nullopt);
    QVERIFY(startBlocked(feed, m_scene));
    QVERIFY(feed.measuredPose());

    QSignalSpy phases(&feed, &CameraFeed::phaseChanged);
    QSignalSpy frames(&feed, &CameraFeed::frameChanged);
    feed.stop();
    QCOMPARE(feed.phase(), CameraFeed::Phase::Stopped);
    QVERIFY(!feed.active());
    QCOMPARE(phases.count(), 1);
    // The read is still blocked: nobody has opened the pipe for writing.
    QCOMPARE(threadsInOpen(), 1);
    QCOMPARE(feed.retiring(), 1);
    QCOMPARE(CameraRun::alive(), 1);
    QVERIFY(feed.measuredPose());  // the latest frame stays

    // Another source starts at once beside it.
    QCOMPARE(feed.start({vision::SourceKind::Video, m_scene.video.toStdString()}, true), std::nullopt);
    QTRY_VERIFY_WITH_TIMEOUT(feed.framesTaken() >= 2, 20000);
    QCOMPARE(feed.phase(), CameraFeed::Phase::Running);
    QCOMPARE(threadsInOpen(), 1);
    feed.stop();
    QTRY_COMPARE(CameraRun::alive(), 1);  // the video's worker has gone

    // The pipe lets the reader go (there was one waiting): it reads nothing, which would be a
    // failure naming b.png, were it still heard.
    phases.clear();
    frames.clear();
    QVERIFY(releaseReader(m_scene.fifo));
    QTRY_COMPARE_WITH_TIMEOUT(CameraRun::alive(), 0, 20000);
    QCOMPARE(feed.retiring(), 0);
    QCOMPARE(threadsInOpen(), 0);
    QTest::qWait(50);
    QCOMPARE(phases.count(), 0);
    QCOMPARE(frames.count(), 0);
    QCOMPARE(feed.phase(), CameraFeed::Phase::Stopped);
    QVERIFY(feed.message().isEmpty());
}

void TestCameraStop::aStartWaitsForTheStoppedReadOfTheSameSource() {
    CameraFeed feed;
    QCOMPARE(feed.loadSetup(m_scene.setup), std::nullopt);
    QVERIFY(startBlocked(feed, m_scene));
    feed.stop();
    // The dock says why nothing opens.
    RobotModel model;
    CameraPanel panel(&feed, &model);
    auto* status = panel.findChild<QLabel*>(QStringLiteral("cameraStatus"));
    QVERIFY(status);
    QSignalSpy waiting(&feed, &CameraFeed::waitingChanged);
    // The same folder again: its new reader waits for the old one to let go of the pipe.
    QCOMPARE(feed.start(folderOf(m_scene)), std::nullopt);
    QCOMPARE(feed.phase(), CameraFeed::Phase::Starting);
    QVERIFY(feed.waitingForRelease());
    QCOMPARE(waiting.count(), 1);
    QVERIFY2(status->text().startsWith(QStringLiteral("Waiting for the stopped read of this source to return (at most 12 s)")),
             qPrintable(status->text()));
    // Only the stopped read's end or the release wait (12 s) can start it: with every event
    // handled, it still waits, its reader not started.
    QCoreApplication::sendPostedEvents();
    QCoreApplication::processEvents();
    QCOMPARE(feed.phase(), CameraFeed::Phase::Starting);
    QVERIFY(feed.waitingForRelease());
    QCOMPARE(waiting.count(), 1);
    QCOMPARE(feed.framesTaken(), 0);
    QCOMPARE(threadsInOpen(), 1);
    QCOMPARE(CameraRun::alive(), 2);

    QVERIFY(releaseReader(m_scene.fifo));
    QTRY_COMPARE_WITH_TIMEOUT(feed.phase(), CameraFeed::Phase::Running, 20000);
    QVERIFY(!feed.waitingForRelease());
    QCOMPARE(waiting.count(), 2);
    QVERIFY2(status->text().startsWith(QStringLiteral("Running:")), qPrintable(status->text()));
    QTRY_VERIFY_WITH_TIMEOUT(feed.framesTaken() >= 1, 20000);
    QVERIFY(feed.measuredPose());
    // The new reader waits on the pipe in its turn.
    QVERIFY(blockedInOpen(1));
    QCOMPARE(CameraRun::alive(), 1);

    // Stopped while it waits to start, nothing starts.
    feed.stop();
    QCOMPARE(feed.start(folderOf(m_scene)), std::nullopt);
    QCOMPARE(feed.phase(), CameraFeed::Phase::Starting);
    feed.stop();
    QCOMPARE(feed.phase(), CameraFeed::Phase::Stopped);
    QCOMPARE(CameraRun::alive(), 1);
    QVERIFY(releaseReader(m_scene.fifo));
    QTRY_COMPARE_WITH_TIMEOUT(CameraRun::alive(), 0, 20000);
    // The run went after its ended() was handled (it deletes itself there): whatever the end
    // of the read could start has had its turn.
    QCoreApplication::sendPostedEvents();
    QCoreApplication::processEvents();
    QCOMPARE(feed.phase(), CameraFeed::Phase::Stopped);
    QCOMPARE(threadsInOpen(), 0);
}

void TestCameraStop::aStartGivesUpOnAReadThatNeverReturns() {
    CameraFeed feed;
    feed.setReleaseWait(std::chrono::milliseconds(300));
    QCOMPARE(feed.loadSetup(m_scene.setup), std::nullopt);
    QVERIFY(startBlocked(feed, m_scene));
    feed.stop();
    QCOMPARE(feed.start(folderOf(m_scene)), std::nullopt);
    QCOMPARE(feed.phase(), CameraFeed::Phase::Starting);
    QTRY_COMPARE_WITH_TIMEOUT(feed.phase(), CameraFeed::Phase::Failed, 5000);
    QVERIFY2(feed.message().contains(m_scene.folder + QStringLiteral(" is still held by the stopped read")),
             qPrintable(feed.message()));
    QCOMPARE(CameraRun::alive(), 1);  // the start that never began is gone
    QCOMPARE(threadsInOpen(), 1);

    QVERIFY(releaseReader(m_scene.fifo));
    QTRY_COMPARE_WITH_TIMEOUT(CameraRun::alive(), 0, 20000);
    QCOMPARE(feed.phase(), CameraFeed::Phase::Failed);
    // Once it has let go, a start works.
    QCOMPARE(feed.start({vision::SourceKind::Video, m_scene.video.toStdString()}), std::nullopt);
    QTRY_COMPARE_WITH_TIMEOUT(feed.phase(), CameraFeed::Phase::Ended, 20000);
    QVERIFY(feed.framesTaken() >= 1);
    QTRY_COMPARE(CameraRun::alive(), 0);
}

void TestCameraStop::destroyingTheFeedWhileTheReadBlocks() {
    auto feed = std::make_unique<CameraFeed>();
    QCOMPARE(feed->loadSetup(m_scene.setup), std::nullopt);
    QVERIFY(startBlocked(*feed, m_scene));
    QElapsedTimer clock;
    clock.start();
    feed.reset();
    // It waited its bound for the read, then left it (a hang would be far longer).
    QVERIFY2(clock.elapsed() >= CameraFeed::kExitWait.count() - 50, qPrintable(QString::number(clock.elapsed())));
    QVERIFY2(clock.elapsed() < CameraFeed::kExitWait.count() + 3000, qPrintable(QString::number(clock.elapsed())));
    QCOMPARE(threadsInOpen(), 1);
    QCOMPARE(CameraRun::alive(), 1);
    // Released after the feed has gone, the worker ends and its run deletes itself.
    QVERIFY(releaseReader(m_scene.fifo));
    QTRY_COMPARE_WITH_TIMEOUT(CameraRun::alive(), 0, 20000);
    QCOMPARE(threadsInOpen(), 0);
}

void TestCameraStop::theProgramEndsWhileTheReadBlocks() {
    // This program again, asked to start the folder and return from main() while the read blocks.
    QProcess child;
    child.start(QCoreApplication::applicationFilePath(), {QStringLiteral("--exit-while-blocked"), m_dir.path()});
    QVERIFY(child.waitForStarted());
    QVERIFY2(child.waitForFinished(30000), "the program did not end");
    const QString err = QString::fromLocal8Bit(child.readAllStandardError());
    QCOMPARE(child.exitStatus(), QProcess::NormalExit);
    QVERIFY2(child.exitCode() == 0, qPrintable(err));
    QVERIFY2(err.contains(QStringLiteral("has not returned")), qPrintable(err));
    // Its reader went with it: nobody waits on the pipe.
    QVERIFY(!releaseReader(m_scene.fifo));
}

// The child of theProgramEndsWhileTheReadBlocks: exit 0 once the feed's worker is blocked
// (the feed then goes before the application, as in the studio), 4 when it never blocked.
static int exitWhileBlocked(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    Scene scene;
    const QDir dir(QString::fromLocal8Bit(argv[2]));
    scene.setup = dir.filePath(QStringLiteral("setup.json"));
    scene.folder = dir.filePath(QStringLiteral("frames"));
    CameraFeed feed;
    if (feed.loadSetup(scene.setup)) return 4;
    return startBlocked(feed, scene) ? 0 : 4;
}

int main(int argc, char** argv) {
    if (argc == 3 && qstrcmp(argv[1], "--exit-while-blocked") == 0) return exitWhileBlocked(argc, argv);
    // Widgets: the dock's status is checked too.
    QApplication app(argc, argv);
    TestCameraStop test;
    return QTest::qExec(&test, argc, argv);
}

#include "test_camera_stop.moc"

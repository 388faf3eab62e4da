// rrr-studio FILE.rrr from outside: a session's screenshot, and bad sessions refused with the
// field named and the documented exit status.

#include "studio_process.h"
#include "io/robot_file.h"
#include "io/session_file.h"

#include <QFile>
#include <QImage>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

namespace {

using Run = rrr::test::StudioRun;

Run studio(const QStringList& args, const QTemporaryDir& home) { return rrr::test::runStudio(args, home, 30000); }

void write(const QString& path, const std::string& text) {
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(text.data(), static_cast<qint64>(text.size()));
}

}  // namespace

class TestStudioSessionCli : public QObject {
    Q_OBJECT
private slots:
    void sessionScreenshot() {
        QTemporaryDir home;
        rrr::Session s;
        s.robot = rrr::presetRobot("prototype");
        s.pose = rrr::Pose{10, 240, rrr::degToRad(140)};
        s.overlays = {{"workspace", true}, {"grid", false}};
        const QString file = home.filePath(QStringLiteral("proto.rrr"));
        rrr::saveSessionFile(file.toStdString(), s);
        const QString png = home.filePath(QStringLiteral("shot.png"));
        const Run r = studio({file, QStringLiteral("--screenshot"), png, QStringLiteral("--size"), QStringLiteral("500x400")}, home);
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QImage image(png);
        QCOMPARE(image.size(), QSize(500, 400));
        // A second session on the line, or a session with --robot, is a bad argument.
        QCOMPARE(studio({file, file, QStringLiteral("--screenshot"), png}, home).code, 2);
        QCOMPARE(studio({file, QStringLiteral("--robot"), QStringLiteral("thesis"), QStringLiteral("--screenshot"), png}, home).code, 2);
    }

    void badSessionsExitWithTheField() {
        QTemporaryDir home;
        rrr::Session s;
        std::string text = rrr::sessionToJson(s);
        text.replace(text.find("\"mode\": \"+++\",\n  \"namedPoses\""), 13, "\"mode\": \"+?+\"");
        const QString bad = home.filePath(QStringLiteral("bad.rrr"));
        write(bad, text);
        const QString png = home.filePath(QStringLiteral("x.png"));
        Run r = studio({bad, QStringLiteral("--screenshot"), png}, home);
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains(QStringLiteral("mode:")), qPrintable(r.err));
        QVERIFY(!QFile::exists(png));
        // A pose the robot cannot reach: refused, exit 3.
        s.pose = rrr::Pose{0, 1e5, 0};
        const QString far = home.filePath(QStringLiteral("far.rrr"));
        write(far, rrr::sessionToJson(s));
        r = studio({far, QStringLiteral("--screenshot"), png}, home);
        QCOMPARE(r.code, 3);
        QVERIFY2(r.err.contains(QStringLiteral("pose:")), qPrintable(r.err));
    }
};

QTEST_GUILESS_MAIN(TestStudioSessionCli)
#include "test_studio_session_cli.moc"

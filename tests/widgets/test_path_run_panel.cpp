// Run on machine (the Path dock's) offscreen, over a MachineController on the simulated
// machine and on the GRBL emulator: runs to the path's last steps, cancel, an alarm
// mid-run, the E-stop, and the button's guard (not zeroed, failing path); the ink a run
// collects from the machine's reported poses against the path's pen-down stretches.
#include "grbl_emulator.h"
#include "skipped_time.h"

#include "emergency_stop.h"
#include "ink_model.h"
#include "machine_panel.h"
#include "path_model.h"
#include "path_player.h"
#include "path_run_panel.h"
#include "paused_run.h"
#include "run_ink.h"
#include "robot_model.h"

#include "drive/grbl_machine.h"
#include "drive/path_limits.h"
#include "control/machine_controller.h"
#include "control/machine_session.h"
#include "motion/path_pauses.h"

#include <QAction>
#include <QApplication>
#include <QFile>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>

using namespace rrr;
using drive::MachineState;

namespace {

// The thesis home pose, then lines 2 to 5: a square of 40 units.
const char* kSquare = "G0 X0 Y1000 A150\nG1 X40 F6000\nG1 Y1040\nG1 X0\nG1 Y1000\n";
// The same square with a program pause (M0, line 4) after its second side.
const char* kSquareWithPause = "G0 X0 Y1000 A150\nG1 X40 F6000\nG1 Y1040\nM0 (turn the paper)\nG1 X0\nG1 Y1000\n";

// Two pen-down strokes (lines 3 and 7) joined by a pen-up G0, away from the home pose: the
// run starts with a long move to (-300, 800).
const char* kTwoStrokes = "G0 X-300 Y800 A150\nM3\nG1 X300 Y800\nM5\nG0 X300 Y1200\nM3\nG1 X-300 Y1200\nM5\n";

double distanceToPolyline(const Vec2& p, const std::vector<Vec2>& line) {
    double best = 1e300;
    for (std::size_t k = 1; k < line.size(); ++k) {
        const Vec2 a = line[k - 1], d = line[k] - a;
        const double len2 = d.squaredNorm();
        const double s = len2 > 0.0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
        best = std::min(best, (a + s * d - p).norm());
    }
    if (line.size() == 1) best = (line[0] - p).norm();
    return best;
}

drive::GrblOptions quickOptions() {
    drive::GrblOptions o;
    o.bannerWait_ms = 150;
    o.answerTimeout_ms = 1000;
    return o;
}

}  // namespace

class TestPathRunPanel : public QObject {
    Q_OBJECT

private:
    struct Fixture {
        RobotModel model;
        PathModel path{&model};
        PathPlayer player{&path};
        control::MachineSession session{nullptr, false};
        control::MachineController controller{&session, std::nullopt};
        MachinePanel machinePanel{&model, &controller};
        PausedRun run{&controller};
        PathRunPanel panel{&path, &run, &player};
        // The run's ink, as the studio records it (services/run_ink.h).
        InkModel ink{&path, &player};
        RunInk runInk{&run, &path, &ink};
        QTemporaryDir dir;
        test::SkippedTime time{session};
        explicit Fixture(double speed_deg_s = 60.0) {
            drive::MotorSet motors = session.motors();
            for (auto& m : motors) {
                m.maxSpeed_deg_s = speed_deg_s;
                m.accel_deg_s2 = 10.0 * speed_deg_s;
            }
            (void)session.setMotors(motors);
            // The path is timed within the motors' limits, as the studio does.
            path.setRateLimits(drive::rateLimitsOf(motors));
            machinePanel.show();
            panel.show();
        }
        drive::Machine* machine() const { return session.machine(); }
        bool loadGcode(const char* text) {
            const QString file = dir.filePath(QStringLiteral("square.gcode"));
            QFile f(file);
            if (!f.open(QIODevice::WriteOnly)) return false;
            f.write(text);
            f.close();
            path.setFile(file);
            return path.state() == PathState::Ok;
        }
        bool connectSimulated() {
            session.useSimulated();
            machine()->connectMachine();
            return machine()->state() == MachineState::Idle;
        }
        bool connectGrbl(const std::string& port) {
            session.useGrbl(QString::fromStdString(port), quickOptions());
            machine()->connectMachine();
            return QTest::qWaitFor([&] { return machine()->state() == MachineState::Idle; }, 4000);
        }
        bool zeroAtHome() {
            if (controller.setZero(control::MachineController::homeCranks())) return false;
            return QTest::qWaitFor([&] { return controller.commanded() == control::MachineController::homeCranks(); }, 3000);
        }
        //! How far P moves, at most, for one step of one motor along the path [robot units]:
        //! the machine's reported poses are that coarse.
        double stepResolution() const {
            double perRad = 0.0;
            const auto& s = path.samples();
            for (std::size_t k = 1; k < s.size(); ++k) {
                double dTheta = 0.0;
                for (int i = 0; i < 3; ++i) dTheta = std::max(dTheta, std::abs(s[k].angles.crank[i] - s[k - 1].angles.crank[i]));
                const double dP = std::hypot(s[k].pose.x - s[k - 1].pose.x, s[k].pose.y - s[k - 1].pose.y);
                if (dTheta > 1e-9) perRad = std::max(perRad, dP / dTheta);
            }
            double stepRad = 0.0;
            for (const auto& m : session.motors()) stepRad = std::max(stepRad, degToRad(1.0 / m.stepsPerDegree()));
            return perRad * stepRad;
        }
        //! The ink the run collected has the path's pen-down stretches, and nothing else.
        void expectTheInkOfThePath(std::size_t minPoses) const {
            const std::vector<InkStroke> want = inkOf(path.samples());
            const std::vector<InkStroke>& got = ink.strokes();
            QCOMPARE(want.size(), std::size_t{2});
            QCOMPARE(got.size(), want.size());
            // Three motors, each rounded to its step, and the reports between knots.
            const double tol = 3.0 * stepResolution();
            qInfo("ink tolerance %.2f units; strokes of %zu and %zu reported poses", tol, got[0].points.size(), got[1].points.size());
            QVERIFY(tol > 0.0 && tol < 20.0);
            for (std::size_t k = 0; k < want.size(); ++k) {
                QVERIFY(got[k].points.size() >= minPoses);
                for (const Vec2& p : got[k].points)
                    QVERIFY2(distanceToPolyline(p, want[k].points) <= tol,
                             qPrintable(QStringLiteral("stroke %1: (%2, %3) is %4 from the path's stroke")
                                            .arg(k).arg(p.x()).arg(p.y()).arg(distanceToPolyline(p, want[k].points))));
                // The whole stretch was drawn, end to end.
                QVERIFY((got[k].points.front() - want[k].points.front()).norm() <= tol);
                QVERIFY((got[k].points.back() - want[k].points.back()).norm() <= tol);
            }
        }
        QString message() const { return panel.messageLabel()->isVisible() ? panel.messageLabel()->text() : QString(); }
        bool ended(int timeout_ms) {
            return QTest::qWaitFor([&] { return !controller.running() && !message().isEmpty(); }, timeout_ms);
        }
        //! The steps of the path's last cranks on the turns the machine took.
        void expectAtTheLastPoint() const {
            const auto& last = path.samples().back().angles.crank;
            for (int i = 0; i < 3; ++i) {
                const double turns = (controller.commanded()[i] - radToDeg(last[i])) / 360.0;
                QVERIFY2(std::abs(turns - std::round(turns)) < 1e-9, qPrintable(QString::number(turns)));
            }
            QCOMPARE(machine()->position(), controller.commandedSteps());
            QCOMPARE(machine()->state(), MachineState::Idle);
        }
    };

private slots:
    void initTestCase() { qRegisterMetaType<drive::MotionOutcome>(); }

    void runsOnTheSimulatedMachine() {
        Fixture f;
        QVERIFY(f.loadGcode(kSquare));
        QVERIFY(!f.panel.runButton()->isEnabled());
        QVERIFY2(f.panel.readinessLabel()->text().contains("not connected"), qPrintable(f.panel.readinessLabel()->text()));
        QVERIFY(f.connectSimulated());
        QVERIFY(f.zeroAtHome());
        QVERIFY2(f.panel.runButton()->isEnabled(), qPrintable(f.panel.readinessLabel()->text()));
        QVERIFY(f.panel.readinessLabel()->text().startsWith("Ready"));
        QVERIFY(!f.panel.holdButton()->isEnabled());
        QVERIFY(!f.panel.cancelButton()->isEnabled());
        QSignalSpy machinePoses(&f.model, &RobotModel::machineCranksChanged);
        QSignalSpy timeline(&f.player, &PathPlayer::timeChanged);
        f.panel.runButton()->click();
        QVERIFY(f.controller.running());
        QVERIFY(!f.panel.runButton()->isEnabled());
        QVERIFY(f.panel.cancelButton()->isEnabled());
        QVERIFY(f.panel.holdButton()->isEnabled());
        // The move to the start comes first (home cranks are not the path's first cranks).
        QVERIFY2(f.panel.progressLabel()->text().contains("start"), qPrintable(f.panel.progressLabel()->text()));
        QTRY_VERIFY_WITH_TIMEOUT(f.panel.progressLabel()->text().contains("line"), 5000);
        QVERIFY2(f.panel.progressLabel()->text().contains("Segment"), qPrintable(f.panel.progressLabel()->text()));
        QVERIFY(f.ended(20000));
        QVERIFY2(f.message().startsWith("Run done"), qPrintable(f.message()));
        f.expectAtTheLastPoint();
        QCOMPARE(f.panel.progressBar()->value(), f.panel.progressBar()->maximum());
        // The machine's reported pose reached the model along the run, and the timeline
        // followed it to the end.
        QVERIFY2(machinePoses.count() > 20, qPrintable(QString::number(machinePoses.count())));
        QVERIFY(f.model.machineCranks().has_value());
        QCOMPARE(f.model.machineCranks()->theta, f.session.reportedCranks()->theta);
        QVERIFY2(timeline.count() > 10, qPrintable(QString::number(timeline.count())));
        QCOMPARE(f.player.time(), f.path.duration());
        const Pose end = f.path.samples().back().pose;
        QVERIFY(std::abs(f.model.pose().x - end.x) < 1e-9 && std::abs(f.model.pose().y - end.y) < 1e-9);
        QVERIFY(f.panel.runButton()->isEnabled());
    }

    void holdPausesAndCancelStopsShort() {
        Fixture f(30.0);
        QVERIFY(f.loadGcode(kSquare));
        QVERIFY(f.connectSimulated());
        QVERIFY(f.zeroAtHome());
        f.panel.runButton()->click();
        QVERIFY(f.controller.running());
        QTRY_VERIFY_WITH_TIMEOUT(f.panel.progressBar()->value() > 150, 10000);
        f.panel.holdButton()->click();
        QTRY_COMPARE_WITH_TIMEOUT(f.machine()->state(), MachineState::Hold, 2000);
        QTRY_VERIFY_WITH_TIMEOUT(f.panel.resumeButton()->isEnabled(), 1000);
        QVERIFY(!f.panel.holdButton()->isEnabled());
        const drive::Steps held = f.machine()->position();
        f.time.pass(1.0);  // a held run's clock stands still
        QCOMPARE(f.machine()->position(), held);
        f.panel.resumeButton()->click();
        QTRY_COMPARE_WITH_TIMEOUT(f.machine()->state(), MachineState::Run, 2000);
        QTRY_VERIFY_WITH_TIMEOUT(f.machine()->position() != held, 2000);
        const int before = f.panel.progressBar()->value();
        QVERIFY(before < 900);
        f.panel.cancelButton()->click();
        QVERIFY(f.ended(5000));
        QVERIFY2(f.message().startsWith("Run cancelled"), qPrintable(f.message()));
        QCOMPARE(f.machine()->state(), MachineState::Idle);
        // Stopped short of the end, and the controller knows where.
        QVERIFY(f.machine()->position() != drive::stepsFor(f.session.motors(), f.controller.nearestTurn(Cranks{f.path.samples().back().angles.crank})));
        QCOMPARE(f.controller.commandedSteps(), f.machine()->position());
        QVERIFY(f.panel.progressBar()->value() < f.panel.progressBar()->maximum());
        QVERIFY(f.panel.runButton()->isEnabled());
        QVERIFY(!f.panel.cancelButton()->isEnabled());
    }

    void aProgramPauseHoldsTheRunUntilResumed() {
        Fixture f;
        // The square with an M0 on line 4, after its second side: the run holds at (40, 1040).
        QVERIFY(f.loadGcode(kSquareWithPause));
        QCOMPARE(pauseCount(*f.path.path()), 1);
        QVERIFY(f.connectSimulated());
        QVERIFY(f.zeroAtHome());
        QVERIFY2(f.panel.readinessLabel()->text().contains("pauses"), qPrintable(f.panel.readinessLabel()->text()));
        QSignalSpy paused(f.panel.pausedRun(), &PausedRun::paused);
        QSignalSpy results(&f.panel, &PathRunPanel::resultShown);
        f.panel.runButton()->click();
        QCOMPARE(f.panel.pausedRun()->phase(), PausedRun::Phase::Running);
        QVERIFY(paused.wait(20000));
        QCOMPARE(paused.first().first().toInt(), 4);
        QCOMPARE(f.panel.pausedRun()->phase(), PausedRun::Phase::Paused);
        QCOMPARE(f.panel.pausedRun()->pauseLine(), 4);
        // Stopped there, idle, the pen up, and the panel says so.
        QVERIFY(!f.controller.running());
        QCOMPARE(f.machine()->state(), MachineState::Idle);
        QCOMPARE(f.machine()->penDown(), std::optional<bool>(false));
        QVERIFY2(f.message().contains("line 4") && f.message().contains("Resume"), qPrintable(f.message()));
        QCOMPARE(results.size(), 1);
        QVERIFY2(f.panel.readinessLabel()->text().startsWith("Paused at line 4"), qPrintable(f.panel.readinessLabel()->text()));
        QVERIFY(f.panel.resumeButton()->isEnabled());
        QVERIFY(f.panel.cancelButton()->isEnabled());
        QVERIFY(!f.panel.holdButton()->isEnabled());
        QVERIFY(!f.panel.runButton()->isEnabled());
        const std::optional<Configuration> at = f.model.machineConfiguration();
        QVERIFY(at);
        const double tol = 3.0 * f.stepResolution();
        QVERIFY2(std::hypot(at->pose.x - 40.0, at->pose.y - 1040.0) <= tol,
                 qPrintable(QStringLiteral("(%1, %2), tolerance %3").arg(at->pose.x).arg(at->pose.y).arg(tol)));
        const int bar = f.panel.progressBar()->value();
        QVERIFY2(bar > 300 && bar < 700, qPrintable(QString::number(bar)));  // half the square
        // Nothing moves while it is paused: five seconds of the machine's and the
        // controller's time go by at once.
        const drive::Steps held = f.machine()->position();
        f.time.pass(5.0);
        QCOMPARE(f.machine()->position(), held);
        QCOMPARE(f.panel.pausedRun()->phase(), PausedRun::Phase::Paused);
        // Resume runs the rest from there, to the path's last point.
        f.panel.resumeButton()->click();
        QCOMPARE(f.panel.pausedRun()->phase(), PausedRun::Phase::Running);
        QVERIFY(f.controller.running());
        QVERIFY(QTest::qWaitFor([&] { return f.panel.pausedRun()->phase() == PausedRun::Phase::Idle; }, 20000));
        QVERIFY2(f.message().startsWith("Run done"), qPrintable(f.message()));
        f.expectAtTheLastPoint();
        QCOMPARE(f.panel.progressBar()->value(), f.panel.progressBar()->maximum());
        QCOMPARE(f.player.time(), f.path.duration());
        QCOMPARE(paused.size(), 1);
        QVERIFY(f.panel.runButton()->isEnabled());
    }

    void cancelAtAPauseEndsTheRunThere() {
        Fixture f;
        QVERIFY(f.loadGcode(kSquareWithPause));
        QVERIFY(f.connectSimulated());
        QVERIFY(f.zeroAtHome());
        QSignalSpy paused(f.panel.pausedRun(), &PausedRun::paused);
        f.panel.runButton()->click();
        QVERIFY(paused.wait(20000));
        const drive::Steps at = f.machine()->position();
        f.panel.cancelButton()->click();
        QCOMPARE(f.panel.pausedRun()->phase(), PausedRun::Phase::Idle);
        QVERIFY2(f.message().startsWith("Run cancelled"), qPrintable(f.message()));
        QCOMPARE(f.machine()->position(), at);
        QVERIFY(!f.panel.resumeButton()->isEnabled());
        QVERIFY(f.panel.runButton()->isEnabled());
    }

    void theEstopEndsAPausedRun() {
        Fixture f;
        QVERIFY(f.loadGcode(kSquareWithPause));
        QVERIFY(f.connectSimulated());
        QVERIFY(f.zeroAtHome());
        QSignalSpy paused(f.panel.pausedRun(), &PausedRun::paused);
        f.panel.runButton()->click();
        QVERIFY(paused.wait(20000));
        EmergencyStop estop(&f.controller);
        estop.action()->trigger();
        QVERIFY(f.controller.estopLatched());
        QCOMPARE(f.panel.pausedRun()->phase(), PausedRun::Phase::Idle);
        QVERIFY2(f.message().startsWith("Run stopped"), qPrintable(f.message()));
        QVERIFY(!f.panel.resumeButton()->isEnabled());
        QVERIFY(!f.panel.runButton()->isEnabled());
        // Resume is refused whatever asks for it.
        QVERIFY(f.panel.pausedRun()->resume().has_value());
    }

    void aPauseBeforeTheFirstMoveHoldsBeforeAnythingMoves() {
        Fixture f;
        QVERIFY(f.loadGcode("G0 X0 Y1000 A150\nM0 (pen in)\nG1 X40 F6000\nG1 Y1040\n"));
        QVERIFY(f.connectSimulated());
        QVERIFY(f.zeroAtHome());
        const drive::Steps home = f.machine()->position();
        QSignalSpy paused(f.panel.pausedRun(), &PausedRun::paused);
        f.panel.runButton()->click();
        QCOMPARE(paused.size(), 1);
        QCOMPARE(paused.first().first().toInt(), 2);
        QVERIFY(!f.controller.running());
        QCOMPARE(f.machine()->position(), home);
        f.panel.resumeButton()->click();
        QVERIFY(QTest::qWaitFor([&] { return f.panel.pausedRun()->phase() == PausedRun::Phase::Idle; }, 20000));
        QVERIFY2(f.message().startsWith("Run done"), qPrintable(f.message()));
        f.expectAtTheLastPoint();
    }

    void toolbarEstopStopsTheRun() {
        Fixture f(30.0);
        QVERIFY(f.loadGcode(kSquare));
        QVERIFY(f.connectSimulated());
        QVERIFY(f.zeroAtHome());
        f.panel.runButton()->click();
        QTRY_VERIFY_WITH_TIMEOUT(f.panel.progressBar()->value() > 100, 10000);
        // The action the main window's toolbar button shows.
        EmergencyStop estop(&f.controller);
        estop.action()->trigger();
        QVERIFY(f.ended(5000));
        QVERIFY2(f.message().startsWith("Run stopped"), qPrintable(f.message()));
        QVERIFY(f.controller.estopLatched());
        QVERIFY(!f.panel.runButton()->isEnabled());
        QVERIFY2(f.panel.readinessLabel()->text().contains("E-stop"), qPrintable(f.panel.readinessLabel()->text()));
        // A click anyway is refused with the same words, and nothing moves.
        f.panel.run();
        QVERIFY2(f.message().contains("Run refused") && f.message().contains("E-stop"), qPrintable(f.message()));
        QVERIFY(!f.controller.running());
        QVERIFY(!f.machine()->isMoving());
    }

    void failingPathCannotRun() {
        Fixture f;
        QVERIFY(f.connectSimulated());
        QVERIFY(f.zeroAtHome());
        // Far out of reach.
        f.path.setWaypoints({Pose{0.0, 1000.0, degToRad(150.0)}, Pose{5000.0, 1000.0, degToRad(150.0)}});
        QCOMPARE(f.path.state(), PathState::Fails);
        QVERIFY(!f.panel.runButton()->isEnabled());
        QVERIFY2(f.panel.readinessLabel()->text().contains("fails its check"), qPrintable(f.panel.readinessLabel()->text()));
        f.panel.run();
        QVERIFY2(f.message().startsWith("Run refused"), qPrintable(f.message()));
        QVERIFY(!f.machine()->isMoving());
    }

    void inkOfARunOnTheSimulatedMachine() {
        Fixture f;
        QVERIFY(f.loadGcode(kTwoStrokes));
        QVERIFY(f.connectSimulated());
        QVERIFY(f.zeroAtHome());
        QTRY_VERIFY_WITH_TIMEOUT(f.panel.runButton()->isEnabled(), 2000);
        f.panel.runButton()->click();
        QVERIFY(f.controller.running());
        QVERIFY(f.ended(30000));
        QVERIFY2(f.message().startsWith("Run done"), qPrintable(f.message()));
        f.expectAtTheLastPoint();
        // The long move to (-300, 800) drew nothing: the first stroke starts there.
        f.expectTheInkOfThePath(20);
    }

    void inkOfARunOnGrblWithThePenLeftDown() {
        test::GrblEmulator::Options eo;
        eo.bannerOnStart = true;
        test::GrblEmulator emu(eo);
        Fixture f;
        QVERIFY(f.loadGcode(kTwoStrokes));
        QVERIFY(f.connectGrbl(emu.slavePath()));
        QVERIFY(f.zeroAtHome());
        // Left down by someone else: the travel to the start must lift it.
        static_cast<drive::GrblMachine*>(f.machine())->sendCommand("M3");
        QTRY_VERIFY_WITH_TIMEOUT(emu.spindleOn(), 2000);
        QTRY_VERIFY_WITH_TIMEOUT(f.panel.runButton()->isEnabled(), 2000);
        f.panel.runButton()->click();
        QVERIFY(f.controller.running());
        QVERIFY(f.ended(40000));
        QVERIFY2(f.message().startsWith("Run done"), qPrintable(f.message()));
        // GRBL reports five times a second: fewer poses, the ends exact (the pen moves at rest).
        f.expectTheInkOfThePath(3);
        // On the controller too: the spindle went off before the first motion line.
        const auto events = emu.spindleEvents();
        QVERIFY(events.size() >= 2);
        QVERIFY(!events[1].on);
        QCOMPARE(events[1].motionLines, 0);
    }

    void runsOnGrblAfterSetZero() {
        test::GrblEmulator::Options eo;
        eo.bannerOnStart = true;
        test::GrblEmulator emu(eo);
        Fixture f;
        QVERIFY(f.loadGcode(kSquare));
        QVERIFY(f.connectGrbl(emu.slavePath()));
        // A freshly booted controller: its position is unknown, so no run.
        QTRY_VERIFY_WITH_TIMEOUT(!f.controller.zeroed(), 2000);
        QVERIFY(!f.panel.runButton()->isEnabled());
        QVERIFY2(f.panel.readinessLabel()->text().contains("set zero or home"), qPrintable(f.panel.readinessLabel()->text()));
        f.panel.run();
        QVERIFY2(f.message().contains("Run refused"), qPrintable(f.message()));
        QCOMPARE(emu.motionLineCount(), 0);
        QVERIFY(f.zeroAtHome());
        QTRY_VERIFY_WITH_TIMEOUT(f.panel.runButton()->isEnabled(), 2000);
        // Set zero is a work offset: the emulator's machine position differs by it.
        QTRY_COMPARE_WITH_TIMEOUT(f.machine()->position(), f.controller.commandedSteps(), 2000);
        drive::Steps offset{};
        for (int i = 0; i < 3; ++i) offset[i] = emu.positionSteps()[i] - f.machine()->position()[i];
        QSignalSpy machinePoses(&f.model, &RobotModel::machineCranksChanged);
        f.panel.runButton()->click();
        QVERIFY(f.controller.running());
        QVERIFY(f.ended(30000));
        QVERIFY2(f.message().startsWith("Run done"), qPrintable(f.message()));
        f.expectAtTheLastPoint();
        drive::Steps expected = f.controller.commandedSteps();
        for (int i = 0; i < 3; ++i) expected[i] += offset[i];
        QCOMPARE(emu.positionSteps(), expected);
        QCOMPARE(QString::fromStdString(emu.stateName()), QStringLiteral("Idle"));
        QVERIFY(emu.motionLineCount() > 10);
        // GRBL's status reports (5 a second) reached the model's machine layer along the run.
        QVERIFY2(machinePoses.count() >= std::floor(f.path.duration() * 5.0) - 1,
                 qPrintable(QStringLiteral("%1 in %2 s").arg(machinePoses.count()).arg(f.path.duration())));
        QVERIFY(machinePoses.count() >= 3);
        qInfo("%.2f s path, %d motion lines, %d machine poses shown", f.path.duration(), emu.motionLineCount(),
              static_cast<int>(machinePoses.count()));
        QCOMPARE(emu.plannerStarvations(), 0);
        QVERIFY(!emu.rxOverrun());
    }

    void grblAlarmMidRunIsShownWithItsLine() {
        test::GrblEmulator::Options eo;
        eo.bannerOnStart = true;
        test::GrblEmulator emu(eo);
        Fixture f(30.0);
        QVERIFY(f.loadGcode(kSquare));
        QVERIFY(f.connectGrbl(emu.slavePath()));
        QVERIFY(f.zeroAtHome());
        QTRY_VERIFY_WITH_TIMEOUT(f.panel.runButton()->isEnabled(), 2000);
        f.panel.runButton()->click();
        QTRY_VERIFY_WITH_TIMEOUT(f.panel.progressBar()->value() > 200, 15000);
        emu.raiseAlarm(1);
        QVERIFY(f.ended(8000));
        const QString m = f.message();
        qInfo().noquote() << "shown:" << m;
        QVERIFY2(m.startsWith("Run aborted") || m.startsWith("Run lost"), qPrintable(m));
        QVERIFY2(m.contains("Alarm 1") && m.contains("line "), qPrintable(m));
        QVERIFY(!f.panel.runButton()->isEnabled());
        QVERIFY2(f.panel.readinessLabel()->text().contains("alarm") || f.panel.readinessLabel()->text().contains("not known"),
                 qPrintable(f.panel.readinessLabel()->text()));
    }
};

int main(int argc, char** argv) {
    QTemporaryDir home;
    qputenv("XDG_CONFIG_HOME", (home.path() + "/config").toLocal8Bit());
    qputenv("XDG_STATE_HOME", (home.path() + "/state").toLocal8Bit());
    QApplication app(argc, argv);
    TestPathRunPanel tests;
    return QTest::qExec(&tests, argc, argv);
}
#include "test_path_run_panel.moc"

// The machine panel offscreen over a MachineController, on the simulated machine and on
// the GRBL emulator.
#include "grbl_emulator.h"
#include "skipped_time.h"

#include "emergency_stop.h"
#include "machine_panel.h"
#include "machine_parport_dialog.h"
#include "robot_model.h"

#include "control/machine_controller.h"
#include "control/machine_session.h"

#include <QApplication>
#include <QTemporaryDir>

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalSpy>
#include <QTest>
#include <QTranslator>
#include <QVBoxLayout>

#include <cmath>
#include <vector>

using namespace rrr;
using drive::MachineState;
using drive::MotionEnd;
using drive::MotionOutcome;

namespace {

//! Sends a key event, marked auto-repeat or not, as the window system would.
void sendKey(QWidget* to, QEvent::Type type, Qt::Key key, bool autoRepeat) {
    const QString text = QKeySequence(key).toString().toLower();
    QKeyEvent event(type, key, Qt::NoModifier, text, autoRepeat);
    QApplication::sendEvent(to, &event);
}

}  // namespace

class TestMachinePanel : public QObject {
    Q_OBJECT

private:
    struct Fixture {
        RobotModel model;
        control::MachineSession session{nullptr, false};
        control::MachineController controller{&session, std::nullopt};
        MachinePanel panel{&model, &controller};
        test::SkippedTime time{session};
        Fixture() {
            drive::MotorSet motors = session.motors();
            for (auto& m : motors) {
                m.maxSpeed_deg_s = 180;
                m.accel_deg_s2 = 1800;
            }
            (void)session.setMotors(motors);
            panel.show();
        }
        drive::Machine* machine() const { return session.machine(); }
        const drive::MotorSettings& motor(int i) const { return session.motors()[i]; }
        bool connectSimulated() {
            panel.backendBox()->setCurrentIndex(0);
            panel.connectButton()->click();
            return machine()->state() == MachineState::Idle;
        }
        void setStep(MachinePanel::JogStep step) const { panel.stepBox()->setCurrentIndex(static_cast<int>(step)); }
        bool idle() const { return !controller.busy() && machine()->state() == MachineState::Idle; }
        QString message() const { return panel.messageLabel()->isVisible() ? panel.messageLabel()->text() : QString(); }
        //! The message when it reports a refusal or a motion that went wrong, else empty.
        QString problem() const {
            const QString m = message();
            for (const char* word : {"refused", "ended", "stopped", "failed"})
                if (m.contains(QLatin1String(word), Qt::CaseInsensitive)) return m;
            return {};
        }
    };

    //! Ends of the motions of `spy` (a MachineController::motionFinished spy).
    static std::vector<MotionEnd> ends(const QSignalSpy& spy) {
        std::vector<MotionEnd> out;
        for (const QList<QVariant>& args : spy) out.push_back(args[0].value<MotionOutcome>().end);
        return out;
    }

private slots:
    void initTestCase() { qRegisterMetaType<MotionOutcome>(); }

    void pressAndHoldJogsAndStopsOnRelease() {
        Fixture f;
        QVERIFY(f.connectSimulated());
        f.setStep(MachinePanel::JogStep::Continuous);
        f.panel.speedSpin()->setValue(30.0);
        QTest::mousePress(f.panel.jogButton(1, +1), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(f.machine()->position()[1] > 10, 3000);
        QCOMPARE(f.machine()->state(), MachineState::Jog);
        QTest::mouseRelease(f.panel.jogButton(1, +1), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(f.idle(), 2000);
        const auto stopped = f.machine()->position();
        f.time.pass(1.0);
        QCOMPARE(f.machine()->position(), stopped);
        // It stopped long before the soft limit (720° ≈ 1743 steps).
        QVERIFY2(stopped[1] > 10 && stopped[1] < 400, qPrintable(QString::number(stopped[1])));
        QCOMPARE(stopped[0], 0);
        // The model is told where the machine is.
        QVERIFY(f.model.machineCranks().has_value());
        QCOMPARE(f.model.machineCranks()->theta[1], f.motor(1).toRadians(stopped[1]));
        QVERIFY(f.panel.positionLabel(1)->text().contains(QString::number(stopped[1])));

        // The same with a held key (W is M2 +, S is M2 −).
        f.panel.setFocus();
        QTest::keyPress(&f.panel, Qt::Key_S);
        QTRY_VERIFY_WITH_TIMEOUT(f.machine()->position()[1] < stopped[1] - 5, 3000);
        QVERIFY(f.machine()->isMoving());
        QTest::keyRelease(&f.panel, Qt::Key_S);
        QTRY_VERIFY_WITH_TIMEOUT(f.idle(), 2000);
        const auto back = f.machine()->position();
        f.time.pass(1.0);
        QCOMPARE(f.machine()->position(), back);
    }

    void stepJogMovesExactly() {
        Fixture f;
        QVERIFY(f.connectSimulated());
        f.setStep(MachinePanel::JogStep::Five);
        f.panel.speedSpin()->setValue(90.0);
        f.panel.jogButton(2, -1)->click();
        QTRY_VERIFY_WITH_TIMEOUT(f.idle(), 2000);
        QCOMPARE(f.machine()->position()[2], f.motor(2).stepsForDegrees(-5.0));
        QCOMPARE(f.controller.commanded()[2], -5.0);
        f.setStep(MachinePanel::JogStep::OneStep);
        f.panel.jogButton(2, +1)->click();
        QTRY_VERIFY_WITH_TIMEOUT(f.idle(), 2000);
        QCOMPARE(f.machine()->position()[2], f.motor(2).stepsForDegrees(-5.0) + 1);
    }

    // Issue 8, defect 1: each click used to round to a whole step from the present position,
    // so ten 1° clicks made 20 steps (8.26°) and ten 0.1° clicks 10 steps (4.13°).
    void stepJogsAccumulateInsteadOfRounding() {
        Fixture f;
        QVERIFY(f.connectSimulated());
        f.panel.speedSpin()->setValue(180.0);
        QSignalSpy finished(&f.controller, &control::MachineController::motionFinished);
        f.setStep(MachinePanel::JogStep::One);
        for (int k = 0; k < 10; ++k) {
            QTest::mouseClick(f.panel.jogButton(0, +1), Qt::LeftButton);
            QTRY_VERIFY_WITH_TIMEOUT(f.idle(), 3000);
        }
        QCOMPARE(f.machine()->position()[0], 24);  // round(10° × 2.4206 steps/°)
        QCOMPARE(f.motor(0).stepsForDegrees(10.0), 24);
        QVERIFY(std::abs(f.controller.commanded()[0] - 10.0) < 1e-9);
        QVERIFY(std::abs(f.motor(0).toDegrees(24) - 9.92) < 0.01);
        QVERIFY2(f.problem().isEmpty(), qPrintable(f.problem()));
        for (MotionEnd e : ends(finished)) QCOMPARE(e, MotionEnd::Done);

        // Ten 0.1° clicks: +1°, within half a step.
        f.setStep(MachinePanel::JogStep::Tenth);
        for (int k = 0; k < 10; ++k) {
            QTest::mouseClick(f.panel.jogButton(0, +1), Qt::LeftButton);
            QTRY_VERIFY_WITH_TIMEOUT(f.idle(), 3000);
        }
        const double halfStep = 0.5 / f.motor(0).stepsPerDegree();
        QVERIFY(std::abs(f.controller.commanded()[0] - 11.0) < 1e-9);
        QCOMPARE(f.machine()->position()[0], f.motor(0).stepsForDegrees(11.0));
        QVERIFY(std::abs(f.motor(0).toDegrees(f.machine()->position()[0]) - 11.0) <= halfStep);
        QVERIFY2(f.problem().isEmpty(), qPrintable(f.problem()));
    }

    // The same with clicks as fast as they come: none is refused as "still moving", the
    // controller adds them to the jog in progress.
    void fastStepClicksAllCount() {
        Fixture f;
        QVERIFY(f.connectSimulated());
        f.panel.speedSpin()->setValue(20.0);
        QSignalSpy finished(&f.controller, &control::MachineController::motionFinished);
        f.setStep(MachinePanel::JogStep::One);
        for (int k = 0; k < 10; ++k) QTest::mouseClick(f.panel.jogButton(1, +1), Qt::LeftButton);
        QVERIFY(f.machine()->isMoving());
        QVERIFY2(f.problem().isEmpty(), qPrintable(f.problem()));
        QTRY_VERIFY_WITH_TIMEOUT(f.idle(), 5000);
        QCOMPARE(f.machine()->position()[1], 24);
        QCOMPARE(finished.count(), 1);  // the coalesced jog ends once
        QCOMPARE(ends(finished).front(), MotionEnd::Done);

        f.setStep(MachinePanel::JogStep::Tenth);
        for (int k = 0; k < 10; ++k) QTest::mouseClick(f.panel.jogButton(2, -1), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(f.idle(), 5000);
        const double halfStep = 0.5 / f.motor(2).stepsPerDegree();
        QVERIFY(std::abs(f.motor(2).toDegrees(f.machine()->position()[2]) + 1.0) <= halfStep);
        QVERIFY(std::abs(f.controller.commanded()[2] + 1.0) < 1e-9);
        QVERIFY2(f.problem().isEmpty(), qPrintable(f.problem()));
    }

    // Issue 8, defect 2: under key auto-repeat (X11: 660 ms, then 25 Hz) the jog must run
    // on, not be stopped and restarted by every release/press pair, and stop on the real
    // release. Both kinds of pair are sent: marked auto-repeat, and unmarked back to back
    // (X11 marks a pair only if the press has arrived by the time the release is read).
    void heldKeyRunsThroughAutoRepeat() {
        for (const bool marked : {true, false}) {
            Fixture f;
            QVERIFY(f.connectSimulated());
            const double speed = 30.0;
            f.panel.speedSpin()->setValue(speed);
            f.panel.setFocus();
            QSignalSpy finished(&f.controller, &control::MachineController::motionFinished);
            QSignalSpy states(&f.session, &control::MachineSession::stateChanged);
            sendKey(&f.panel, QEvent::KeyPress, Qt::Key_W, false);
            QElapsedTimer held;
            held.start();
            QCOMPARE(f.machine()->state(), MachineState::Jog);
            std::vector<double> samples, times;  // M2 [°] and [s] after each pair
            while (held.elapsed() < 1300) {
                QTest::qWait(40);
                sendKey(&f.panel, QEvent::KeyRelease, Qt::Key_W, marked);
                sendKey(&f.panel, QEvent::KeyPress, Qt::Key_W, marked);
                samples.push_back(f.motor(1).toDegrees(f.machine()->position()[1]));
                times.push_back(held.elapsed() / 1000.0);
                QCOMPARE(f.machine()->state(), MachineState::Jog);
            }
            QTest::qWait(45);  // half as long again as the 30 ms release wait: still running
            QCOMPARE(f.machine()->state(), MachineState::Jog);
            const double heldFor_s = held.elapsed() / 1000.0;
            sendKey(&f.panel, QEvent::KeyRelease, Qt::Key_W, false);
            QTRY_VERIFY_WITH_TIMEOUT(f.idle(), 2000);
            const double moved = f.motor(1).toDegrees(f.machine()->position()[1]);

            QVERIFY2(finished.count() == 1, qPrintable(QString::number(finished.count())));
            QCOMPARE(ends(finished).front(), MotionEnd::Cancelled);
            // One jog: Jog once, then Idle once at the end.
            int jogs = 0;
            for (const QList<QVariant>& s : states) jogs += s[0].value<MachineState>() == MachineState::Jog;
            QCOMPARE(jogs, 1);
            // Monotonic and about linear: as fast in the second half of the hold as in the first.
            for (std::size_t i = 1; i < samples.size(); ++i) QVERIFY(samples[i] >= samples[i - 1]);
            const std::size_t mid = samples.size() / 2;
            const double firstRate = (samples[mid] - samples.front()) / (times[mid] - times.front());
            const double secondRate = (samples.back() - samples[mid]) / (times.back() - times[mid]);
            QVERIFY2(firstRate > 0.6 * speed && secondRate > 0.6 * speed && secondRate < 1.6 * firstRate,
                     qPrintable(QStringLiteral("%1 then %2 °/s").arg(firstRate).arg(secondRate)));
            // About speed × time held (a slow test machine only makes the wait longer).
            QVERIFY2(moved > 0.7 * speed * heldFor_s && moved < 1.3 * speed * heldFor_s + 3.0,
                     qPrintable(QStringLiteral("%1° in %2 s").arg(moved).arg(heldFor_s)));
            QVERIFY2(f.problem().isEmpty(), qPrintable(f.problem()));
        }
    }

    // Held buttons: Space on a focused button auto-repeats like a key, and a button pressed
    // again while its jog still decelerates goes on instead of being refused as busy.
    void heldButtonRunsThroughAutoRepeatAndRepress() {
        Fixture f;
        QVERIFY(f.connectSimulated());
        f.setStep(MachinePanel::JogStep::Continuous);
        f.panel.speedSpin()->setValue(30.0);
        QSignalSpy finished(&f.controller, &control::MachineController::motionFinished);
        QPushButton* plus = f.panel.jogButton(0, +1);
        plus->setFocus();
        sendKey(plus, QEvent::KeyPress, Qt::Key_Space, false);
        QCOMPARE(f.machine()->state(), MachineState::Jog);
        QElapsedTimer held;
        held.start();
        while (held.elapsed() < 800) {
            QTest::qWait(40);
            sendKey(plus, QEvent::KeyRelease, Qt::Key_Space, true);
            sendKey(plus, QEvent::KeyPress, Qt::Key_Space, true);
            QCOMPARE(f.machine()->state(), MachineState::Jog);
        }
        QCOMPARE(finished.count(), 0);
        sendKey(plus, QEvent::KeyRelease, Qt::Key_Space, false);
        QTRY_VERIFY_WITH_TIMEOUT(f.idle(), 2000);
        QCOMPARE(finished.count(), 1);
        const double first = f.motor(0).toDegrees(f.machine()->position()[0]);
        QVERIFY2(first > 0.7 * 30.0 * 0.8, qPrintable(QString::number(first)));

        // Release and press again at once: the jog goes on once the first has stopped.
        QTest::mousePress(plus, Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(f.motor(0).toDegrees(f.machine()->position()[0]) > first + 3.0, 2000);
        QTest::mouseRelease(plus, Qt::LeftButton);
        QTest::mousePress(plus, Qt::LeftButton);
        QVERIFY2(f.problem().isEmpty(), qPrintable(f.problem()));
        const double atRepress = f.motor(0).toDegrees(f.machine()->position()[0]);
        QTRY_VERIFY_WITH_TIMEOUT(f.motor(0).toDegrees(f.machine()->position()[0]) > atRepress + 6.0, 3000);
        QCOMPARE(f.machine()->state(), MachineState::Jog);
        QTest::mouseRelease(plus, Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(f.idle(), 2000);
        const auto end = f.machine()->position();
        f.time.pass(1.0);
        QCOMPARE(f.machine()->position(), end);
        QVERIFY2(f.problem().isEmpty(), qPrintable(f.problem()));
    }

    void estopIsLatchedByTheControllerAndRefusesEveryMotion() {
        QWidget window;
        auto* layout = new QVBoxLayout(&window);
        auto* other = new QLineEdit(&window);
        layout->addWidget(other);
        Fixture f;
        EmergencyStop estop(&f.controller);  // the studio's Esc, as main() makes it
        f.panel.setParent(&window);
        layout->addWidget(&f.panel);
        window.show();
        f.panel.show();
        QVERIFY(!f.panel.estopButton()->isEnabled());
        QVERIFY(f.connectSimulated());
        QVERIFY(f.panel.estopButton()->isEnabled());
        QSignalSpy finished(&f.controller, &control::MachineController::motionFinished);
        f.setStep(MachinePanel::JogStep::Five);
        f.panel.speedSpin()->setValue(5.0);
        f.panel.jogButton(0, +1)->click();  // a second's move
        QTRY_VERIFY_WITH_TIMEOUT(f.machine()->position()[0] > 0, 2000);
        QVERIFY(f.machine()->isMoving());
        // Esc anywhere in the window.
        QApplication::setActiveWindow(&window);
        other->setFocus();
        QTest::keyClick(other, Qt::Key_Escape);
        QCOMPARE(finished.count(), 1);
        QCOMPARE(ends(finished).front(), MotionEnd::Stopped);
        QVERIFY(!f.machine()->isMoving());
        const auto p = f.machine()->position();
        QVERIFY(p[0] < f.motor(0).stepsForDegrees(5.0));
        f.time.pass(1.0);
        QCOMPARE(f.machine()->position(), p);
        QVERIFY(f.message().contains("Emergency stop"));
        // The simulated drive is simply idle again; the controller's latch refuses motion
        // until it is cleared, and the panel shows the latch.
        QCOMPARE(f.machine()->state(), MachineState::Idle);
        QVERIFY(f.controller.estopLatched());
        QVERIFY2(f.panel.stateLabel()->text().contains("E-STOP"), qPrintable(f.panel.stateLabel()->text()));
        QVERIFY(f.panel.clearEstopButton()->isVisible());
        QVERIFY(f.panel.estopButton()->isEnabled());
        QVERIFY(!f.panel.goToModelButton()->isEnabled());
        QVERIFY(!f.panel.followCheck()->isEnabled());
        for (int m = 0; m < 3; ++m) QVERIFY(!f.panel.jogButton(m, +1)->isEnabled());
        for (int a = 0; a < 3; ++a) QVERIFY(!f.panel.cartesianButton(a, -1)->isEnabled());
        // Requests that reach the controller anyway are refused, with the way out.
        f.panel.goToModelPose();
        QVERIFY(!f.machine()->isMoving());
        QVERIFY2(f.message().contains("Go to model pose refused") && f.message().contains("Clear E-stop"),
                 qPrintable(f.message()));
        f.panel.setFocus();
        QTest::keyPress(&f.panel, Qt::Key_W);
        QVERIFY(!f.machine()->isMoving());
        QVERIFY2(f.message().startsWith("Jog refused"), qPrintable(f.message()));
        QTest::keyRelease(&f.panel, Qt::Key_W);
        f.panel.followCheck()->setChecked(true);
        QTRY_VERIFY_WITH_TIMEOUT(!f.panel.followCheck()->isChecked(), 2000);
        QVERIFY2(f.message().contains("Follow stopped"), qPrintable(f.message()));
        QVERIFY(!f.controller.following());
        f.time.pass(1.0);
        QCOMPARE(f.machine()->position(), p);
        QCOMPARE(finished.count(), 1);
        // The latch is the drive's: it survives a reconnect.
        f.panel.connectButton()->click();
        QCOMPARE(f.machine()->state(), MachineState::Disconnected);
        QVERIFY(!f.model.machineCranks().has_value());
        QVERIFY(f.controller.estopLatched());
        QVERIFY(f.connectSimulated());
        QVERIFY(f.controller.estopLatched());
        QVERIFY(f.panel.stateLabel()->text().contains("E-STOP"));
        QVERIFY(!f.panel.jogButton(0, +1)->isEnabled());
        f.panel.clearEstopButton()->click();
        QVERIFY(!f.controller.estopLatched());
        QVERIFY(!f.panel.clearEstopButton()->isVisible());
        QVERIFY(!f.panel.stateLabel()->text().contains("E-STOP"));
        QVERIFY(f.panel.goToModelButton()->isEnabled());
        QVERIFY(f.panel.jogButton(0, +1)->isEnabled());
        f.panel.jogButton(0, +1)->click();
        QVERIFY(f.machine()->isMoving());
        QTRY_VERIFY_WITH_TIMEOUT(f.idle(), 3000);
        f.panel.setParent(nullptr);
    }

    void estopStaysInViewInAShortPanel() {
        Fixture f;
        QVERIFY(f.connectSimulated());
        f.panel.resize(320, 300);  // far shorter than the controls
        QCoreApplication::processEvents();
        QPushButton* estop = f.panel.estopButton();
        for (QWidget* w = estop->parentWidget(); w && w != &f.panel; w = w->parentWidget())
            QVERIFY2(!qobject_cast<QScrollArea*>(w) && !qobject_cast<QScrollArea*>(w->parentWidget()),
                     "the E-stop must not be inside the scrolling part");
        const QRect r(estop->mapTo(&f.panel, QPoint(0, 0)), estop->size());
        QVERIFY2(f.panel.rect().contains(r), qPrintable(QStringLiteral("%1,%2 %3x%4").arg(r.x()).arg(r.y()).arg(r.width()).arg(r.height())));
        QVERIFY(estop->isVisible());
        // The controls below scroll instead.
        auto* scroll = f.panel.findChild<QScrollArea*>(QStringLiteral("machineScroll"));
        QVERIFY(scroll);
        QVERIFY(scroll->verticalScrollBar()->maximum() > 0);
        QVERIFY(!scroll->horizontalScrollBar()->isVisible());
    }

    void setZeroDeclaresTheModelCranksOrHome() {
        Fixture f;
        QVERIFY(f.connectSimulated());
        f.panel.setZeroAtHome();
        QCOMPARE(f.controller.commanded(), control::MachineController::homeCranks());
        QCOMPARE(f.machine()->position(), drive::stepsFor(f.session.motors(), control::MachineController::homeCranks()));
        QVERIFY2(f.message().startsWith("Zero set"), qPrintable(f.message()));
        // The model's cranks, wrapped to the first turn.
        Cranks c = f.model.cranks();
        c.theta[2] -= 2.0 * kPi;
        QVERIFY(f.model.setCranks(c));
        f.panel.setZeroAtModel();
        for (int i = 0; i < 3; ++i) {
            const double want = wrapTwoPi(f.model.cranks().theta[i]) * 180.0 / kPi;
            QVERIFY(std::abs(f.controller.commanded()[i] - want) < 1e-9);
            QVERIFY(f.controller.commanded()[i] >= 0.0 && f.controller.commanded()[i] < 360.0);
        }
    }

    // The platform jog's length step follows the robot's size.
    void cartesianStepScalesWithTheRobot() {
        Fixture f;
        const double thesisStep = f.panel.cartesianLengthSpin()->value();
        QCOMPARE(thesisStep, std::round(f.model.robot().size() / 100.0));
        const double thesisSize = f.model.robot().size();
        QVERIFY(!f.model.loadRobot(QStringLiteral("prototype")));
        const double ratio = f.model.robot().size() / thesisSize;
        QVERIFY(ratio < 0.5);
        QCOMPARE(f.panel.cartesianLengthSpin()->value(), thesisStep * ratio);
        // A step the user chose keeps its share of the size.
        f.panel.cartesianLengthSpin()->setValue(2.5);
        QVERIFY(!f.model.loadRobot(QStringLiteral("thesis")));
        QCOMPARE(f.panel.cartesianLengthSpin()->value(), 2.5 / ratio);
    }

    // Platform jogs go through the controller's check along the crank path.
    void cartesianJogRefusedWithAReason() {
        Fixture f;
        QVERIFY(f.connectSimulated());
        f.panel.setZeroAtModel();  // the machine now stands at the model's configuration
        QVERIFY(f.model.machineConfiguration().has_value());
        const auto before = f.machine()->position();
        for (double up : {1200.0, 5000.0}) {
            f.panel.cartesianLengthSpin()->setValue(up);
            f.panel.cartesianButton(1, +1)->click();
            // The first obstacle on the way is named.
            const QString why = f.message();
            QVERIFY2(why.startsWith("Platform jog refused"), qPrintable(why));
            QVERIFY2(why.contains("singularity") || why.contains("out of reach") || why.contains("assembly"), qPrintable(why));
            QVERIFY(!f.machine()->isMoving());
        }
        f.time.pass(1.0);
        QCOMPARE(f.machine()->position(), before);
        // A small step is fine, moves the platform by that much and clears the refusal.
        f.panel.cartesianLengthSpin()->setValue(10.0);
        f.panel.speedSpin()->setValue(60.0);
        const Pose start = f.model.machineConfiguration()->pose;
        f.panel.cartesianButton(0, +1)->click();
        QVERIFY(f.machine()->isMoving());
        QVERIFY2(f.message().isEmpty(), qPrintable(f.message()));
        QTRY_VERIFY_WITH_TIMEOUT(f.idle(), 3000);
        const Pose end = f.model.machineConfiguration()->pose;
        // Within the step resolution of the cranks (2.4 steps/°).
        QVERIFY2(std::abs(end.x - start.x - 10.0) < 4.0, qPrintable(QString::number(end.x - start.x)));
        QVERIFY(std::abs(end.y - start.y) < 4.0);
        // The next step starts from the commanded pose: two more make +30 in all.
        f.panel.cartesianButton(0, +1)->click();
        QTRY_VERIFY_WITH_TIMEOUT(f.idle(), 3000);
        f.panel.cartesianButton(0, +1)->click();
        QTRY_VERIFY_WITH_TIMEOUT(f.idle(), 3000);
        const Pose after = f.model.machineConfiguration()->pose;
        QVERIFY2(std::abs(after.x - start.x - 30.0) < 4.0, qPrintable(QString::number(after.x - start.x)));
    }

    // The controller's path refusals reach the panel in Spanish too (their texts used to be
    // filed under another context than the one looked up).
    void refusalsAreTranslated() {
        QTranslator spanish;
        QVERIFY(spanish.load(QStringLiteral(":/i18n/rrr_studio_es.qm")));
        QCoreApplication::installTranslator(&spanish);
        {
            Fixture f;
            QVERIFY(f.connectSimulated());
            f.panel.setZeroAtModel();
            f.panel.cartesianLengthSpin()->setValue(5000.0);
            f.panel.cartesianButton(1, +1)->click();
            const QString why = f.message();
            QVERIFY2(why.startsWith(QStringLiteral("Se rechazó «Movimiento de la plataforma»: ")), qPrintable(why));
            QVERIFY2(why.contains(QStringLiteral("fuera de alcance")) || why.contains(QStringLiteral("singularidad")) ||
                         why.contains(QStringLiteral("ensamble")),
                     qPrintable(why));
            f.controller.emergencyStop();
            f.panel.goToModelPose();
            QVERIFY2(f.message().contains(QStringLiteral("Liberar paro")), qPrintable(f.message()));
            QVERIFY(f.panel.stateLabel()->text().contains(QStringLiteral("PARO DE EMERGENCIA")));
        }
        QCoreApplication::removeTranslator(&spanish);
    }

    // Issue 8, defect 5: refusals that no longer hold leave the screen.
    void busyRefusalIsClearedOnceIdle() {
        Fixture f;
        QVERIFY(f.connectSimulated());
        f.panel.setZeroAtModel();
        f.setStep(MachinePanel::JogStep::Five);
        f.panel.speedSpin()->setValue(10.0);
        f.panel.jogButton(0, +1)->click();
        QVERIFY(f.machine()->isMoving());
        f.panel.goToModelPose();
        QVERIFY2(f.message().contains("still moving"), qPrintable(f.message()));
        QTRY_VERIFY_WITH_TIMEOUT(f.idle(), 3000);
        QVERIFY2(f.message().isEmpty(), qPrintable(f.message()));
        // The request is possible now.
        f.panel.goToModelPose();
        QVERIFY(f.machine()->isMoving());
        QTRY_VERIFY_WITH_TIMEOUT(f.idle(), 3000);
        QCOMPARE(f.machine()->position(), drive::stepsFor(f.session.motors(), f.controller.nearestTurn(f.model.cranks())));
    }

    void platformRefusalIsClearedOnDisconnect() {
        Fixture f;
        QVERIFY(f.connectSimulated());
        f.panel.setZeroAtModel();
        f.panel.cartesianLengthSpin()->setValue(5000.0);
        f.panel.cartesianButton(1, +1)->click();
        QVERIFY2(f.message().startsWith("Platform jog refused"), qPrintable(f.message()));
        f.panel.connectButton()->click();
        QCOMPARE(f.machine()->state(), MachineState::Disconnected);
        QVERIFY2(f.message().isEmpty(), qPrintable(f.message()));
    }

    void resetAndUnlockSayWhatTheyDid() {
        Fixture f;
        QVERIFY(f.connectSimulated());
        f.panel.resetButton()->click();
        QVERIFY2(f.message().contains("Reset: nothing was queued"), qPrintable(f.message()));
        f.panel.unlockButton()->click();
        QVERIFY2(f.message().contains("nothing to unlock"), qPrintable(f.message()));
        // A reset during a move drops it, and says so.
        QSignalSpy finished(&f.controller, &control::MachineController::motionFinished);
        f.setStep(MachinePanel::JogStep::Five);
        f.panel.speedSpin()->setValue(5.0);
        f.panel.jogButton(1, -1)->click();
        QVERIFY(f.machine()->isMoving());
        f.panel.resetButton()->click();
        QVERIFY(!f.machine()->isMoving());
        QCOMPARE(finished.count(), 1);
        QCOMPARE(ends(finished).front(), MotionEnd::Stopped);
        QVERIFY2(f.message().contains("Reset: the motion was dropped"), qPrintable(f.message()));
        // The commanded angle follows the machine where it stopped.
        QCOMPARE(drive::stepsFor(f.session.motors(), f.controller.commanded()), f.machine()->position());
    }

    void followTracksTheModel() {
        Fixture f;
        QVERIFY(f.connectSimulated());
        f.panel.setZeroAtModel();
        f.panel.speedSpin()->setValue(180.0);
        f.panel.followCheck()->setChecked(true);
        QVERIFY(f.controller.following());
        const Cranks c0 = f.model.cranks();
        for (int k = 1; k <= 5; ++k) {
            Cranks c = c0;
            c.theta[0] += degToRad(1.0 * k);
            QVERIFY(f.model.dragCrank(0, c.theta[0]));
            QTest::qWait(20);
        }
        const drive::Steps want = drive::stepsFor(f.session.motors(), f.controller.nearestTurn(f.model.cranks()));
        QTRY_COMPARE_WITH_TIMEOUT(f.machine()->position(), want, 3000);
        QVERIFY(f.panel.followCheck()->isChecked());
        // Switched off by the drive: the box follows and says why.
        f.machine()->disconnectMachine();
        QVERIFY(!f.panel.followCheck()->isChecked());
        QVERIFY2(f.message().startsWith("Follow stopped") && f.message().contains("not connected"), qPrintable(f.message()));
    }

    void parportDialogChecksPins() {
        drive::ParportConfig c;
        MachineParportDialog dialog(c);
        dialog.stepEdit(1)->setText(QStringLiteral("D9"));
        dialog.tryAccept();
        QVERIFY(dialog.result() != QDialog::Accepted);
        QVERIFY2(dialog.errorLabel()->text().contains("M2 step"), qPrintable(dialog.errorLabel()->text()));
        dialog.stepEdit(1)->setText(QStringLiteral("D1"));  // M1's direction pin
        dialog.tryAccept();
        QVERIFY(dialog.errorLabel()->text().contains("used twice"));
        dialog.stepEdit(1)->setText(QStringLiteral("!C3"));
        dialog.phaseEdit(0)->setText(QStringLiteral("D0 D1 D2"));
        dialog.tryAccept();
        QVERIFY(dialog.errorLabel()->text().contains("four pins"));
        dialog.phaseEdit(0)->setText(QStringLiteral("D0 D1 D2 D3"));
        dialog.tryAccept();
        QCOMPARE(dialog.result(), int(QDialog::Accepted));
        QCOMPARE(dialog.config().step[1], *drive::parsePin("!C3"));
    }

    void missingParallelPortIsExplained() {
        Fixture f;
        f.panel.backendBox()->setCurrentIndex(2);
        f.panel.parportEdit()->setText(QStringLiteral("/dev/rrr-no-such-parport"));
        f.panel.connectButton()->click();
        QCOMPARE(f.machine()->state(), MachineState::Disconnected);
        QVERIFY2(f.panel.messageLabel()->text().contains("no such device"), qPrintable(f.panel.messageLabel()->text()));
    }

    // A controller that has just booted (its banner, MPos all zero) is not zeroed: the
    // panel says so beside the state and takes no absolute move until Set zero or Home.
    void notZeroedIsShownAndGuardsAbsoluteMoves() {
        test::GrblEmulator::Options eo;
        eo.bannerOnStart = true;
        test::GrblEmulator emu(eo);
        Fixture f;
        f.panel.backendBox()->setCurrentIndex(1);
        f.panel.portBox()->setEditText(QString::fromStdString(emu.slavePath()));
        f.panel.connectButton()->click();
        QTRY_COMPARE_WITH_TIMEOUT(f.machine()->state(), MachineState::Idle, 4000);
        QTRY_VERIFY_WITH_TIMEOUT(!f.controller.zeroed(), 2000);
        QVERIFY(f.panel.zeroLabel()->isVisible());
        QVERIFY2(f.panel.zeroLabel()->text().contains("Not zeroed") && f.panel.zeroLabel()->text().contains("home"),
                 qPrintable(f.panel.zeroLabel()->text()));
        QVERIFY(!f.panel.goToModelButton()->isEnabled());
        QVERIFY(!f.panel.followCheck()->isEnabled());
        for (int a = 0; a < 3; ++a) QVERIFY(!f.panel.cartesianButton(a, +1)->isEnabled());
        // Relative jogs are how the machine is brought to a known pose.
        QVERIFY(f.panel.jogButton(0, +1)->isEnabled());
        f.panel.goToModelPose();
        QVERIFY(!f.machine()->isMoving());
        QVERIFY2(f.message().contains("Go to model pose refused") && f.message().contains("set zero or home"),
                 qPrintable(f.message()));
        f.panel.setZeroAtHome();
        QTRY_VERIFY_WITH_TIMEOUT(f.controller.zeroed(), 3000);
        QVERIFY(!f.panel.zeroLabel()->isVisible());
        QVERIFY(f.panel.goToModelButton()->isEnabled());
        QVERIFY(f.panel.cartesianButton(0, +1)->isEnabled());
        QTRY_VERIFY_WITH_TIMEOUT(f.message().startsWith("Zero set"), 2000);
        QCOMPARE(f.machine()->position(), drive::stepsFor(f.session.motors(), control::MachineController::homeCranks()));
        f.panel.connectButton()->click();
        QCOMPARE(f.machine()->state(), MachineState::Disconnected);
        QVERIFY(!f.panel.zeroLabel()->isVisible());
    }

    // Configure reads what GRBL stores first and asks, listing each setting's old and new
    // value; only Write them sends $100..$132, Cancel sends nothing.
    void configureAsksFirstWithTheOldAndNewValues() {
        test::GrblEmulator::Options eo;
        eo.bannerOnStart = true;
        test::GrblEmulator emu(eo);
        Fixture f;
        drive::MotorSet motors = f.session.motors();
        motors[1].maxSpeed_deg_s = 45;  // $111 = 2700 °/min; the emulator stores 1800
        QVERIFY(!f.session.setMotors(motors));
        f.panel.backendBox()->setCurrentIndex(1);
        f.panel.portBox()->setEditText(QString::fromStdString(emu.slavePath()));
        f.panel.connectButton()->click();
        QTRY_COMPARE_WITH_TIMEOUT(f.machine()->state(), MachineState::Idle, 4000);
        const auto settingsWritten = [&emu] {
            int n = 0;
            for (const auto& l : emu.lines()) n += l.rfind("$1", 0) == 0;
            return n;
        };
        for (const bool write : {false, true}) {
            f.panel.configureButton()->click();
            QMessageBox* box = nullptr;
            QTRY_VERIFY_WITH_TIMEOUT((box = f.panel.findChild<QMessageBox*>(QStringLiteral("configureConfirmation"))) != nullptr, 3000);
            const QString list = box->informativeText();
            const QStringList rows = list.split(QLatin1Char('\n'));
            const auto row = [&rows](const char* setting) {
                for (const QString& r : rows)
                    if (r.startsWith(QLatin1String(setting))) return r;
                return QString();
            };
            QVERIFY2(row("$111").contains(QStringLiteral("1800.000 → 2700")) && row("$111").contains(QStringLiteral("changes")), qPrintable(list));
            // GRBL's three decimals of 2.420635 are no change.
            QVERIFY2(row("$100").contains(QStringLiteral("2.421 → 2.420635")) && !row("$100").contains(QStringLiteral("changes")), qPrintable(list));
            QVERIFY2(list.contains(QStringLiteral("$100")) && list.contains(QStringLiteral("$132")), qPrintable(list));
            QCOMPARE(list.count(QLatin1Char('\n')), 11);  // twelve settings
            QCOMPARE(settingsWritten(), 0);
            if (write) {
                for (QAbstractButton* b : box->buttons())
                    if (box->buttonRole(b) == QMessageBox::AcceptRole) b->click();
                QTRY_VERIFY_WITH_TIMEOUT(f.message().contains(QStringLiteral("configured")), 3000);
                QCOMPARE(settingsWritten(), 12);
                QCOMPARE(emu.setting(111), 2700.0);
            } else {
                box->button(QMessageBox::Cancel)->click();
                QTRY_VERIFY(!f.panel.findChild<QMessageBox*>(QStringLiteral("configureConfirmation")));
                QCOMPARE(settingsWritten(), 0);
                QCOMPARE(emu.setting(111), 1800.0);
            }
        }
    }

    // A message appearing or going does not move the buttons below it: a click aimed at one
    // must not land on another.
    void messagesDoNotMoveTheButtons() {
        Fixture f;
        f.panel.resize(360, 900);
        QVERIFY(f.connectSimulated());
        QCoreApplication::processEvents();
        QPushButton* configure = f.panel.configureButton();
        f.panel.clearEstop();  // clears the message line (the connection may have left one)
        QVERIFY(f.message().isEmpty());
        QCoreApplication::processEvents();
        const QPoint before = configure->mapTo(&f.panel, QPoint(0, 0));
        // Reset says what it did: a message line appears.
        f.panel.resetButton()->click();
        QTRY_VERIFY(!f.message().isEmpty());
        QCoreApplication::processEvents();
        QCOMPARE(configure->mapTo(&f.panel, QPoint(0, 0)), before);
        // And goes (Clear E-stop clears the message line).
        f.panel.clearEstop();
        QVERIFY(f.message().isEmpty());
        QCoreApplication::processEvents();
        QCOMPARE(configure->mapTo(&f.panel, QPoint(0, 0)), before);
    }

    void keepDtrClearsHupclOnThePort() {
        test::GrblEmulator::Options eo;
        eo.bannerOnStart = true;
        test::GrblEmulator emu(eo);
        Fixture f;
        f.panel.backendBox()->setCurrentIndex(1);
        f.panel.portBox()->setEditText(QString::fromStdString(emu.slavePath()));
        f.panel.keepDtrCheck()->setChecked(true);
        // Kept by the session with the other GRBL settings, as the pen's settle time is.
        QVERIFY(f.session.grblSettings().keepDtr);
        f.panel.connectButton()->click();
        QTRY_COMPARE_WITH_TIMEOUT(f.machine()->state(), MachineState::Idle, 4000);
        const int fd = ::open(emu.slavePath().c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
        QVERIFY(fd >= 0);
        termios t{};
        QCOMPARE(tcgetattr(fd, &t), 0);
        ::close(fd);
        QCOMPARE(t.c_cflag & HUPCL, tcflag_t(0));
        f.panel.keepDtrCheck()->setChecked(false);
        QVERIFY(!f.session.grblSettings().keepDtr);
    }

    void penSettleIsKeptAndTakenByTheNextConnection() {
        test::GrblEmulator::Options eo;
        eo.bannerOnStart = true;
        test::GrblEmulator emu(eo);
        Fixture f;
        QDoubleSpinBox* settle = f.panel.penSettleSpin();
        QVERIFY(settle);
        QCOMPARE(settle->value(), 0.15);
        QCOMPARE(settle->minimum(), 0.0);
        QCOMPARE(settle->maximum(), 5.0);
        settle->setValue(0.4);
        QCOMPARE(f.session.grblSettings().penSettle_s, 0.4);
        // Out of range is not taken: the box stops at 5 s, the session refuses more.
        settle->setValue(9.0);
        QCOMPARE(settle->value(), 5.0);
        QVERIFY(f.session.setGrblSettings(drive::GrblSettings{9.0}).has_value());
        QCOMPARE(f.session.grblSettings().penSettle_s, 5.0);
        settle->setValue(0.4);
        f.panel.backendBox()->setCurrentIndex(1);
        f.panel.portBox()->setEditText(QString::fromStdString(emu.slavePath()));
        f.panel.connectButton()->click();
        QTRY_COMPARE_WITH_TIMEOUT(f.machine()->state(), MachineState::Idle, 4000);
        QCOMPARE(f.machine()->penSettle_s(), 0.4);
        // A panel made later (the window rebuilt for another language) shows the session's value.
        MachinePanel again(&f.model, &f.controller);
        QCOMPARE(again.penSettleSpin()->value(), 0.4);
    }

    void lostGrblMachineIsShown() {
        test::GrblEmulator::Options eo;
        eo.bannerOnStart = true;
        test::GrblEmulator emu(eo);
        Fixture f;
        f.panel.backendBox()->setCurrentIndex(1);
        f.panel.portBox()->setEditText(QString::fromStdString(emu.slavePath()));
        f.panel.connectButton()->click();
        QTRY_COMPARE_WITH_TIMEOUT(f.machine()->state(), MachineState::Idle, 4000);
        QVERIFY(f.panel.stateLabel()->text().contains("GRBL"));
        // Hold-to-jog over GRBL: a $J= line on press, the jog cancel byte on release.
        f.setStep(MachinePanel::JogStep::Continuous);
        f.panel.speedSpin()->setValue(20.0);
        QTest::mousePress(f.panel.jogButton(0, -1), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(QString::fromStdString(emu.stateName()), QStringLiteral("Jog"), 2000);
        QTRY_VERIFY_WITH_TIMEOUT(emu.positionSteps()[0] < -2, 2000);
        QTest::mouseRelease(f.panel.jogButton(0, -1), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(!f.machine()->isMoving(), 2000);
        QCOMPARE(emu.realtimeCount(0x85), 1);
        QCOMPARE(QString::fromStdString(emu.stateName()), QStringLiteral("Idle"));
        QVERIFY(emu.positionSteps()[0] < 0);
        QTRY_COMPARE_WITH_TIMEOUT(f.machine()->position(), emu.positionSteps(), 1000);
        // E-stop: jog cancel and feed hold, raw, then a soft reset so that nothing resumes.
        f.panel.estopButton()->click();
        QTRY_COMPARE_WITH_TIMEOUT(emu.realtimeCount('!'), 1, 1000);
        QCOMPARE(emu.realtimeCount(0x85), 2);
        QTRY_VERIFY_WITH_TIMEOUT(emu.realtimeCount(0x18) >= 1, 2000);
        QVERIFY(f.controller.estopLatched());
        emu.unplug();
        QTRY_COMPARE_WITH_TIMEOUT(f.machine()->state(), MachineState::Disconnected, 4000);
        QVERIFY(f.panel.stateLabel()->text().contains("Disconnected"));
        QVERIFY2(f.panel.messageLabel()->text().contains("lost"), qPrintable(f.panel.messageLabel()->text()));
        QVERIFY(!f.panel.jogButton(0, +1)->isEnabled());
    }
};

int main(int argc, char** argv) {
    // The panel keeps preferences (Keep DTR) and the drive its per-port memory: both in
    // directories of the test's own.
    QTemporaryDir home;
    qputenv("XDG_CONFIG_HOME", (home.path() + "/config").toLocal8Bit());
    qputenv("XDG_STATE_HOME", (home.path() + "/state").toLocal8Bit());
    QApplication app(argc, argv);
    TestMachinePanel tests;
    return QTest::qExec(&tests, argc, argv);
}
#include "test_machine_panel.moc"

// The jog panel offscreen, on the simulated machine and on the GRBL emulator.
#include "grbl_emulator.h"

#include "jog_cartesian.h"
#include "jog_panel.h"
#include "jog_parport_dialog.h"
#include "robot_model.h"

#include "drive/machine_session.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalSpy>
#include <QTest>

using namespace rrr;

class TestJogPanel : public QObject {
    Q_OBJECT

private:
    struct Fixture {
        RobotModel model;
        drive::MachineSession session{nullptr, false};
        JogPanel panel{&model, &session};
        Fixture() {
            drive::MotorSet motors = session.motors();
            for (auto& m : motors) {
                m.maxSpeed_deg_s = 180;
                m.accel_deg_s2 = 1800;
            }
            session.setMotors(motors);
            panel.show();
        }
        drive::Machine* machine() const { return session.machine(); }
        bool connectSimulated() {
            panel.backendBox()->setCurrentIndex(0);
            panel.connectButton()->click();
            return machine()->state() == drive::MachineState::Idle;
        }
    };

private slots:
    void pressAndHoldJogsAndStopsOnRelease() {
        Fixture f;
        QVERIFY(f.connectSimulated());
        f.panel.stepBox()->setCurrentIndex(static_cast<int>(JogPanel::JogStep::Continuous));
        f.panel.speedSpin()->setValue(30.0);
        QTest::mousePress(f.panel.jogButton(1, +1), Qt::LeftButton);
        QTest::qWait(400);
        QCOMPARE(f.machine()->state(), drive::MachineState::Jog);
        QVERIFY(f.machine()->position()[1] > 0);
        QTest::mouseRelease(f.panel.jogButton(1, +1), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(!f.machine()->isMoving(), 2000);
        const auto stopped = f.machine()->position();
        QTest::qWait(300);
        QCOMPARE(f.machine()->position(), stopped);
        // ~0.4 s at 30°/s ≈ 12° ≈ 29 steps: it stopped long before the limit.
        QVERIFY(stopped[1] > 10 && stopped[1] < 100);
        QCOMPARE(stopped[0], 0);
        // The model is told where the machine is.
        QVERIFY(f.model.machineCranks().has_value());
        QCOMPARE(f.model.machineCranks()->theta[1], f.session.motors()[1].toRadians(stopped[1]));
        QVERIFY(f.panel.positionLabel(1)->text().contains(QString::number(stopped[1])));

        // The same with a held key (W is M2 +, S is M2 −).
        f.panel.setFocus();
        QTest::keyPress(&f.panel, Qt::Key_S);
        QTest::qWait(300);
        QVERIFY(f.machine()->isMoving());
        QTest::keyRelease(&f.panel, Qt::Key_S);
        QTRY_VERIFY_WITH_TIMEOUT(!f.machine()->isMoving(), 2000);
        QVERIFY(f.machine()->position()[1] < stopped[1]);
    }

    void stepJogMovesExactly() {
        Fixture f;
        QVERIFY(f.connectSimulated());
        f.panel.stepBox()->setCurrentIndex(static_cast<int>(JogPanel::JogStep::Five));
        f.panel.speedSpin()->setValue(90.0);
        f.panel.jogButton(2, -1)->click();
        QTRY_VERIFY_WITH_TIMEOUT(!f.machine()->isMoving(), 2000);
        QCOMPARE(f.machine()->position()[2], f.session.motors()[2].toSteps(degToRad(-5.0)));
        f.panel.stepBox()->setCurrentIndex(static_cast<int>(JogPanel::JogStep::OneStep));
        f.panel.jogButton(2, +1)->click();
        QTRY_VERIFY_WITH_TIMEOUT(!f.machine()->isMoving(), 2000);
        QCOMPARE(f.machine()->position()[2], f.session.motors()[2].toSteps(degToRad(-5.0)) + 1);
    }

    void estopStopsAMoveAndIsAlwaysThereWhileConnected() {
        Fixture f;
        QVERIFY(!f.panel.estopButton()->isEnabled());
        QVERIFY(f.connectSimulated());
        QVERIFY(f.panel.estopButton()->isEnabled());
        QSignalSpy finished(&f.session, &drive::MachineSession::motionFinished);
        f.panel.speedSpin()->setValue(20.0);
        f.panel.goToModelButton()->click();  // thesis home cranks: a long way from 0
        QTest::qWait(150);
        QVERIFY(f.machine()->isMoving());
        QVERIFY(f.panel.estopButton()->isEnabled());
        QApplication::setActiveWindow(&f.panel);
        QTest::keyClick(&f.panel, Qt::Key_Escape);
        QCOMPARE(finished.count(), 1);
        QCOMPARE(finished[0][0].toBool(), false);
        QVERIFY(!f.machine()->isMoving());
        const auto p = f.machine()->position();
        QTest::qWait(200);
        QCOMPARE(f.machine()->position(), p);
        QVERIFY(f.panel.messageLabel()->text().contains("Emergency stop"));
        // The simulated drive is simply idle again, but the panel stays E-stopped: it says so
        // and refuses motion until the user clears it.
        QCOMPARE(f.machine()->state(), drive::MachineState::Idle);
        QVERIFY(f.panel.estopLatched());
        QVERIFY2(f.panel.stateLabel()->text().contains("E-STOP"), qPrintable(f.panel.stateLabel()->text()));
        QVERIFY(f.panel.clearEstopButton()->isVisible());
        QVERIFY(f.panel.estopButton()->isEnabled());
        QVERIFY(!f.panel.goToModelButton()->isEnabled());
        QVERIFY(!f.panel.jogButton(0, +1)->isEnabled());
        QVERIFY(!f.panel.cartesianButton(0, +1)->isEnabled());
        f.panel.goToModelPose();
        QVERIFY(!f.machine()->isMoving());
        QVERIFY(f.panel.messageLabel()->text().contains("Clear E-stop"));
        f.panel.setFocus();
        QTest::keyPress(&f.panel, Qt::Key_W);
        QVERIFY(!f.machine()->isMoving());
        QTest::keyRelease(&f.panel, Qt::Key_W);
        QTest::qWait(100);
        QCOMPARE(f.machine()->position(), p);
        QVERIFY(f.panel.stateLabel()->text().contains("E-STOP"));
        f.panel.clearEstopButton()->click();
        QVERIFY(!f.panel.estopLatched());
        QVERIFY(!f.panel.clearEstopButton()->isVisible());
        QVERIFY(!f.panel.stateLabel()->text().contains("E-STOP"));
        QVERIFY(f.panel.goToModelButton()->isEnabled());
        QVERIFY(f.panel.jogButton(0, +1)->isEnabled());
        // A latch is also ended by disconnecting.
        f.panel.emergencyStop();
        QVERIFY(f.panel.estopLatched());
        f.panel.connectButton()->click();
        QCOMPARE(f.machine()->state(), drive::MachineState::Disconnected);
        QVERIFY(!f.panel.estopButton()->isEnabled());
        QVERIFY(!f.panel.estopLatched());
        QVERIFY(!f.model.machineCranks().has_value());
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
        auto* scroll = f.panel.findChild<QScrollArea*>(QStringLiteral("jogScroll"));
        QVERIFY(scroll);
        QVERIFY(scroll->verticalScrollBar()->maximum() > 0);
        QVERIFY(!scroll->horizontalScrollBar()->isVisible());
    }

    void cartesianJogRefusedWithAReason() {
        Fixture f;
        QVERIFY(f.connectSimulated());
        f.panel.setZeroAtModel();  // the machine now stands at the model's configuration
        QVERIFY(f.model.machineConfiguration().has_value());
        const auto before = f.machine()->position();
        f.panel.cartesianLengthSpin()->setValue(5000.0);
        f.panel.cartesianButton(1, +1)->click();
        // The first obstacle on the way is named: here a singularity comes before the edge.
        const QString why = f.panel.messageLabel()->text();
        QVERIFY2(why.startsWith("Platform jog refused"), qPrintable(why));
        QVERIFY2(why.contains("workspace") || why.contains("singularity"), qPrintable(why));
        QVERIFY(!f.machine()->isMoving());
        QTest::qWait(100);
        QCOMPARE(f.machine()->position(), before);
        // A small step is fine and moves the platform by that much.
        f.panel.cartesianLengthSpin()->setValue(10.0);
        f.panel.speedSpin()->setValue(60.0);
        const Pose start = f.model.machineConfiguration()->pose;
        f.panel.cartesianButton(0, +1)->click();
        QVERIFY(f.machine()->isMoving());
        QTRY_VERIFY_WITH_TIMEOUT(!f.machine()->isMoving(), 3000);
        const Pose end = f.model.machineConfiguration()->pose;
        // Within the step resolution of the cranks (2.4 steps/°).
        QVERIFY2(std::abs(end.x - start.x - 10.0) < 4.0, qPrintable(QString::number(end.x - start.x)));
        QVERIFY(std::abs(end.y - start.y) < 4.0);
    }

    void cartesianPlanRefusesAModeChangeAndASingularity() {
        const Robot robot = Robot::thesis();
        RobotModel model;
        const Configuration c = model.configuration();
        WorkingMode other = model.workingMode();
        other.sign[0] = -other.sign[0];
        CartesianPlan p = planCartesianJog(robot, c, c.pose, other);
        QVERIFY(!p.cranks);
        QVERIFY(p.refusal.contains("working mode"));
        p = planCartesianJog(robot, c, Pose{c.pose.x + 5, c.pose.y, c.pose.phi}, model.workingMode());
        QVERIFY2(p.cranks.has_value(), qPrintable(p.refusal));
        // Straight up until a chain stretches out: type I singularity or workspace edge.
        p = planCartesianJog(robot, c, Pose{c.pose.x, c.pose.y + 1200, c.pose.phi}, model.workingMode(), 200);
        QVERIFY(!p.cranks);
        QVERIFY2(p.refusal.contains("singularity") || p.refusal.contains("workspace"), qPrintable(p.refusal));
    }

    void followTracksTheModel() {
        Fixture f;
        QVERIFY(f.connectSimulated());
        f.panel.setZeroAtModel();
        f.panel.speedSpin()->setValue(180.0);
        f.panel.followCheck()->setChecked(true);
        const Cranks c0 = f.model.cranks();
        for (int k = 1; k <= 5; ++k) {
            Cranks c = c0;
            c.theta[0] += degToRad(1.0 * k);
            QVERIFY(f.model.dragCrank(0, c.theta[0]));
            QTest::qWait(20);
        }
        const drive::Steps want = f.session.stepsFor(f.model.cranks());
        QTRY_COMPARE_WITH_TIMEOUT(f.machine()->position(), want, 3000);
    }

    void parportDialogChecksPins() {
        drive::ParportConfig c;
        JogParportDialog dialog(c);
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
        QCOMPARE(f.machine()->state(), drive::MachineState::Disconnected);
        QVERIFY2(f.panel.messageLabel()->text().contains("no such device"), qPrintable(f.panel.messageLabel()->text()));
    }

    void lostGrblMachineIsShown() {
        test::GrblEmulator::Options eo;
        eo.bannerOnStart = true;
        test::GrblEmulator emu(eo);
        Fixture f;
        f.panel.backendBox()->setCurrentIndex(1);
        f.panel.portBox()->setEditText(QString::fromStdString(emu.slavePath()));
        f.panel.connectButton()->click();
        QTRY_COMPARE_WITH_TIMEOUT(f.machine()->state(), drive::MachineState::Idle, 4000);
        QVERIFY(f.panel.stateLabel()->text().contains("GRBL"));
        // Hold-to-jog over GRBL: a $J= line on press, the jog cancel byte on release.
        f.panel.stepBox()->setCurrentIndex(static_cast<int>(JogPanel::JogStep::Continuous));
        f.panel.speedSpin()->setValue(20.0);
        QTest::mousePress(f.panel.jogButton(0, -1), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(QString::fromStdString(emu.stateName()), QStringLiteral("Jog"), 2000);
        QTest::qWait(200);
        QTest::mouseRelease(f.panel.jogButton(0, -1), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(!f.machine()->isMoving(), 2000);
        QCOMPARE(emu.realtimeCount(0x85), 1);
        QCOMPARE(QString::fromStdString(emu.stateName()), QStringLiteral("Idle"));
        QVERIFY(emu.positionSteps()[0] < 0);
        QTRY_COMPARE_WITH_TIMEOUT(f.machine()->position(), emu.positionSteps(), 1000);
        // E-stop sends jog cancel and feed hold, raw.
        f.panel.estopButton()->click();
        QTRY_COMPARE_WITH_TIMEOUT(emu.realtimeCount('!'), 1, 1000);
        QCOMPARE(emu.realtimeCount(0x85), 2);
        emu.unplug();
        QTRY_COMPARE_WITH_TIMEOUT(f.machine()->state(), drive::MachineState::Disconnected, 4000);
        QVERIFY(f.panel.stateLabel()->text().contains("Disconnected"));
        QVERIFY2(f.panel.messageLabel()->text().contains("lost"), qPrintable(f.panel.messageLabel()->text()));
        QVERIFY(!f.panel.jogButton(0, +1)->isEnabled());
    }
};

QTEST_MAIN(TestJogPanel)
#include "test_jog_panel.moc"

#pragma once
//! The setup most drive tests share: a MachineSession without persistence, a
//! MachineController on it, motor limits of the test's choosing, and the ways onto a machine
//! (GRBL on an emulator's pty, the parallel port on a recording output) with bounded waits.
//! The session, its machines and the controller run on a steady clock that passTime()
//! moves on at once, so "nothing more happens" is checked without sleeping.
//! Header only: the tests that use it link Qt6::Test and GoogleTest already.

#include "grbl_emulator.h"
#include "recording_output.h"

#include "drive/clock.h"
#include "drive/grbl_machine.h"
#include "control/machine_controller.h"
#include "control/machine_session.h"
#include "drive/parport_machine.h"

#include <QCoreApplication>
#include <QSignalSpy>
#include <QString>
#include <QTest>

#include <gtest/gtest.h>

#include <memory>

namespace rrr::test {

//! A polite GRBL that has booted already (its banner out before the driver opens the port).
inline GrblEmulator::Options bootedGrbl() {
    GrblEmulator::Options o;
    o.bannerOnStart = true;
    return o;
}

//! GRBL options with short waits, so that a hostile controller is found out quickly.
inline drive::GrblOptions quickGrbl(double penSettle_s = 0.15) {
    drive::GrblOptions o;
    o.bannerWait_ms = 150;
    o.answerTimeout_ms = 1000;
    o.penSettle_s = penSettle_s;
    return o;
}

struct ControllerBench {
    control::MachineSession session{nullptr, false};
    control::MachineController controller{&session, std::nullopt};
    //! The time of the session's machines and of the controller: real time plus each skip.
    std::shared_ptr<drive::SteadyClock> time = std::make_shared<drive::SteadyClock>();

    //! Every motor limited to `speed_deg_s` and `accel_deg_s2`.
    ControllerBench(double speed_deg_s, double accel_deg_s2) {
        session.setClock(time);
        drive::MotorSet motors = session.motors();
        for (auto& m : motors) {
            m.maxSpeed_deg_s = speed_deg_s;
            m.accel_deg_s2 = accel_deg_s2;
        }
        EXPECT_FALSE(session.setMotors(motors));
    }
    drive::Machine* machine() const { return session.machine(); }

    //! GRBL on `emu`'s pty; true once the driver reports it Idle (at most 4 s).
    bool connectGrbl(const GrblEmulator& emu, const drive::GrblOptions& options = quickGrbl()) {
        session.useGrbl(QString::fromStdString(emu.slavePath()), options);
        machine()->connectMachine();
        return QTest::qWaitFor([&] { return machine()->state() == drive::MachineState::Idle; }, 4000);
    }
    //! `s` seconds of the drive's time go by at once, in skips of 300 ms (less than GRBL's
    //! answer timeout): every wait the machine and the controller had running falls due in
    //! them and fires. On a connected GRBL each skip sends a status query, and its answer is
    //! waited for (a line read), so that the link's watchdog is fed as in real time; a
    //! controller that stops answering is waited for once (at most 2 s), not again.
    void passTime(double s) {
        bool answering = true;
        for (double gone = 0.0; gone < s; gone += 0.3) {
            auto* grbl = qobject_cast<drive::GrblMachine*>(machine());
            const qint64 read = grbl ? grbl->linesRead() : 0;
            time->skip(300000000);
            if (answering && grbl && grbl->isConnected())
                answering = QTest::qWaitFor([&] { return grbl->linesRead() > read || !grbl->isConnected(); }, 2000);
            else
                QCoreApplication::processEvents();
        }
    }
    //! The parallel port on a recording output writing to `log`; true once connected.
    bool connectParport(const drive::ParportConfig& config, const std::shared_ptr<RecordingOutput::Log>& log) {
        session.useMachine(std::make_unique<drive::ParportMachine>(config, session.motors(), std::make_unique<RecordingOutput>(log)),
                           control::Backend::Parport);
        machine()->connectMachine();
        return machine()->state() == drive::MachineState::Idle;
    }
    //! Set zero at `deg` [°]; true once the controller confirmed it (at most 3 s).
    bool zero(const drive::CrankDegrees& deg) {
        QSignalSpy done(&controller, &control::MachineController::zeroFinished);
        if (controller.setZero(deg)) return false;
        if (done.isEmpty() && !done.wait(3000)) return false;
        return done[0][0].value<drive::RequestOutcome>().confirmed() && QTest::qWaitFor([&] { return controller.commanded() == deg && !controller.busy(); }, 3000);
    }
};

}  // namespace rrr::test

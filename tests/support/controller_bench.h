#pragma once
//! The setup most drive tests share: a MachineSession without persistence, a
//! MachineController on it, motor limits of the test's choosing, and the ways onto a machine
//! (GRBL on an emulator's pty, the parallel port on a recording output) with bounded waits.
//! Header only: the tests that use it link Qt6::Test and GoogleTest already.

#include "grbl_emulator.h"
#include "recording_output.h"

#include "drive/grbl_machine.h"
#include "control/machine_controller.h"
#include "control/machine_session.h"
#include "drive/parport_machine.h"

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

    //! Every motor limited to `speed_deg_s` and `accel_deg_s2`.
    ControllerBench(double speed_deg_s, double accel_deg_s2) {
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

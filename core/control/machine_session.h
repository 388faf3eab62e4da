#pragma once
//! The machine the studio talks to: owns the current backend (simulated by default) and
//! the motor settings (persisted with QSettings), and gives positions as crank angles.

#include "drive/grbl_machine.h"
#include "drive/grbl_settings.h"
#include "drive/machine.h"
#include "drive/step_generator.h"

#include "kinematics/types.h"

#include <QObject>
#include <QString>

#include <memory>
#include <optional>

namespace rrr::control {

//! Which kind of machine the session drives.
enum class Backend { Simulated, Grbl, Parport };

//! Owner of the current machine and of the motor and port settings.
class MachineSession : public QObject {
    Q_OBJECT
public:
    //! Loads the motor settings from QSettings (`persist` false: defaults, nothing saved).
    explicit MachineSession(QObject* parent = nullptr, bool persist = true);
    ~MachineSession() override;

    //! The current backend; never null.
    drive::Machine* machine() const { return m_machine.get(); }
    Backend backend() const { return m_backend; }

    //! Replace the backend (the old one is disconnected first). Not connected yet.
    void useSimulated();
    void useGrbl(const QString& port, const drive::GrblOptions& options = {});
    void useParport(const drive::ParportConfig& config);
    //! For tests and tools: any machine built on this session's motor settings.
    void useMachine(std::unique_ptr<drive::Machine> machine, Backend backend);
    //! The time the machines and the controller run on (drive/clock.h): the simulation, the
    //! parallel port's steps and GRBL's timeouts, for the present simulated machine when
    //! nothing moves and for every useSimulated(), useParport() and useGrbl() after, and at
    //! once for the controller's timers; null: the steady clock. Tests move theirs on
    //! instead of sleeping.
    void setClock(std::shared_ptr<drive::Clock> clock);
    //! The clock set (steadyClock() when none).
    std::shared_ptr<drive::Clock> clock() const;

    const drive::MotorSet& motors() const { return m_motors; }
    //! Validates, stores (QSettings) and hands the settings to the backend.
    [[nodiscard]] std::optional<QString> setMotors(const drive::MotorSet& motors);

    //! Parallel-port pins and timing (persisted like the motors).
    const drive::ParportConfig& parportConfig() const { return m_parport; }
    //! Validates and stores; the next useParport() takes it.
    [[nodiscard]] std::optional<QString> setParportConfig(const drive::ParportConfig& config);

    //! The GRBL backend's stored settings (persisted like the motors); callers of
    //! useGrbl() put them in its options.
    const drive::GrblSettings& grblSettings() const { return m_grbl; }
    //! Validates and stores; the next useGrbl() takes it.
    [[nodiscard]] std::optional<QString> setGrblSettings(const drive::GrblSettings& grbl);
    //! GRBL options with the stored settings in them.
    drive::GrblOptions grblOptions(drive::GrblOptions options = {}) const;

    //! Reported crank angles [rad] while connected.
    std::optional<Cranks> reportedCranks() const;
    //! Crank angles [rad] of motor positions.
    Cranks cranksFor(const drive::Steps& steps) const;

signals:
    //! The backend object was replaced (reconnect signal handlers to machine()).
    void machineChanged();
    //! setClock() gave a new time.
    void clockChanged();
    void stateChanged(rrr::drive::MachineState state);
    //! The reported crank angles changed.
    void positionChanged();
    void error(const QString& text);
    void message(const QString& text);
    void motionFinished(const rrr::drive::MotionOutcome& outcome);
    void motorsChanged();

private:
    void install(std::unique_ptr<drive::Machine> machine, Backend backend);

    std::unique_ptr<drive::Machine> m_machine;
    std::shared_ptr<drive::Clock> m_clock;
    Backend m_backend = Backend::Simulated;
    drive::MotorSet m_motors;
    drive::ParportConfig m_parport;
    drive::GrblSettings m_grbl;
    bool m_persist = true;
};

}  // namespace rrr::control

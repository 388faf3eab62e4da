#pragma once
//! A machine with three stepper motors (M1..M3 turning the cranks of chains 1..3), seen
//! through one asynchronous interface whatever drives it: GRBL, parallel port, simulation.
//! Every call returns at once; results arrive as signals on the caller's (GUI) thread.

#include "drive/motor_settings.h"

#include <QObject>
#include <QString>

#include <optional>

namespace rrr::drive {

//! Machine states; the GRBL names where they exist.
enum class MachineState { Disconnected, Connecting, Idle, Run, Jog, Hold, Alarm, Door, Check, Home, Sleep };

//! User-facing name of a state ("Idle", "Disconnected", ...).
QString stateName(MachineState state);

//! The drive interface every backend implements; positions in absolute motor steps.
class Machine : public QObject {
    Q_OBJECT
public:
    explicit Machine(const MotorSet& motors, QObject* parent = nullptr);
    ~Machine() override;

    //! "GRBL on /dev/ttyACM0", "Simulated machine", ...
    virtual QString description() const = 0;
    //! Opens the connection; stateChanged reports Idle (or Alarm) once it is up, or
    //! Disconnected with an error() saying why it failed.
    virtual void connectMachine() = 0;
    virtual void disconnectMachine() = 0;

    MachineState state() const { return m_state; }
    bool isConnected() const { return m_state != MachineState::Disconnected && m_state != MachineState::Connecting; }
    //! Last reported absolute motor positions [steps].
    const Steps& position() const { return m_position; }
    const MotorSet& motors() const { return m_motors; }
    void setMotors(const MotorSet& motors) { m_motors = motors; }
    //! True while a move or jog started here has not finished.
    bool isMoving() const { return m_moving; }

    //! Coordinated move of all three motors to absolute `target`; the lead motor runs at
    //! `speed_deg_s` (each motor also within its own limits). Refused (returns the reason,
    //! sends nothing) when not ready or outside a soft limit; motionFinished ends it.
    std::optional<QString> moveTo(const Steps& target, double speed_deg_s);
    //! Incremental jog to an absolute target (a step-size jog), same checks as moveTo.
    std::optional<QString> jogTo(const Steps& target, double speed_deg_s);
    //! Continuous jog of one motor (0..2) in `direction` (±1) until cancelJog(), stopping
    //! at the soft limit at the latest.
    std::optional<QString> jogContinuous(int motor, int direction, double speed_deg_s);
    //! Decelerating stop of a jog (key or button released).
    virtual void cancelJog() = 0;
    //! Stop everything now: GRBL jog cancel + feed hold, parallel port pulses off.
    virtual void emergencyStop() = 0;
    virtual void hold() = 0;
    virtual void resume() = 0;
    //! Soft reset (GRBL 0x18); clears a queued motion.
    virtual void reset() = 0;
    virtual void home() = 0;
    //! Clears an alarm lock (GRBL $X).
    virtual void unlock() = 0;
    //! Declares the current physical position to be `position` [steps].
    virtual void setZero(const Steps& position) = 0;
    //! Writes the motor settings to the controller (GRBL $100..$132); configured() ends it.
    virtual void configure();

    //! Why the machine cannot take a motion command now, or nullopt.
    std::optional<QString> notReadyReason() const;

signals:
    void stateChanged(rrr::drive::MachineState state);
    void positionChanged(const rrr::drive::Steps& steps);
    //! Something went wrong; `text` says what in words (alarm and error meanings included).
    void error(const QString& text);
    //! Informational controller output ([MSG:...], banner, settings).
    void message(const QString& text);
    //! A move or jog ended: `ok` false with the reason when it was refused or aborted.
    void motionFinished(bool ok, const QString& reason);
    void configured(bool ok, const QString& reason);

protected:
    virtual void startMove(const Steps& target, double speed_deg_s) = 0;
    //! `continuous` jogs head for a soft limit and end with cancelJog().
    virtual void startJog(const Steps& target, double speed_deg_s, bool continuous) = 0;
    void setState(MachineState state);
    void setPosition(const Steps& steps);
    void finishMotion(bool ok, const QString& reason = {});
    void setMoving(bool moving) { m_moving = moving; }
    //! Lead-motor speed in steps/s for a move, clamped to a sane positive value.
    double leadSpeedSteps(const Steps& target, double speed_deg_s) const;

private:
    MotorSet m_motors;
    MachineState m_state = MachineState::Disconnected;
    Steps m_position{};
    bool m_moving = false;
};

}  // namespace rrr::drive

Q_DECLARE_METATYPE(rrr::drive::Steps)

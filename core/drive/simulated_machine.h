#pragma once
//! A machine without hardware: motors move on the same trapezoidal profiles as the step
//! generator, in real time, driven by a timer on the owner's thread.

#include "drive/machine.h"
#include "drive/profile.h"

#include <QElapsedTimer>
#include <QTimer>

#include <optional>

namespace rrr::drive {

//! The default backend when no hardware is connected.
class SimulatedMachine : public Machine {
    Q_OBJECT
public:
    explicit SimulatedMachine(const MotorSet& motors, QObject* parent = nullptr);

    QString description() const override;
    void connectMachine() override;
    void disconnectMachine() override;
    void cancelJog() override;
    void emergencyStop() override;
    void hold() override;
    void resume() override;
    void reset() override;
    void home() override;
    void unlock() override;
    void setZero(const Steps& position) override;
    //! Stops the run where it is (the simulation has no inertia).
    void cancelRun() override;

protected:
    //! PenTravel::Up lifts the simulated pen at once (it needs no settling).
    std::optional<QString> startMove(const Steps& target, double speed_deg_s, PenTravel pen) override;
    std::optional<QString> startJog(const Steps& target, double speed_deg_s, bool continuous) override;
    //! Follows the knots in real time, linearly between them; a hold pauses the clock.
    std::optional<QString> startRun(const CrankRun& run) override;
    //! A late run stops where it is, the pen lifted.
    void motionOverdue(const QString& why) override;

private:
    void start(const Steps& target, double speed_deg_s, MachineState running);
    void tick();
    void tickRun();
    double runTime() const;
    double elapsed() const;

    QTimer m_timer;
    QElapsedTimer m_clock;
    std::optional<CoordinatedMove> m_move;
    Steps m_heldTarget{};
    double m_heldSpeed = 0.0;
    bool m_stopping = false;
    bool m_holding = false;
    bool m_running = false;  //!< a trajectory run (run()) is in progress
    double m_pausedTotal_s = 0.0;
    double m_holdStart_s = 0.0;
};

}  // namespace rrr::drive

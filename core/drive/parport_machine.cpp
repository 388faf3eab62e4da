#include "drive/parport_machine.h"

namespace rrr::drive {

ParportMachine::ParportMachine(const ParportConfig& config, const MotorSet& motors,
                               std::unique_ptr<ParportOutput> output, QObject* parent)
    : Machine(motors, parent), m_config(config),
      m_generator(output ? std::move(output) : makePpdevOutput(), config) {
    m_poll.setInterval(10);
    m_poll.setTimerType(Qt::PreciseTimer);
    connect(&m_poll, &QTimer::timeout, this, &ParportMachine::poll);
}

ParportMachine::~ParportMachine() { m_generator.stop(); }

QString ParportMachine::description() const {
    return tr("Parallel port %1").arg(QString::fromStdString(m_config.device));
}

void ParportMachine::connectMachine() {
    if (state() != MachineState::Disconnected) return;
    if (auto e = m_generator.start()) {
        emit error(tr("Cannot open the parallel port: %1").arg(QString::fromStdString(*e)));
        return;
    }
    m_finishedSeen = m_generator.finishedMoves();
    setPosition(m_generator.position());
    setState(MachineState::Idle);
    emit message(tr("Step generator: %1").arg(QString::fromStdString(m_generator.realtimeNote())));
    m_poll.start();
}

void ParportMachine::disconnectMachine() {
    if (state() == MachineState::Disconnected) return;
    m_poll.stop();
    m_generator.stop();
    m_holding = false;
    finishMotion(false, tr("disconnected"));
    setState(MachineState::Disconnected);
}

void ParportMachine::begin(const Steps& target, double speed_deg_s, MachineState running) {
    m_stopRequested = false;
    m_heldTarget = target;
    m_heldSpeed = speed_deg_s;
    if (!m_generator.move(target, leadSpeedSteps(target, speed_deg_s), motors())) {
        finishMotion(false, tr("the step generator is busy"));
        return;
    }
    setState(running);
}

void ParportMachine::startMove(const Steps& target, double speed_deg_s) {
    begin(target, speed_deg_s, MachineState::Run);
}

void ParportMachine::startJog(const Steps& target, double speed_deg_s, bool /*continuous*/) {
    begin(target, speed_deg_s, MachineState::Jog);
}

void ParportMachine::poll() {
    setPosition(m_generator.position());
    const std::uint64_t finished = m_generator.finishedMoves();
    if (finished == m_finishedSeen) return;
    m_finishedSeen = finished;
    if (m_holding && m_generator.position() != m_heldTarget && !m_generator.lastMoveHalted()) {
        setState(MachineState::Hold);
        return;
    }
    m_holding = false;
    setState(MachineState::Idle);
    const JitterStats j = m_generator.jitter();
    if (j.count > 0)
        emit message(tr("Step timing: %1 edges, lateness median %2 µs, p99 %3 µs")
                         .arg(j.count).arg(j.median_us, 0, 'f', 1).arg(j.p99_us, 0, 'f', 1));
    if (m_generator.lastMoveHalted())
        finishMotion(false, tr("emergency stop"));
    else
        finishMotion(!m_stopRequested, m_stopRequested ? tr("stopped") : QString());
}

void ParportMachine::cancelJog() {
    if (state() != MachineState::Jog) return;
    m_stopRequested = true;
    m_generator.cancel();
}

void ParportMachine::emergencyStop() {
    m_holding = false;
    m_generator.halt();
}

void ParportMachine::hold() {
    if (!m_generator.busy()) return;
    if (state() == MachineState::Jog) {
        cancelJog();
        return;
    }
    m_holding = true;
    m_generator.cancel();
}

void ParportMachine::resume() {
    if (!m_holding || state() != MachineState::Hold) return;
    m_holding = false;
    begin(m_heldTarget, m_heldSpeed, MachineState::Run);
}

void ParportMachine::reset() {
    m_holding = false;
    m_generator.halt();
    if (state() == MachineState::Hold) {
        setState(MachineState::Idle);
        finishMotion(false, tr("reset"));
    }
}

void ParportMachine::home() {
    emit error(tr("The parallel port drive has no homing switches: use Set zero at a known pose"));
}

void ParportMachine::unlock() {}

void ParportMachine::setZero(const Steps& steps) {
    if (!m_generator.setPosition(steps)) {
        emit error(tr("Cannot set zero while the motors move"));
        return;
    }
    setPosition(steps);
}

}  // namespace rrr::drive

#include "drive/machine.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace rrr::drive {

QString stateName(MachineState state) {
    switch (state) {
    case MachineState::Disconnected: return QObject::tr("Disconnected");
    case MachineState::Connecting: return QObject::tr("Connecting");
    case MachineState::Idle: return QObject::tr("Idle");
    case MachineState::Run: return QObject::tr("Run");
    case MachineState::Jog: return QObject::tr("Jog");
    case MachineState::Hold: return QObject::tr("Hold");
    case MachineState::Alarm: return QObject::tr("Alarm");
    case MachineState::Door: return QObject::tr("Door");
    case MachineState::Check: return QObject::tr("Check");
    case MachineState::Home: return QObject::tr("Home");
    case MachineState::Sleep: return QObject::tr("Sleep");
    }
    return QObject::tr("Unknown");
}

Machine::Machine(const MotorSet& motors, QObject* parent) : QObject(parent), m_motors(motors) {
    qRegisterMetaType<rrr::drive::Steps>();
    qRegisterMetaType<rrr::drive::MachineState>();
}

Machine::~Machine() = default;

void Machine::configure() { emit configured(true, {}); }

std::optional<QString> Machine::notReadyReason() const {
    switch (m_state) {
    case MachineState::Idle: return std::nullopt;
    case MachineState::Disconnected:
    case MachineState::Connecting: return tr("the machine is not connected");
    case MachineState::Alarm: return tr("the machine is in alarm: unlock or home it first");
    case MachineState::Hold: return tr("the machine is in feed hold: resume or reset it first");
    case MachineState::Door: return tr("the safety door is open");
    default: break;
    }
    if (m_moving) return tr("the machine is still moving");
    return tr("the machine is busy (%1)").arg(stateName(m_state));
}

std::optional<QString> Machine::moveTo(const Steps& target, double speed_deg_s) {
    if (!std::isfinite(speed_deg_s) || speed_deg_s <= 0.0) return tr("the speed must be a positive number");
    if (auto why = notReadyReason()) return why;
    if (m_moving) return tr("the machine is still moving");
    if (auto why = softLimitViolation(m_motors, target)) return why;
    m_moving = true;
    startMove(target, speed_deg_s);
    return std::nullopt;
}

std::optional<QString> Machine::jogTo(const Steps& target, double speed_deg_s) {
    if (!std::isfinite(speed_deg_s) || speed_deg_s <= 0.0) return tr("the speed must be a positive number");
    if (auto why = notReadyReason()) return why;
    if (m_moving) return tr("the machine is still moving");
    if (auto why = softLimitViolation(m_motors, target)) return why;
    m_moving = true;
    startJog(target, speed_deg_s, false);
    return std::nullopt;
}

std::optional<QString> Machine::jogContinuous(int motor, int direction, double speed_deg_s) {
    if (motor < 0 || motor > 2) return tr("no such motor: %1").arg(motor + 1);
    if (direction != 1 && direction != -1) return tr("the jog direction must be +1 or -1");
    const MotorSettings& m = m_motors[motor];
    Steps target = m_position;
    if (m.softLimits) {
        target[motor] = direction > 0 ? m.maxSteps() : m.minSteps();
        if ((direction > 0 && m_position[motor] >= target[motor]) ||
            (direction < 0 && m_position[motor] <= target[motor]))
            return tr("M%1 is at its soft limit").arg(motor + 1);
    } else {
        // Without limits a held key still ends after one crank turn.
        target[motor] += direction * static_cast<std::int64_t>(std::llround(360.0 * m.stepsPerDegree()));
    }
    if (!std::isfinite(speed_deg_s) || speed_deg_s <= 0.0) return tr("the speed must be a positive number");
    if (auto why = notReadyReason()) return why;
    if (m_moving) return tr("the machine is still moving");
    m_moving = true;
    startJog(target, speed_deg_s, true);
    return std::nullopt;
}

void Machine::setState(MachineState state) {
    if (state == m_state) return;
    m_state = state;
    emit stateChanged(state);
}

void Machine::setPosition(const Steps& steps) {
    if (steps == m_position) return;
    m_position = steps;
    emit positionChanged(steps);
}

void Machine::finishMotion(bool ok, const QString& reason) {
    if (!m_moving) return;
    m_moving = false;
    emit motionFinished(ok, reason);
}

double Machine::leadSpeedSteps(const Steps& target, double speed_deg_s) const {
    int lead = 0;
    std::int64_t best = -1;
    for (int i = 0; i < 3; ++i) {
        const std::int64_t d = std::llabs(target[i] - m_position[i]);
        if (d > best) { best = d; lead = i; }
    }
    return std::max(1e-3, speed_deg_s * m_motors[lead].stepsPerDegree());
}

}  // namespace rrr::drive

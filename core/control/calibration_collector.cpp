#include "calibration_collector.h"

#include "drive/motor_settings.h"

#include <QPointer>

namespace rrr::control {

CalibrationSample CollectedSample::sample() const {
    CalibrationSample s;
    for (int i = 0; i < 3; ++i) s.commanded.theta[i] = degToRad(commanded[i]);
    s.measured = reading.pose;
    s.covariance = reading.covariance;
    return s;
}

CalibrationCollector::CalibrationCollector(MachineController* controller, PoseCamera* camera, QObject* parent)
    : QObject(parent), m_controller(controller), m_camera(camera) {
    connect(m_controller, &MachineController::motionFinished, this, &CalibrationCollector::onMotionFinished);
}

drive::Refused CalibrationCollector::start(const Robot& robot, const WorkingMode& mode, std::vector<CalibrationPose> poses, double speed_deg_s,
                                    const Pose& from) {
    if (running()) return drive::Refusal{drive::Refusal::Reason::Busy, QStringLiteral("a collection is already running")};
    if (poses.empty()) return drive::Refusal{drive::Refusal::Reason::BadRequest, QStringLiteral("no poses to visit")};
    if (const drive::Refused r = m_controller->mayRunPath()) return r;
    const std::optional<Configuration> present = m_controller->presentConfiguration(robot, from, mode);
    if (!present)
        return drive::Refusal{drive::Refusal::Reason::PathRefused, QStringLiteral("the machine's cranks do not assemble the robot in working mode %1 (set zero first)")
                                                         .arg(QString::fromStdString(mode.toString()))};
    m_hub = *present;
    m_at = m_hub.pose;
    m_robot = robot;
    m_mode = mode;
    m_poses = std::move(poses);
    m_speed = speed_deg_s;
    m_index = 0;
    m_atHub = true;
    m_samples.clear();
    ++m_generation;
    m_controller->claim(this);
    m_claimed = m_controller;
    next();
    return std::nullopt;
}

CalibrationCollector::~CalibrationCollector() {
    // Not driving once gone, even mid-collection (the controller may already be gone too).
    if (m_claimed) m_claimed->release(this);
}

void CalibrationCollector::cancel() {
    switch (m_phase) {
    case Phase::Idle: return;
    case Phase::Moving:
        // Not after the move: a dialog closed or cancelled mid-move must not leave the motors
        // turning. The late motionFinished of the stopped move is ignored (Idle by then).
        m_phase = Phase::Idle;
        m_controller->emergencyStop();
        return finish(CollectEnd::Cancelled, "cancelled: the move was stopped at once by the E-stop");
    case Phase::Measuring:
        ++m_generation;  // the reading under way is ignored, and its pose with it
        m_samples.pop_back();
        return finish(CollectEnd::Cancelled, "cancelled");
    }
}

void CalibrationCollector::next() {
    if (m_index >= static_cast<int>(m_poses.size())) return finish(CollectEnd::Done, {});
    const CalibrationPose& target = m_poses[static_cast<std::size_t>(m_index)];
    const std::optional<Configuration> present = m_controller->presentConfiguration(*m_robot, m_at, m_mode);
    if (!present)
        return finish(CollectEnd::MoveRefused, "the machine's cranks no longer assemble the robot in working mode " + m_mode.toString());
    m_phase = Phase::Moving;
    m_toHub = false;
    Configuration ends;
    drive::Refused r = m_controller->moveAlong(*m_robot, present->pose, target.cranks, m_speed, &ends);
    // A straight crank move between two poses may cross a singularity where one through the
    // start configuration does not: go back there first.
    if (r && r->reason == drive::Refusal::Reason::PathRefused && !m_atHub) {
        r = m_controller->moveAlong(*m_robot, present->pose, Cranks{m_hub.angles.crank}, m_speed, &ends);
        m_toHub = !r;
    }
    m_moving = ends.pose;
    if (r) {
        const bool lost = r->reason == drive::Refusal::Reason::NotConnected || r->reason == drive::Refusal::Reason::NotZeroed;
        finish(lost ? CollectEnd::MachineLost : CollectEnd::MoveRefused, "move refused: " + r->text.toStdString());
    }
}

void CalibrationCollector::onMotionFinished(const drive::MotionOutcome& outcome) {
    if (m_phase != Phase::Moving) return;
    if (outcome.end == drive::MotionEnd::Lost) return finish(CollectEnd::MachineLost, "machine lost: " + outcome.detail.toStdString());
    // An alarm that loses the position (a hard limit) ends the move: no pose is known now.
    if (!m_controller->zeroed())
        return finish(CollectEnd::MachineLost, "the machine's position was lost: " + outcome.detail.toStdString());
    if (!outcome.done()) return finish(CollectEnd::MoveFailed, "the move did not reach its target: " + outcome.detail.toStdString());
    m_at = m_moving;
    if (m_toHub) {
        m_atHub = true;
        return next();
    }
    m_atHub = false;
    drive::Machine* m = m_controller->machine();
    // Done means idle at the target steps; checked again here, the sample depends on it.
    const drive::Steps target = m_controller->commandedSteps();
    if (m->state() != drive::MachineState::Idle || m->position() != target)
        return finish(CollectEnd::MoveFailed, "the machine does not report Idle at the target steps");
    CollectedSample s;
    s.pose = m_index;
    s.commanded = m_controller->commanded();
    s.steps = m->position();
    m_samples.push_back(s);
    m_phase = Phase::Measuring;
    const int pose = m_index;
    const unsigned generation = m_generation;
    QPointer<CalibrationCollector> self(this);
    m_camera->measure([self, pose, generation](const PoseReading& reading) {
        if (self && self->m_generation == generation) self->onReading(pose, reading);
    });
}

void CalibrationCollector::onReading(int pose, const PoseReading& reading) {
    if (m_phase != Phase::Measuring || pose != m_index) return;
    if (!reading.ok) {
        m_samples.pop_back();
        return finish(CollectEnd::MeasureFailed, "no measurement: " + (reading.message.empty() ? std::string("no reason given") : reading.message));
    }
    m_samples.back().reading = reading;
    emit progress(m_index, static_cast<int>(m_poses.size()));
    ++m_index;
    next();
}

void CalibrationCollector::finish(CollectEnd end, const std::string& detail) {
    m_phase = Phase::Idle;
    m_controller->release(this);
    m_claimed.clear();
    CollectOutcome o;
    o.end = end;
    o.pose = end == CollectEnd::Done ? -1 : m_index;
    o.detail = detail;
    emit finished(o);
}

}  // namespace rrr::control

#include "run_ink.h"

#include "ink_model.h"
#include "path_model.h"
#include "paused_run.h"
#include "robot_model.h"

#include "control/machine_controller.h"
#include "control/machine_session.h"
#include "drive/machine.h"
#include "kinematics/tool_point.h"

namespace rrr {

RunInk::RunInk(PausedRun* run, PathModel* path, InkModel* ink, QObject* parent)
    : QObject(parent), m_run(run), m_path(path), m_ink(ink) {
    connect(m_run, &PausedRun::started, this, &RunInk::begin);
    connect(m_run, &PausedRun::finished, this, &RunInk::end);
    connect(m_path, &PathModel::changed, this, [this] { m_recording = false; });
    connect(m_path->robotModel(), &RobotModel::machineCranksChanged, this, &RunInk::machineMoved);
    // The pen moves at rest: a stroke starts (or ends) exactly where the machine stands.
    watchPen();
    connect(m_run->controller()->session(), &control::MachineSession::machineChanged, this, &RunInk::watchPen);
}

void RunInk::watchPen() {
    connect(m_run->controller()->machine(), &drive::Machine::penChanged, this, &RunInk::machineMoved, Qt::UniqueConnection);
}

void RunInk::begin() {
    m_recording = true;
    m_ink->beginRun();
    machineMoved();
}

void RunInk::end() {
    if (m_recording) m_ink->endRun();
    m_recording = false;
}

void RunInk::machineMoved() {
    if (!m_recording || !m_ink->collecting()) return;
    const std::optional<Configuration> at = m_path->robotModel()->machineConfiguration();
    if (!at) return;
    const std::optional<bool> pen = m_run->controller()->machine()->penDown();
    // The pen is at the tool point.
    const Pose pen_at = toolPose(at->pose, m_path->robotModel()->toolOffset());
    m_ink->addReported(Vec2(pen_at.x, pen_at.y), pen.value_or(false));
}

}  // namespace rrr

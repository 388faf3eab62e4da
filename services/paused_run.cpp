#include "paused_run.h"

namespace rrr {

PausedRun::PausedRun(control::MachineController* controller, QObject* parent) : QObject(parent), m_controller(controller) {
    connect(m_controller, &control::MachineController::runProgress, this, &PausedRun::onProgress);
    connect(m_controller, &control::MachineController::runFinished, this, &PausedRun::onFinished);
    connect(m_controller, &control::MachineController::estopChanged, this, &PausedRun::onEstop);
}

drive::Refused PausedRun::start(const Robot& robot, const Path& path, const std::vector<TrajectorySample>& samples) {
    if (m_phase != Phase::Idle) return drive::Refusal{drive::Refusal::Reason::Busy, tr("a run is in progress")};
    if (const drive::Refused why = m_controller->mayRunPath()) return why;
    std::vector<PathPiece> pieces = splitAtPauses(path, samples);
    if (pieces.empty()) return drive::Refusal{drive::Refusal::Reason::BadRequest, tr("the path has no trajectory")};
    m_robot = robot;
    m_pieces = std::move(pieces);
    m_duration_s = samples.back().t;
    m_segments = static_cast<int>(path.segments().size());
    m_next = 0;
    m_last = control::RunProgress{};
    if (m_pieces.front().pauseBeforeLine > 0) {
        // Held before the first move: nothing has moved yet.
        m_phase = Phase::Paused;
        emit started();
        emit paused(m_pieces.front().pauseBeforeLine);
        return std::nullopt;
    }
    if (const drive::Refused why = runNext()) {
        m_pieces.clear();
        return why;
    }
    emit started();
    return std::nullopt;
}

drive::Refused PausedRun::runNext() {
    const PathPiece& piece = m_pieces[m_next];
    // Counted before the call: the controller may report progress from within it.
    ++m_next;
    m_ours = true;
    const Phase was = m_phase;
    m_phase = Phase::Running;
    if (const drive::Refused why = m_controller->runPath(m_robot, piece.path, piece.samples)) {
        m_ours = false;
        --m_next;
        m_phase = was;
        return why;
    }
    return std::nullopt;
}

drive::Refused PausedRun::resume() {
    if (m_phase != Phase::Paused) return drive::Refusal{drive::Refusal::Reason::BadRequest, tr("the run is not paused")};
    return runNext();
}

void PausedRun::cancel() {
    switch (m_phase) {
    case Phase::Running: m_controller->cancelRun(); break;
    case Phase::Paused: end(drive::MotionOutcome{drive::MotionEnd::Cancelled, tr("cancelled at the pause"), -1, false, false}, m_last); break;
    case Phase::Idle: break;
    }
}

control::RunProgress PausedRun::whole(control::RunProgress p) const {
    if (m_next == 0) return p;
    const PathPiece& piece = m_pieces[m_next - 1];
    if (p.phase != control::RunProgress::Phase::Approach) {
        p.t_s += piece.startTime_s;
        if (p.pathSegment >= 0) p.pathSegment += piece.firstSegment;
    }
    p.duration_s = m_duration_s;
    p.fraction = m_duration_s > 0.0 ? p.t_s / m_duration_s : 0.0;
    return p;
}

void PausedRun::onProgress(const control::RunProgress& p) {
    if (!m_ours) return;
    m_last = whole(p);
    emit progress(m_last);
}

void PausedRun::onFinished(const drive::MotionOutcome& outcome, const control::RunProgress& at) {
    if (!m_ours) return;
    m_ours = false;
    m_last = whole(at);
    if (!outcome.done() || m_next >= m_pieces.size()) return end(outcome, m_last);
    m_phase = Phase::Paused;
    emit paused(m_pieces[m_next].pauseBeforeLine);
}

void PausedRun::onEstop(bool latched) {
    // A piece running ends by the controller's own E-stop; a pause has nothing moving to stop.
    if (latched && m_phase == Phase::Paused)
        end(drive::MotionOutcome{drive::MotionEnd::Stopped, tr("E-stop at the pause"), -1, false, false}, m_last);
}

void PausedRun::end(const drive::MotionOutcome& outcome, const control::RunProgress& at) {
    m_phase = Phase::Idle;
    m_pieces.clear();
    m_next = 0;
    control::RunProgress last = at;
    last.phase = control::RunProgress::Phase::Finished;
    emit finished(outcome, last);
}

}  // namespace rrr

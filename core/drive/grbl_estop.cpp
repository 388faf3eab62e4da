// Stopping: jog cancel, feed hold then soft reset, for the E-stop and for a run that must end.
#include "drive/grbl_machine.h"
#include "drive/grbl_machine_detail.h"

#include <algorithm>
#include <cmath>

namespace rrr::drive {

using namespace grbl_detail;

void GrblMachine::stopRun(MotionEnd end, const QString& detail, int knot, bool penChange) {
    m_link.dropQueued([](const GrblLink::Line& l) { return isRunTag(l.tag) || l.tag == static_cast<int>(Tag::MoveSync); });
    m_runEnd = RunEnd{end, detail, knot, penChange};
    m_resetAlarm = false;
    m_motion = Motion::RunStopping;
    writeRealtime(grbl::kFeedHold);
    writeRealtime(grbl::kStatusQuery);
    // The planner still holds blocks: after the hold a soft reset drops them (GRBL keeps
    // its position when reset in a completed hold), so nothing can resume.
    m_stop = Stop::Holding;
    m_stopForRun = true;
    m_stopTimer.start(kHoldBeforeReset_ms);
}

void GrblMachine::onStopTimeout() {
    if (m_stop == Stop::Holding) {
        // The hold did not report a stop in time: reset anyway, nothing may resume.
        m_stop = Stop::Resetting;
        m_resetExpected = true;
        writeRealtime(grbl::kSoftReset);
        m_stopTimer.start(std::max(1, m_options.answerTimeout_ms));
    } else if (m_stop == Stop::Resetting) {
        m_stop = Stop::None;
        if (m_stopForRun) {
            m_stopForRun = false;
            const RunEnd e = m_runEnd.value_or(RunEnd{MotionEnd::Aborted, {}, -1});
            m_runEnd.reset();
            m_motion = Motion::None;
            finishMotion(MotionEnd::Aborted, e.detail + tr(" (feed hold and soft reset sent, but GRBL did not restart)"), e.knot, e.penChange);
            return;
        }
        emit emergencyStopFinished(RequestOutcome{RequestOutcome::End::Failed, tr("jog cancel, feed hold and soft reset sent, but GRBL did not restart")});
    }
}

void GrblMachine::cancelRun() {
    if (!isMoving() || m_kind != Kind::Run || m_motion == Motion::RunStopping) return;
    stopRun(MotionEnd::Cancelled, tr("run cancelled"), -1);
}

void GrblMachine::cancelJog() {
    if (!isMoving()) return;
    switch (m_motion) {
    case Motion::Sent:
        if (m_link.dropQueued([](const GrblLink::Line& l) { return l.tag == static_cast<int>(Tag::Jog); }) > 0) {
            // Never reached GRBL.
            m_motion = Motion::None;
            finishMotion(MotionEnd::Cancelled, tr("jog cancelled"));
            return;
        }
        m_motion = Motion::SentCancelled;
        return;
    case Motion::Running:
        if (m_kind == Kind::Move) return;
        // Jog cancel acts on jogs only; a move is stopped with a feed hold or reset.
        m_motion = Motion::Cancelling;
        // Ask where it stopped at once rather than at the next poll.
        writeRealtime(grbl::kJogCancel);
        writeRealtime(grbl::kStatusQuery);
        return;
    default: return;
    }
}

void GrblMachine::emergencyStop() {
    if (!m_link.isOpen()) return;
    // Nothing queued may go out any more, settings included.
    m_link.dropQueued([](const GrblLink::Line&) { return true; });
    writeRealtime(grbl::kJogCancel);
    writeRealtime(grbl::kFeedHold);
    writeRealtime(grbl::kStatusQuery);
    dropMotionState();
    m_stopForRun = false;
    finishMotion(MotionEnd::Stopped, tr("emergency stop"));
    if (m_linkPhase != LinkPhase::Up) {
        // Not talking to GRBL yet: a reset is all there is to send.
        m_stop = Stop::Resetting;
        m_resetExpected = true;
        writeRealtime(grbl::kSoftReset);
        m_stopTimer.start(std::max(1, m_options.answerTimeout_ms));
    } else {
        m_stop = Stop::Holding;
        m_stopTimer.start(kHoldBeforeReset_ms);
    }
    emit message(tr("Emergency stop: jog cancel and feed hold sent; soft reset follows"));
}

}  // namespace rrr::drive

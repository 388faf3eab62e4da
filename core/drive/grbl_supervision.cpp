// Motion supervision: a move that makes no progress while GRBL says it runs is stuck.
#include "drive/grbl_machine.h"
#include "drive/grbl_machine_detail.h"

#include <algorithm>
#include <cmath>

namespace rrr::drive {

using namespace grbl_detail;

void GrblMachine::superviseMotion() {
    if (!isMoving() || m_motion == Motion::PenLift || m_motion == Motion::Sent || m_motion == Motion::SentCancelled ||
        m_motion == Motion::RunStopping)
        return;
    if (state() != MachineState::Run && state() != MachineState::Jog) return;
    if (!m_lastProgress.isValid() || m_lastProgress.elapsed() < m_stallLimit_ms) return;
    const QString why = position() == target()
        ? tr("the controller reports %1 at the target but never finishes").arg(stateName(state()))
        : tr("no progress for %1 s in %2 at %3 steps (target %4)")
              .arg(m_stallLimit_ms / 1000.0, 0, 'f', 1).arg(stateName(state()), stepsText(position()), stepsText(target()));
    motionOverdue(why);
}

void GrblMachine::motionOverdue(const QString& why) {
    if (m_kind == Kind::Run) {
        if (m_motion != Motion::RunStopping) stopRun(MotionEnd::Aborted, why, -1);
        return;
    }
    // Stop it for real: a stuck or late move must not go on behind the user's back.
    m_link.dropQueued([](const GrblLink::Line& l) {
        return l.tag == static_cast<int>(Tag::Move) || l.tag == static_cast<int>(Tag::MoveSync) || l.tag == static_cast<int>(Tag::Jog) ||
               l.tag == static_cast<int>(Tag::PenUp) || l.tag == static_cast<int>(Tag::PenSettle);
    });
    m_heldMove.clear();
    writeRealtime(grbl::kJogCancel);
    writeRealtime(grbl::kFeedHold);
    m_motion = Motion::None;
    finishMotion(MotionEnd::Aborted, why + tr(" (jog cancel and feed hold sent)"));
}

}  // namespace rrr::drive

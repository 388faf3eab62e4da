// The handshake: the port opened, the banner (or a reset that asks for it), the work offsets, then Up.
#include "drive/grbl_machine.h"
#include "drive/grbl_machine_detail.h"

#include <algorithm>
#include <cmath>

namespace rrr::drive {

using namespace grbl_detail;

void GrblMachine::connectMachine() {
    if (state() != MachineState::Disconnected) return;
    if (auto why = m_link.open()) {
        emit error(tr("Cannot connect: %1").arg(*why));
        return;
    }
    m_wco = {};
    m_wcoKnown = false;
    m_motion = Motion::None;
    m_stop = Stop::None;
    m_stopForRun = false;
    m_runEnd.reset();
    m_resetExpected = false;
    m_resetAlarm = false;
    m_bootBanner = false;
    m_startedFresh = false;
    m_zeroPending.reset();
    m_unexpectedOks = m_badStatus = m_garbageLines = 0;
    m_linkPhase = LinkPhase::AwaitBanner;
    m_lastReport.clear();
    setState(MachineState::Connecting);
    m_bannerTimer.start(std::max(1, m_options.bannerWait_ms));
    // A GRBL that is already running answers a status query at once, and then neither the
    // banner wait nor a reset is needed; one that is booting prints its banner first.
    m_pollTimer.start();
    writeRealtime(grbl::kStatusQuery);
}

void GrblMachine::onBanner() {
    // A banner means GRBL (re)started: its receive buffer is empty and queued motion gone.
    m_link.clear();
    m_wcoKnown = false;
    m_bannerTimer.stop();
    // A reset turns the spindle enable (the pen) off.
    if (penDown().value_or(false)) setPen(false);
    const bool expected = m_resetExpected;
    m_resetExpected = false;
    switch (m_linkPhase) {
    case LinkPhase::AwaitBanner:
        // Nothing of ours caused it: the board booted (power-up, or DTR reset on open).
        if (!expected) m_bootBanner = true;
        break;
    case LinkPhase::AwaitBannerAfterReset:
    case LinkPhase::AwaitFirstStatus:
    case LinkPhase::AwaitOffsets:
        break;
    case LinkPhase::Up:
        if (!expected) {
            const QString why = tr("the controller restarted (reset banner): the position is lost; set zero or home");
            dropMotionState();
            finishMotion(MotionEnd::Lost, why);
            emit positionLost(why);
            emit error(why);
        } else if (m_motion == Motion::RunStopping && m_runEnd) {
            RunEnd e = *m_runEnd;
            // The drive stopped the run itself: say how, and what that left behind.
            if (e.end == MotionEnd::Aborted) {
                e.detail += m_resetAlarm ? tr("; stopped with feed hold and soft reset, which left GRBL in alarm 3 (unlock before moving)")
                                         : tr("; stopped with feed hold and soft reset");
            }
            dropMotionState();
            finishMotion(e.end, e.detail, e.knot, e.penChange);
        } else {
            dropMotionState();
            finishMotion(MotionEnd::Stopped, tr("controller reset"));
        }
        break;
    case LinkPhase::Closed: return;
    }
    m_resetAlarm = false;
    if (m_stop == Stop::Resetting) {
        m_stop = Stop::None;
        m_stopTimer.stop();
        if (!m_stopForRun)
            emit emergencyStopFinished(RequestOutcome{RequestOutcome::End::Confirmed, tr("jog cancel, feed hold and soft reset done: nothing queued can resume")});
        m_stopForRun = false;
    }
    if (m_linkPhase != LinkPhase::Up) m_linkPhase = LinkPhase::AwaitFirstStatus;
    m_link.setStreaming(true);
    m_link.setWatchdog(true);
    m_pollTimer.start();
    writeRealtime(grbl::kStatusQuery);
}

void GrblMachine::onBannerTimeout() {
    if (m_linkPhase == LinkPhase::AwaitBanner) {
        // Already booted (or it does not print on open): ask for the banner with a reset.
        m_linkPhase = LinkPhase::AwaitBannerAfterReset;
        m_resetExpected = true;
        writeRealtime(grbl::kSoftReset);
        m_bannerTimer.start(std::max(1, m_options.answerTimeout_ms));
        return;
    }
    if (m_linkPhase == LinkPhase::AwaitBannerAfterReset)
        lose(tr("no GRBL banner from %1 (wrong port or baud rate?)").arg(m_path));
}

void GrblMachine::askOffsets() {
    m_linkPhase = LinkPhase::AwaitOffsets;
    m_g54 = {};
    m_g92 = {};
    if (auto why = queue("$#", Tag::Offsets)) lose(*why);
}

}  // namespace rrr::drive

// What GRBL says: lines, alarms, the answers to our lines, status reports.
#include "drive/grbl_machine.h"
#include "drive/grbl_machine_detail.h"

#include <algorithm>
#include <cmath>

namespace rrr::drive {

using namespace grbl_detail;

void GrblMachine::onLine(const QByteArray& line) {
    if (line.startsWith('<')) {
        if (auto report = grbl::parseStatus(std::string_view(line.constData(), line.size()))) {
            m_link.noteValidAnswer();
            m_badStatus = 0;
            m_garbageLines = 0;
            onStatus(*report);
            return;
        }
        m_link.noteInvalidAnswer(line);
        emit message(tr("Unreadable status report: %1").arg(grbl::printable(line)));
        if (++m_badStatus >= kMaxBadStatus)
            lose(tr("unreadable status reports (%1 in a row; last: \"%2\")").arg(m_badStatus).arg(grbl::printable(line)));
        return;
    }
    if (line.startsWith("ALARM:")) {
        m_link.noteValidAnswer();
        bool ok = false;
        const int code = line.mid(6).toInt(&ok);
        onAlarm(ok ? code : -1);
        return;
    }
    if (line.startsWith("Grbl ")) {
        m_link.noteValidAnswer();
        emit message(grbl::printable(line));
        onBanner();
        return;
    }
    if (m_linkPhase == LinkPhase::AwaitOffsets) {
        if (auto o = grbl::parseOffset(std::string_view(line.constData(), line.size()))) {
            m_link.noteValidAnswer();
            if (o->name == "G54") m_g54 = o->value;
            if (o->name == "G92") m_g92 = o->value;
            return;
        }
    }
    if (m_settingsRead && line.startsWith('$')) {
        // `$N=value` while `$$` is answered: kept, not shown line by line.
        const qsizetype eq = line.indexOf('=');
        bool numbered = false;
        const int n = eq > 1 ? line.mid(1, eq - 1).toInt(&numbered) : 0;
        if (numbered) {
            m_link.noteValidAnswer();
            m_garbageLines = 0;
            (*m_settingsRead)[n] = grbl::printable(line.mid(eq + 1));
            return;
        }
    }
    if (isTextLine(line)) {
        m_link.noteValidAnswer();
        m_garbageLines = 0;
        emit message(line.startsWith("[MSG:") ? grbl::printable(line.mid(5, line.size() - 6)) : grbl::printable(line));
        return;
    }
    m_link.noteInvalidAnswer(line);
    if (++m_garbageLines >= kMaxGarbageLines)
        lose(tr("the controller sends lines that are not GRBL (last: \"%1\")").arg(grbl::printable(line)));
}

void GrblMachine::onAlarm(int code) {
    const QString text = tr("Alarm %1: %2").arg(code).arg(grbl::alarmText(code));
    // GRBL 1.1 raises limit, abort and homing alarms through its reset (mc_reset), which
    // turns the spindle enable off; after a probe alarm (4, 5) or one it does not know the
    // pen is not known.
    if (code == 4 || code == 5 || code < 1 || code > 9) forgetPen();
    else if (penDown().value_or(false)) setPen(false);
    setState(MachineState::Alarm);
    if (code == 3 && m_stop == Stop::Resetting) {
        // Our own soft reset reached a controller still in motion (a stuck one ignores the
        // feed hold): alarm 3 is the echo of that stop, not its cause. The motion ends with
        // its cause once GRBL has restarted (onBanner).
        m_resetAlarm = true;
        emit message(tr("%1 (after the drive's own soft reset)").arg(text));
        return;
    }
    // GRBL dropped its planner: nothing of a run or move may follow (it would be refused anyway).
    m_link.dropQueued([](const GrblLink::Line& l) { return isRunTag(l.tag) || l.tag == static_cast<int>(Tag::MoveSync); });
    m_motion = Motion::None;
    m_runEnd.reset();
    // Hard limit and abort during motion: GRBL itself says the position is lost. Said before
    // the motion ends, so that whoever hears of the end knows the position is gone.
    const bool ownStop = m_stop != Stop::None;
    if ((code == 1 || code == 3) && !ownStop) emit positionLost(text);
    finishMotion(MotionEnd::Aborted, text);
    emit error(text);
}

void GrblMachine::onUnexpectedAnswer(bool ok, int code) {
    if (!ok) {
        emit error(tr("GRBL error %1: %2").arg(code).arg(grbl::errorText(code)));
        return;
    }
    if (++m_unexpectedOks >= kMaxUnexpectedOks)
        lose(tr("the controller acknowledges lines it was never sent (%1 unexpected \"ok\")").arg(m_unexpectedOks));
}

void GrblMachine::onAnswer(const GrblLink::Line& line, bool ok, int code) {
    const QString errorMessage = ok ? QString()
        : tr("GRBL error %1: %2 (in \"%3\")").arg(code).arg(grbl::errorText(code), grbl::printable(line.text));
    switch (static_cast<Tag>(line.tag)) {
    case Tag::Jog:
        if (!ok) {
            m_motion = Motion::None;
            finishMotion(MotionEnd::Aborted, errorMessage);
            break;
        }
        if (m_motion == Motion::SentCancelled) {
            // The cancel came before GRBL started the jog; it only acts in Jog state.
            writeRealtime(grbl::kJogCancel);
            m_motion = Motion::Cancelling;
        } else if (m_motion == Motion::Sent) {
            m_motion = Motion::Running;
        }
        // Then where it is: the jog may already be over.
        writeRealtime(grbl::kStatusQuery);
        break;
    case Tag::Move:
        if (!ok) {
            m_motion = Motion::None;
            m_link.dropQueued([](const GrblLink::Line& l) { return l.tag == static_cast<int>(Tag::MoveSync); });
            finishMotion(MotionEnd::Aborted, errorMessage);
        } else if (m_motion == Motion::Sent) {
            m_motion = Motion::Running;
        }
        break;
    case Tag::RunLine:
        if (!isMoving() || m_kind != Kind::Run || m_motion == Motion::RunStopping) break;
        if (ok) {
            ++m_runAcked;
            if (m_motion == Motion::Sent) m_motion = Motion::Running;
        } else {
            // Answers come in order: this is line m_runAcked, the segment to that knot.
            const int knot = m_runAcked;
            stopRun(MotionEnd::Aborted,
                    tr("GRBL refused run segment %1 of %2 (\"%3\"): %4").arg(knot).arg(run().segments()).arg(runLineText(knot), errorMessage),
                    knot);
        }
        break;
    case Tag::RunPen:
        if (!isMoving() || m_kind != Kind::Run || m_motion == Motion::RunStopping || m_penAcked >= m_penLines.size()) break;
        if (ok) {
            // GRBL runs M3/M5 only once its planner is empty: the motors stand at the pen's
            // knot, so the stroke starts or ends exactly there, not at the last report.
            const auto& change = m_penLines[m_penAcked++];
            if (change.second >= 0 && change.second <= run().segments()) {
                setPosition(run().knots[static_cast<std::size_t>(change.second)].steps);
                reachKnot(change.second);
            }
            setPen(change.first);
        } else {
            const auto [down, knot] = m_penLines[m_penAcked];
            stopRun(MotionEnd::Aborted, tr("GRBL refused the pen command %1 at run segment %2: %3").arg(down ? "M3" : "M5").arg(knot).arg(errorMessage),
                    knot, true);
        }
        break;
    case Tag::RunDwell:
        // The pen's settle dwell after the last pen line acknowledged.
        if (!ok && isMoving() && m_kind == Kind::Run && m_motion != Motion::RunStopping) {
            const int knot = m_penAcked > 0 ? m_penLines[m_penAcked - 1].second : 0;
            stopRun(MotionEnd::Aborted, tr("GRBL refused the pen's settle dwell at run segment %1: %2").arg(knot).arg(errorMessage), knot, true);
        }
        break;
    case Tag::PenUp:
    case Tag::PenSettle:
        if (!isMoving() || m_kind != Kind::Move || m_motion != Motion::PenLift) break;
        if (!ok) {
            m_link.dropQueued([](const GrblLink::Line& l) { return l.tag == static_cast<int>(Tag::PenSettle); });
            m_motion = Motion::None;
            m_heldMove.clear();
            finishMotion(MotionEnd::Aborted, tr("GRBL refused to lift the pen before the move, so nothing moved: %1").arg(errorMessage));
            break;
        }
        if (static_cast<Tag>(line.tag) == Tag::PenUp) setPen(false);
        // The move goes out once the pen is up and (when there is a dwell) has settled.
        if (static_cast<Tag>(line.tag) == Tag::PenSettle || settleLine().isEmpty()) {
            const QByteArray move = m_heldMove;
            m_heldMove.clear();
            m_motion = Motion::Sent;
            if (auto why = sendMove(move)) {
                m_motion = Motion::None;
                finishMotion(MotionEnd::Aborted, *why);
            }
        }
        break;
    case Tag::MoveSync:
        // G4 P0 is acknowledged only once the planner has run empty; the move is done
        // when a report then shows Idle at the target.
        if (m_motion == Motion::Running || m_motion == Motion::Sent) {
            if (ok) {
                m_motion = Motion::Settling;
                writeRealtime(grbl::kStatusQuery);
            } else {
                m_motion = Motion::None;
                finishMotion(MotionEnd::Aborted, errorMessage);
            }
        }
        break;
    case Tag::Setting:
        if (!ok && m_configError.isEmpty()) m_configError = errorMessage;
        if (m_configLeft > 0 && --m_configLeft == 0) {
            emit configured(m_configError.isEmpty() ? RequestOutcome{RequestOutcome::End::Confirmed, {}} : RequestOutcome{RequestOutcome::End::Failed, m_configError});
            m_configError.clear();
        }
        break;
    case Tag::ReadSettings:
        if (m_settingsRead) {
            ControllerSettings read{ControllerSettings::Status::Read, std::move(*m_settingsRead), {}};
            if (!ok) read = ControllerSettings{ControllerSettings::Status::Refused, {}, errorMessage};
            m_settingsRead.reset();
            emit settingsRead(read);
        }
        return;
    case Tag::SetZero:
        if (!m_zeroPending) break;
        if (ok) {
            m_zeroAcked = true;
            writeRealtime(grbl::kStatusQuery);
        } else {
            m_zeroPending.reset();
            emit zeroFinished(RequestOutcome{RequestOutcome::End::Failed, errorMessage});
        }
        break;
    case Tag::Home:
        if (ok) {
            emit message(tr("Homing done"));
            emit homed();
            writeRealtime(grbl::kStatusQuery);
        }
        break;
    case Tag::Unlock:
        if (ok) {
            emit message(state() == MachineState::Alarm ? tr("Unlocked") : tr("Not in alarm: nothing to unlock"));
            writeRealtime(grbl::kStatusQuery);
        }
        break;
    case Tag::Offsets:
        if (ok) {
            // GRBL's work coordinate offset: the G54 origin shifted by G92.
            for (int i = 0; i < 3; ++i) m_wco[i] = m_g54[i] + m_g92[i];
            m_wcoKnown = true;
        }
        // Without `$#` (an error) the next report carrying WCO will do.
        writeRealtime(grbl::kStatusQuery);
        return;
    case Tag::Plain:
        if (ok) writeRealtime(grbl::kStatusQuery);
        break;
    }
    if (!ok) emit error(errorMessage);
}

void GrblMachine::onStatus(const grbl::StatusReport& report) {
    if (report.wco) {
        m_wco = *report.wco;
        m_wcoKnown = true;
    }
    if (m_linkPhase == LinkPhase::AwaitBanner || m_linkPhase == LinkPhase::AwaitBannerAfterReset) {
        // Running already (it answered before any banner): no reset, the position is kept.
        m_bannerTimer.stop();
        m_resetExpected = false;
        m_link.setStreaming(true);
        m_link.setWatchdog(true);
        m_startedFresh = false;
        if (!m_wcoKnown) askOffsets();
        else m_linkPhase = LinkPhase::Up;
    } else if (m_linkPhase == LinkPhase::AwaitFirstStatus) {
        const bool atZero = report.mpos && (*report.mpos)[0] == 0.0 && (*report.mpos)[1] == 0.0 && (*report.mpos)[2] == 0.0;
        m_startedFresh = m_bootBanner && atZero;
        if (!m_wcoKnown && !report.wpos) askOffsets();
        else m_linkPhase = LinkPhase::Up;
    } else if (m_linkPhase == LinkPhase::AwaitOffsets && (m_wcoKnown || report.wpos)) {
        m_linkPhase = LinkPhase::Up;
    }
    if (m_linkPhase != LinkPhase::Up) return;  // no position without the work offsets

    std::array<double, 3> wpos{};
    for (int i = 0; i < 3; ++i)
        wpos[i] = report.wpos ? (*report.wpos)[i] : (*report.mpos)[i] - m_wco[i];
    Steps steps{};
    for (int i = 0; i < 3; ++i) steps[i] = motors()[i].stepsForGrblUnits(wpos[i]);
    if (steps != position() || report.state != state()) m_lastProgress.start();
    setPosition(steps);
    setState(report.state);

    if (m_zeroPending && m_zeroAcked) {
        const Steps want = *m_zeroPending;
        m_zeroPending.reset();
        m_zeroAcked = false;
        if (steps == want)
            emit zeroFinished(RequestOutcome{RequestOutcome::End::Confirmed, {}});
        else
            emit zeroFinished(RequestOutcome{RequestOutcome::End::Failed, tr("after set zero the controller reports %1 steps, not %2").arg(stepsText(steps), stepsText(want))});
    }

    if (m_stop == Stop::Holding &&
        ((report.state == MachineState::Hold && report.subState == 0) || report.state == MachineState::Idle ||
         report.state == MachineState::Alarm)) {
        // Stopped: now the reset drops whatever is queued, so that nothing can resume.
        m_stop = Stop::Resetting;
        m_resetExpected = true;
        writeRealtime(grbl::kSoftReset);
        m_stopTimer.start(std::max(1, m_options.answerTimeout_ms));
    }

    if (!isMoving()) return;
    if (m_kind == Kind::Run) trackRun(steps);
    if (m_motion == Motion::None || m_motion == Motion::PenLift || m_motion == Motion::Sent ||
        m_motion == Motion::SentCancelled || m_motion == Motion::RunStopping)
        return;
    // A move or run is over only after its G4 P0 answer; a jog once GRBL leaves Jog.
    if (m_motion == Motion::Running && (m_kind == Kind::Move || m_kind == Kind::Run)) return;
    if (report.state == MachineState::Jog || report.state == MachineState::Run || report.state == MachineState::Hold)
        return;  // still going, or paused by the user
    const Motion was = m_motion;
    m_motion = Motion::None;
    if (report.state != MachineState::Idle)
        finishMotion(MotionEnd::Aborted,
                     tr("the move ended in state %1 at %2 steps").arg(stateName(report.state), stepsText(steps)));
    else if (steps == target())
        finishMotion(MotionEnd::Done);
    else if (was == Motion::Cancelling)
        finishMotion(MotionEnd::Cancelled, tr("jog cancelled"));
    else
        finishMotion(MotionEnd::Aborted,
                     tr("the controller is idle at %1 steps, not at the target %2: it took the command but did not move there")
                         .arg(stepsText(steps), stepsText(target())));
}

}  // namespace rrr::drive

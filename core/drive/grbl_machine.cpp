#include "drive/grbl_machine.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace rrr::drive {

namespace {
// Consecutive unreadable status reports, or lines of garbage, after which the link is
// not trusted: a real GRBL never sends them.
constexpr int kMaxBadStatus = 3;
constexpr int kMaxGarbageLines = 20;
// "ok"s with no line waiting for them: GRBL never sends one on its own.
constexpr int kMaxUnexpectedOks = 3;
// Longest wait for the feed hold to stop the motors before the E-stop resets anyway [ms].
constexpr int kHoldBeforeReset_ms = 800;

QString stepsText(const Steps& s) { return QStringLiteral("%1, %2, %3").arg(s[0]).arg(s[1]).arg(s[2]); }

bool isTextLine(const QByteArray& line) {
    // Lines GRBL prints besides answers and reports: [MSG:…], [GC:…], $N=value, >startup.
    return line.startsWith('[') || line.startsWith('$') || line.startsWith('>');
}
}  // namespace

GrblMachine::GrblMachine(const QString& portPath, const GrblOptions& options, const MotorSet& motors,
                         std::shared_ptr<const Clock> clock, QObject* parent)
    : Machine(motors, parent), m_path(portPath), m_options(options),
      m_link(portPath, GrblLink::Options{options.baud, options.answerTimeout_ms, options.keepDtr}),
      m_lastProgress(clock) {
    m_link.setClock(clock);
    m_pollTimer.setClock(clock);
    m_bannerTimer.setClock(clock);
    m_stopTimer.setClock(clock);
    m_pollTimer.setInterval(std::max(200, options.pollInterval_ms));
    m_bannerTimer.setSingleShot(true);
    m_stopTimer.setSingleShot(true);
    connect(&m_link, &GrblLink::answered, this, &GrblMachine::onAnswer);
    connect(&m_link, &GrblLink::unexpectedAnswer, this, &GrblMachine::onUnexpectedAnswer);
    connect(&m_link, &GrblLink::received, this, &GrblMachine::onLine);
    connect(&m_link, &GrblLink::lost, this, &GrblMachine::lose);
    connect(&m_link, &GrblLink::written, this, [this](const QByteArray& bytes) {
        // The status query goes out five times a second: its answers tell what it found.
        if (bytes.size() == 1 && bytes[0] == grbl::kStatusQuery) return;
        const QByteArray name = bytes.size() == 1 ? grbl::realtimeName(bytes[0]) : QByteArray();
        emit traffic(LinkDirection::Sent, name.isEmpty() ? bytes : name);
    });
    connect(&m_link, &GrblLink::lineRead, this, [this](const QByteArray& line) {
        // A report that says what the last one said is no news.
        if (line.startsWith('<')) {
            if (line == m_lastReport) return;
            m_lastReport = line;
        }
        emit traffic(LinkDirection::Received, line);
    });
    connect(&m_pollTimer, &ClockTimer::timeout, this, [this] {
        writeRealtime(grbl::kStatusQuery);
        superviseMotion();
    });
    connect(&m_bannerTimer, &ClockTimer::timeout, this, &GrblMachine::onBannerTimeout);
    connect(&m_stopTimer, &ClockTimer::timeout, this, [this] {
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
    });
}

GrblMachine::~GrblMachine() { m_link.close(); }

bool GrblMachine::isRunTag(int tag) {
    return tag == static_cast<int>(Tag::RunLine) || tag == static_cast<int>(Tag::RunPen) || tag == static_cast<int>(Tag::RunDwell);
}

QString GrblMachine::description() const { return tr("GRBL on %1").arg(m_path); }

QString GrblMachine::stateKey() const { return QStringLiteral("grbl:") + m_path; }

QString GrblMachine::portName() const { return m_path; }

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

void GrblMachine::disconnectMachine() {
    if (state() == MachineState::Disconnected) return;
    m_pollTimer.stop();
    m_bannerTimer.stop();
    m_stopTimer.stop();
    m_link.close();
    m_linkPhase = LinkPhase::Closed;
    dropMotionState();
    finishMotion(MotionEnd::Lost, tr("disconnected"));
    setState(MachineState::Disconnected);
}

void GrblMachine::dropMotionState() {
    m_motion = Motion::None;
    m_heldMove.clear();
    m_runEnd.reset();
    if (m_configLeft > 0) {
        m_configLeft = 0;
        emit configured(RequestOutcome{RequestOutcome::End::Failed, tr("the controller was reset or lost")});
    }
    if (m_zeroPending) {
        m_zeroPending.reset();
        emit zeroFinished(RequestOutcome{RequestOutcome::End::Failed, tr("the controller was reset or lost")});
    }
    if (m_settingsRead) {
        m_settingsRead.reset();
        emit settingsRead(ControllerSettings{ControllerSettings::Status::Refused, {}, tr("the controller was reset or lost")});
    }
}

void GrblMachine::lose(const QString& why) {
    if (state() == MachineState::Disconnected) return;
    const bool connecting = m_linkPhase != LinkPhase::Up;
    m_pollTimer.stop();
    m_bannerTimer.stop();
    m_stopTimer.stop();
    m_link.close();
    m_linkPhase = LinkPhase::Closed;
    const QString text = connecting ? tr("Cannot connect: %1").arg(why) : tr("Machine lost: %1").arg(why);
    // GRBL keeps its spindle enable as it was: known up stays up, anything else is unknown.
    if (penDown() != false) forgetPen();
    dropMotionState();
    finishMotion(MotionEnd::Lost, text);
    if (m_stop != Stop::None) {
        m_stop = Stop::None;
        if (!m_stopForRun) emit emergencyStopFinished(RequestOutcome{RequestOutcome::End::Failed, text});
        m_stopForRun = false;
    }
    setState(MachineState::Disconnected);
    emit error(text);
}

void GrblMachine::writeRealtime(char byte) { m_link.writeRealtime(QByteArray(1, byte)); }

std::optional<QString> GrblMachine::queue(const QByteArray& text, Tag tag, bool sync) {
    return m_link.send(text, static_cast<int>(tag), sync);
}

void GrblMachine::sendCommand(const QByteArray& line) {
    const QByteArray text = line.trimmed();
    if (text.isEmpty()) return;
    if (auto why = queue(text, Tag::Plain)) emit error(tr("Not sent: %1").arg(*why));
}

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

void GrblMachine::askOffsets() {
    m_linkPhase = LinkPhase::AwaitOffsets;
    m_g54 = {};
    m_g92 = {};
    if (auto why = queue("$#", Tag::Offsets)) lose(*why);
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

QByteArray GrblMachine::axisWords(const std::array<double, 3>& deg) const {
    static const char names[3] = {'X', 'Y', 'Z'};
    QByteArray words;
    for (int i = 0; i < 3; ++i) words += ' ' + QByteArray(1, names[i]) + grbl::number(deg[i], 4);
    return words;
}

double GrblMachine::feedFor(const Steps& target, double speed_deg_s) const {
    // GRBL's F is the speed along the XYZ vector [deg/min]; the request is the lead motor's.
    double len2 = 0.0;
    double lead = 0.0;
    for (int i = 0; i < 3; ++i) {
        const double d = static_cast<double>(target[i] - position()[i]) / motors()[i].stepsPerDegree();
        len2 += d * d;
        lead = std::max(lead, std::abs(d));
    }
    if (lead <= 0.0) return speed_deg_s * 60.0;
    return speed_deg_s * 60.0 * std::sqrt(len2) / lead;
}

void GrblMachine::beginMotion(const Steps& target, double speed_deg_s) {
    m_motion = Motion::Sent;
    m_lastProgress.start();
    // A step takes 1/(steps/s) seconds at the lead speed; three of them, plus the ramp.
    double slowest_ms = 0.0;
    for (int i = 0; i < 3; ++i) {
        const double v = std::min(speed_deg_s, motors()[i].maxSpeed_deg_s);
        if (target[i] != position()[i])
            slowest_ms = std::max(slowest_ms, 3000.0 / (v * motors()[i].stepsPerDegree()) + 1000.0 * v / motors()[i].accel_deg_s2);
    }
    m_stallLimit_ms = static_cast<int>(std::min(600000.0, std::max<double>(m_options.stallTimeout_ms, slowest_ms)));
}

QByteArray GrblMachine::dwellLine(double seconds) { return "G4 P" + grbl::number(seconds, 3); }

QByteArray GrblMachine::settleLine() const {
    const double s = std::clamp(m_options.penSettle_s, 0.0, kMaxPenSettle_s);
    if (!(s > 0.0)) return {};
    return dwellLine(s);
}

Refused GrblMachine::startMove(const Steps& target, double speed_deg_s, PenTravel pen) {
    if (m_linkPhase != LinkPhase::Up) return Refusal{Refusal::Reason::NotConnected, tr("the controller is not ready")};
    if (auto why = queueMove(target, speed_deg_s, pen)) return Refusal{Refusal::Reason::Controller, *why};
    return std::nullopt;
}

Refused GrblMachine::startJog(const Steps& target, double speed_deg_s, bool continuous) {
    if (m_linkPhase != LinkPhase::Up) return Refusal{Refusal::Reason::NotConnected, tr("the controller is not ready")};
    if (auto why = queueJog(target, speed_deg_s, continuous)) return Refusal{Refusal::Reason::Controller, *why};
    return std::nullopt;
}

Refused GrblMachine::startRun(const CrankRun& run) {
    if (m_linkPhase != LinkPhase::Up) return Refusal{Refusal::Reason::NotConnected, tr("the controller is not ready")};
    if (auto why = queueRun(run)) return Refusal{Refusal::Reason::Controller, *why};
    return std::nullopt;
}

std::optional<QString> GrblMachine::queueMove(const Steps& target, double speed_deg_s, PenTravel pen) {
    std::array<double, 3> deg{};
    for (int i = 0; i < 3; ++i) deg[i] = motors()[i].grblUnitsOf(target[i]);
    const QByteArray line = "G90 G1" + axisWords(deg) + " F" + grbl::number(feedFor(target, speed_deg_s), 3);
    m_kind = Kind::Move;
    if (pen == PenTravel::Up) {
        // M5 waits for the planner like every spindle command; the move is held back until
        // GRBL has taken it (and the dwell), so a refused M5 moves nothing.
        if (auto why = queue("M5", Tag::PenUp)) return why;
        const QByteArray settle = settleLine();
        if (!settle.isEmpty()) {
            if (auto why = queue(settle, Tag::PenSettle)) {
                m_link.dropQueued([](const GrblLink::Line& l) { return l.tag == static_cast<int>(Tag::PenUp); });
                return why;
            }
        }
        beginMotion(target, speed_deg_s);
        m_motion = Motion::PenLift;
        m_heldMove = line;
        return std::nullopt;
    }
    beginMotion(target, speed_deg_s);
    return sendMove(line);
}

std::optional<QString> GrblMachine::sendMove(const QByteArray& line) {
    if (auto why = queue(line, Tag::Move)) {
        m_motion = Motion::None;
        return why;
    }
    if (auto why = queue("G4 P0", Tag::MoveSync)) {
        // Cannot happen for a five-character line on an open port; never leave G1 alone.
        m_link.dropQueued([](const GrblLink::Line& l) { return l.tag == static_cast<int>(Tag::Move); });
        writeRealtime(grbl::kFeedHold);
        m_motion = Motion::None;
        return why;
    }
    return std::nullopt;
}

std::optional<QString> GrblMachine::queueJog(const Steps& target, double speed_deg_s, bool continuous) {
    std::array<double, 3> deg{};
    QByteArray mode;
    if (continuous) {
        // A held key: relative jog as far as the limit; release sends the jog cancel.
        mode = "G91";
        for (int i = 0; i < 3; ++i) deg[i] = motors()[i].grblUnitsOf(target[i]) - motors()[i].grblUnitsOf(position()[i]);
    } else {
        // Step jogs name the absolute target, so that thousands of them cannot drift.
        mode = "G90";
        for (int i = 0; i < 3; ++i) deg[i] = motors()[i].grblUnitsOf(target[i]);
    }
    const QByteArray line = "$J=" + mode + axisWords(deg) + " F" + grbl::number(feedFor(target, speed_deg_s), 3);
    if (auto why = queue(line, Tag::Jog)) return why;
    m_kind = continuous ? Kind::HeldJog : Kind::StepJog;
    beginMotion(target, speed_deg_s);
    return std::nullopt;
}

std::optional<QString> GrblMachine::queueRun(const CrankRun& run) {
    // Every line is checked before any goes out: a run is sent whole or not at all.
    std::vector<std::pair<QByteArray, Tag>> lines;
    std::vector<std::pair<bool, int>> pens;
    lines.reserve(run.knots.size() + 1);
    lines.emplace_back("G90", Tag::RunLine);
    // The pen (the spindle enable) before each segment that needs it changed, and up at the
    // end; M3 and M5 wait for the planner to run empty, so the pen moves at rest, and the
    // dwell behind each holds the motion until it has settled.
    const QByteArray settle = settleLine();
    auto pen = [&](bool down, int knot) {
        lines.emplace_back(down ? "M3" : "M5", Tag::RunPen);
        pens.emplace_back(down, knot);
        if (!settle.isEmpty()) lines.emplace_back(settle, Tag::RunDwell);
    };
    double longest_s = 0.0;
    for (int k = 1; k <= run.segments(); ++k) {
        const RunKnot& a = run.knots[k - 1];
        const RunKnot& b = run.knots[k];
        if (run.pen && (k == 1 || b.penDown != a.penDown)) pen(b.penDown, k - 1);
        const double dt = b.t_s - a.t_s;
        longest_s = std::max(longest_s, dt);
        if (b.dwell) {
            // The path's dwell: GRBL's P is in seconds, and it waits for the planner to run
            // empty first (the motors are at rest there anyway). Answered once it is over.
            lines.emplace_back(dwellLine(dt), Tag::RunLine);
            continue;
        }
        double len2 = 0.0;
        QByteArray words = "G1";
        static const char names[3] = {'X', 'Y', 'Z'};
        for (int i = 0; i < 3; ++i) {
            const double u = motors()[i].grblUnitsOf(b.steps[i]);
            const double d = u - motors()[i].grblUnitsOf(a.steps[i]);
            len2 += d * d;
            words += names[i] + grbl::number(u, 4);
        }
        // GRBL times a block by its step-rounded length at F: the segment takes dt.
        const double feed = std::max(grbl::kMinFeed, std::sqrt(len2) / dt * 60.0);
        words += 'F' + grbl::number(feed, 3);
        if (words.size() + 1 > 80) return tr("run segment %1 does not fit a GRBL line: %2").arg(k).arg(QString::fromLatin1(words));
        lines.emplace_back(words, Tag::RunLine);
    }
    if (run.pen) pen(false, run.segments());
    for (const auto& [l, tag] : lines) {
        if (auto why = queue(l, tag)) {
            m_link.dropQueued([](const GrblLink::Line& q) { return isRunTag(q.tag); });
            return why;
        }
    }
    if (auto why = queue("G4 P0", Tag::MoveSync)) {
        m_link.dropQueued([](const GrblLink::Line& q) { return isRunTag(q.tag); });
        writeRealtime(grbl::kFeedHold);
        return why;
    }
    m_kind = Kind::Run;
    m_runAcked = 0;
    m_penLines = std::move(pens);
    m_penAcked = 0;
    m_runEnd.reset();
    m_motion = Motion::Sent;
    m_lastProgress.start();
    // A segment moves at least one step: no progress for three segment times is a stall.
    m_stallLimit_ms = static_cast<int>(std::min(600000.0, std::max<double>(m_options.stallTimeout_ms, 3000.0 * longest_s)));
    return std::nullopt;
}

QString GrblMachine::runLineText(int knot) const {
    if (knot <= 0 || knot > run().segments()) return QStringLiteral("G90");
    if (run().knots[knot].dwell) return QString::fromLatin1(dwellLine(run().knots[knot].t_s - run().knots[knot - 1].t_s));
    QString t;
    for (int i = 0; i < 3; ++i)
        t += QStringLiteral("%1%2").arg(QChar("XYZ"[i])).arg(motors()[i].grblUnitsOf(run().knots[knot].steps[i]), 0, 'f', 4);
    return QStringLiteral("G1") + t;
}

void GrblMachine::trackRun(const Steps& steps) {
    // The knot nearest the reported position among those GRBL has taken and not yet
    // passed by our count: progress between reports is not known more finely.
    const auto& knots = run().knots;
    const int last = std::min<int>(m_runAcked, run().segments());
    int best = runReached();
    std::int64_t bestDist = -1;
    for (int k = runReached(); k <= last; ++k) {
        std::int64_t d = 0;
        for (int i = 0; i < 3; ++i) d += std::llabs(knots[k].steps[i] - steps[i]);
        if (bestDist < 0 || d < bestDist) bestDist = d, best = k;
    }
    reachKnot(best);
}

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

void GrblMachine::refresh() {
    if (m_linkPhase == LinkPhase::Up) writeRealtime(grbl::kStatusQuery);
}

void GrblMachine::hold() { writeRealtime(grbl::kFeedHold); }

void GrblMachine::resume() { writeRealtime(grbl::kCycleStart); }

void GrblMachine::reset() {
    if (!m_link.isOpen()) return;
    m_link.dropQueued([](const GrblLink::Line&) { return true; });
    m_resetExpected = true;
    writeRealtime(grbl::kSoftReset);
    emit message(tr("Soft reset sent"));
    // GRBL answers with its banner, which ends any motion (see onBanner).
}

void GrblMachine::home() {
    if (auto why = queue("$H", Tag::Home)) emit error(tr("Cannot home: %1").arg(*why));
}

void GrblMachine::unlock() {
    if (auto why = queue("$X", Tag::Unlock)) emit error(tr("Cannot unlock: %1").arg(*why));
}

void GrblMachine::setZero(const Steps& steps) {
    if (m_zeroPending) {
        emit zeroFinished(RequestOutcome{RequestOutcome::End::Refused, tr("a set zero is already waiting for the controller")});
        return;
    }
    std::array<double, 3> deg{};
    for (int i = 0; i < 3; ++i) deg[i] = motors()[i].grblUnitsOf(steps[i]);
    // G10 L20 sets the G54 offset so that the current position reads as the given one.
    if (auto why = queue("G10 L20 P1" + axisWords(deg), Tag::SetZero)) {
        emit zeroFinished(RequestOutcome{RequestOutcome::End::Refused, *why});
        return;
    }
    m_zeroPending = steps;
    m_zeroAcked = false;
}

void GrblMachine::readSettings() {
    const auto refuse = [this](const QString& why) {
        emit settingsRead(ControllerSettings{ControllerSettings::Status::Refused, {}, why});
    };
    if (m_linkPhase != LinkPhase::Up) return refuse(tr("the machine is not connected"));
    if (state() != MachineState::Idle && state() != MachineState::Alarm) return refuse(tr("GRBL reports its settings only when idle"));
    if (m_settingsRead) return refuse(tr("the settings are being read already"));
    m_settingsRead.emplace();
    if (auto why = queue("$$", Tag::ReadSettings)) {
        m_settingsRead.reset();
        refuse(*why);
    }
}

void GrblMachine::configure() {
    if (m_linkPhase != LinkPhase::Up) {
        emit configured(RequestOutcome{RequestOutcome::End::Refused, tr("the machine is not connected")});
        return;
    }
    if (state() != MachineState::Idle && state() != MachineState::Alarm) {
        emit configured(RequestOutcome{RequestOutcome::End::Refused, tr("GRBL takes settings only when idle")});
        return;
    }
    const auto lines = grbl::settingsLines(motors());
    m_configLeft = static_cast<int>(lines.size());
    m_configError.clear();
    for (const QByteArray& l : lines) {
        if (auto why = queue(l, Tag::Setting, true)) {
            m_link.dropQueued([](const GrblLink::Line& q) { return q.tag == static_cast<int>(Tag::Setting); });
            m_configLeft = 0;
            emit configured(RequestOutcome{RequestOutcome::End::Refused, *why});
            return;
        }
    }
}

}  // namespace rrr::drive

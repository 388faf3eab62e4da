#include "drive/grbl_machine.h"
#include "drive/grbl_machine_detail.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace rrr::drive {

using namespace grbl_detail;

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
    connect(&m_stopTimer, &ClockTimer::timeout, this, &GrblMachine::onStopTimeout);
}

GrblMachine::~GrblMachine() { m_link.close(); }

bool GrblMachine::isRunTag(int tag) {
    return tag == static_cast<int>(Tag::RunLine) || tag == static_cast<int>(Tag::RunPen) || tag == static_cast<int>(Tag::RunDwell);
}

QString GrblMachine::description() const { return tr("GRBL on %1").arg(m_path); }

QString GrblMachine::stateKey() const { return QStringLiteral("grbl:") + m_path; }

QString GrblMachine::portName() const { return m_path; }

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

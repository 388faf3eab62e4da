#include "drive/grbl_machine.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace rrr::drive {

namespace {
// GRBL's buffer is 128 bytes; keeping one free mirrors its reference streaming script.
constexpr int kUsableRx = grbl::kRxBufferSize - 1;
constexpr int kMaxLine = 80;  // GRBL's line buffer
}  // namespace

GrblMachine::GrblMachine(const QString& portPath, const GrblOptions& options, const MotorSet& motors,
                         QObject* parent)
    : Machine(motors, parent), m_path(portPath), m_options(options) {
    m_pollTimer.setInterval(std::max(200, options.pollInterval_ms));
    m_bannerTimer.setSingleShot(true);
    m_watchdog.setInterval(100);
    connect(&m_port, &QSerialPort::readyRead, this, &GrblMachine::onReadyRead);
    connect(&m_port, &QSerialPort::errorOccurred, this, &GrblMachine::onPortError);
    connect(&m_port, &QSerialPort::bytesWritten, this, [this](qint64) {
        // Progress restarts the stall clock; an empty buffer stops it.
        if (m_port.bytesToWrite() == 0)
            m_writeStall.invalidate();
        else
            m_writeStall.start();
    });
    connect(&m_pollTimer, &QTimer::timeout, this, [this] { writeRaw(QByteArray(1, grbl::kStatusQuery)); });
    connect(&m_bannerTimer, &QTimer::timeout, this, &GrblMachine::onBannerTimeout);
    connect(&m_watchdog, &QTimer::timeout, this, &GrblMachine::watchdog);
}

GrblMachine::~GrblMachine() { closePort(); }

QString GrblMachine::description() const { return tr("GRBL on %1").arg(m_path); }

void GrblMachine::connectMachine() {
    if (state() != MachineState::Disconnected) return;
    if (m_path.isEmpty()) {
        emit error(tr("No serial port given"));
        return;
    }
    m_port.setPortName(m_path);
    if (!m_port.open(QIODevice::ReadWrite)) {
        QString why = m_port.errorString();
        if (m_port.error() == QSerialPort::PermissionError)
            why += tr(" (add the user to the 'dialout' group)");
        else if (m_port.error() == QSerialPort::DeviceNotFoundError)
            why = tr("no such device");
        emit error(tr("Cannot open %1: %2").arg(m_path, why));
        return;
    }
    if (!m_port.setBaudRate(m_options.baud) || !m_port.setDataBits(QSerialPort::Data8) ||
        !m_port.setParity(QSerialPort::NoParity) || !m_port.setStopBits(QSerialPort::OneStop) ||
        !m_port.setFlowControl(QSerialPort::NoFlowControl)) {
        const QString why = m_port.errorString();
        closePort();
        emit error(tr("Cannot set up %1 at %2 baud: %3").arg(m_path).arg(m_options.baud).arg(why));
        return;
    }
    m_rx.clear();
    m_bytesSent = 0;
    m_bannerSeen = false;
    m_resetSent = false;
    m_wco = {};
    clearQueues({});
    m_lastRx.start();
    m_writeStall.invalidate();
    setState(MachineState::Connecting);
    m_bannerTimer.start(std::max(1, m_options.bannerWait_ms));
    m_watchdog.start();
}

void GrblMachine::disconnectMachine() {
    if (state() == MachineState::Disconnected) return;
    closePort();
    clearQueues(tr("disconnected"));
    setState(MachineState::Disconnected);
}

void GrblMachine::closePort() {
    m_pollTimer.stop();
    m_bannerTimer.stop();
    m_watchdog.stop();
    if (m_port.isOpen()) m_port.close();
}

void GrblMachine::clearQueues(const QString& reason) {
    m_outbox.clear();
    m_inflight.clear();
    m_inflightBytes = 0;
    m_jogAcked = m_jogActive = m_cancelPending = m_cancelled = m_awaitFinalStatus = false;
    if (m_configLeft > 0) {
        m_configLeft = 0;
        emit configured(false, reason);
    }
    finishMotion(false, reason);
}

void GrblMachine::lose(const QString& why) {
    if (state() == MachineState::Disconnected) return;
    closePort();
    const QString text = tr("Machine lost: %1").arg(why);
    clearQueues(text);
    setState(MachineState::Disconnected);
    emit error(text);
}

void GrblMachine::onPortError(QSerialPort::SerialPortError err) {
    if (err == QSerialPort::NoError || err == QSerialPort::TimeoutError) return;
    if (!m_port.isOpen()) return;
    lose(m_port.errorString().isEmpty() ? tr("serial port error") : m_port.errorString());
}

void GrblMachine::watchdog() {
    if (!m_port.isOpen()) return;
    if (m_bannerSeen && m_lastRx.elapsed() > m_options.answerTimeout_ms) {
        lose(tr("no answer for %1 ms").arg(m_options.answerTimeout_ms));
        return;
    }
    if (m_writeStall.isValid() && m_writeStall.elapsed() > m_options.answerTimeout_ms)
        lose(tr("writes to %1 are not going out").arg(m_path));
}

void GrblMachine::writeRaw(const QByteArray& bytes) {
    if (!m_port.isOpen()) return;
    const qint64 n = m_port.write(bytes);
    if (n != bytes.size()) {
        lose(tr("write failed: %1").arg(m_port.errorString()));
        return;
    }
    m_bytesSent += n;
    if (!m_writeStall.isValid()) m_writeStall.start();
    // Push the bytes to the device now instead of at the next event-loop pass; flush()
    // never blocks, it writes what the device takes.
    m_port.flush();
}

void GrblMachine::queue(QByteArray text, Kind kind, bool sync) {
    if (!m_port.isOpen()) return;
    if (text.size() + 1 > kMaxLine) {
        emit error(tr("Command too long for GRBL (%1 characters): %2").arg(text.size()).arg(QString::fromLatin1(text)));
        return;
    }
    m_outbox.push_back({std::move(text), kind, sync});
    pump();
}

void GrblMachine::sendCommand(const QByteArray& line) {
    const QByteArray text = line.trimmed();
    if (text.isEmpty() || text.contains('\n') || text.contains('\r')) return;
    queue(text, Kind::Plain);
}

void GrblMachine::pump() {
    while (!m_outbox.empty() && m_port.isOpen() && m_bannerSeen) {
        const Line& next = m_outbox.front();
        const int len = static_cast<int>(next.text.size()) + 1;
        if (!m_inflight.empty() && (next.sync || m_inflight.back().sync)) break;
        if (m_inflightBytes + len > kUsableRx) break;
        Line line = std::move(m_outbox.front());
        m_outbox.pop_front();
        m_inflightBytes += len;
        writeRaw(line.text + '\n');
        m_inflight.push_back(std::move(line));
    }
}

void GrblMachine::onReadyRead() {
    m_rx += m_port.readAll();
    m_lastRx.start();
    qsizetype nl;
    while ((nl = m_rx.indexOf('\n')) >= 0) {
        QByteArray line = m_rx.left(nl);
        m_rx.remove(0, nl + 1);
        if (line.endsWith('\r')) line.chop(1);
        handleLine(line.trimmed());
        if (!m_port.isOpen()) return;
    }
    if (m_rx.size() > 4096) {
        // Not GRBL (or line noise): never grow without bound.
        lose(tr("unexpected data without line ends"));
    }
}

void GrblMachine::handleLine(const QByteArray& line) {
    if (line.isEmpty()) return;
    if (line == "ok") {
        onAck(true, 0);
    } else if (line.startsWith("error:")) {
        bool ok = false;
        const int code = line.mid(6).toInt(&ok);
        onAck(false, ok ? code : -1);
    } else if (line.startsWith('<')) {
        if (auto report = grbl::parseStatus(std::string_view(line.constData(), line.size())))
            onStatus(*report);
        else
            emit message(tr("Unreadable status report: %1").arg(QString::fromLatin1(line)));
    } else if (line.startsWith("ALARM:")) {
        bool ok = false;
        const int code = line.mid(6).toInt(&ok);
        const QString text = tr("Alarm %1: %2").arg(code).arg(grbl::alarmText(ok ? code : -1));
        setState(MachineState::Alarm);
        m_jogActive = false;
        finishMotion(false, text);
        emit error(text);
    } else if (line.startsWith("Grbl ")) {
        emit message(QString::fromLatin1(line));
        onBanner();
    } else if (line.startsWith("[MSG:")) {
        emit message(QString::fromLatin1(line.mid(5, line.size() - 6)));
    } else {
        emit message(QString::fromLatin1(line));
    }
}

void GrblMachine::onBanner() {
    // A banner means GRBL (re)started: its receive buffer is empty and queued motion gone.
    m_inflight.clear();
    m_inflightBytes = 0;
    m_outbox.clear();
    m_jogAcked = m_jogActive = m_cancelPending = m_awaitFinalStatus = false;
    finishMotion(false, tr("controller reset"));
    m_bannerTimer.stop();
    m_bannerSeen = true;
    m_wco = {};
    m_pollTimer.start();
    writeRaw(QByteArray(1, grbl::kStatusQuery));
}

void GrblMachine::onBannerTimeout() {
    if (m_bannerSeen || !m_port.isOpen()) return;
    if (!m_resetSent) {
        m_resetSent = true;
        writeRaw(QByteArray(1, grbl::kSoftReset));
        m_bannerTimer.start(std::max(1, m_options.answerTimeout_ms));
        return;
    }
    const QString why = tr("no GRBL banner from %1 (wrong port or baud rate?)").arg(m_path);
    closePort();
    setState(MachineState::Disconnected);
    emit error(tr("Cannot connect: %1").arg(why));
}

void GrblMachine::onAck(bool ok, int code) {
    if (m_inflight.empty()) {
        if (!ok) emit error(tr("GRBL error %1: %2").arg(code).arg(grbl::errorText(code)));
        return;
    }
    const Line line = std::move(m_inflight.front());
    m_inflight.pop_front();
    m_inflightBytes -= static_cast<int>(line.text.size()) + 1;
    const QString errorMessage = ok ? QString()
        : tr("GRBL error %1: %2 (in \"%3\")").arg(code).arg(grbl::errorText(code), QString::fromLatin1(line.text));
    switch (line.kind) {
    case Kind::Jog:
        if (ok) {
            m_jogAcked = true;
            if (m_cancelPending) {
                // The cancel came before GRBL started the jog; it only acts in Jog state.
                m_cancelPending = false;
                writeRaw(QByteArray(1, grbl::kJogCancel));
            }
            // Then where it is: the jog may already be over.
            writeRaw(QByteArray(1, grbl::kStatusQuery));
        } else {
            m_jogActive = false;
            finishMotion(false, errorMessage);
        }
        break;
    case Kind::Move:
        if (!ok) finishMotion(false, errorMessage);
        break;
    case Kind::MoveSync:
        // G4 P0 is acknowledged only once the planner has run empty: the move is done.
        if (isMoving()) {
            if (ok) {
                // Report the end once a status shows where the motors stopped.
                m_awaitFinalStatus = true;
                writeRaw(QByteArray(1, grbl::kStatusQuery));
            } else {
                finishMotion(false, errorMessage);
            }
        }
        break;
    case Kind::Setting:
        if (!ok && m_configError.isEmpty()) m_configError = errorMessage;
        if (m_configLeft > 0 && --m_configLeft == 0) {
            emit configured(m_configError.isEmpty(), m_configError);
            m_configError.clear();
        }
        break;
    case Kind::SetZero:
    case Kind::Plain:
        if (ok) writeRaw(QByteArray(1, grbl::kStatusQuery));
        break;
    }
    if (!ok) emit error(errorMessage);
    pump();
}

void GrblMachine::onStatus(const grbl::StatusReport& report) {
    if (report.wco) m_wco = *report.wco;
    std::array<double, 3> wpos{};
    for (int i = 0; i < 3; ++i)
        wpos[i] = report.wpos ? (*report.wpos)[i] : (*report.mpos)[i] - m_wco[i];
    Steps steps{};
    for (int i = 0; i < 3; ++i)
        steps[i] = static_cast<std::int64_t>(std::llround(wpos[i] * motors()[i].stepsPerDegree()));
    setPosition(steps);
    setState(report.state);
    if (m_awaitFinalStatus) {
        m_awaitFinalStatus = false;
        finishMotion(true);
    }
    if (m_jogActive && m_jogAcked && report.state != MachineState::Jog) {
        m_jogActive = false;
        const bool cancelled = m_cancelled;
        m_cancelled = false;
        if (report.state == MachineState::Idle)
            finishMotion(!cancelled, cancelled ? tr("jog cancelled") : QString());
        else
            finishMotion(false, tr("jog ended in state %1").arg(stateName(report.state)));
    }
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

void GrblMachine::startMove(const Steps& target, double speed_deg_s) {
    std::array<double, 3> deg{};
    for (int i = 0; i < 3; ++i) deg[i] = static_cast<double>(target[i]) / motors()[i].stepsPerDegree();
    m_jogActive = false;
    queue("G90 G1" + axisWords(deg) + " F" + grbl::number(feedFor(target, speed_deg_s), 3), Kind::Move);
    queue("G4 P0", Kind::MoveSync);
}

void GrblMachine::startJog(const Steps& target, double speed_deg_s, bool continuous) {
    std::array<double, 3> deg{};
    QByteArray mode;
    if (continuous) {
        // A held key: relative jog as far as the limit; release sends the jog cancel.
        mode = "G91";
        for (int i = 0; i < 3; ++i)
            deg[i] = static_cast<double>(target[i] - position()[i]) / motors()[i].stepsPerDegree();
    } else {
        // Step jogs name the absolute target, so that thousands of them cannot drift.
        mode = "G90";
        for (int i = 0; i < 3; ++i) deg[i] = static_cast<double>(target[i]) / motors()[i].stepsPerDegree();
    }
    m_jogAcked = false;
    m_jogActive = true;
    m_cancelPending = false;
    m_cancelled = false;
    queue("$J=" + mode + axisWords(deg) + " F" + grbl::number(feedFor(target, speed_deg_s), 3), Kind::Jog);
}

void GrblMachine::cancelJog() {
    if (!m_port.isOpen() || !m_jogActive) return;
    m_cancelled = true;
    if (!m_jogAcked) {
        const bool unsent = std::any_of(m_outbox.begin(), m_outbox.end(), [](const Line& l) { return l.kind == Kind::Jog; });
        if (unsent) {
            // Never reached GRBL: drop it.
            std::erase_if(m_outbox, [](const Line& l) { return l.kind == Kind::Jog; });
            m_jogActive = false;
            finishMotion(false, tr("jog cancelled"));
            return;
        }
        m_cancelPending = true;
        return;
    }
    // Ask where it stopped at once rather than at the next poll.
    writeRaw(QByteArray(1, grbl::kJogCancel) + QByteArray(1, grbl::kStatusQuery));
}

void GrblMachine::emergencyStop() {
    if (!m_port.isOpen()) return;
    std::erase_if(m_outbox, [](const Line& l) { return l.kind != Kind::Setting; });
    if (m_jogActive && !m_jogAcked) m_cancelPending = true;
    m_cancelled = true;
    writeRaw(QByteArray(1, grbl::kJogCancel) + QByteArray(1, grbl::kFeedHold));
    emit message(tr("Emergency stop: jog cancel and feed hold sent"));
}

void GrblMachine::hold() { writeRaw(QByteArray(1, grbl::kFeedHold)); }

void GrblMachine::resume() { writeRaw(QByteArray(1, grbl::kCycleStart)); }

void GrblMachine::reset() {
    if (!m_port.isOpen()) return;
    writeRaw(QByteArray(1, grbl::kSoftReset));
    // GRBL answers with its banner, which clears the counters (see onBanner).
}

void GrblMachine::home() { queue("$H", Kind::Plain); }

void GrblMachine::unlock() { queue("$X", Kind::Plain); }

void GrblMachine::setZero(const Steps& steps) {
    std::array<double, 3> deg{};
    for (int i = 0; i < 3; ++i) deg[i] = static_cast<double>(steps[i]) / motors()[i].stepsPerDegree();
    // G10 L20 sets the G54 offset so that the current position reads as the given one.
    queue("G10 L20 P1" + axisWords(deg), Kind::SetZero);
}

void GrblMachine::configure() {
    if (!m_port.isOpen() || !m_bannerSeen) {
        emit configured(false, tr("the machine is not connected"));
        return;
    }
    if (state() != MachineState::Idle && state() != MachineState::Alarm) {
        emit configured(false, tr("GRBL takes settings only when idle"));
        return;
    }
    const auto lines = grbl::settingsLines(motors());
    m_configLeft = static_cast<int>(lines.size());
    m_configError.clear();
    for (const QByteArray& l : lines) queue(l, Kind::Setting, true);
}

}  // namespace rrr::drive

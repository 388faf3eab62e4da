#include "drive/grbl_link.h"

#include "drive/grbl_protocol.h"

#include <termios.h>

#include <algorithm>

namespace rrr::drive {

namespace {
// GRBL's serial receive buffer is 128 bytes; keeping one free mirrors its reference
// streaming script.
constexpr int kUsableRx = 127;
constexpr int kMaxLine = 80;  // GRBL's line buffer, newline included
// Data without a line end beyond this is not GRBL (or line noise).
constexpr int kMaxPending = 4096;
}  // namespace

GrblLink::GrblLink(const QString& path, const Options& options, QObject* parent)
    : QObject(parent), m_path(path), m_options(options) {
    qRegisterMetaType<rrr::drive::GrblLink::Line>();
    m_watchdogTimer.setInterval(100);
    connect(&m_port, &QSerialPort::readyRead, this, &GrblLink::onReadyRead);
    connect(&m_port, &QSerialPort::errorOccurred, this, &GrblLink::onPortError);
    connect(&m_port, &QSerialPort::bytesWritten, this, [this](qint64) {
        // Progress restarts the stall clock; an empty buffer stops it.
        if (m_port.bytesToWrite() == 0)
            m_writeStall.invalidate();
        else
            m_writeStall.start();
    });
    connect(&m_watchdogTimer, &ClockTimer::timeout, this, &GrblLink::watchdog);
}

GrblLink::~GrblLink() { close(); }

void GrblLink::setClock(const std::shared_ptr<const Clock>& clock) {
    m_watchdogTimer.setClock(clock);
    m_lastValid.setClock(clock);
    m_writeStall.setClock(clock);
}

std::optional<QString> GrblLink::open() {
    if (m_port.isOpen()) return std::nullopt;
    if (m_path.isEmpty()) return tr("no serial port given");
    m_port.setPortName(m_path);
    if (!m_port.open(QIODevice::ReadWrite)) {
        QString why = m_port.errorString();
        if (m_port.error() == QSerialPort::PermissionError)
            why += tr(" (add the user to the 'dialout' group)");
        else if (m_port.error() == QSerialPort::DeviceNotFoundError)
            why = tr("no such device");
        return tr("cannot open %1: %2").arg(m_path, why);
    }
    if (!m_port.setBaudRate(m_options.baud) || !m_port.setDataBits(QSerialPort::Data8) ||
        !m_port.setParity(QSerialPort::NoParity) || !m_port.setStopBits(QSerialPort::OneStop) ||
        !m_port.setFlowControl(QSerialPort::NoFlowControl)) {
        const QString why = m_port.errorString();
        m_port.close();
        return tr("cannot set up %1 at %2 baud: %3").arg(m_path).arg(m_options.baud).arg(why);
    }
    if (m_options.keepDtr) {
        termios t{};
        const int fd = handle();
        if (fd < 0 || tcgetattr(fd, &t) != 0) {
            m_port.close();
            return tr("cannot read the line settings of %1 to keep DTR").arg(m_path);
        }
        t.c_cflag &= ~static_cast<tcflag_t>(HUPCL);
        if (tcsetattr(fd, TCSANOW, &t) != 0) {
            m_port.close();
            return tr("cannot clear HUPCL on %1 to keep DTR").arg(m_path);
        }
    }
    m_rx.clear();
    m_bytesSent = 0;
    m_linesRead = 0;
    m_streaming = false;
    m_lastInvalid.clear();
    m_bytesSinceValid = 0;
    clear();
    m_writeStall.invalidate();
    m_lastValid.start();
    m_watchdogTimer.start();
    return std::nullopt;
}

void GrblLink::close() {
    m_watchdogTimer.stop();
    m_watching = false;
    m_streaming = false;
    if (m_port.isOpen()) m_port.close();
    clear();
}

int GrblLink::handle() const { return m_port.isOpen() ? static_cast<int>(m_port.handle()) : -1; }

void GrblLink::setStreaming(bool on) {
    m_streaming = on;
    pump();
}

void GrblLink::setWatchdog(bool on) {
    m_watching = on;
    m_lastValid.start();
}

void GrblLink::clear() {
    m_outbox.clear();
    m_inflight.clear();
    m_inflightBytes = 0;
}

int GrblLink::dropQueued(const std::function<bool(const Line&)>& drop) {
    return static_cast<int>(std::erase_if(m_outbox, drop));
}

bool GrblLink::hasQueued(const std::function<bool(const Line&)>& match) const {
    return std::any_of(m_outbox.begin(), m_outbox.end(), match);
}

std::optional<QString> GrblLink::send(const QByteArray& text, int tag, bool sync) {
    if (!m_port.isOpen()) return tr("the serial port is not open");
    if (text.isEmpty() || text.contains('\n') || text.contains('\r')) return tr("not a single command line");
    if (text.size() + 1 > kMaxLine)
        return tr("command too long for GRBL (%1 characters, at most %2): %3")
            .arg(text.size()).arg(kMaxLine - 1).arg(QString::fromLatin1(text.left(40)) + QStringLiteral("…"));
    m_outbox.push_back({text, tag, sync});
    pump();
    return std::nullopt;
}

void GrblLink::pump() {
    while (!m_outbox.empty() && m_port.isOpen() && m_streaming) {
        const Line& next = m_outbox.front();
        const int len = static_cast<int>(next.text.size()) + 1;
        if (!m_inflight.empty() && (next.sync || m_inflight.back().sync)) break;
        if (m_inflightBytes + len > kUsableRx) break;
        Line line = std::move(m_outbox.front());
        m_outbox.pop_front();
        m_inflightBytes += len;
        const QByteArray bytes = line.text + '\n';
        const QByteArray text = line.text;
        m_inflight.push_back(std::move(line));
        if (writeBytes(bytes)) emit written(text);
    }
}

void GrblLink::writeRealtime(const QByteArray& bytes) {
    if (writeBytes(bytes)) emit written(bytes);
}

bool GrblLink::writeBytes(const QByteArray& bytes) {
    if (!m_port.isOpen()) return false;
    const qint64 n = m_port.write(bytes);
    if (n != bytes.size()) {
        fail(tr("write failed: %1").arg(m_port.errorString()));
        return false;
    }
    m_bytesSent += n;
    if (!m_writeStall.isValid()) m_writeStall.start();
    // Push the bytes to the device now instead of at the next event-loop pass; flush()
    // never blocks, it writes what the device takes.
    m_port.flush();
    return true;
}

void GrblLink::onReadyRead() {
    const QByteArray data = m_port.readAll();
    m_bytesSinceValid += data.size();
    m_rx += data;
    qsizetype nl;
    while (m_port.isOpen() && (nl = m_rx.indexOf('\n')) >= 0) {
        QByteArray line = m_rx.left(nl).trimmed();
        m_rx.remove(0, nl + 1);
        if (line.isEmpty()) continue;
        ++m_linesRead;
        emit lineRead(line);
        if (line == "ok" || line.startsWith("error:")) {
            noteValidAnswer();
            bool ok = line == "ok";
            int code = 0;
            if (!ok) {
                bool isNumber = false;
                code = line.mid(6).toInt(&isNumber);
                if (!isNumber) code = -1;
            }
            if (m_inflight.empty()) {
                emit unexpectedAnswer(ok, code);
                continue;
            }
            const Line answered = std::move(m_inflight.front());
            m_inflight.pop_front();
            m_inflightBytes -= static_cast<int>(answered.text.size()) + 1;
            emit this->answered(answered, ok, code);
            pump();
        } else {
            emit received(line);
        }
    }
    if (m_port.isOpen() && m_rx.size() > kMaxPending) fail(tr("unexpected data without line ends"));
}

void GrblLink::onPortError(QSerialPort::SerialPortError err) {
    if (err == QSerialPort::NoError || err == QSerialPort::TimeoutError) return;
    if (!m_port.isOpen()) return;
    // A vanished device (USB adapter pulled, pty closed) reports whatever errno was left
    // from an earlier call ("Inappropriate ioctl for device", "File exists"): name what
    // happened instead.
    if (err == QSerialPort::ResourceError || err == QSerialPort::ReadError || err == QSerialPort::WriteError ||
        err == QSerialPort::UnknownError)
        fail(tr("the serial port %1 failed (cable pulled or device gone)").arg(m_path));
    else
        fail(m_port.errorString().isEmpty() ? tr("serial port error") : m_port.errorString());
}

void GrblLink::watchdog() {
    if (!m_port.isOpen()) return;
    if (m_watching && m_lastValid.elapsed() > m_options.answerTimeout_ms) {
        if (m_lastInvalid.isEmpty() && m_bytesSinceValid == 0)
            fail(tr("no answer for %1 ms").arg(m_options.answerTimeout_ms));
        else if (m_lastInvalid.isEmpty())
            fail(tr("no valid answer for %1 ms (%2 bytes that are not GRBL lines)").arg(m_options.answerTimeout_ms).arg(m_bytesSinceValid));
        else
            fail(tr("no valid answer for %1 ms (last line: \"%2\")")
                     .arg(m_options.answerTimeout_ms)
                     .arg(grbl::printable(m_lastInvalid)));
        return;
    }
    if (m_writeStall.isValid() && m_writeStall.elapsed() > m_options.answerTimeout_ms)
        fail(tr("writes to %1 are not going out").arg(m_path));
}

void GrblLink::fail(const QString& why) {
    if (!m_port.isOpen()) return;
    close();
    emit lost(why);
}

}  // namespace rrr::drive

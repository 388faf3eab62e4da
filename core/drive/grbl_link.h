#pragma once
//! The serial line to a GRBL controller: lines out with GRBL's character-counting flow
//! control (never more than its 128-byte receive buffer in flight), each `ok`/`error:n`
//! matched to the line it answers, real-time bytes written at once, and a watchdog that
//! declares the line lost when no valid answer comes. Knows nothing of motion.

#include "drive/clock_timer.h"

#include <QByteArray>
#include <QObject>
#include <QSerialPort>
#include <QString>

#include <deque>
#include <functional>
#include <optional>

namespace rrr::drive {

//! One GRBL serial connection.
class GrblLink : public QObject {
    Q_OBJECT
public:
    struct Options {
        qint32 baud = 115200;
        //! Connected and no valid answer (or no write progress) for this long: lost [ms].
        int answerTimeout_ms = 2000;
        //! Clear HUPCL once open, so that closing the port keeps DTR up and the next
        //! open does not reboot an Arduino.
        bool keepDtr = false;
    };

    //! A line in the queue; `tag` is the owner's (what kind of command it is).
    struct Line {
        QByteArray text;
        int tag = 0;
        bool sync = false;  //!< send only into an empty buffer (EEPROM writes)
    };

    GrblLink(const QString& path, const Options& options, QObject* parent = nullptr);
    ~GrblLink() override;

    //! The watchdog's time (steadyClock() unless set).
    void setClock(const std::shared_ptr<const Clock>& clock);

    const QString& path() const { return m_path; }
    //! Opens and sets up the port; the reason on failure (nothing stays open).
    [[nodiscard]] std::optional<QString> open();
    void close();
    bool isOpen() const { return m_port.isOpen(); }

    //! Lines are written only while streaming (after GRBL's banner); queued before.
    void setStreaming(bool on);
    //! Queues a line (without its newline); the reason when GRBL could not take it.
    [[nodiscard]] std::optional<QString> send(const QByteArray& text, int tag, bool sync = false);
    //! Writes bytes at once, outside the line flow (real-time commands).
    void writeRealtime(const QByteArray& bytes);
    //! Forgets every queued and unanswered line (GRBL reset: its buffer is empty).
    void clear();
    //! Removes unsent lines for which `drop` holds; returns how many.
    int dropQueued(const std::function<bool(const Line&)>& drop);
    bool hasQueued(const std::function<bool(const Line&)>& match) const;
    //! Lines sent but not yet answered.
    bool hasUnanswered() const { return !m_inflight.empty(); }

    //! The owner understood a line: the watchdog is fed only by valid answers, so that
    //! garbage cannot keep a dead controller alive.
    void noteValidAnswer() {
        m_lastValid.start();
        m_bytesSinceValid = 0;
    }
    //! The owner could not make sense of `line`; named when the watchdog gives up.
    void noteInvalidAnswer(const QByteArray& line) { m_lastInvalid = line.left(60); }
    //! Arms the watchdog (after the banner); disarmed while connecting.
    void setWatchdog(bool on);

    int bufferedBytes() const { return m_inflightBytes; }
    qint64 bytesSent() const { return m_bytesSent; }
    //! Lines read since opening, answers and reports included.
    qint64 linesRead() const { return m_linesRead; }
    //! Native handle of the open port (for termios), -1 when closed.
    int handle() const;

signals:
    //! `line` (sent with `tag`) was answered `ok` (code 0) or `error:code`.
    void answered(const rrr::drive::GrblLink::Line& line, bool ok, int code);
    //! An `ok` or `error:n` with no line waiting for it.
    void unexpectedAnswer(bool ok, int code);
    //! Any other line (status, banner, alarm, message, setting), without its line end.
    void received(const QByteArray& line);
    //! The line is gone (port error, closed, silence, stalled writes, flood); it is closed.
    void lost(const QString& why);
    //! Bytes handed to the port: a command line (without its newline) or real-time bytes.
    void written(const QByteArray& bytes);
    //! Every line read, answers included, trimmed and before it is interpreted.
    void lineRead(const QByteArray& line);

private:
    void pump();
    //! False when the port was closed or the write failed (the link is then lost).
    bool writeBytes(const QByteArray& bytes);
    void onReadyRead();
    void onPortError(QSerialPort::SerialPortError error);
    void watchdog();
    void fail(const QString& why);

    QString m_path;
    Options m_options;
    QSerialPort m_port;
    ClockTimer m_watchdogTimer;
    ClockStopwatch m_lastValid;
    ClockStopwatch m_writeStall;
    QByteArray m_rx;
    std::deque<Line> m_outbox;
    std::deque<Line> m_inflight;
    int m_inflightBytes = 0;
    qint64 m_bytesSent = 0;
    qint64 m_linesRead = 0;
    bool m_streaming = false;
    bool m_watching = false;
    QByteArray m_lastInvalid;
    qint64 m_bytesSinceValid = 0;
};

}  // namespace rrr::drive

Q_DECLARE_METATYPE(rrr::drive::GrblLink::Line)

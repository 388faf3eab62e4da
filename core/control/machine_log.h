#pragma once
//! The machine log, what CNC senders call a console: every connection, line sent and answer
//! received (GRBL), state change, refusal, E-stop, clear, abort with its cause and outcome,
//! one line each with its time, backend and port. The studio and `rrr` append to the same
//! file ($XDG_STATE_HOME/rrr-studio/machine.log, else ~/.local/state/rrr-studio), opened
//! for each line so that both can write it at once; at the size limit it becomes
//! machine.log.1 (the one older file kept). A write that fails is reported once
//! (writeFailed) and never stops the machine: the entries are still kept and signalled.
//!
//! A line: `2026-12-25T07:00:49.123+01:00 grbl /dev/ttyACM0 sent G1X10F600` — ISO 8601
//! local time with its offset, the backend, the port ("-" for none), the kind, the text
//! (control characters escaped, so one event is always one line).

#include "drive/machine.h"
#include "drive/motion_outcome.h"

#include <QDateTime>
#include <QObject>
#include <QString>

#include <array>
#include <deque>
#include <functional>
#include <optional>

namespace rrr::control {

class MachineController;
class MachineSession;

//! What an entry is about.
enum class LogKind { Connection, Sent, Received, State, Refusal, Estop, Clear, Abort, Outcome, Message, Error };

//! Every kind, in the order above.
inline constexpr std::array<LogKind, 11> kLogKinds{LogKind::Connection, LogKind::Sent,  LogKind::Received, LogKind::State,
                                                   LogKind::Refusal,    LogKind::Estop, LogKind::Clear,    LogKind::Abort,
                                                   LogKind::Outcome,    LogKind::Message, LogKind::Error};

//! The word a kind is written as in the file ("sent", "abort", ...): never translated.
QString kindWord(LogKind kind);

//! One event.
struct LogEntry {
    QDateTime time;
    LogKind kind = LogKind::Message;
    QString backend;  //!< "simulated", "grbl", "parport"
    QString port;     //!< the device; empty for the simulation
    QString text;
    //! The entry as one line of the file (no line end).
    QString line() const;
};

//! Text made fit for one log line: control characters as \n, \r, \t or \xNN, and the
//! backslash doubled.
QString oneLine(const QString& text);

class MachineLog : public QObject {
    Q_OBJECT
public:
    //! The time of an entry.
    using Clock = std::function<QDateTime()>;
    //! The file is rotated when a line would take it past this size [bytes].
    static constexpr qint64 kRotateAt_bytes = 10 * 1024 * 1024;
    //! Entries kept in memory for a console [entries].
    static constexpr int kKeptEntries = 5000;

    //! Appends to `path`; empty: no file, the entries are only kept and signalled.
    explicit MachineLog(QString path, QObject* parent = nullptr);
    ~MachineLog() override;

    //! $XDG_STATE_HOME/rrr-studio/machine.log, or ~/.local/state/rrr-studio/machine.log.
    static QString defaultPath();
    const QString& path() const { return m_path; }

    //! For tests: another rotation size [bytes] and another clock.
    void setRotateAt(qint64 bytes) { m_rotateAt = bytes; }
    void setClock(Clock clock);

    //! Records what `controller`, its session and every machine the session drives do, for
    //! as long as they exist (the log may outlive them).
    void attach(control::MachineController* controller);

    //! Adds an entry for the machine attached last; written, kept and signalled.
    void record(LogKind kind, const QString& text);
    //! The latest entries, oldest first (at most kKeptEntries).
    const std::deque<LogEntry>& entries() const { return m_entries; }
    //! Why the last write failed; nullopt while writing works.
    const std::optional<QString>& writeFailure() const { return m_failure; }

signals:
    //! An entry was added.
    void recorded(const rrr::control::LogEntry& entry);
    //! Writing the file failed (reported once, until a write works again); the entries go
    //! on being kept and signalled.
    void writeFailed(const QString& why);

private:
    void attachMachine(control::MachineSession* session);
    void onState(drive::MachineState state);
    void onOutcome(const QString& what, const drive::MotionOutcome& outcome);
    void keep(const LogEntry& entry);
    //! Appends `line`; the reason when it could not.
    [[nodiscard]] std::optional<QString> append(const QString& line);

    QString m_path;
    qint64 m_rotateAt = kRotateAt_bytes;
    Clock m_clock;
    std::deque<LogEntry> m_entries;
    std::optional<QString> m_failure;
    QString m_backend = QStringLiteral("simulated");
    QString m_port;
    QString m_description;
    drive::MachineState m_state = drive::MachineState::Disconnected;
    drive::Machine* m_machine = nullptr;
};

}  // namespace rrr::control

Q_DECLARE_METATYPE(rrr::control::LogEntry)

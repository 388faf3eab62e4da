#include "control/machine_log.h"

#include "control/machine_controller.h"
#include "control/machine_memory.h"
#include "control/machine_session.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>

namespace rrr::control {

namespace {

QString backendWord(control::Backend backend) {
    switch (backend) {
    case control::Backend::Simulated: return QStringLiteral("simulated");
    case control::Backend::Grbl: return QStringLiteral("grbl");
    case control::Backend::Parport: return QStringLiteral("parport");
    }
    return QStringLiteral("unknown");
}

bool connectedState(drive::MachineState s) { return s != drive::MachineState::Disconnected && s != drive::MachineState::Connecting; }

QString escaped(char32_t c) {
    switch (c) {
    case '\n': return QStringLiteral("\\n");
    case '\r': return QStringLiteral("\\r");
    case '\t': return QStringLiteral("\\t");
    case '\\': return QStringLiteral("\\\\");
    default: return QStringLiteral("\\x%1").arg(static_cast<unsigned>(c), 2, 16, QChar('0'));
    }
}

//! The word of an outcome, as the CLI names it.
QString endWord(drive::MotionEnd end) {
    switch (end) {
    case drive::MotionEnd::Done: return QStringLiteral("done");
    case drive::MotionEnd::Cancelled: return QStringLiteral("cancelled");
    case drive::MotionEnd::Stopped: return QStringLiteral("stopped");
    case drive::MotionEnd::Aborted: return QStringLiteral("aborted");
    case drive::MotionEnd::Lost: return QStringLiteral("lost");
    }
    return QStringLiteral("unknown");
}

}  // namespace

QString kindWord(LogKind kind) {
    switch (kind) {
    case LogKind::Connection: return QStringLiteral("connection");
    case LogKind::Sent: return QStringLiteral("sent");
    case LogKind::Received: return QStringLiteral("received");
    case LogKind::State: return QStringLiteral("state");
    case LogKind::Refusal: return QStringLiteral("refusal");
    case LogKind::Estop: return QStringLiteral("estop");
    case LogKind::Clear: return QStringLiteral("clear");
    case LogKind::Abort: return QStringLiteral("abort");
    case LogKind::Outcome: return QStringLiteral("outcome");
    case LogKind::Message: return QStringLiteral("message");
    case LogKind::Error: return QStringLiteral("error");
    }
    return QStringLiteral("unknown");
}

QString oneLine(const QString& text) {
    QString out;
    out.reserve(text.size());
    for (char32_t c : text.toUcs4()) {
        if (c < 0x20 || c == 0x7f || c == '\\') out += escaped(c);
        else out += QString::fromUcs4(&c, 1);
    }
    return out;
}

QString LogEntry::line() const {
    // The offset written out: the file is read across time zones and clock changes.
    const QDateTime t = time.toOffsetFromUtc(time.offsetFromUtc());
    const QString where = port.isEmpty() ? QStringLiteral("-") : oneLine(port).replace(' ', QStringLiteral("\\x20"));
    return QStringLiteral("%1 %2 %3 %4 %5").arg(t.toString(Qt::ISODateWithMs), backend, where, kindWord(kind), oneLine(text));
}

MachineLog::MachineLog(QString path, QObject* parent) : QObject(parent), m_path(std::move(path)) {
    qRegisterMetaType<rrr::control::LogEntry>();
    m_clock = [] { return QDateTime::currentDateTime(); };
}

MachineLog::~MachineLog() = default;

QString MachineLog::defaultPath() { return control::MachineMemoryStore::defaultDirectory() + QStringLiteral("/machine.log"); }

void MachineLog::setClock(Clock clock) {
    if (clock) m_clock = std::move(clock);
}

void MachineLog::attach(control::MachineController* controller) {
    using control::MachineController;
    control::MachineSession* session = controller->session();
    attachMachine(session);
    connect(session, &control::MachineSession::machineChanged, this, [this, session] { attachMachine(session); });
    connect(controller, &MachineController::refused, this,
            [this](const QString& request, const drive::Refusal& r) { record(LogKind::Refusal, request + QStringLiteral(" refused: ") + r.text); });
    connect(controller, &MachineController::estopChanged, this, [this](bool latched) {
        // Latched while connecting: the controller has it from what was kept, not a new stop.
        if (latched) record(LogKind::Estop, connectedState(m_state) ? QStringLiteral("E-stop latched") : QStringLiteral("E-stop latched (kept from before)"));
        else record(LogKind::Clear, QStringLiteral("E-stop cleared"));
    });
    connect(controller, &MachineController::emergencyStopFinished, this, [this](const drive::RequestOutcome& o) {
        record(LogKind::Estop, (o.confirmed() ? QStringLiteral("E-stop confirmed: ") : QStringLiteral("E-stop NOT confirmed: ")) + o.detail);
    });
    connect(controller, &MachineController::motionFinished, this,
            [this](const drive::MotionOutcome& o) { onOutcome(QStringLiteral("motion"), o); });
    connect(controller, &MachineController::runFinished, this,
            [this](const drive::MotionOutcome& o, const control::RunProgress&) { onOutcome(QStringLiteral("run"), o); });
    connect(controller, &MachineController::zeroFinished, this, [this](const drive::RequestOutcome& o) {
        record(LogKind::Outcome, o.confirmed() ? QStringLiteral("set zero done") : QStringLiteral("set zero failed: ") + o.detail);
    });
    connect(controller, &MachineController::followChanged, this, [this](const FollowChange& change) {
        switch (change.kind) {
        case FollowChange::Kind::On: record(LogKind::State, QStringLiteral("follow on")); break;
        case FollowChange::Kind::Off: record(LogKind::State, QStringLiteral("follow off")); break;
        case FollowChange::Kind::Ended: record(LogKind::State, QStringLiteral("follow off: ") + change.why); break;
        }
    });
    connect(controller, &MachineController::notice, this,
            [this](const drive::Notice& n) { record(n.problem() ? LogKind::Error : LogKind::Message, n.text); });
}

void MachineLog::attachMachine(control::MachineSession* session) {
    using drive::Machine;
    if (m_machine) disconnect(m_machine, nullptr, this, nullptr);
    Machine* m = session->machine();
    m_machine = m;
    m_backend = backendWord(session->backend());
    m_port = m->portName();
    m_description = m->description();
    m_state = m->state();
    // The machine may go before the log (the log outlives the session in `rrr`).
    connect(m, &QObject::destroyed, this, [this, m] {
        if (m_machine == m) m_machine = nullptr;
    });
    connect(m, &Machine::stateChanged, this, &MachineLog::onState);
    connect(m, &Machine::traffic, this, [this](drive::LinkDirection d, const QByteArray& line) {
        // Bytes as Latin-1: whatever came over the line is shown, escaped by line().
        record(d == drive::LinkDirection::Sent ? LogKind::Sent : LogKind::Received, QString::fromLatin1(line));
    });
    connect(m, &Machine::error, this, [this](const QString& text) { record(LogKind::Error, text); });
    connect(m, &Machine::message, this, [this](const QString& text) { record(LogKind::Message, text); });
    connect(m, &Machine::homed, this, [this] { record(LogKind::Outcome, QStringLiteral("homing cycle done")); });
    connect(m, &Machine::configured, this, [this](const drive::RequestOutcome& o) {
        record(LogKind::Outcome, o.confirmed() ? QStringLiteral("configure done") : QStringLiteral("configure failed: ") + o.detail);
    });
}

void MachineLog::onState(drive::MachineState state) {
    using drive::MachineState;
    const MachineState was = m_state;
    m_state = state;
    if (state == was) return;
    if (state == MachineState::Connecting) {
        record(LogKind::Connection, QStringLiteral("connecting to ") + m_description);
    } else if (state == MachineState::Disconnected) {
        record(LogKind::Connection, QStringLiteral("disconnected from ") + m_description);
    } else if (!connectedState(was)) {
        record(LogKind::Connection, QStringLiteral("connected to %1 (%2)").arg(m_description, drive::stateName(state)));
    } else {
        record(LogKind::State, QStringLiteral("%1 -> %2").arg(drive::stateName(was), drive::stateName(state)));
    }
}

void MachineLog::onOutcome(const QString& what, const drive::MotionOutcome& o) {
    const bool plain = o.end == drive::MotionEnd::Done || o.end == drive::MotionEnd::Cancelled;
    QString text = what + ' ' + endWord(o.end);
    if (!o.detail.isEmpty()) text += QStringLiteral(": ") + o.detail;
    record(plain ? LogKind::Outcome : LogKind::Abort, text);
}

void MachineLog::record(LogKind kind, const QString& text) { keep(LogEntry{m_clock(), kind, m_backend, m_port, text}); }

void MachineLog::keep(const LogEntry& entry) {
    if (!m_path.isEmpty()) {
        if (const std::optional<QString> why = append(entry.line())) {
            const bool news = !m_failure;
            m_failure = why;
            if (news) {
                // Once: in the entries (for a console) and as a signal; the machine goes on.
                const QString text = tr("cannot write the machine log %1: %2; the machine goes on, unlogged").arg(m_path, *why);
                m_entries.push_back(LogEntry{entry.time, LogKind::Error, entry.backend, entry.port, text});
                if (static_cast<int>(m_entries.size()) > kKeptEntries) m_entries.pop_front();
                emit recorded(m_entries.back());
                emit writeFailed(text);
            }
        } else {
            m_failure.reset();
        }
    }
    m_entries.push_back(entry);
    if (static_cast<int>(m_entries.size()) > kKeptEntries) m_entries.pop_front();
    emit recorded(entry);
}

std::optional<QString> MachineLog::append(const QString& line) {
    const QByteArray bytes = line.toUtf8() + '\n';
    const QFileInfo info(m_path);
    if (!QDir().mkpath(info.absolutePath())) return tr("cannot create the folder %1").arg(info.absolutePath());
    if (info.exists() && info.isFile() && info.size() > 0 && info.size() + bytes.size() > m_rotateAt) {
        // The older half is kept once; whoever rotates first wins, the other appends.
        const QString older = m_path + QStringLiteral(".1");
        QFile::remove(older);
        if (!QFile::rename(m_path, older) && QFileInfo(m_path).size() + bytes.size() > m_rotateAt)
            return tr("cannot rotate it to %1").arg(older);
    }
    // Opened for each line: the studio and rrr append to the same file, and a rotation by
    // one of them is seen by the other at its next line.
    QFile file(m_path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Append | QIODevice::Unbuffered)) return file.errorString();
    if (file.write(bytes) != bytes.size()) return file.errorString();
    return std::nullopt;
}

}  // namespace rrr::control

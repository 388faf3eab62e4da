#include "control/machine_memory.h"

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>

#include <cmath>

namespace rrr::control {

namespace {

QString tr(const char* text) { return QCoreApplication::translate("rrr::control::MachineMemory", text); }

// A state file is a few hundred bytes; anything much larger is not one.
constexpr qint64 kMaxFileSize = 64 * 1024;

QJsonArray toArray(const drive::CrankDegrees& v) { return {v[0], v[1], v[2]}; }
QJsonArray toArray(const drive::Steps& v) {
    // As decimal text: JSON numbers are doubles, step counts are 64-bit.
    return {QString::number(v[0]), QString::number(v[1]), QString::number(v[2])};
}

bool readDegrees(const QJsonValue& value, drive::CrankDegrees& out) {
    const QJsonArray a = value.toArray();
    if (!value.isArray() || a.size() != 3) return false;
    for (int i = 0; i < 3; ++i) {
        if (!a[i].isDouble() || !std::isfinite(a[i].toDouble()) || std::abs(a[i].toDouble()) > 1e7) return false;
        out[i] = a[i].toDouble();
    }
    return true;
}

bool readSteps(const QJsonValue& value, drive::Steps& out) {
    const QJsonArray a = value.toArray();
    if (!value.isArray() || a.size() != 3) return false;
    for (int i = 0; i < 3; ++i) {
        bool ok = false;
        out[i] = a[i].toString().toLongLong(&ok);
        if (!ok) return false;
    }
    return true;
}

}  // namespace

MachineMemoryStore::MachineMemoryStore(QString directory) : m_dir(directory.isEmpty() ? defaultDirectory() : std::move(directory)) {}

QString MachineMemoryStore::defaultDirectory() {
    QString base = qEnvironmentVariable("XDG_STATE_HOME");
    // The XDG rule: only an absolute path counts.
    if (base.isEmpty() || !QDir::isAbsolutePath(base)) base = QDir::homePath() + QStringLiteral("/.local/state");
    return base + QStringLiteral("/rrr-studio");
}

QString MachineMemoryStore::pathFor(const QString& key) const {
    QString name;
    for (QChar c : key) name += (c.isLetterOrNumber() && c.unicode() < 128) || c == '.' || c == '-' ? c : QChar('_');
    const QByteArray hash = QCryptographicHash::hash(key.toUtf8(), QCryptographicHash::Sha1).toHex().left(8);
    return m_dir + QStringLiteral("/machine-") + name.left(80) + '-' + QString::fromLatin1(hash) + QStringLiteral(".json");
}

std::optional<MachineMemory> MachineMemoryStore::load(const QString& key, QString* problem) const {
    const QString path = pathFor(key);
    QFile file(path);
    if (!file.exists()) return std::nullopt;
    auto bad = [&](const QString& why) -> std::optional<MachineMemory> {
        if (problem) *problem = tr("ignoring %1: %2").arg(path, why);
        return std::nullopt;
    };
    if (!QFileInfo(path).isFile()) return bad(tr("not a regular file"));
    if (file.size() > kMaxFileSize) return bad(tr("larger than %1 bytes").arg(kMaxFileSize));
    if (!file.open(QIODevice::ReadOnly)) return bad(file.errorString());
    QJsonParseError err{};
    const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &err);
    if (err.error != QJsonParseError::NoError) return bad(tr("not JSON (%1)").arg(err.errorString()));
    const QJsonObject o = doc.object();
    if (o.value(QStringLiteral("key")).toString() != key) return bad(tr("it belongs to another machine"));
    MachineMemory m;
    if (!readDegrees(o.value(QStringLiteral("commanded_deg")), m.commanded)) return bad(tr("commanded_deg must be three finite numbers"));
    if (!readSteps(o.value(QStringLiteral("reported_steps")), m.reported)) return bad(tr("reported_steps must be three integers"));
    if (!o.value(QStringLiteral("zeroed")).isBool() || !o.value(QStringLiteral("estop")).isBool())
        return bad(tr("zeroed and estop must be true or false"));
    m.zeroed = o.value(QStringLiteral("zeroed")).toBool();
    m.estop = o.value(QStringLiteral("estop")).toBool();
    return m;
}

std::optional<QString> MachineMemoryStore::save(const QString& key, const MachineMemory& memory) const {
    if (!QDir().mkpath(m_dir)) return tr("cannot create %1").arg(m_dir);
    const QString path = pathFor(key);
    QJsonObject o;
    o[QStringLiteral("key")] = key;
    o[QStringLiteral("commanded_deg")] = toArray(memory.commanded);
    o[QStringLiteral("reported_steps")] = toArray(memory.reported);
    o[QStringLiteral("zeroed")] = memory.zeroed;
    o[QStringLiteral("estop")] = memory.estop;
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) return tr("cannot write %1: %2").arg(path, file.errorString());
    file.write(QJsonDocument(o).toJson());
    if (!file.commit()) return tr("cannot write %1: %2").arg(path, file.errorString());
    QString problem;
    const std::optional<MachineMemory> back = load(key, &problem);
    if (!back || !(*back == memory)) return tr("%1 did not read back as written%2").arg(path, problem.isEmpty() ? QString() : QStringLiteral(": ") + problem);
    return std::nullopt;
}

std::optional<QString> MachineMemoryStore::forget(const QString& key) const {
    const QString path = pathFor(key);
    QFile file(path);
    if (!file.exists()) return std::nullopt;
    if (!file.remove()) return tr("cannot remove %1: %2").arg(path, file.errorString());
    return std::nullopt;
}

}  // namespace rrr::control

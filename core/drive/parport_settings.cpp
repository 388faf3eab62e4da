#include "drive/parport_settings.h"

#include <QCoreApplication>
#include <QSettings>
#include <QStringList>

namespace rrr::drive {

QString driveModeName(DriveMode mode) {
    switch (mode) {
    case DriveMode::StepDir: return QStringLiteral("step-dir");
    case DriveMode::FullStep: return QStringLiteral("full-step");
    case DriveMode::HalfStep: return QStringLiteral("half-step");
    }
    return QStringLiteral("step-dir");
}

std::optional<DriveMode> parseDriveMode(const QString& text) {
    for (DriveMode m : {DriveMode::StepDir, DriveMode::FullStep, DriveMode::HalfStep})
        if (text.trimmed().compare(driveModeName(m), Qt::CaseInsensitive) == 0) return m;
    return std::nullopt;
}

QString parportProblemText(const ParportProblem& p) {
    // Spelled out for lupdate: the context is the one looked up at run time.
    using K = ParportProblem::Kind;
    switch (p.kind) {
    case K::NegativeTiming: return QCoreApplication::translate("rrr::drive::ParportConfig", "step timings must not be negative");
    case K::LongTiming: return QCoreApplication::translate("rrr::drive::ParportConfig", "step timings must be at most 10 ms");
    case K::PenSettle: return QCoreApplication::translate("rrr::drive::ParportConfig", "the pen's settle time must be 0 to 5 s");
    case K::NoSuchPin:
    case K::PinTwice: break;
    }
    QString what;
    switch (p.role) {
    case ParportProblem::Role::Step: what = QCoreApplication::translate("rrr::drive::ParportConfig", "M%1 step").arg(p.motor); break;
    case ParportProblem::Role::Direction:
        what = QCoreApplication::translate("rrr::drive::ParportConfig", "M%1 direction").arg(p.motor);
        break;
    case ParportProblem::Role::Phase:
        what = QCoreApplication::translate("rrr::drive::ParportConfig", "M%1 phase %2").arg(p.motor).arg(p.phase);
        break;
    case ParportProblem::Role::Pen: what = QCoreApplication::translate("rrr::drive::ParportConfig", "pen"); break;
    }
    if (p.kind == K::NoSuchPin) return QCoreApplication::translate("rrr::drive::ParportConfig", "%1: no such pin").arg(what);
    return QCoreApplication::translate("rrr::drive::ParportConfig", "%1: pin %2 is used twice").arg(what, QString::fromStdString(p.pin));
}

std::optional<QString> validateParport(const ParportConfig& config) {
    if (const std::optional<ParportProblem> p = config.problem()) return parportProblemText(*p);
    return std::nullopt;
}

namespace {

void readPin(QSettings& s, const QString& key, Pin& pin) {
    if (!s.contains(key)) return;
    if (auto p = parsePin(s.value(key).toString().trimmed().toStdString())) pin = *p;
}

void readTime(QSettings& s, const QString& key, std::int64_t& value, qlonglong max = 10000000) {
    bool ok = false;
    const qlonglong v = s.value(key, static_cast<qlonglong>(value)).toLongLong(&ok);
    if (ok && v >= 0 && v <= max) value = v;
}

}  // namespace

ParportConfig loadParportConfig(QSettings& s) {
    ParportConfig c;
    s.beginGroup(QStringLiteral("drive/parport"));
    c.device = s.value(QStringLiteral("device"), QString::fromStdString(c.device)).toString().toStdString();
    if (auto m = parseDriveMode(s.value(QStringLiteral("mode"), driveModeName(c.mode)).toString())) c.mode = *m;
    for (int i = 0; i < 3; ++i) {
        readPin(s, QStringLiteral("step%1").arg(i + 1), c.step[i]);
        readPin(s, QStringLiteral("dir%1").arg(i + 1), c.dir[i]);
        for (int k = 0; k < 4; ++k) readPin(s, QStringLiteral("phase%1_%2").arg(i + 1).arg(k + 1), c.phase[i][k]);
    }
    readTime(s, QStringLiteral("stepLength_ns"), c.stepLength_ns);
    readTime(s, QStringLiteral("stepSpace_ns"), c.stepSpace_ns);
    readTime(s, QStringLiteral("dirSetup_ns"), c.dirSetup_ns);
    readTime(s, QStringLiteral("dirHold_ns"), c.dirHold_ns);
    c.realtime = s.value(QStringLiteral("realtime"), c.realtime).toBool();
    // "none" (or nothing) for no pen output.
    if (auto p = parsePin(s.value(QStringLiteral("pen")).toString().trimmed().toStdString())) c.pen = *p;
    readTime(s, QStringLiteral("penSettle_ns"), c.penSettle_ns, 5000000000LL);
    s.endGroup();
    // Pins read one by one may clash (hand edits): then the defaults are safer.
    if (c.validate()) {
        ParportConfig d;
        d.device = c.device;
        return d;
    }
    return c;
}

void saveParportConfig(QSettings& s, const ParportConfig& c) {
    s.beginGroup(QStringLiteral("drive/parport"));
    s.setValue(QStringLiteral("device"), QString::fromStdString(c.device));
    s.setValue(QStringLiteral("mode"), driveModeName(c.mode));
    for (int i = 0; i < 3; ++i) {
        s.setValue(QStringLiteral("step%1").arg(i + 1), QString::fromStdString(pinName(c.step[i])));
        s.setValue(QStringLiteral("dir%1").arg(i + 1), QString::fromStdString(pinName(c.dir[i])));
        for (int k = 0; k < 4; ++k)
            s.setValue(QStringLiteral("phase%1_%2").arg(i + 1).arg(k + 1), QString::fromStdString(pinName(c.phase[i][k])));
    }
    s.setValue(QStringLiteral("stepLength_ns"), static_cast<qlonglong>(c.stepLength_ns));
    s.setValue(QStringLiteral("stepSpace_ns"), static_cast<qlonglong>(c.stepSpace_ns));
    s.setValue(QStringLiteral("dirSetup_ns"), static_cast<qlonglong>(c.dirSetup_ns));
    s.setValue(QStringLiteral("dirHold_ns"), static_cast<qlonglong>(c.dirHold_ns));
    s.setValue(QStringLiteral("realtime"), c.realtime);
    s.setValue(QStringLiteral("pen"), c.pen ? QString::fromStdString(pinName(*c.pen)) : QStringLiteral("none"));
    s.setValue(QStringLiteral("penSettle_ns"), static_cast<qlonglong>(c.penSettle_ns));
    s.endGroup();
}

}  // namespace rrr::drive

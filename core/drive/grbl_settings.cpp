#include "drive/grbl_settings.h"

#include "drive/grbl_machine.h"

#include <QSettings>

#include <cmath>

namespace rrr::drive {

std::optional<QString> GrblSettings::validate() const {
    if (!std::isfinite(penSettle_s) || penSettle_s < 0.0 || penSettle_s > kMaxPenSettle_s)
        return QCoreApplication::translate("rrr::drive::GrblSettings", "the pen's settle time must be 0 to %1 s").arg(kMaxPenSettle_s);
    return std::nullopt;
}

GrblSettings loadGrblSettings(QSettings& settings) {
    GrblSettings g;
    bool ok = false;
    const double settle = settings.value(QStringLiteral("drive/grbl/penSettle_s"), g.penSettle_s).toDouble(&ok);
    GrblSettings read = g;
    read.penSettle_s = settle;
    read.keepDtr = settings.value(QStringLiteral("drive/grbl/keepDtr"), g.keepDtr).toBool();
    // A hand-edited file must not make the drive misbehave.
    return ok && !read.validate() ? read : g;
}

void saveGrblSettings(QSettings& settings, const GrblSettings& grbl) {
    settings.setValue(QStringLiteral("drive/grbl/penSettle_s"), grbl.penSettle_s);
    settings.setValue(QStringLiteral("drive/grbl/keepDtr"), grbl.keepDtr);
}

}  // namespace rrr::drive

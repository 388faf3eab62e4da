#pragma once
//! The GRBL backend's settings kept in QSettings ("drive/grbl/..."), beside the motor and
//! parallel-port settings: the pen's settle time after each M3/M5, and whether DTR stays up
//! when the port closes.

#include <QCoreApplication>
#include <QString>

#include <optional>

class QSettings;

namespace rrr::drive {

struct GrblSettings {
    //! GrblOptions::penSettle_s [s], 0 to kMaxPenSettle_s.
    double penSettle_s = 0.15;
    //! GrblOptions::keepDtr: an Arduino is not reset when the port closes (nor, on most
    //! systems, when it opens again).
    bool keepDtr = false;

    //! Why the settings cannot be used, naming the field, or nullopt.
    [[nodiscard]] std::optional<QString> validate() const;
    bool operator==(const GrblSettings&) const = default;
};

//! Reads the settings; a missing or invalid key keeps its default.
GrblSettings loadGrblSettings(QSettings& settings);
void saveGrblSettings(QSettings& settings, const GrblSettings& grbl);

}  // namespace rrr::drive

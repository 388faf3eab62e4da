#pragma once
//! What the drive remembers of a machine between runs, one small JSON file per port in
//! the user's state directory ($XDG_STATE_HOME/rrr-studio, else ~/.local/state/rrr-studio).

#include "drive/motor_settings.h"

#include <QString>

#include <optional>

namespace rrr::control {

//! The remembered state of one machine.
struct MachineMemory {
    //! Commanded crank angles [°]: exact, never rounded to steps.
    drive::CrankDegrees commanded{};
    //! The step counts the machine reported when this was saved: the commanded angles
    //! are used again only while the machine still reports these.
    drive::Steps reported{};
    //! False after a fresh boot or reset until Set zero or homing.
    bool zeroed = true;
    //! The E-stop latch.
    bool estop = false;
    bool operator==(const MachineMemory&) const = default;
};

//! Reads and writes MachineMemory files.
class MachineMemoryStore {
public:
    //! `directory` empty: the user's state directory.
    explicit MachineMemoryStore(QString directory = {});

    //! $XDG_STATE_HOME/rrr-studio, or ~/.local/state/rrr-studio.
    static QString defaultDirectory();
    const QString& directory() const { return m_dir; }
    //! The file for a machine key ("grbl:/dev/ttyACM0").
    QString pathFor(const QString& key) const;

    //! The memory of `key`; nullopt when there is none. An unreadable file is reported in
    //! `problem` (and ignored).
    std::optional<MachineMemory> load(const QString& key, QString* problem = nullptr) const;
    //! Writes atomically and reads the file back; the reason when that failed.
    [[nodiscard]] std::optional<QString> save(const QString& key, const MachineMemory& memory) const;
    //! Removes the memory of `key` (nothing when there is none); the reason when it stays.
    [[nodiscard]] std::optional<QString> forget(const QString& key) const;

private:
    QString m_dir;
};

}  // namespace rrr::control

// The machine memory file of one port, as the drive reads it at connect: any bytes are
// either ignored with a reason or give a memory that saves and loads back unchanged.

#include "control/machine_memory.h"

#include <QFile>
#include <QTemporaryDir>

#include <cmath>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using rrr::control::MachineMemory;
    using rrr::control::MachineMemoryStore;
    static const QTemporaryDir dir;
    static const MachineMemoryStore store(dir.path());
    // The seed corpus's files belong to this key.
    static const QString key = QStringLiteral("grbl:/dev/ttyACM0");
    if (!dir.isValid()) __builtin_trap();

    QFile file(store.pathFor(key));
    if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate)) __builtin_trap();
    if (file.write(reinterpret_cast<const char*>(data), static_cast<qint64>(size)) != static_cast<qint64>(size))
        __builtin_trap();
    file.close();

    QString problem;
    const std::optional<MachineMemory> memory = store.load(key, &problem);
    if (!memory) {
        if (problem.isEmpty()) __builtin_trap();  // an ignored file always says why
        return 0;
    }
    if (!problem.isEmpty()) __builtin_trap();
    for (double deg : memory->commanded)
        if (!std::isfinite(deg)) __builtin_trap();
    // What was read is what a save writes and reads back (save checks that itself).
    if (store.save(key, *memory)) __builtin_trap();
    if (store.load(key) != memory) __builtin_trap();
    return 0;
}

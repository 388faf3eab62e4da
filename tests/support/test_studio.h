#pragma once
//! The studio for window tests, wired as main() wires it (rrr::studio::Studio): the model, the
//! machine with its controller, log, runs and E-stop, the path and its ink, the named poses,
//! the history, the camera, and the windows over them. Nothing is kept between runs: no
//! session settings, no machine memory, the machine log in a folder of its own.

#include "studio.h"

#include <QTemporaryDir>

namespace rrr::test {

inline studio::Studio::Options studioOptions(const QTemporaryDir& logDir) {
    studio::Studio::Options o;
    o.machineLog = logDir.filePath(QStringLiteral("machine.log"));
    o.persistSession = false;
    o.memory = std::nullopt;
    return o;
}

//! The model and the studio over it, in the order they must go.
struct TestStudio {
    QTemporaryDir logDir;
    RobotModel model;
    studio::Studio studio{&model, studioOptions(logDir)};
};

}  // namespace rrr::test

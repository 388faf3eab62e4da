#pragma once
//! What the studio remembers between runs (QSettings): the robot's source and the last pose.

#include <QSettings>
#include <QString>

namespace rrr {
class RobotModel;
}

namespace rrr::studio {

//! Stores where the robot came from (preset name or file) and the current pose and mode.
void saveSession(QSettings& settings, const RobotModel& model, const QString& robotSource);

//! Loads the remembered robot, working mode and pose into the model and returns the robot's
//! source. Anything that no longer works (a moved file, a pose the robot cannot reach) is
//! skipped: the thesis robot, or the home pose, is used instead.
QString restoreSession(const QSettings& settings, RobotModel& model);

}  // namespace rrr::studio

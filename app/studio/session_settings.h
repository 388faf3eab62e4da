#pragma once
//! What the studio remembers between runs (QSettings): the robot's source and the last pose.

#include <QSettings>
#include <QString>

class QWidget;

namespace rrr {
class RobotModel;
}

namespace rrr::studio {

//! Stores where the model's robot came from (preset name or file) and its pose and mode.
void saveSession(QSettings& settings, const RobotModel& model);

//! Loads the remembered robot (with its source), working mode and pose into the model.
//! Anything that no longer works (a moved file, a pose the robot cannot reach) is skipped:
//! the thesis robot, or the home pose, is used instead.
void restoreSession(const QSettings& settings, RobotModel& model);

//! Gives `window` the place and size of `previous` (the window it replaces, shown): its
//! client geometry, not a saved frame geometry, which a window manager would offset by its
//! title bar each time.
void placeLike(QWidget& window, const QWidget& previous);

//! Moves and, if it must, shrinks a top-level window so that all of it (title bar to status
//! bar) lies inside the available area of the screen it is on (else the primary screen).
void keepOnScreen(QWidget& window);

}  // namespace rrr::studio

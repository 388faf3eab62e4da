#pragma once
//! Set zero from camera: the platform pose averaged over the feed's last frames (never a
//! single frame) solved in the working mode the machine runs in, its cranks declared as the
//! machine's present position (the first turn, [0°, 360°), as Set zero at the model does).
//! Refused while the average is not full or its σ is above vision::checkAverage's limits.

#include "control/machine_controller.h"

#include "kinematics/robot.h"
#include "kinematics/types.h"

#include <QCoreApplication>
#include <QString>

#include <optional>
#include <variant>

namespace rrr {

class CameraFeed;

class CameraZero {
    Q_DECLARE_TR_FUNCTIONS(rrr::CameraZero)

public:
    //! The cranks [°, first turn] of `measured` in `mode`, or why there are none (the chain
    //! that cannot reach it and by how much).
    static std::variant<drive::CrankDegrees, QString> cranksFor(const Robot& robot, const WorkingMode& mode,
                                                                const Pose& measured);
    //! Why Set zero from camera cannot be done now (no machine, no fresh measurement, an
    //! average not yet full or too uncertain for `robot`), or nothing when it may be tried.
    [[nodiscard]] static std::optional<QString> unavailable(const control::MachineController& controller, const CameraFeed& feed,
                                              const Robot& robot);
    //! Checks, solves and calls setZero; the reason when refused (nothing was sent then).
    //! On success the controller's zeroFinished() tells how it ended.
    [[nodiscard]] static std::optional<QString> apply(control::MachineController& controller, const CameraFeed& feed,
                                                      const Robot& robot, const WorkingMode& mode);
};

}  // namespace rrr

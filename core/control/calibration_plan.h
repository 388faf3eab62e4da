#pragma once
//! Where a machine can take calibration samples: designCalibrationPoses' options for the
//! machine as it stands — the motors' soft limits, and only poses that a checked crank move
//! reaches from the present configuration and comes back from (the collector's way round a
//! refused move goes through it) — plus whatever further test the caller has (the camera
//! sees the platform).
//! What `rrr calibrate collect` and the studio's robot calibration both plan with.

#include "control/machine_controller.h"

#include "kinematics/calibration_design.h"

#include <functional>
#include <optional>
#include <string>

namespace rrr::control {

//! The options, or nullopt (with `why`) when the machine's commanded cranks do not assemble
//! the robot in `mode`. `hint` picks the assembly they stand in (they may assemble the robot
//! twice in one working mode): the configuration nearest it. A pose is admissible when the
//! checked move from there reaches it, ends at it (not in another assembly of its cranks) and
//! has a checked move back to the start. The admissibility test holds copies only: it may
//! run on any thread.
std::optional<CalibrationDesignOptions> machineDesignOptions(const MachineController& controller, const Robot& robot,
                                                             const Pose& hint, const WorkingMode& mode, int count,
                                                             std::function<bool(const Pose&)> alsoAdmissible, std::string* why);

}  // namespace rrr::control

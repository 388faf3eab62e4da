#pragma once
//! Checks a Cartesian jog of the platform before anything moves: the straight path from
//! the machine's configuration to the target pose must stay in the workspace, away from
//! singularities and in one working mode.

#include "kinematics/inverse.h"
#include "kinematics/jacobian.h"

#include <QString>

#include <optional>

namespace rrr {

//! Outcome of planCartesianJog().
struct CartesianPlan {
    std::optional<Cranks> cranks;  //!< target crank angles when the jog is allowed
    QString refusal;               //!< why not, when it is refused
};

//! Plans a jog from `from` (a closed configuration, e.g. the machine's) to `to`, keeping
//! working mode `mode`. At least `samples` intermediate poses are checked along the way
//! (more on long paths).
CartesianPlan planCartesianJog(const Robot& robot, const Configuration& from, const Pose& to,
                               const WorkingMode& mode, int samples = 24);

}  // namespace rrr

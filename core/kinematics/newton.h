#pragma once
//! Newton's method on the three closure equations |B_i − C_i|² = link_i² in (x, y, φ)
//! for fixed cranks, and the pieces of a direct solve shared by the direct and the tracking
//! solvers.

#include "forward.h"
#include "robot.h"

namespace rrr::detail {

//! Fixed cranks with their vectors c_i and tips C_i, computed once per direct solve.
struct CrankFrame {
    Cranks cranks;
    std::array<Vec2, 3> vecs;  //!< c_i = C_i − A_i
    std::array<Vec2, 3> tips;  //!< C_i
};
CrankFrame crankFrame(const Robot& robot, const Cranks& cranks);

struct NewtonOutcome {
    bool converged = false;
    int iterations = 0;
    double residual = 0.0;  //!< max_i | |B_i − C_i|² − l_i² | / (2 l_i) ≈ length error
    //! det of the closure Jacobian at the last evaluated pose: the sign of det A (each row
    //! is A's row divided by its link length), which tells the assembly branch.
    double jacobianDet = 0.0;
};

//! Iterates from `pose` (updated in place). `maxStep` limits the step (relative to the robot
//! size for x, y; radians for φ) so that a far start cannot jump to another branch.
NewtonOutcome newtonPolish(const Robot& robot, const CrankFrame& frame, Pose& pose, int maxIterations,
                           double maxStep = 1e300);

//! completeForward (forward.h) for a crank frame already computed.
FkSolution completeForward(const Robot& robot, const Pose& pose, const CrankFrame& frame);

}  // namespace rrr::detail

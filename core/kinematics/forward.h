#pragma once
//! Direct position problem: three crank angles → every real assembly mode.
//!
//! With the crank tips C_i fixed, joint B_i lies on the circle of radius link_i around C_i:
//! the 3-RPR direct problem. Eliminating the position leaves a trigonometric polynomial of
//! degree 3 in φ (six roots at most); it is solved as a sextic in a half-angle variable
//! taken about a point well away from any root, so φ = 180° is an ordinary value, and
//! tangential (double) roots are found at the critical points of the polynomial.

#include "jacobian.h"

namespace rrr {

struct FkSolution {
    Pose pose;
    ChainAngles angles;     //!< the given cranks and the computed link angles
    WorkingMode mode;
    double residual = 0.0;  //!< max over chains of | |B_i − C_i| − link_i | [robot units]
    SingularityMeasure measure;
    SingularityKind singular = SingularityKind::None;
};

struct FkResult {
    //! Ok / Degraded (some solution near a singularity) / Unreachable (no assembly mode) /
    //! InvalidInput (non-finite cranks, or a degenerate case with a continuum of solutions).
    Status status = Status::InvalidInput;
    SmallVec<FkSolution, 6> solutions;  //!< ordered by φ in [0, 2π)
};

FkResult solveForward(const Robot& robot, const Cranks& cranks);

//! The closed configuration with a given pose and cranks: link angles, mode, residual and
//! singularity measures. Shared by the direct solvers.
FkSolution completeForward(const Robot& robot, const Pose& pose, const Cranks& cranks);

}  // namespace rrr

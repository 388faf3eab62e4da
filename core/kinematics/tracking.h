#pragma once
//! Tracking direct solver for live dragging: Newton from the previous configuration.

#include "forward.h"

namespace rrr {

struct TrackResult {
    //! Ok / Degraded: solved on the same assembly branch. Unreachable: Newton found no
    //! assembly near the previous one, or it would have to cross a type-II singularity
    //! (change of assembly branch); `reason` says which.
    Status status = Status::InvalidInput;
    FkSolution solution;  //!< valid when Ok or Degraded
    int iterations = 0;
    enum class Reason { None, NoConvergence, BranchChange, InvalidInput } reason = Reason::None;
};

//! Solves the direct problem for `cranks` starting from `previous` (a closed configuration,
//! e.g. the last solution). The result stays on the assembly branch of `previous`.
TrackResult trackForward(const Robot& robot, const Configuration& previous, const Cranks& cranks);

}  // namespace rrr

#pragma once
//! Inverse position problem: platform pose → the six joint angles, in closed form.

#include "jacobian.h"

namespace rrr {

//! Why a chain cannot reach its platform joint.
struct ChainFailure {
    int chain = 0;  //!< 0..2
    //! Distance |B_i − A_i| minus the nearest reachable distance: > 0 too far (beyond
    //! crank + link), < 0 too close (inside |crank − link|). In robot units.
    double excess = 0.0;
};

//! One inverse solution.
struct IkSolution {
    WorkingMode mode;
    ChainAngles angles;
    double residual = 0.0;  //!< max over chains of | |B_i − C_i| − link_i | [robot units]
    SingularityMeasure measure;
    SingularityKind singular = SingularityKind::None;
};

struct IkResult {
    Status status = Status::InvalidInput;
    SmallVec<IkSolution, 8> solutions;      //!< all modes, ordered by mode index
    SmallVec<ChainFailure, 3> unreachable;  //!< filled when status is Unreachable
};

//! All working modes (up to 8) for a pose.
IkResult solveInverse(const Robot& robot, const Pose& pose);

struct IkModeResult {
    Status status = Status::InvalidInput;
    IkSolution solution;                    //!< valid when status is Ok or Degraded
    SmallVec<ChainFailure, 3> unreachable;  //!< filled when status is Unreachable
};

//! One chosen working mode.
IkModeResult solveInverse(const Robot& robot, const Pose& pose, const WorkingMode& mode);

//! Working mode of a closed configuration (sign of crank × link per chain).
WorkingMode workingModeOf(const ChainAngles& angles);

namespace detail {

//! The two builds of the inverse solver, from one source: plain double code, one chain at a
//! time, and the three chains in the lanes of one AVX2 vector (x86-64 CPUs with AVX2 and FMA;
//! the answers differ from the scalar ones by rounding only). solveInverse takes the vector
//! build where the CPU has it; both are reachable here for tests and benchmarks.
enum class InverseKernel { Scalar, Avx2 };

//! Whether this build and this CPU can run the kernel.
bool kernelAvailable(InverseKernel kernel);

//! solveInverse with the given kernel; the scalar one where Avx2 is not available.
IkModeResult solveInverse(InverseKernel kernel, const Robot& robot, const Pose& pose, const WorkingMode& mode);
IkResult solveInverse(InverseKernel kernel, const Robot& robot, const Pose& pose);

}  // namespace detail

}  // namespace rrr

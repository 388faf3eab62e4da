#pragma once
//! Inverse position problem for many poses per call, for maps over the task plane.
//!
//! The same closed form as inverse.h (crank and link from the triangle A_i, C_i, B_i) with
//! the poses in the lanes of a vector instead of the chains: eight poses at a time in one
//! AVX-512 vector on x86-64 CPUs with AVX-512 (F, DQ, VL), four in one AVX2 vector on those
//! with AVX2 and FMA, one at a time elsewhere. Angles and both
//! singularity measures agree with solveInverse() to rounding; a pose within rounding of a
//! reach limit may be reported either way.

#include "robot.h"

#include <cstddef>

namespace rrr {

//! Poses as arrays (structure of arrays). With `phi` null every pose has the angle `fixedPhi`.
struct PoseArrays {
    const double* x = nullptr;
    const double* y = nullptr;
    const double* phi = nullptr;  //!< [rad], or null
    double fixedPhi = 0.0;        //!< [rad], used when `phi` is null
    std::size_t count = 0;
    //! Optional, for the crank rates: the poses' first and second derivatives (x′, y′, φ′) and
    //! (x″, y″, φ″) with respect to some parameter (time, or the length along a path).
    const double* d1[3] = {nullptr, nullptr, nullptr};
    const double* d2[3] = {nullptr, nullptr, nullptr};
};

//! Where the results go: arrays of `count` entries, each optional (null: not computed).
//! Unreachable poses get NaN in every array but `reachable`.
struct IkBatchOutput {
    double* crank[3] = {nullptr, nullptr, nullptr};  //!< θ1, θ3, θ5 [rad], in (−π, π]
    double* link[3] = {nullptr, nullptr, nullptr};   //!< θ2, θ4, θ6 [rad], in (−π, π]
    double* typeI = nullptr;         //!< SingularityMeasure::typeI
    double* typeII = nullptr;        //!< SingularityMeasure::typeII
    //! typeII with the sign of det A: its zero crossings are the type II singularity curves.
    double* typeIISigned = nullptr;
    //! Inverse condition number 1/κ₂ of the Jacobian (ẋ, ẏ, size·φ̇) → θ̇, lengths in units
    //! of the robot size: 1 isotropic, 0 singular (either type).
    double* dexterity = nullptr;
    unsigned char* reachable = nullptr;  //!< 1 reachable in the mode, 0 not
    //! θ′ and θ″ of each crank from the poses' d1 and d2 (chain_rates.h), computed only when all
    //! six derivative inputs and all six of these are given. NaN where unreachable and where
    //! the chain is at a type I singularity (its closeness below 1e-10: c × l ≈ 0).
    double* crankD1[3] = {nullptr, nullptr, nullptr};
    double* crankD2[3] = {nullptr, nullptr, nullptr};
};

//! Solves every pose of `poses` in working mode `mode`. Non-finite poses are unreachable.
void solveInverseBatch(const Robot& robot, const PoseArrays& poses, const WorkingMode& mode, const IkBatchOutput& out);

//! 1/κ₂ of a 3×3 matrix M given by G = M·Mᵀ's upper triangle (g00, g01, g02, g11, g12, g22)
//! and det M: √(λmin/λmax) of G, the smallest eigenvalue taken from det M so that it keeps
//! its digits near a singularity.
double inverseConditionNumber(double g00, double g01, double g02, double g11, double g12, double g22, double detM);

namespace detail {

//! The builds of the batch, from one source; solveInverseBatch takes the widest the CPU has.
enum class BatchKernel { Scalar, Avx2, Avx512 };

//! Whether this build and this CPU can run the kernel.
bool kernelAvailable(BatchKernel kernel);
//! The kernel solveInverseBatch runs here.
BatchKernel widestKernel();
//! "scalar", "AVX2", "AVX-512".
const char* kernelName(BatchKernel kernel);

//! solveInverseBatch with the given kernel, for tests and benchmarks; the widest available one
//! not wider than it.
void solveInverseBatch(BatchKernel kernel, const Robot& robot, const PoseArrays& poses, const WorkingMode& mode,
                       const IkBatchOutput& out);

}  // namespace detail

}  // namespace rrr

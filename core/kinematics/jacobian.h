#pragma once
//! Compact velocity model A·ẋ = B·θ̇ and the singularity measures built on it.
//!
//! For chain i with crank vector c_i = C_i − A_i, link vector L_i = B_i − C_i and platform
//! arm e_i = R(φ)·b_i, differentiating |B_i − C_i|² = l_i² gives
//!   L_i·ṗ + (e_i × L_i)·ω = (c_i × L_i)·θ̇_i,
//! so row i of A is [L_ix, L_iy, e_i × L_i] and B = diag(c_i × L_i), with ẋ = (ẋ, ẏ, φ̇).

#include "robot.h"

#include <Eigen/Core>

namespace rrr {

//! Joint positions of one configuration, the common input of the differential models.
struct Configuration {
    Pose pose;
    ChainAngles angles;
};

struct Jacobians {
    Eigen::Matrix3d A;  //!< rows [L_ix, L_iy, e_i × L_i]
    Eigen::Matrix3d B;  //!< diag(c_i × L_i)
};

//! A and B for a configuration. Uses the link angles, so it is valid for any
//! configuration that closes (from either position solver).
Jacobians jacobians(const Robot& robot, const Configuration& config);

//! A and B from the crank vectors c_i, link vectors L_i and platform arms e_i = R(φ)·b_i.
Jacobians jacobians(const std::array<Vec2, 3>& crankVecs, const std::array<Vec2, 3>& linkVecs,
                    const std::array<Vec2, 3>& arms);

//! Unit-free closeness to the two singularity types, each in [0, 1]; 0 is singular.
struct SingularityMeasure {
    //! Type I (det B → 0): min over chains of |sin| of the crank–link angle.
    double typeI = 1.0;
    //! Type II (det A → 0): |det A| with each row of A scaled to unit length, where the
    //! moment column is divided by the robot size. By Hadamard's inequality it is ≤ 1.
    double typeII = 1.0;
    //! Chain (0..2) with the smallest type-I measure.
    int typeIChain = 0;
};

//! Below this closeness a solution is reported as `Degraded` (about 1.1° for type I).
constexpr double kSingularThreshold = 0.02;

//! Both measures of a configuration. typeII does not change when a row of A is multiplied
//! by a non-zero number (rows are normalised), so callers may pass rows in any scale.
SingularityMeasure singularityMeasure(const Robot& robot, const Jacobians& j);

//! The nearer singularity if it is below kSingularThreshold, else None.
SingularityKind classify(const SingularityMeasure& m);

}  // namespace rrr

#pragma once
//! Compact velocity model A·ẋ = B·θ̇ and the singularity measures built on it.
//!
//! For chain i with crank vector c_i = C_i − A_i, link vector L_i = B_i − C_i and platform
//! arm e_i = R(φ)·b_i, differentiating |B_i − C_i|² = l_i² gives
//!   L_i·ṗ + (e_i × L_i)·ω = (c_i × L_i)·θ̇_i,
//! so row i of A is [L_ix, L_iy, e_i × L_i] and B = diag(c_i × L_i), with ẋ = (ẋ, ẏ, φ̇).

#include "robot.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>

namespace rrr {

struct Jacobians {
    Eigen::Matrix3d A;  //!< rows [L_ix, L_iy, e_i × L_i]
    Eigen::Matrix3d B;  //!< diag(c_i × L_i)
};

//! The vectors the model is written in, per chain: crank c_i = C_i − A_i, link
//! L_i = B_i − C_i and platform arm e_i = R(φ)·b_i [robot units].
struct ChainVectors {
    std::array<Vec2, 3> crank, link, arm;
};

//! The chain vectors of a configuration, from its crank and link angles and φ.
ChainVectors chainVectors(const Robot& robot, const Configuration& config);

//! A and B for a configuration. Uses the link angles, so it is valid for any
//! configuration that closes (from either position solver).
Jacobians jacobians(const Robot& robot, const Configuration& config);

//! A and B from the crank vectors c_i, link vectors L_i and platform arms e_i = R(φ)·b_i.
Jacobians jacobians(const std::array<Vec2, 3>& crankVecs, const std::array<Vec2, 3>& linkVecs,
                    const std::array<Vec2, 3>& arms);

//! The platform rate ẋ = A⁻¹·B·θ̇ for crank rates θ̇ (LU with partial pivoting). Not finite,
//! or meaningless, where A is singular: check singularityMeasure() first.
Eigen::Vector3d platformRate(const Jacobians& j, const Eigen::Vector3d& crankRates);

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

namespace detail {

//! Both measures from A and the diagonal of B in units of the robot size (Robot::ChainTable's):
//! rows of A may carry any factor near 1 (typeII does not change when a row is multiplied by
//! a non-zero number: rows are normalised), and |bDiag[i]| = |c_i × L_i| / size². Inline: the
//! inverse solver calls it once per solution.
inline SingularityMeasure singularityMeasure(const Robot::ChainTable& table, const Eigen::Matrix3d& A,
                                             const Eigen::Vector3d& bDiag) {
    SingularityMeasure m;
    m.typeI = 2.0;
    for (int i = 0; i < 3; ++i) {
        // |c × L| / (|c| |L|) = |sin| of the crank–link angle; |L| = link, |c| = crank.
        const double v = std::abs(bDiag[i]) * table.invCrankLink[i];
        if (v < m.typeI) {
            m.typeI = v;
            m.typeIChain = i;
        }
    }
    // A loop closed to within its residual (|L| a few 1e-10 off the link) can put |sin| that
    // much above 1; the measure is in [0, 1].
    m.typeI = std::min(m.typeI, 1.0);
    // det of A (its moment column in units of the size) with each row scaled to unit length:
    // det(A) divided by the product of the row norms.
    double normProduct = 1.0;
    for (int i = 0; i < 3; ++i) normProduct *= A(i, 0) * A(i, 0) + A(i, 1) * A(i, 1) + A(i, 2) * A(i, 2);
    const double det = A(0, 0) * (A(1, 1) * A(2, 2) - A(1, 2) * A(2, 1)) -
                       A(0, 1) * (A(1, 0) * A(2, 2) - A(1, 2) * A(2, 0)) +
                       A(0, 2) * (A(1, 0) * A(2, 1) - A(1, 1) * A(2, 0));
    m.typeII = normProduct > 0.0 ? std::min(1.0, std::abs(det) / std::sqrt(normProduct)) : 0.0;
    return m;
}

}  // namespace detail

//! Both measures from A and the diagonal of B in robot units (as jacobians() gives them).
//! They are taken to units of the robot size first, so that the products of the row norms
//! neither underflow nor overflow for a robot in any units.
inline SingularityMeasure singularityMeasure(const Robot& robot, const Eigen::Matrix3d& A,
                                             const Eigen::Vector3d& bDiag) {
    const double inv = robot.invSize();
    Eigen::Matrix3d a = A * inv;
    a.col(2) *= inv;  // the moment column is a length times A's others
    return detail::singularityMeasure(robot.table(), a, bDiag * inv * inv);
}

//! Both measures of a configuration.
inline SingularityMeasure singularityMeasure(const Robot& robot, const Jacobians& j) {
    return singularityMeasure(robot, j.A, j.B.diagonal());
}

//! The nearer singularity if it is below kSingularThreshold, else None.
inline SingularityKind classify(const SingularityMeasure& m) {
    if (m.typeI >= kSingularThreshold && m.typeII >= kSingularThreshold) return SingularityKind::None;
    return m.typeI <= m.typeII ? SingularityKind::TypeI : SingularityKind::TypeII;
}

}  // namespace rrr

#pragma once
//! The orientation workspace: at a point P, which platform angles φ the robot reaches.
//!
//! Chain i reaches B_i = P + R(φ)·b_i iff inner_i ≤ |w_i + R(φ)·b_i| ≤ outer_i with
//! w_i = P − A_i; squared, |w_i|² + |b_i|² + 2·w_i·R(φ)b_i must lie in [inner_i², outer_i²],
//! so for each sampled φ the test is one dot product and two comparisons per chain, against
//! bounds that depend on P only. The working mode does not matter: every mode reaches the
//! same points.

#include "kinematics/robot.h"

#include <vector>

namespace rrr::analysis {

class OrientationSampler {
public:
    //! φ sampled at k·2π/samples, k = 0 … samples − 1.
    OrientationSampler(const Robot& robot, int samples);

    int samples() const { return m_samples; }
    //! How many of the sampled φ the robot reaches at `p` (robot units).
    int reachableCount(const Vec2& p) const;
    //! Whether sample k is reachable at `p` (the same test, one angle).
    bool reachable(const Vec2& p, int k) const;

private:
    struct Chain {
        Vec2 base;            // A_i / size
        double b2 = 0, bNorm = 0;  // |b_i|² and |b_i| in units of the size
        double inner2 = 0, outer2 = 0, inner = 0, outer = 0;
    };
    const Robot* m_robot;
    int m_samples;
    Chain m_chains[3];
    std::vector<double> m_rbx[3], m_rby[3];  // R(φ_k)·b_i / size
};

}  // namespace rrr::analysis

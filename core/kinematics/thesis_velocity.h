#pragma once
//! The thesis's velocity model (chapter 2), as written: the unknowns are the time
//! derivatives of the unit complex numbers p, q (chain 1), r, s (chain 2), t, u (chain 3)
//! and v (platform); each norm condition |k| = 1 becomes k0·k̇0 + k1·k̇1 = 0 and a link's
//! angular rate is ω = k0·k̇1 − k1·k̇0. Inverse: a 12×12 linear system; direct: 10×10.
//! Kept beside the compact 3×3 model (velocity.h) as an independent check of it.

#include "velocity.h"

namespace rrr {

//! 12×12: platform twist → the derivatives of p, q, r, s, t, u → joint rates.
VelocityResult thesisInverseVelocity(const Robot& robot, const Configuration& config,
                                     const Twist& twist);
//! 10×10: crank rates → the derivatives of q, s, u, v and of P → twist and link rates.
VelocityResult thesisDirectVelocity(const Robot& robot, const Configuration& config,
                                    const std::array<double, 3>& crankRates);

}  // namespace rrr

#pragma once
//! The thesis's acceleration model (chapter 3), as written: second derivatives of the unit
//! complex numbers, norm conditions k0·k̈0 + k1·k̈1 + k̇0² + k̇1² = 0, the quadratic velocity
//! terms on the right-hand side. Inverse: 12×12; direct: 10×10 (same matrices as velocity).

#include "velocity.h"

namespace rrr {

AccelerationResult thesisInverseAcceleration(const Robot& robot, const Configuration& config,
                                             const Twist& twist, const Twist& accel);
AccelerationResult thesisDirectAcceleration(const Robot& robot, const Configuration& config,
                                            const std::array<double, 3>& crankRates,
                                            const std::array<double, 3>& crankAccels);

}  // namespace rrr

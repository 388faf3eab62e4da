#pragma once
//! The limits a machine's motors put on a path: what `rrr run` times and checks a path
//! within, and what the studio's path model uses while a machine's settings are loaded.

#include "drive/motor_settings.h"

#include "motion/crank_move.h"
#include "motion/timing.h"

namespace rrr::drive {

//! Crank speed and acceleration limits [rad/s], [rad/s²] of the motors, slowed down
//! uniformly by `scale` (speeds × scale, accelerations × scale²: the same trajectory, longer).
CrankRateLimits rateLimitsOf(const MotorSet& motors, double scale = 1.0);
//! The motors' soft limits as crank-angle limits [rad]; unbounded for a motor without.
CrankLimits crankLimitsOf(const MotorSet& motors);

}  // namespace rrr::drive

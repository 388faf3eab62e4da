#include "drive/path_limits.h"

#include "kinematics/types.h"

namespace rrr::drive {

CrankRateLimits rateLimitsOf(const MotorSet& motors, double scale) {
    CrankRateLimits limits;
    for (int i = 0; i < 3; ++i) {
        limits.speed[i] = degToRad(motors[i].maxSpeed_deg_s * scale);
        limits.accel[i] = degToRad(motors[i].accel_deg_s2 * scale * scale);
    }
    return limits;
}

CrankLimits crankLimitsOf(const MotorSet& motors) {
    CrankLimits limits;
    for (int i = 0; i < 3; ++i) {
        if (!motors[i].softLimits) continue;
        limits.min[i] = degToRad(motors[i].minDeg);
        limits.max[i] = degToRad(motors[i].maxDeg);
    }
    return limits;
}

}  // namespace rrr::drive

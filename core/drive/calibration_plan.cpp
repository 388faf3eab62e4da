#include "calibration_plan.h"

#include "drive/path_limits.h"

#include "kinematics/inverse.h"
#include "motion/crank_move.h"

namespace rrr::drive {

std::optional<CalibrationDesignOptions> machineDesignOptions(const MachineController& controller, const Robot& robot,
                                                             const WorkingMode& mode, int count,
                                                             std::function<bool(const Pose&)> alsoAdmissible, std::string* why) {
    const MotorSet& motors = controller.session()->motors();
    CalibrationDesignOptions o;
    o.count = count;
    for (std::size_t i = 0; i < 3; ++i)
        if (motors[i].softLimits) o.crankLimits[i] = std::array<double, 2>{degToRad(motors[i].minDeg), degToRad(motors[i].maxDeg)};
    const std::optional<Configuration> present = controller.presentConfiguration(robot, Pose{}, mode);
    if (!present) {
        if (why) *why = "the machine's cranks do not assemble the robot in working mode " + mode.toString() + " (set zero first)";
        return std::nullopt;
    }
    const Cranks start = controller.session()->cranksFor(controller.machine()->position());
    const CrankDegrees startDeg = controller.commanded();
    const CrankLimits limits = crankLimitsOf(motors);
    o.admissible = [robot, mode, present = *present, start, startDeg, limits, also = std::move(alsoAdmissible)](const Pose& p) {
        if (also && !also(p)) return false;
        const IkModeResult ik = solveInverse(robot, p, mode);
        if (ik.status != Status::Ok && ik.status != Status::Degraded) return false;
        // The turn of each crank nearest where the machine stands, as moveAlong() takes it.
        Cranks to;
        for (int i = 0; i < 3; ++i) to.theta[i] = degToRad(startDeg[i]) + wrapPi(ik.solution.angles.crank[i] - start.theta[i]);
        return checkCrankMove(robot, present, to, limits).status == MoveStatus::Ok;
    };
    return o;
}

}  // namespace rrr::drive

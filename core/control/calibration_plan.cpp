#include "calibration_plan.h"

#include "drive/path_limits.h"

#include "kinematics/inverse.h"
#include "motion/crank_move.h"

#include <cmath>

namespace rrr::control {

std::optional<CalibrationDesignOptions> machineDesignOptions(const MachineController& controller, const Robot& robot,
                                                             const Pose& hint, const WorkingMode& mode, int count,
                                                             std::function<bool(const Pose&)> alsoAdmissible, std::string* why) {
    const drive::MotorSet& motors = controller.session()->motors();
    CalibrationDesignOptions o;
    o.count = count;
    for (std::size_t i = 0; i < 3; ++i)
        if (motors[i].softLimits) o.crankLimits[i] = std::array<double, 2>{degToRad(motors[i].minDeg), degToRad(motors[i].maxDeg)};
    const std::optional<Configuration> present = controller.presentConfiguration(robot, hint, mode);
    if (!present) {
        if (why) *why = "the machine's cranks do not assemble the robot in working mode " + mode.toString() + " (set zero first)";
        return std::nullopt;
    }
    const Cranks start = controller.session()->cranksFor(controller.machine()->position());
    const drive::CrankDegrees startDeg = controller.commanded();
    const CrankLimits limits = drive::crankLimitsOf(motors);
    o.admissible = [robot, mode, present = *present, start, startDeg, limits, also = std::move(alsoAdmissible)](const Pose& p) {
        if (also && !also(p)) return false;
        const IkModeResult ik = solveInverse(robot, p, mode);
        if (ik.status != Status::Ok && ik.status != Status::Degraded) return false;
        // The turn of each crank nearest where the machine stands, as moveAlong() takes it.
        Cranks to;
        for (int i = 0; i < 3; ++i) to.theta[i] = degToRad(startDeg[i]) + wrapPi(ik.solution.angles.crank[i] - start.theta[i]);
        const CrankMoveCheck there = checkCrankMove(robot, present, to, limits);
        if (there.status != MoveStatus::Ok) return false;
        // The move must end at this pose, not in another assembly of its cranks in the same
        // working mode (the prototype's home cranks have two in +++): the machine would stand
        // where the plan does not say, and the collector would check its next moves from the
        // wrong configuration. The slack is the tracking's, far below the assemblies' distance.
        const Pose& end = there.configuration.pose;
        if (std::hypot(end.x - p.x, end.y - p.y) > 1e-3 * robot.size() || std::abs(wrapPi(end.phi - p.phi)) > 1e-3) return false;
        // And back: a move between two poses that the check refuses goes through the start.
        Cranks back;
        for (int i = 0; i < 3; ++i) back.theta[i] = degToRad(startDeg[static_cast<std::size_t>(i)]);
        return checkCrankMove(robot, there.configuration, back, limits).status == MoveStatus::Ok;
    };
    return o;
}

}  // namespace rrr::control

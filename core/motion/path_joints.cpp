#include "path_joints.h"

#include "kinematics/chain_rates.h"
#include "kinematics/geometry.h"

namespace rrr {

namespace {

// Below this type-I closeness B is treated as singular (as velocity.cpp does).
constexpr double kSolvable = 1e-10;

}  // namespace

PathJoints pathJoints(const Robot& robot, const WorkingMode& mode, const PathPoint& point) {
    PathJoints out;
    const IkModeResult ik = solveInverse(robot, point.pose, mode);
    out.status = ik.status;
    out.unreachable = ik.unreachable;
    if (ik.status != Status::Ok && ik.status != Status::Degraded) return out;
    out.angles = ik.solution.angles;
    out.measure = ik.solution.measure;
    if (out.measure.typeI < kSolvable) {
        out.status = Status::Unreachable;
        return out;
    }
    double sn, cs;
    fastSinCos(point.pose.phi, sn, cs);
    for (int i = 0; i < 3; ++i) {
        const Vec2 c = robot.crank(i) * unit(out.angles.crank[i]);
        const Vec2 l = robot.link(i) * unit(out.angles.link[i]);
        const Vec2 e = rotate(robot.platform(i), cs, sn);
        chainRates(c.x(), c.y(), l.x(), l.y(), e.x(), e.y(), 1.0 / robot.link(i), 1.0 / cross(c, l), point.d1[0],
                   point.d1[1], point.d1[2], point.d2[0], point.d2[1], point.d2[2], out.d1[i], out.d2[i]);
    }
    return out;
}

}  // namespace rrr

#include "jacobian.h"

#include "geometry.h"

#include <Eigen/LU>

namespace rrr {

Jacobians jacobians(const std::array<Vec2, 3>& crankVecs, const std::array<Vec2, 3>& linkVecs,
                    const std::array<Vec2, 3>& arms) {
    Jacobians j;
    j.B.setZero();
    for (int i = 0; i < 3; ++i) {
        j.A(i, 0) = linkVecs[i].x();
        j.A(i, 1) = linkVecs[i].y();
        j.A(i, 2) = cross(arms[i], linkVecs[i]);
        j.B(i, i) = cross(crankVecs[i], linkVecs[i]);
    }
    return j;
}

ChainVectors chainVectors(const Robot& robot, const Configuration& config) {
    ChainVectors v;
    double s, c;
    fastSinCos(config.pose.phi, s, c);
    for (int i = 0; i < 3; ++i) {
        v.crank[i] = robot.crank(i) * unit(config.angles.crank[i]);
        v.link[i] = robot.link(i) * unit(config.angles.link[i]);
        v.arm[i] = rotate(robot.platform(i), c, s);
    }
    return v;
}

Jacobians jacobians(const Robot& robot, const Configuration& config) {
    const ChainVectors v = chainVectors(robot, config);
    return jacobians(v.crank, v.link, v.arm);
}

Eigen::Vector3d platformRate(const Jacobians& j, const Eigen::Vector3d& crankRates) {
    return j.A.partialPivLu().solve(j.B * crankRates);
}

}  // namespace rrr

#include "jacobian.h"

#include "geometry.h"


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

Jacobians jacobians(const Robot& robot, const Configuration& config) {
    double s, c;
    fastSinCos(config.pose.phi, s, c);
    std::array<Vec2, 3> crankVecs, linkVecs, arms;
    for (int i = 0; i < 3; ++i) {
        crankVecs[i] = robot.crank(i) * unit(config.angles.crank[i]);
        linkVecs[i] = robot.link(i) * unit(config.angles.link[i]);
        arms[i] = rotate(robot.platform(i), c, s);
    }
    return jacobians(crankVecs, linkVecs, arms);
}

}  // namespace rrr

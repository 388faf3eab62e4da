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

SingularityMeasure singularityMeasure(const Robot& robot, const Jacobians& j) {
    SingularityMeasure m;
    m.typeI = 2.0;
    for (int i = 0; i < 3; ++i) {
        // |c × L| / (|c| |L|) = |sin| of the crank–link angle; |L| = link, |c| = crank.
        const double v = std::abs(j.B(i, i)) / (robot.crank(i) * robot.link(i));
        if (v < m.typeI) {
            m.typeI = v;
            m.typeIChain = i;
        }
    }
    // det of A with the moment column divided by the size and each row scaled to unit
    // length: det(A)/size divided by the product of the scaled row norms. Written out: this
    // runs once per inverse solution.
    const Eigen::Matrix3d& A = j.A;
    const double inv = 1.0 / robot.size();
    double normProduct = 1.0;
    for (int i = 0; i < 3; ++i) {
        const double m2 = A(i, 2) * inv;
        normProduct *= A(i, 0) * A(i, 0) + A(i, 1) * A(i, 1) + m2 * m2;
    }
    const double det = (A(0, 0) * (A(1, 1) * A(2, 2) - A(1, 2) * A(2, 1)) -
                        A(0, 1) * (A(1, 0) * A(2, 2) - A(1, 2) * A(2, 0)) +
                        A(0, 2) * (A(1, 0) * A(2, 1) - A(1, 1) * A(2, 0))) *
                       inv;
    m.typeII = normProduct > 0.0 ? std::min(1.0, std::abs(det) / std::sqrt(normProduct)) : 0.0;
    return m;
}

SingularityKind classify(const SingularityMeasure& m) {
    if (m.typeI >= kSingularThreshold && m.typeII >= kSingularThreshold) return SingularityKind::None;
    return m.typeI <= m.typeII ? SingularityKind::TypeI : SingularityKind::TypeII;
}

}  // namespace rrr

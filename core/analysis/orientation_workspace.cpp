#include "orientation_workspace.h"

#include <cmath>

namespace rrr::analysis {

OrientationSampler::OrientationSampler(const Robot& robot, int samples) : m_robot(&robot), m_samples(samples) {
    const double inv = robot.invSize();
    // The reach limits widened by the solvers' rounding slack (Robot::reachExcess).
    constexpr double slack = 1e-12;
    for (int i = 0; i < 3; ++i) {
        Chain& c = m_chains[i];
        c.base = robot.base(i) * inv;
        c.bNorm = robot.platform(i).norm() * inv;
        c.b2 = c.bNorm * c.bNorm;
        c.outer = (robot.crank(i) + robot.link(i)) * inv + slack;
        c.inner = std::max(0.0, std::abs(robot.crank(i) - robot.link(i)) * inv - slack);
        c.outer2 = c.outer * c.outer;
        c.inner2 = c.inner * c.inner;
        m_rbx[i].resize(std::size_t(samples));
        m_rby[i].resize(std::size_t(samples));
        const Vec2 b = robot.platform(i) * inv;
        for (int k = 0; k < samples; ++k) {
            const double phi = 2.0 * kPi * k / samples;
            const double co = std::cos(phi), si = std::sin(phi);
            m_rbx[i][std::size_t(k)] = co * b.x() - si * b.y();
            m_rby[i][std::size_t(k)] = si * b.x() + co * b.y();
        }
    }
}

int OrientationSampler::reachableCount(const Vec2& p) const {
    const Vec2 q = p * m_robot->invSize();
    double wx[3], wy[3], lo[3], hi[3];
    for (int i = 0; i < 3; ++i) {
        const Chain& c = m_chains[i];
        wx[i] = q.x() - c.base.x(), wy[i] = q.y() - c.base.y();
        const double w2 = wx[i] * wx[i] + wy[i] * wy[i], w = std::sqrt(w2);
        // |w + R·b| lies in [|w| − |b|, |w| + |b|]: no angle at all when that misses the annulus.
        if (!(w - c.bNorm <= c.outer) || !(w + c.bNorm >= c.inner)) return 0;
        lo[i] = 0.5 * (c.inner2 - w2 - c.b2);
        hi[i] = 0.5 * (c.outer2 - w2 - c.b2);
    }
    const double *x0 = m_rbx[0].data(), *y0 = m_rby[0].data(), *x1 = m_rbx[1].data(), *y1 = m_rby[1].data(),
                 *x2 = m_rbx[2].data(), *y2 = m_rby[2].data();
    int count = 0;
    // Branch-free, so that the compiler can put several angles in one vector.
    for (int k = 0; k < m_samples; ++k) {
        const double d0 = wx[0] * x0[k] + wy[0] * y0[k];
        const double d1 = wx[1] * x1[k] + wy[1] * y1[k];
        const double d2 = wx[2] * x2[k] + wy[2] * y2[k];
        count += int(d0 >= lo[0]) & int(d0 <= hi[0]) & int(d1 >= lo[1]) & int(d1 <= hi[1]) & int(d2 >= lo[2]) &
                 int(d2 <= hi[2]);
    }
    return count;
}

bool OrientationSampler::reachable(const Vec2& p, int k) const {
    const Vec2 q = p * m_robot->invSize();
    for (int i = 0; i < 3; ++i) {
        const Chain& c = m_chains[i];
        const double wx = q.x() - c.base.x(), wy = q.y() - c.base.y();
        const double d2 = wx * wx + wy * wy + c.b2 + 2.0 * (wx * m_rbx[i][std::size_t(k)] + wy * m_rby[i][std::size_t(k)]);
        if (!(d2 >= c.inner2 && d2 <= c.outer2)) return false;
    }
    return true;
}

}  // namespace rrr::analysis

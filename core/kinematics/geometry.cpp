#include "geometry.h"

#include <algorithm>

namespace rrr {

CircleIntersection intersectCircles(const Vec2& c0, double r0, const Vec2& c1, double r1) {
    CircleIntersection out;
    const Vec2 d = c1 - c0;
    const double dist = d.norm();
    const double tol = 1e-12 * std::max(r0, r1);
    if (dist <= tol) {
        out.count = std::abs(r0 - r1) <= tol ? -1 : 0;
        return out;
    }
    if (dist > r0 + r1 + tol || dist < std::abs(r0 - r1) - tol) return out;
    // Distance from c0 along d to the chord, and half chord length.
    const double a = (r0 * r0 - r1 * r1 + dist * dist) / (2.0 * dist);
    const double h2 = r0 * r0 - a * a;
    const Vec2 u = d / dist;
    const Vec2 mid = c0 + a * u;
    if (h2 <= tol * std::max(r0, r1)) {
        out.count = 1;
        out.points[0] = mid;
        return out;
    }
    const double h = std::sqrt(h2);
    const Vec2 n(-u.y(), u.x());
    out.count = 2;
    out.points[0] = mid + h * n;
    out.points[1] = mid - h * n;
    return out;
}

}  // namespace rrr

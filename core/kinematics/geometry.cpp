#include "geometry.h"

#include <algorithm>

namespace rrr {

namespace {

// Distance from c0 along u (the unit vector to c1) to the circles' chord, and the square of
// its half length (negative where the circles miss).
struct Chord {
    Vec2 u;
    double along, halfSq;
};
Chord chord(const Vec2& d, double dist, double r0, double r1) {
    const double along = (r0 * r0 - r1 * r1 + dist * dist) / (2.0 * dist);
    return {d / dist, along, r0 * r0 - along * along};
}

}  // namespace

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
    const Chord ch = chord(d, dist, r0, r1);
    const Vec2& u = ch.u;
    const double h2 = ch.halfSq;
    const Vec2 mid = c0 + ch.along * u;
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

std::array<Vec2, 2> crossingsOrNearest(const Vec2& c0, double r0, const Vec2& c1, double r1) {
    const Vec2 d = c1 - c0;
    const double dist = d.norm();
    if (!(dist > 0.0)) return {c0, c0};
    const Chord ch = chord(d, dist, r0, r1);
    const Vec2 mid = c0 + ch.along * ch.u;
    const Vec2 side = std::sqrt(std::max(0.0, ch.halfSq)) * Vec2(-ch.u.y(), ch.u.x());
    return {mid + side, mid - side};
}

}  // namespace rrr

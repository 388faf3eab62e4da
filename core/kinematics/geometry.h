#pragma once
//! Planar geometric primitives used by the solvers.

#include "fast_math.h"
#include "types.h"

#include <array>

namespace rrr {

inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

//! Unit vector at angle a [rad].
inline Vec2 unit(double a) {
    double s, c;
    fastSinCos(a, s, c);
    return {c, s};
}

//! Rotates v by the angle whose cosine and sine are c, s.
inline Vec2 rotate(const Vec2& v, double c, double s) {
    return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

struct CircleIntersection {
    int count = 0;  //!< 0, 1 (tangent) or 2; -1 for coincident circles
    Vec2 points[2];
};

//! Intersection of circle (c0, r0) with circle (c1, r1). Tangency within a relative
//! tolerance of 1e-12 of the radii gives one point.
CircleIntersection intersectCircles(const Vec2& c0, double r0, const Vec2& c1, double r1);

//! The two crossings of circle (c0, r0) with circle (c1, r1), as starts for an iteration:
//! where the circles just miss each other, both are the point of the first circle's line of
//! centres that lies where the chord would be. Concentric circles: c0 twice.
std::array<Vec2, 2> crossingsOrNearest(const Vec2& c0, double r0, const Vec2& c1, double r1);

}  // namespace rrr

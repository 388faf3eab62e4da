#pragma once
//! atan2 to within 2 ulp of π, inlined: the position solvers spend most of their time here.
//! The octant is reduced to |z| ≤ tan(π/8) and atan(z) = z·P(z²), P a degree-11 polynomial
//! from a Chebyshev fit of atan(√w)/√w on [0, tan²(π/8)] (fit error 1.3e-18).

#include <cmath>

namespace rrr {

inline double fastAtan2(double y, double x) {
    constexpr double kPiOver4 = 0.78539816339744830962;
    constexpr double kPiOver2 = 1.57079632679489661923;
    constexpr double kPi = 3.14159265358979323846;
    constexpr double kTanPiOver8 = 0.41421356237309504880;
    const double ax = std::abs(x), ay = std::abs(y);
    const bool swap = ay > ax;
    const double num = swap ? ax : ay, den = swap ? ay : ax;
    if (den == 0.0) return 0.0;
    // atan(n/d) = π/4 + atan((n − d)/(n + d)) above tan(π/8): one division either way.
    const bool upper = num > kTanPiOver8 * den;
    const double a = upper ? (num - den) / (num + den) : num / den;
    const double base = upper ? kPiOver4 : 0.0;
    const double w = a * a;
    double p = -0.017805397205419446;
    p = p * w + 0.03796525745386593;
    p = p * w - 0.05035102456601552;
    p = p * w + 0.05846878297330872;
    p = p * w - 0.06662951813629191;
    p = p * w + 0.07692045330902225;
    p = p * w - 0.09090896809064027;
    p = p * w + 0.11111110744919658;
    p = p * w - 0.14285714279250245;
    p = p * w + 0.19999999999940893;
    p = p * w - 0.3333333333333312;
    p = p * w + 1.0;
    double r = base + a * p;
    if (swap) r = kPiOver2 - r;
    if (x < 0.0) r = kPi - r;
    return y < 0.0 ? -r : r;
}

}  // namespace rrr

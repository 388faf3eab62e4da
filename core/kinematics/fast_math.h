#pragma once
//! Inlined atan2 and sincos for the position solvers, which otherwise spend most of their time
//! in the library calls. Both are accurate to a few units in the last place of π.

#include "simd.h"

#include <cmath>

namespace rrr {

//! The reduction and polynomials of fastSinCos, for a double or lane by lane for a vector:
//! x = k·π/2 + r with |r| ≤ π/4 (Cody–Waite, π/2 in three parts, valid for |x| ≤ 1e5), then
//! sin r = r·S(r²) and cos r = C(r²) with degree-7 polynomials from Chebyshev fits (fit
//! errors 1.8e-21 and 3.0e-20). The caller turns (sin r, cos r) by the quadrant k mod 4.
template <typename T>
RRR_SIMD_INLINE void sinCosReduced(T x, T& k, T& sinR, T& cosR) {
    constexpr double kTwoOverPi = 0.63661977236758134308;
    constexpr double kPio2a = 1.5707963267341256;     // 33 bits: k·a is exact
    constexpr double kPio2b = 6.077100506506192e-11;
    constexpr double kPio2c = 3.5215598651832e-27;
    // Round to nearest by adding and removing 1.5·2^52 (|x·2/π| < 2^51 here), which keeps
    // the library call out of the hot path.
    constexpr double kRound = 6755399441055744.0;
    k = (x * kTwoOverPi + kRound) - kRound;
    const T r = ((x - k * kPio2a) - k * kPio2b) - k * kPio2c;
    // Both polynomials by Estrin's scheme: independent multiply-adds, short dependency chains.
    const T w = r * r, w2 = w * w, w4 = w2 * w2;
    const T s0 = -0.16666666666666666 + 0.008333333333333321 * w;
    const T s1 = -0.00019841269841253478 + 2.7557319213562225e-06 * w;
    const T s2 = -2.5052104779095043e-08 + 1.6058352428871255e-10 * w;
    const T sp = s0 + w2 * s1 + w4 * (s2 - 7.578090160922686e-13 * w2);
    sinR = r + r * w * sp;
    const T c0 = -0.5 + 0.04166666666666645 * w;
    const T c1 = -0.0013888888888861095 + 2.4801587283881152e-05 * w;
    const T c2 = -2.7557313097790086e-07 + 2.0875582380663952e-09 * w;
    const T cp = c0 + w2 * c1 + w4 * (c2 - 1.1353379638297575e-11 * w2);
    cosR = 1.0 + w * cp;
}

//! cos and sin of x, accurate to a few units in the last place; |x| > 1e5 (and NaN, ±inf)
//! goes to the library.
inline void fastSinCos(double x, double& sinOut, double& cosOut) {
    if (!(std::abs(x) <= 1e5)) {
        sinOut = std::sin(x);
        cosOut = std::cos(x);
        return;
    }
    double k, s, c;
    sinCosReduced(x, k, s, c);
    switch (static_cast<long>(k) & 3) {
    case 0: sinOut = s, cosOut = c; break;
    case 1: sinOut = c, cosOut = -s; break;
    case 2: sinOut = -s, cosOut = -c; break;
    default: sinOut = -c, cosOut = s; break;
    }
}

//! atan2(y, x) for a double or, lane by lane, a simd::D4 (the same expressions either way).
//! The octant is reduced to |z| ≤ tan(π/8) and atan(z) = z·P(z²), P of degree 11 from a
//! Chebyshev fit of atan(√w)/√w on [0, tan²(π/8)] (fit error 1.3e-18). atan2(±0, ±0) is 0.
template <typename T>
RRR_SIMD_INLINE T fastAtan2T(T y, T x) {
    using simd::abs;
    using simd::select;
    constexpr double kPiOver4 = 0.78539816339744830962;
    constexpr double kPiOver2 = 1.57079632679489661923;
    constexpr double kPi = 3.14159265358979323846;
    constexpr double kTanPiOver8 = 0.41421356237309504880;
    const T ax = abs(x), ay = abs(y);
    const auto swap = ay > ax;
    const T num = select(swap, ax, ay), den = select(swap, ay, ax);
    // atan(n/d) = π/4 + atan((n − d)/(n + d)) above tan(π/8): one division either way.
    const auto upper = num > kTanPiOver8 * den;
    const T a = select(upper, num - den, num) / select(upper, num + den, den);
    // atan(a) = a + a·w·Q(w), w = a², Q of degree 10 evaluated by Estrin's scheme (a tree
    // of independent multiply-adds rather than one long chain of them).
    const T w = a * a, w2 = w * w, w4 = w2 * w2;
    const T q0 = -0.3333333333333312 + 0.19999999999940893 * w;
    const T q1 = -0.14285714279250245 + 0.11111110744919658 * w;
    const T q2 = -0.09090896809064027 + 0.07692045330902225 * w;
    const T q3 = -0.06662951813629191 + 0.05846878297330872 * w;
    const T q4 = -0.05035102456601552 + 0.03796525745386593 * w;
    const T q5 = -0.017805397205419446 * w2 + q4;
    const T r0 = q0 + q1 * w2, r1 = q2 + q3 * w2;
    const T q = r0 + w4 * (r1 + w4 * q5);
    const T t = a + (a * w) * q;
    T r = select(upper, kPiOver4 + t, t);
    r = select(swap, kPiOver2 - r, r);
    r = select(x < 0.0, kPi - r, r);
    r = select(y < 0.0, -r, r);
    return select(den == 0.0, T{}, r);
}

inline double fastAtan2(double y, double x) { return fastAtan2T(y, x); }

}  // namespace rrr

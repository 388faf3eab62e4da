#pragma once
//! A chain's crank rate and acceleration from the platform's, by the compact velocity model.
//!
//! Chain i closes as A_i + c + l = P + e, with c the crank vector, l the link vector and
//! e = R(φ)·b_i. Differentiating once with respect to any parameter (′) and crossing with l
//! removes the link's rate: θ′·(c × l) = l·p′ + (e × l)·φ′. Differentiating twice, the
//! quadratic terms h = −|l|²ψ′² + φ′²·(l·e) − θ′²·(l·c) (ψ′ the link's rate, from
//! l × l′ = |l|²ψ′ with l′ = p′ + φ′·e⊥ − θ′·c⊥) give θ″·(c × l) = l·p″ + (e × l)·φ″ − h.
//! Written once for a double and, lane by lane, for the vectors of simd.h.

#include "simd.h"

namespace rrr {

//! Inputs in any one length unit (the rates come out per unit of the parameter either way):
//! the crank, link and arm vectors, 1/|l|, and the platform's first and second derivatives
//! (p′, φ′, p″, φ″). `invB` is 1/(c × l), which the caller has (or must check) anyway.
template <typename T>
RRR_SIMD_INLINE void chainRates(T cx, T cy, T lx, T ly, T ex, T ey, T invLink, T invB, T p1x, T p1y, T w1, T p2x,
                                T p2y, T w2, T& d1, T& d2) {
    const T moment = ex * ly - ey * lx;
    const T t1 = (lx * p1x + ly * p1y + moment * w1) * invB;
    // l′ = p′ + φ′·e⊥ − θ′·c⊥ with v⊥ = (−v_y, v_x); ψ′·|l| = (l × l′)/|l|.
    const T vx = p1x - w1 * ey + t1 * cy, vy = p1y + w1 * ex - t1 * cx;
    const T psi1l = (lx * vy - ly * vx) * invLink;
    const T h = w1 * w1 * (lx * ex + ly * ey) - t1 * t1 * (lx * cx + ly * cy) - psi1l * psi1l;
    d1 = t1;
    d2 = (lx * p2x + ly * p2y + moment * w2 - h) * invB;
}

}  // namespace rrr

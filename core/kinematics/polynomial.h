#pragma once
//! Real roots of a real polynomial of low degree, including double roots.

namespace rrr {

//! Maximum degree handled by realPolynomialRoots.
constexpr int kMaxPolyDegree = 8;

//! Real roots of a[0] + a[1]·t + … + a[n]·t^n (a[n] ≠ 0, 1 ≤ n ≤ kMaxPolyDegree), ascending.
//! Roots are isolated between the roots of the derivative (found the same way), so a
//! tangential root shows up as a critical point where the polynomial vanishes to within its
//! rounding error; it is reported once. Returns the number written to `roots`.
int realPolynomialRoots(const double* a, int n, double* roots);

//! Value of the polynomial at t (Horner).
double evalPolynomial(const double* a, int n, double t);

}  // namespace rrr

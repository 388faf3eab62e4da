#pragma once
//! Real roots of a real polynomial of low degree, including double roots.

namespace rrr {

//! Maximum degree handled by realPolynomialRoots.
constexpr int kMaxPolyDegree = 8;
//! Room `roots` must have: two close roots and the critical point between them can all be
//! returned when rounding hides which is which: the roots (≤ degree) and the critical points
//! (≤ 2·degree − 3, counting those of the derivatives) at most.
constexpr int kMaxRootCandidates = 3 * kMaxPolyDegree;

//! Real roots of a[0] + a[1]·t + … + a[n]·t^n (a[n] ≠ 0, 1 ≤ n ≤ kMaxPolyDegree), ascending.
//! Roots are isolated between the roots of the derivative (found the same way), so a
//! tangential root shows up as a critical point where the polynomial vanishes to within its
//! rounding error; it is reported once. Where two roots are so close that rounding blurs the
//! critical point between them, that point is returned too, so the list may hold a few more
//! entries than there are roots (at most kMaxRootCandidates): callers that polish and verify
//! the roots lose none. Each root is refined until |p| there is within the rounding of
//! Horner's scheme (as accurate as the root's conditioning allows in doubles). Returns the
//! number written to `roots`.
//!
//! `coefficientError` is how far each a[i] may be from the coefficient meant (0: exact). A
//! tangential root is then only known to within that error: a critical point where |p| is
//! within it counts as a root too, whichever side of zero rounding put it on.
int realPolynomialRoots(const double* a, int n, double* roots, double coefficientError = 0.0);

//! Whether the root t could be a double root, or one of two roots too close for the
//! coefficients' error to tell apart: moving p(t) by its error bound would make the local
//! quadratic p(t) + p′(t)·s + ½p″(t)·s² gain or lose its pair of real roots. A caller that
//! needs every root of such a pair (each may stand for a different solution) must then find
//! them another way than from the polynomial.
bool possiblyDoubleRoot(const double* a, int n, double t, double coefficientError = 0.0);

//! How far from t the polynomial stays within its error of zero (from its first two
//! derivatives at t, with room): the stretch of t where roots may hide that the
//! coefficients cannot show.
double ambiguousHalfWidth(const double* a, int n, double t, double coefficientError = 0.0);

//! Value of the polynomial at t (Horner).
double evalPolynomial(const double* a, int n, double t);

}  // namespace rrr

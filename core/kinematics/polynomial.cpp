#include "polynomial.h"

#include <algorithm>
#include <cmath>

namespace rrr {

double evalPolynomial(const double* a, int n, double t) {
    double v = a[n];
    for (int i = n - 1; i >= 0; --i) v = v * t + a[i];
    return v;
}

namespace {

// Running error bound of Horner's scheme: how far from zero a computed value may be
// while the true value is zero.
double hornerErrorBound(const double* a, int n, double t) {
    const double at = std::abs(t);
    double s = std::abs(a[n]);
    for (int i = n - 1; i >= 0; --i) s = s * at + std::abs(a[i]);
    return 1e-13 * s * n;
}

// Root of a polynomial that is monotone on [lo, hi] with a sign change: Newton steps kept
// inside the bracket, bisection when a step would leave it or stall.
double refineRoot(const double* a, int n, const double* da, double lo, double hi, double flo) {
    double x = 0.5 * (lo + hi);
    for (int it = 0; it < 100; ++it) {
        const double fx = evalPolynomial(a, n, x);
        if (fx == 0.0) return x;
        if ((fx < 0) == (flo < 0)) {
            lo = x;
            flo = fx;
        } else {
            hi = x;
        }
        const double dfx = evalPolynomial(da, n - 1, x);
        double next = dfx != 0.0 ? x - fx / dfx : 0.5 * (lo + hi);
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        if (std::abs(next - x) <= 4e-16 * std::max(1.0, std::abs(x))) return next;
        if (hi - lo <= 4e-16 * std::max(1.0, std::abs(lo))) return 0.5 * (lo + hi);
        x = next;
    }
    return x;
}

}  // namespace

int realPolynomialRoots(const double* a, int n, double* roots) {
    if (n == 1) {
        roots[0] = -a[0] / a[1];
        return 1;
    }
    double da[kMaxPolyDegree] = {};
    for (int i = 1; i <= n; ++i) da[i - 1] = i * a[i];
    double crit[kMaxPolyDegree] = {};
    const int nc = realPolynomialRoots(da, n - 1, crit);

    // Cauchy's bound holds every root.
    double bound = 0.0;
    for (int i = 0; i < n; ++i) bound = std::max(bound, std::abs(a[i] / a[n]));
    bound += 1.0;

    double pts[kMaxPolyDegree + 2];
    int np = 0;
    pts[np++] = -bound;
    for (int k = 0; k < nc; ++k)
        if (crit[k] > -bound && crit[k] < bound) pts[np++] = crit[k];
    pts[np++] = bound;

    int count = 0;
    auto add = [&](double r) {
        if (count > 0 && std::abs(r - roots[count - 1]) <= 1e-14 * std::max(1.0, std::abs(r))) return;
        roots[count++] = r;
    };
    double fPrev = evalPolynomial(a, n, pts[0]);
    for (int k = 0; k + 1 < np; ++k) {
        const double x0 = pts[k], x1 = pts[k + 1];
        const double f1 = evalPolynomial(a, n, x1);
        if (k > 0 && std::abs(fPrev) <= hornerErrorBound(a, n, x0)) {
            add(x0);  // a critical point where p vanishes: double (or higher) root
        } else if (k == 0 || std::abs(fPrev) > hornerErrorBound(a, n, x0)) {
            if ((fPrev < 0) != (f1 < 0) && std::abs(f1) > hornerErrorBound(a, n, x1))
                add(refineRoot(a, n, da, x0, x1, fPrev));
        }
        fPrev = f1;
    }
    return count;
}

}  // namespace rrr

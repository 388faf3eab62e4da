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

// Degrees are template parameters below: the solvers call this for one degree at a time,
// and with the degree known the Horner loops unroll, which halves what an evaluation costs.

// How far from zero a computed value may be while the true value is zero: the running error
// bound of Horner's scheme, plus what an error of `coefficientError` in each coefficient
// changes, coefficientError·Σ|t|^i.
template <int N>
double valueErrorBound(const double* a, double t, double coefficientError) {
    const double at = std::abs(t);
    double s = std::abs(a[N]), powers = 1.0;
    for (int i = N - 1; i >= 0; --i) {
        s = s * at + std::abs(a[i]);
        powers = powers * at + 1.0;
    }
    return 1e-13 * s * N + coefficientError * powers;
}

template <int N>
double evalFixed(const double* a, double t) {
    double v = a[N];
    for (int i = N - 1; i >= 0; --i) v = v * t + a[i];
    return v;
}

// p(t), p'(t) and Σ|a_i|·|t|^i in one Horner pass. The computed p(t) is within
// γ_2N·Σ|a_i|·|t|^i of the exact value (γ_2N = 2N·u/(1 − 2N·u), u = 2⁻⁵³; Higham, ch. 5).
struct HornerValue {
    double p, dp, absSum;
};
template <int N>
HornerValue evalWithDerivative(const double* a, double t) {
    const double at = std::abs(t);
    double p = a[N], dp = 0.0, s = std::abs(a[N]);
    for (int i = N - 1; i >= 0; --i) {
        dp = dp * t + p;
        p = p * t + a[i];
        s = s * at + std::abs(a[i]);
    }
    return {p, dp, s};
}

// γ_2N / N with some room, for N ≤ kMaxPolyDegree: the rounding of Horner's scheme.
constexpr double kHornerRounding = 2.3e-16;

// Root of a polynomial that is monotone on [lo, hi] with a sign change: Newton steps kept
// inside the bracket, bisection when a step would leave it or stall. Once |p(x)| is within
// the rounding of its evaluation, x is a root as far as doubles can tell: further steps
// would only wander in that noise (tens of them near a root where p' is small).
template <int N>
double refineRoot(const double* a, double lo, double hi, double flo) {
    double x = 0.5 * (lo + hi);
    for (int it = 0; it < 100; ++it) {
        const HornerValue v = evalWithDerivative<N>(a, x);
        const double fx = v.p;
        if (std::abs(fx) <= kHornerRounding * N * v.absSum) return x;
        if ((fx < 0) == (flo < 0)) {
            lo = x;
            flo = fx;
        } else {
            hi = x;
        }
        const double dfx = v.dp;
        double next = dfx != 0.0 ? x - fx / dfx : 0.5 * (lo + hi);
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        if (std::abs(next - x) <= 4e-16 * std::max(1.0, std::abs(x))) return next;
        if (hi - lo <= 4e-16 * std::max(1.0, std::abs(lo))) return 0.5 * (lo + hi);
        x = next;
    }
    return x;
}

template <int N>
int rootsFixed(const double* a, double* roots, double coefficientError) {
    if constexpr (N == 1) {
        (void)coefficientError;
        roots[0] = -a[0] / a[1];
        return 1;
    } else {
        double da[N] = {};
        for (int i = 1; i <= N; ++i) da[i - 1] = i * a[i];
        double crit[kMaxRootCandidates] = {};
        // The derivative's coefficients i·a[i] are off by at most N times as much.
        const int nc = rootsFixed<N - 1>(da, crit, N * coefficientError);

        // Cauchy's bound holds every root.
        double bound = 0.0;
        for (int i = 0; i < N; ++i) bound = std::max(bound, std::abs(a[i] / a[N]));
        bound += 1.0;

        double pts[kMaxRootCandidates + 2];
        int np = 0;
        pts[np++] = -bound;
        for (int k = 0; k < nc; ++k)
            if (crit[k] > -bound && crit[k] < bound) pts[np++] = crit[k];
        pts[np++] = bound;

        // Candidates: a root in every interval where p changes sign (using the sign p really
        // has at a critical point, however small), and every critical point where p vanishes
        // to within rounding. Two close roots keep their sign changes even when the critical
        // point between them is lost in rounding; a tangential root gives the critical point,
        // and the sign changes rounding may add right next to it are merged into it below.
        double cand[2 * kMaxRootCandidates + 4];
        double candValue[2 * kMaxRootCandidates + 4];
        int nCand = 0;
        double vals[kMaxRootCandidates + 2];
        for (int k = 0; k < np; ++k) vals[k] = evalFixed<N>(a, pts[k]);
        for (int k = 0; k + 1 < np; ++k) {
            const double f0 = vals[k], f1 = vals[k + 1];
            if (f0 != 0.0 && f1 != 0.0 && (f0 < 0) != (f1 < 0)) {
                const double r = refineRoot<N>(a, pts[k], pts[k + 1], f0);
                cand[nCand] = r;
                candValue[nCand++] = std::abs(evalFixed<N>(a, r));
            }
        }
        for (int k = 1; k + 1 < np; ++k)
            if (std::abs(vals[k]) <= valueErrorBound<N>(a, pts[k], coefficientError)) {
                cand[nCand] = pts[k];
                candValue[nCand++] = std::abs(vals[k]);
            }
        // Sort, then merge candidates that coincide to rounding (1e-12 relative), keeping the
        // smallest |p|. Closer merging would lose real pairs: two assemblies can have φ within
        // 1e-6 of each other near a type-II singularity and still be far apart in position.
        for (int i = 1; i < nCand; ++i)
            for (int k = i; k > 0 && cand[k] < cand[k - 1]; --k) {
                std::swap(cand[k], cand[k - 1]);
                std::swap(candValue[k], candValue[k - 1]);
            }
        int count = 0;
        double bestValue = 0.0;
        for (int i = 0; i < nCand; ++i) {
            if (count > 0 && cand[i] - roots[count - 1] <= 1e-12 * std::max(1.0, std::abs(cand[i]))) {
                if (candValue[i] < bestValue) {
                    roots[count - 1] = cand[i];
                    bestValue = candValue[i];
                }
                continue;
            }
            roots[count++] = cand[i];
            bestValue = candValue[i];
        }
        return count;
    }
}

}  // namespace

namespace {

// p, p′ and p″ at t, and how far p(t) may be from its true value.
struct LocalExpansion {
    double p, dp, d2p, error;
};
LocalExpansion localExpansion(const double* a, int n, double t, double coefficientError) {
    const double at = std::abs(t);
    double p = a[n], dp = 0.0, d2p = 0.0, absSum = std::abs(a[n]), powers = 1.0;
    for (int i = n - 1; i >= 0; --i) {
        d2p = d2p * t + dp;
        dp = dp * t + p;
        p = p * t + a[i];
        absSum = absSum * at + std::abs(a[i]);
        powers = powers * at + 1.0;
    }
    return {p, dp, 2.0 * d2p, kHornerRounding * n * absSum + coefficientError * powers};
}

}  // namespace

bool possiblyDoubleRoot(const double* a, int n, double t, double coefficientError) {
    const LocalExpansion e = localExpansion(a, n, t, coefficientError);
    // The pair's discriminant p′² − 2·p·p″ changes sign within |p| ± error; a factor 4 of room
    // for the quadratic being only the start of the Taylor series.
    return e.dp * e.dp <= 8.0 * std::abs(e.d2p) * (std::abs(e.p) + e.error);
}

double ambiguousHalfWidth(const double* a, int n, double t, double coefficientError) {
    const LocalExpansion e = localExpansion(a, n, t, coefficientError);
    // The s where |p′|·s + ½|p″|·s² reaches |p| + error, twice over for room.
    const double slope = std::abs(e.dp), curve = std::abs(e.d2p), level = std::abs(e.p) + e.error;
    if (curve > 0.0) return 2.0 * 2.0 * level / (slope + std::sqrt(slope * slope + 2.0 * curve * level));
    return slope > 0.0 ? 2.0 * level / slope : 0.0;
}

int realPolynomialRoots(const double* a, int n, double* roots, double coefficientError) {
    static_assert(kMaxPolyDegree == 8, "one case per degree below");
    switch (n) {
    case 1: return rootsFixed<1>(a, roots, coefficientError);
    case 2: return rootsFixed<2>(a, roots, coefficientError);
    case 3: return rootsFixed<3>(a, roots, coefficientError);
    case 4: return rootsFixed<4>(a, roots, coefficientError);
    case 5: return rootsFixed<5>(a, roots, coefficientError);
    case 6: return rootsFixed<6>(a, roots, coefficientError);
    case 7: return rootsFixed<7>(a, roots, coefficientError);
    case 8: return rootsFixed<8>(a, roots, coefficientError);
    default: return 0;
    }
}

}  // namespace rrr

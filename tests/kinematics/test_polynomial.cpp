#include "kinematics/fast_math.h"
#include "kinematics/polynomial.h"
#include "kinematics/types.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace rrr;

namespace {

// Coefficients (ascending) of the product of (t − r) over the roots, times `lead`.
std::vector<double> fromRoots(const std::vector<double>& roots, double lead = 1.0) {
    std::vector<double> p{lead};
    for (double r : roots) {
        std::vector<double> q(p.size() + 1, 0.0);
        for (std::size_t i = 0; i < p.size(); ++i) {
            q[i + 1] += p[i];
            q[i] -= r * p[i];
        }
        p = q;
    }
    return p;
}

std::vector<double> roots(const std::vector<double>& p) {
    double out[kMaxRootCandidates];
    const int n = realPolynomialRoots(p.data(), int(p.size()) - 1, out);
    return {out, out + n};
}

TEST(Polynomial, SimpleRealRoots) {
    const std::vector<double> r = roots(fromRoots({-3, -1, 0.5, 2, 7, 11}, 2.5));
    ASSERT_EQ(r.size(), 6u);
    const double expect[] = {-3, -1, 0.5, 2, 7, 11};
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(r[i], expect[i], 1e-10);
}

TEST(Polynomial, DoubleRootIsReportedOnce) {
    const std::vector<double> r = roots(fromRoots({-2, 1, 1, 4}));
    ASSERT_EQ(r.size(), 3u);
    EXPECT_NEAR(r[0], -2, 1e-12);
    EXPECT_NEAR(r[1], 1, 1e-7);
    EXPECT_NEAR(r[2], 4, 1e-12);
}

// (t − 3)(t + 5)((t − 1)² + 1e-8): a double root at 1 pushed 1e-4 into the complex plane,
// as an error in the coefficients can do to a true double root. Exact coefficients: no root
// there (|p(1)| = 1.2e-7). Coefficients known to 1e-7 only: the critical point near 1 is
// within that of zero, so it is a candidate.
TEST(Polynomial, CoefficientErrorKeepsANearDoubleRoot) {
    const std::vector<double> pair = {1 + 1e-8, -2, 1};
    const std::vector<double> outer = fromRoots({3, -5});
    std::vector<double> p(outer.size() + pair.size() - 1, 0.0);
    for (std::size_t i = 0; i < outer.size(); ++i)
        for (std::size_t j = 0; j < pair.size(); ++j) p[i + j] += outer[i] * pair[j];
    double out[kMaxRootCandidates];
    const int exact = realPolynomialRoots(p.data(), int(p.size()) - 1, out);
    ASSERT_EQ(exact, 2);
    EXPECT_NEAR(out[0], -5, 1e-12);
    EXPECT_NEAR(out[1], 3, 1e-12);
    const int noisy = realPolynomialRoots(p.data(), int(p.size()) - 1, out, 1e-7);
    ASSERT_EQ(noisy, 3);
    EXPECT_NEAR(out[0], -5, 1e-12);
    EXPECT_NEAR(out[1], 1, 1e-6);
    EXPECT_NEAR(out[2], 3, 1e-12);
}

// t(t − 1e-7)(t − 2)(t + 3)(t − 5): with exact coefficients the roots 0 and 1e-7 are two,
// but p between them only reaches 7.5e-14, so an error of 1e-12 in each coefficient could
// merge them, or make them complex; the other roots stay simple either way.
TEST(Polynomial, APairCloserThanTheCoefficientErrorIsPossiblyDouble) {
    const std::vector<double> p = fromRoots({0, 1e-7, 2, -3, 5});
    for (const double close : {0.0, 1e-7}) {
        EXPECT_FALSE(possiblyDoubleRoot(p.data(), int(p.size()) - 1, close)) << close;
        EXPECT_TRUE(possiblyDoubleRoot(p.data(), int(p.size()) - 1, close, 1e-12)) << close;
    }
    for (const double simple : {2.0, -3.0, 5.0}) {
        EXPECT_FALSE(possiblyDoubleRoot(p.data(), int(p.size()) - 1, simple, 1e-12)) << simple;
    }
    const std::vector<double> twice = fromRoots({1, 1, 4});
    EXPECT_TRUE(possiblyDoubleRoot(twice.data(), int(twice.size()) - 1, 1.0));
}

// p = (t − 1)² + 1e-10 with coefficients known to 1e-8: p stays within that of zero for
// |t − 1| up to 1.7e-4, and the stretch given covers it (twice over), but not much more.
TEST(Polynomial, AmbiguousStretchCoversWhereThePolynomialIsWithinItsError) {
    const std::vector<double> p = {1 + 1e-10, -2, 1};
    const double width = ambiguousHalfWidth(p.data(), 2, 1.0, 1e-8);
    const double reach = std::sqrt(1e-8 * 3 - 1e-10);  // (t − 1)² + 1e-10 = 1e-8·Σ|t|^i at t ≈ 1
    EXPECT_GT(width, reach);
    EXPECT_LT(width, 4 * reach);
    // Exact coefficients: only the 1e-10 itself, a stretch of about 1e-5.
    EXPECT_LT(ambiguousHalfWidth(p.data(), 2, 1.0), reach / 4);
}

TEST(Polynomial, ComplexPairsGiveNoRoot) {
    // (t² + 1)(t² + 0.01)(t − 3)(t + 5)
    std::vector<double> p = fromRoots({3, -5});
    auto times = [](const std::vector<double>& a, const std::vector<double>& b) {
        std::vector<double> c(a.size() + b.size() - 1, 0.0);
        for (std::size_t i = 0; i < a.size(); ++i)
            for (std::size_t j = 0; j < b.size(); ++j) c[i + j] += a[i] * b[j];
        return c;
    };
    p = times(times(p, {1, 0, 1}), {0.01, 0, 1});
    const std::vector<double> r = roots(p);
    ASSERT_EQ(r.size(), 2u);
    EXPECT_NEAR(r[0], -5, 1e-10);
    EXPECT_NEAR(r[1], 3, 1e-10);
}

TEST(Polynomial, RandomRootSetsAreRecovered) {
    std::mt19937 gen(3);
    std::uniform_real_distribution<double> u(-20, 20);
    for (int trial = 0; trial < 2000; ++trial) {
        const int n = 1 + trial % 6;
        std::vector<double> rs;
        for (int i = 0; i < n; ++i) rs.push_back(u(gen));
        std::sort(rs.begin(), rs.end());
        bool separated = true;
        for (int i = 1; i < n; ++i) separated &= rs[i] - rs[i - 1] > 1e-2;
        if (!separated) continue;
        const std::vector<double> r = roots(fromRoots(rs, u(gen) + 30));
        ASSERT_EQ(r.size(), rs.size()) << trial;
        for (int i = 0; i < n; ++i) EXPECT_NEAR(r[i], rs[i], 1e-8 * (1 + std::abs(rs[i])));
    }
}

// Roots in tight clusters (spacings down to 1e-6) are ill-conditioned: a root is only known
// to about the rounding of p near it divided by |p'| there. Each root found must be that
// accurate (with a factor 10 of room), none may be missed, and well-separated ones must still
// come out to full precision.
TEST(Polynomial, ClusteredRootsAreAsAccurateAsTheirConditioningAllows) {
    std::mt19937 gen(8);
    std::uniform_real_distribution<double> u(-2, 2);
    int clustered = 0;
    for (int trial = 0; trial < 3000; ++trial) {
        const int n = 2 + trial % 5;
        std::vector<double> rs;
        const double centre = u(gen), spacing = std::pow(10.0, -2 - 4 * std::abs(u(gen)) / 2);
        const int inCluster = 2 + trial % (n - 1);
        for (int i = 0; i < inCluster; ++i) rs.push_back(centre + spacing * i);
        while (int(rs.size()) < n) rs.push_back(u(gen) * 5);
        std::sort(rs.begin(), rs.end());
        bool distinct = true;
        for (int i = 1; i < n; ++i) distinct &= rs[i] - rs[i - 1] > 1e-6;
        if (!distinct) continue;
        const std::vector<double> p = fromRoots(rs, u(gen) + 3);
        const std::vector<double> r = roots(p);
        // Attainable error of each root: Horner's rounding γ_2n·Σ|a_i||t|^i over |p'(t)|.
        for (double exact : rs) {
            double absSum = 0, deriv = 0;
            for (int i = n; i >= 0; --i) absSum = absSum * std::abs(exact) + std::abs(p[i]);
            for (int i = n; i >= 1; --i) deriv = deriv * exact + i * p[i];
            const double attainable = 2.3e-16 * n * absSum / std::abs(deriv);
            double nearest = 1e300;
            for (double x : r) nearest = std::min(nearest, std::abs(x - exact));
            EXPECT_LE(nearest, std::max(10 * attainable, 1e-15 * (1 + std::abs(exact))))
                << "trial " << trial << " root " << exact << " spacing " << spacing;
        }
        clustered += spacing < 1e-4;
    }
    EXPECT_GT(clustered, 500);
}

TEST(FastAtan2, MatchesTheLibraryEverywhere) {
    std::mt19937 gen(4);
    std::uniform_real_distribution<double> u(-1, 1);
    double worst = 0;
    for (int k = 0; k < 1000000; ++k) {
        const double scale = std::pow(10.0, 6 * u(gen));
        const double y = u(gen) * scale, x = u(gen) * scale;
        worst = std::max(worst, std::abs(fastAtan2(y, x) - std::atan2(y, x)));
    }
    EXPECT_LT(worst, 4.5e-16);
    // Axes and octant edges.
    for (double a : {0.0, 1.0, -1.0}) {
        for (double b : {1.0, -1.0, 1e-300, -1e-300}) {
            EXPECT_NEAR(fastAtan2(a, b), std::atan2(a, b), 4.5e-16) << a << " " << b;
            EXPECT_NEAR(fastAtan2(b, a), std::atan2(b, a), 4.5e-16) << b << " " << a;
        }
    }
    EXPECT_NEAR(fastAtan2(0.41421356237309503, 1.0), kPi / 8, 4.5e-16);
    EXPECT_EQ(fastAtan2(0.0, 0.0), 0.0);
}

TEST(FastAtan2, VectorLanesMatchTheScalarFunction) {
    // The same template on four lanes at once: each lane must be what the double version gives.
    std::mt19937 gen(5);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int k = 0; k < 100000; ++k) {
        simd::D4 y, x;
        for (int i = 0; i < 4; ++i) {
            const double scale = std::pow(10.0, 6 * u(gen));
            // Some lanes on an axis or at the origin, next to ordinary ones.
            y[i] = (k + i) % 7 == 0 ? 0.0 : u(gen) * scale;
            x[i] = (k + i) % 11 == 0 ? 0.0 : u(gen) * scale;
        }
        const simd::D4 r = fastAtan2T(y, x);
        for (int i = 0; i < 4; ++i) ASSERT_EQ(r[i], fastAtan2(y[i], x[i])) << y[i] << " " << x[i];
    }
}

}  // namespace

namespace {

TEST(FastSinCos, MatchesTheLibraryEverywhere) {
    std::mt19937 gen(6);
    std::uniform_real_distribution<double> u(-1, 1);
    double worst = 0;
    for (int k = 0; k < 1000000; ++k) {
        const double x = u(gen) * std::pow(10.0, 7 * std::abs(u(gen)) - 2);  // up to 1e5 and beyond
        double s, c;
        fastSinCos(x, s, c);
        worst = std::max({worst, std::abs(s - std::sin(x)), std::abs(c - std::cos(x))});
    }
    EXPECT_LT(worst, 4e-16);
    for (double x : {0.0, kPi / 4, kPi / 2, kPi, -kPi, 3 * kPi / 4, 2 * kPi, -1e5, 1e5, 1e6}) {
        double s, c;
        fastSinCos(x, s, c);
        EXPECT_NEAR(s, std::sin(x), 4e-16) << x;
        EXPECT_NEAR(c, std::cos(x), 4e-16) << x;
    }
    double s, c;
    fastSinCos(std::nan(""), s, c);
    EXPECT_TRUE(std::isnan(s) && std::isnan(c));
}

}  // namespace

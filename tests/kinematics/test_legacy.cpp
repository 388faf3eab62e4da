// The VB6 search port against the exact solvers, at the program's home poses.

#include "legacy/legacy_vb6.h"

#include "kinematics/forward.h"
#include "kinematics/geometry.h"
#include "kinematics/inverse.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using rrr::legacy::Geometry;

double angleDiffDeg(double a, double b) { return rrr::radToDeg(rrr::wrapPi(rrr::degToRad(a - b))); }

// How far (in angle-space norm) a chain's angles can sit from the exact ones while the
// search still accepts its tip: the acceptance box is ±tolerance per axis, and the two Int
// truncations move the tip by up to 2 more units per axis. The tip moves by J·Δθ with
// J = [c·ĉ⊥, l·l̂⊥], whose smallest singular value is l·sqrt(1 − |cos γ|) for c = l.
double windowSlackDeg(double crankRad, double linkRad) {
    const double r = (Geometry::tolerance + 2.0) * std::sqrt(2.0);
    const double sigmaMin = Geometry::link * std::sqrt(1.0 - std::abs(std::cos(linkRad - crankRad)));
    return rrr::radToDeg(r / sigmaMin);
}

const rrr::Pose kHome{0.0, 1000.0, rrr::degToRad(150.0)};

TEST(LegacyInverse, HomePoseIsWithinItsOwnResolutionOfTheExactAnswer) {
    const rrr::Robot robot = rrr::Robot::thesis();
    const auto exact = rrr::solveInverse(robot, kHome, rrr::WorkingMode{{1, 1, 1}});
    ASSERT_EQ(exact.status, rrr::Status::Ok);
    const auto& ea = exact.solution.angles;
    EXPECT_NEAR(rrr::radToDeg(ea.crank[0]), 9.602, 1e-3);
    EXPECT_NEAR(rrr::radToDeg(ea.crank[1]), 115.369, 1e-3);
    EXPECT_NEAR(rrr::radToDeg(rrr::wrapTwoPi(ea.crank[2])), 235.772, 1e-3);

    const auto legacy = rrr::legacy::legacyInverse(0.0, 1000.0, 150.0);
    ASSERT_TRUE(legacy.found);
    rrr::ChainAngles la;
    for (int i = 0; i < 3; ++i) {
        SCOPED_TRACE("chain " + std::to_string(i + 1));
        const double dc = angleDiffDeg(legacy.angleDeg[2 * i], rrr::radToDeg(ea.crank[i]));
        const double dl = angleDiffDeg(legacy.angleDeg[2 * i + 1], rrr::radToDeg(ea.link[i]));
        EXPECT_LE(std::hypot(dc, dl), windowSlackDeg(ea.crank[i], ea.link[i]))
            << "legacy " << legacy.angleDeg[2 * i] << ", " << legacy.angleDeg[2 * i + 1];

        // Its tip, with exact trigonometry, lands in the acceptance box around the vertex
        // (box widened by the two truncations and the vertex's own).
        la.crank[i] = rrr::degToRad(legacy.angleDeg[2 * i]);
        la.link[i] = rrr::degToRad(legacy.angleDeg[2 * i + 1]);
        const rrr::Vec2 tip = robot.crankTip(i, la.crank[i]) + robot.link(i) * rrr::unit(la.link[i]);
        const rrr::Vec2 vertex = robot.platformJoint(kHome, i);
        EXPECT_LT(std::abs(tip.x() - vertex.x()), Geometry::tolerance + 3.0);
        EXPECT_LT(std::abs(tip.y() - vertex.y()), Geometry::tolerance + 3.0);
    }
    // The ascending (chains 1, 2) and descending (chain 3) loops pick the +++ mode here.
    EXPECT_EQ(rrr::workingModeOf(la).toString(), "+++");
}

TEST(LegacyInverse, VerticesAreTheTruncatedPlatformPoints) {
    const rrr::Robot robot = rrr::Robot::thesis();
    const auto legacy = rrr::legacy::legacyInverse(0.0, 1000.0, 150.0);
    for (int i = 0; i < 3; ++i) {
        const rrr::Vec2 b = robot.platformJoint(kHome, i);
        EXPECT_EQ(legacy.vertex[i][0], std::floor(legacy.vertex[i][0]));
        EXPECT_NEAR(legacy.vertex[i][0], b.x(), 2.0);
        EXPECT_NEAR(legacy.vertex[i][1], b.y(), 2.0);
    }
}

TEST(LegacyInverse, AsPrintedChain3TestAcceptsAChainThatDoesNotClose) {
    // The listing's chain-3 test compares y against L17 + 2·LL6t: read literally it takes a
    // link pair whose tip is hundreds of units below the vertex, which is why the symmetric
    // reading is the default.
    const rrr::Robot robot = rrr::Robot::thesis();
    const auto literal = rrr::legacy::legacyInverse(0.0, 1000.0, 150.0, rrr::legacy::Chain3Test::AsPrinted);
    ASSERT_TRUE(literal.chainFound[2]);
    const rrr::Vec2 tip = robot.crankTip(2, rrr::degToRad(literal.angleDeg[4])) +
                          robot.link(2) * rrr::unit(rrr::degToRad(literal.angleDeg[5]));
    EXPECT_GT(std::abs(tip.y() - literal.vertex[2][1]), 10.0 * Geometry::tolerance);
    // Chains 1 and 2 do not depend on the reading.
    const auto symmetric = rrr::legacy::legacyInverse(0.0, 1000.0, 150.0);
    for (int k = 0; k < 4; ++k) EXPECT_EQ(literal.angleDeg[k], symmetric.angleDeg[k]);
}

TEST(LegacyInverse, PoseOutOfReachFindsNoSolution) {
    const auto r = rrr::legacy::legacyInverse(5000.0, 5000.0, 0.0);
    EXPECT_FALSE(r.found);
    EXPECT_FALSE(r.chainFound[0]);
    // Every chain ran its full 401 × 401 grid.
    EXPECT_EQ(r.evaluations, 3 * 401 * 401);
}

TEST(LegacyInverse, NonFiniteInputIsRefusedWithoutSearching) {
    const auto r = rrr::legacy::legacyInverse(std::nan(""), 1000.0, 150.0);
    EXPECT_FALSE(r.found);
    EXPECT_EQ(r.evaluations, 0);
    EXPECT_FALSE(rrr::legacy::legacyInverse(0.0, 1000.0, INFINITY).found);
}

TEST(LegacyDirect, HomeCranksLandWithinToleranceOfTheExactAssemblyMode) {
    const rrr::Robot robot = rrr::Robot::thesis();
    const rrr::Cranks cranks{{rrr::degToRad(9.0), rrr::degToRad(115.0), rrr::degToRad(235.0)}};
    const auto exact = rrr::solveForward(robot, cranks);
    ASSERT_TRUE(exact.status == rrr::Status::Ok || exact.status == rrr::Status::Degraded);
    const rrr::FkSolution* home = nullptr;
    for (const auto& s : exact.solutions)
        if (std::hypot(s.pose.x + 3.2266, s.pose.y - 994.8698) < 1e-2) home = &s;
    ASSERT_NE(home, nullptr) << "the exact solver lost the home assembly mode";
    EXPECT_NEAR(rrr::radToDeg(home->pose.phi), 148.2464, 1e-3);

    const auto legacy = rrr::legacy::legacyDirect(9.0, 115.0, 235.0);
    ASSERT_TRUE(legacy.found);
    EXPECT_LT(std::abs(legacy.x - home->pose.x), Geometry::tolerance);
    EXPECT_LT(std::abs(legacy.y - home->pose.y), Geometry::tolerance);
    EXPECT_LT(std::abs(angleDiffDeg(legacy.thetaDeg, rrr::radToDeg(home->pose.phi))), Geometry::stepDeg);
    for (int i = 0; i < 3; ++i) {
        SCOPED_TRACE("link " + std::to_string(i + 1));
        const double dl = angleDiffDeg(legacy.angleDeg[2 * i + 1], rrr::radToDeg(home->angles.link[i]));
        EXPECT_LE(std::abs(dl), windowSlackDeg(home->angles.crank[i], home->angles.link[i]));
    }
}

TEST(LegacyDirect, GivenCranksAreReportedBack) {
    const auto legacy = rrr::legacy::legacyDirect(9.0, 115.0, 235.0);
    EXPECT_EQ(legacy.angleDeg[0], 9.0);
    EXPECT_EQ(legacy.angleDeg[2], 115.0);
    EXPECT_EQ(legacy.angleDeg[4], 235.0);
}

TEST(LegacyDirect, NonFiniteInputIsRefusedWithoutSearching) {
    const auto r = rrr::legacy::legacyDirect(9.0, NAN, 235.0);
    EXPECT_FALSE(r.found);
    EXPECT_EQ(r.evaluations, 0);
}

}  // namespace

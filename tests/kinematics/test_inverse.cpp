#include "kinematics/inverse.h"

#include "kinematics/geometry.h"
#include "random_robots.h"

#include <gtest/gtest.h>

using namespace rrr;

namespace {

double deg360(double rad) { return wrap360(radToDeg(rad)); }

using detail::InverseKernel;

// The solver's checks run on both of its builds (inverse.h, detail): the scalar one and, where
// the CPU has AVX2, the vector one that solveInverse uses there.
class InverseKernels : public ::testing::TestWithParam<InverseKernel> {
protected:
    void SetUp() override {
        if (!detail::kernelAvailable(GetParam())) GTEST_SKIP() << "this CPU cannot run the AVX2 build";
    }
    IkResult solve(const Robot& robot, const Pose& pose) const { return detail::solveInverse(GetParam(), robot, pose); }
    IkModeResult solve(const Robot& robot, const Pose& pose, const WorkingMode& mode) const {
        return detail::solveInverse(GetParam(), robot, pose, mode);
    }
};

INSTANTIATE_TEST_SUITE_P(Builds, InverseKernels, ::testing::Values(InverseKernel::Scalar, InverseKernel::Avx2),
                         [](const auto& info) { return info.param == InverseKernel::Scalar ? "Scalar" : "Avx2"; });

TEST(Inverse, ThesisHomePoseGivesTheVb6Answer) {
    const Robot robot = Robot::thesis();
    const IkModeResult r = solveInverse(robot, {0, 1000, degToRad(150)}, *WorkingMode::parse("+++"));
    ASSERT_EQ(r.status, Status::Ok);
    EXPECT_NEAR(deg360(r.solution.angles.crank[0]), 9.602, 5e-4);
    EXPECT_NEAR(deg360(r.solution.angles.crank[1]), 115.369, 5e-4);
    EXPECT_NEAR(deg360(r.solution.angles.crank[2]), 235.772, 5e-4);
    EXPECT_LT(r.solution.residual, 1e-9 * robot.size());
}

TEST_P(InverseKernels, EveryModeClosesEveryChainAndHasItsSigns) {
    test::RandomRobots rnd(11);
    for (int trial = 0; trial < 300; ++trial) {
        const auto [robot, pose] = rnd.robotAndPose();
        const IkResult all = solve(robot, pose);
        ASSERT_NE(all.status, Status::Unreachable);
        ASSERT_EQ(all.solutions.size(), 8);
        for (int k = 0; k < 8; ++k) {
            const IkSolution& s = all.solutions[k];
            EXPECT_EQ(s.mode.index(), k);
            EXPECT_LT(test::closureError(robot, pose, s.angles.crank), 1e-9 * robot.size());
            EXPECT_LT(s.residual, 1e-9 * robot.size());
            // The link really ends at the platform joint.
            for (int i = 0; i < 3; ++i) {
                const Vec2 end = robot.crankTip(i, s.angles.crank[i]) + robot.link(i) * unit(s.angles.link[i]);
                EXPECT_LT((end - robot.platformJoint(pose, i)).norm(), 1e-9 * robot.size());
            }
            if (s.measure.typeI > 1e-6) {
                EXPECT_EQ(workingModeOf(s.angles), s.mode);
            }
            // The closeness measures are those of the configuration's own Jacobians.
            const SingularityMeasure m = singularityMeasure(robot, jacobians(robot, {pose, s.angles}));
            EXPECT_NEAR(s.measure.typeI, m.typeI, 1e-9);
            EXPECT_NEAR(s.measure.typeII, m.typeII, 1e-9);
            if (std::abs(m.typeI - kSingularThreshold) > 1e-9 && std::abs(m.typeII - kSingularThreshold) > 1e-9) {
                EXPECT_EQ(s.singular, classify(m));
            }
            // One-mode call agrees with the all-modes call.
            const IkModeResult one = solve(robot, pose, s.mode);
            EXPECT_EQ(one.solution.angles.crank, s.angles.crank);
            EXPECT_EQ(one.solution.angles.link, s.angles.link);
        }
    }
}

TEST_P(InverseKernels, UnreachablePoseNamesChainAndDistance) {
    const Robot robot = Robot::thesis();
    // Far beyond chain reach: every chain too far.
    IkResult far = solve(robot, {0, 5000, 0});
    ASSERT_EQ(far.status, Status::Unreachable);
    EXPECT_TRUE(far.solutions.empty());
    ASSERT_EQ(far.unreachable.size(), 3);
    for (const ChainFailure& f : far.unreachable) {
        const double dist = (robot.platformJoint({0, 5000, 0}, f.chain) - robot.base(f.chain)).norm();
        EXPECT_NEAR(f.excess, dist - 1600.0, 1e-9);
        EXPECT_GT(f.excess, 0);
    }
    // Only chain 2 out of reach by a known amount: put B_1 at 1612.5 from A_1 along +x.
    const Pose pose{robot.base(1).x() + 1612.5 - robot.platform(1).x(), robot.base(1).y() - robot.platform(1).y(), 0};
    const IkModeResult one = solve(robot, pose, WorkingMode{});
    ASSERT_EQ(one.status, Status::Unreachable);
    bool sawChain2 = false;
    for (const ChainFailure& f : one.unreachable)
        if (f.chain == 1) {
            sawChain2 = true;
            EXPECT_NEAR(f.excess, 12.5, 1e-9);
        }
    EXPECT_TRUE(sawChain2);
}

TEST_P(InverseKernels, TooCloseIsNegativeExcess) {
    // Crank 800, link 300: the joint must stay at least 500 from the ground joint.
    const Robot robot("short", "u", {Vec2(0, 0), Vec2(2000, 0), Vec2(1000, 1700)}, {800, 800, 800}, {300, 300, 300},
                      {Vec2(-100, 0), Vec2(100, 0), Vec2(0, 100)});
    const Pose pose{100 + 200, 0, 0};  // B_0 at (200, 0): 300 inside the fold limit
    const IkModeResult r = solve(robot, pose, WorkingMode{});
    ASSERT_EQ(r.status, Status::Unreachable);
    ASSERT_GE(r.unreachable.size(), 1);
    EXPECT_EQ(r.unreachable[0].chain, 0);
    EXPECT_NEAR(r.unreachable[0].excess, -300.0, 1e-9);
}

TEST_P(InverseKernels, NonFiniteInputIsInvalid) {
    const Robot robot = Robot::thesis();
    EXPECT_EQ(solve(robot, {std::nan(""), 1000, 0}).status, Status::InvalidInput);
    EXPECT_EQ(solve(robot, {0, INFINITY, 0}, WorkingMode{}).status, Status::InvalidInput);
    EXPECT_EQ(solve(robot, {0, 1000, -INFINITY}).status, Status::InvalidInput);
}

TEST_P(InverseKernels, StretchedChainOnTheLimitIsDegradedTypeOne) {
    const Robot robot = Robot::thesis();
    const Pose pose = test::stretchedChainOnePose(robot);
    const Vec2 dir = (robot.platformJoint(pose, 0) - robot.base(0)).normalized();
    EXPECT_NEAR((robot.platformJoint(pose, 0) - robot.base(0)).norm(), 1600.0, 1e-9);
    const IkModeResult r = solve(robot, pose, WorkingMode{});
    ASSERT_EQ(r.status, Status::Degraded);
    EXPECT_EQ(r.solution.singular, SingularityKind::TypeI);
    EXPECT_EQ(r.solution.measure.typeIChain, 0);
    EXPECT_LT(r.solution.measure.typeI, 1e-6);
    const double expected = std::atan2(dir.y(), dir.x());
    EXPECT_NEAR(wrapPi(r.solution.angles.crank[0] - expected), 0, 1e-7);
    EXPECT_NEAR(wrapPi(r.solution.angles.link[0] - expected), 0, 1e-7);
    // A hair further is out of reach, by that hair.
    const Pose beyond{pose.x + 1e-3 * dir.x(), pose.y + 1e-3 * dir.y(), pose.phi};
    const IkModeResult u = solve(robot, beyond, WorkingMode{});
    ASSERT_EQ(u.status, Status::Unreachable);
    EXPECT_NEAR(u.unreachable[0].excess, 1e-3, 1e-9);
}

TEST_P(InverseKernels, FarAwayPoseHasAFiniteExcess) {
    // |B − A|² overflows here; the distance itself does not.
    const Robot robot = Robot::thesis();
    const IkModeResult r = solve(robot, {1e200, 0, 0}, WorkingMode{});
    ASSERT_EQ(r.status, Status::Unreachable);
    ASSERT_EQ(r.unreachable.size(), 3);
    for (const ChainFailure& f : r.unreachable) EXPECT_NEAR(f.excess / 1e200, 1.0, 1e-12);
}

TEST_P(InverseKernels, PlatformJointOnItsGroundJointTakesTheXAxis) {
    // Crank = link = 800: B_1 may sit on A_1, where every crank angle closes chain 1.
    const Robot robot = Robot::thesis();
    const double phi = degToRad(150);
    const Vec2 arm = rotate(robot.platform(0), std::cos(phi), std::sin(phi));
    const Pose pose{robot.base(0).x() - arm.x(), robot.base(0).y() - arm.y(), phi};
    for (const WorkingMode& mode : {*WorkingMode::parse("+++"), *WorkingMode::parse("-++")}) {
        const IkModeResult r = solve(robot, pose, mode);
        ASSERT_EQ(r.status, Status::Degraded);
        EXPECT_EQ(r.solution.singular, SingularityKind::TypeI);
        EXPECT_EQ(r.solution.measure.typeIChain, 0);
        EXPECT_NEAR(r.solution.angles.crank[0], 0.0, 1e-12);
        EXPECT_NEAR(std::abs(wrapPi(r.solution.angles.link[0])), kPi, 1e-9);
        EXPECT_LT(test::closureError(robot, pose, r.solution.angles.crank), 1e-9 * robot.size());
        EXPECT_LT(r.solution.residual, 1e-9 * robot.size());
    }
}

TEST_P(InverseKernels, FoldedChainOnTheInnerLimitIsDegradedTypeOne) {
    // Chain 1 with crank 800, link 300: B_1 at exactly 500 from A_1 folds the link back onto
    // the crank; chains 2 and 3 reach their joints comfortably.
    const Robot robot("short", "u", {Vec2(0, 0), Vec2(2000, 0), Vec2(1000, 1500)}, {800, 800, 800}, {300, 800, 800},
                      {Vec2(-100, 0), Vec2(100, 0), Vec2(0, 100)});
    const Pose pose{100 + 500, 0, 0};
    const IkModeResult r = solve(robot, pose, WorkingMode{});
    ASSERT_EQ(r.status, Status::Degraded);
    EXPECT_EQ(r.solution.measure.typeIChain, 0);
    EXPECT_LT(r.solution.measure.typeI, 1e-6);
    EXPECT_NEAR(wrapPi(r.solution.angles.crank[0]), 0.0, 1e-7);
    EXPECT_NEAR(std::abs(wrapPi(r.solution.angles.link[0])), kPi, 1e-7);
    // A hair closer is out of reach, by that hair.
    const IkModeResult u = solve(robot, {pose.x - 1e-3, pose.y, pose.phi}, WorkingMode{});
    ASSERT_EQ(u.status, Status::Unreachable);
    EXPECT_NEAR(u.unreachable[0].excess, -1e-3, 1e-9);
}

TEST_P(InverseKernels, FoldedChainWithCrankAndLinkAlmostEqualHasARoundingResidual) {
    // Crank 800, link 800 + 1.6e-7 (1e-10 of the size): folded, B_1 stands 1.6e-7 from A_1.
    // Here one ppm short of the fold, inside the rounding slack: the chain counts as folded.
    // crank² − link² keeps only the rounding of the lengths there, and a crank vector taken
    // from it came out 1e-6 too long: the angles were right, the residual 1e-6 of the size.
    const double gap = 1.6e-7;
    const Robot robot("folded", "u", {Vec2(0, 0), Vec2(200, -800), Vec2(100, 950)}, {800, 500, 500},
                      {800 + gap, 500, 500}, {Vec2(0, 0), Vec2(200, 0), Vec2(100, 150)});
    const Pose pose{gap * (1 - 1e-6), 0, 0};
    for (const WorkingMode& mode : {*WorkingMode::parse("+++"), *WorkingMode::parse("-++")}) {
        SCOPED_TRACE(mode.toString());
        const IkModeResult r = solve(robot, pose, mode);
        ASSERT_EQ(r.status, Status::Degraded);
        EXPECT_EQ(r.solution.measure.typeIChain, 0);
        EXPECT_LT(r.solution.residual, 1e-12 * robot.size());
        EXPECT_LT(test::closureError(robot, pose, r.solution.angles.crank), 1e-12 * robot.size());
    }
}

TEST(InverseBuilds, AvxAndScalarBuildsGiveTheSameAnswers) {
    if (!detail::kernelAvailable(InverseKernel::Avx2)) GTEST_SKIP() << "this CPU cannot run the AVX2 build";
    test::RandomRobots rnd(12);
    int compared = 0;
    for (int trial = 0; trial < 2000; ++trial) {
        const auto [robot, pose] = rnd.robotAndPose();
        const IkResult a = detail::solveInverse(InverseKernel::Scalar, robot, pose);
        const IkResult b = detail::solveInverse(InverseKernel::Avx2, robot, pose);
        ASSERT_EQ(a.solutions.size(), b.solutions.size());
        for (int k = 0; k < a.solutions.size(); ++k) {
            const IkSolution &x = a.solutions[k], &y = b.solutions[k];
            for (int i = 0; i < 3; ++i) {
                // Rounding differs (the vector build fuses multiply-adds); far from a
                // stretched or folded chain it moves an angle by a few ulps only.
                const double tol = x.measure.typeI > 1e-3 ? 1e-12 : 1e-6;
                EXPECT_NEAR(wrapPi(x.angles.crank[i] - y.angles.crank[i]), 0.0, tol);
                EXPECT_NEAR(wrapPi(x.angles.link[i] - y.angles.link[i]), 0.0, tol);
            }
            EXPECT_NEAR(x.measure.typeI, y.measure.typeI, 1e-9);
            EXPECT_NEAR(x.measure.typeII, y.measure.typeII, 1e-9);
            ++compared;
        }
        // One-mode calls of the vector build match its all-modes call exactly.
        const IkModeResult one = detail::solveInverse(InverseKernel::Avx2, robot, pose, WorkingMode::fromIndex(trial % 8));
        EXPECT_EQ(one.solution.angles.crank, b.solutions[trial % 8].angles.crank);
    }
    EXPECT_EQ(compared, 2000 * 8);
}

TEST(WorkingModeText, ParsesAndPrints) {
    for (int k = 0; k < 8; ++k) {
        const WorkingMode m = WorkingMode::fromIndex(k);
        EXPECT_EQ(WorkingMode::parse(m.toString())->index(), k);
    }
    EXPECT_EQ(WorkingMode::fromIndex(5).toString(), "-+-");
    EXPECT_FALSE(WorkingMode::parse("++"));
    EXPECT_FALSE(WorkingMode::parse("+x+"));
    EXPECT_FALSE(WorkingMode::parse("++++"));
}

TEST(Angles, WrapToTheirRanges) {
    EXPECT_DOUBLE_EQ(wrap360(-10), 350);
    EXPECT_DOUBLE_EQ(wrap360(720), 0);
    EXPECT_EQ(wrap360(-1e-15), 0.0);  // rounds to 360: printed as 0
    EXPECT_NEAR(wrapPi(3 * kPi / 2), -kPi / 2, 1e-15);
    EXPECT_GE(wrapTwoPi(-1e-17), 0.0);
    EXPECT_LT(wrapTwoPi(-1e-17), 2 * kPi);
}

// Found by fuzz_solvers: solveForward takes any finite cranks and signs the elbows with cross
// products, but workingModeOf took sin(link − crank), and with a crank of 1e17 rad the
// difference is −1e17 whatever the link angle: both elbows got one sign.
TEST(WorkingModeOf, CranksManyTurnsLarge) {
    for (double crank : {1e17, -3e20, 1e300}) {
        const double along = std::atan2(std::sin(crank), std::cos(crank));  // the crank's direction
        for (int sign : {1, -1}) {
            ChainAngles a;
            a.crank = {crank, 0.0, 0.0};
            a.link = {along + sign * kPi / 2, kPi / 2, -kPi / 2};
            EXPECT_EQ(workingModeOf(a).sign[0], sign) << crank;
            EXPECT_EQ(workingModeOf(a).sign[1], 1);
            EXPECT_EQ(workingModeOf(a).sign[2], -1);
        }
    }
}

}  // namespace

#include "kinematics/inverse.h"

#include "kinematics/geometry.h"
#include "random_robots.h"

#include <gtest/gtest.h>

using namespace rrr;

namespace {

double deg360(double rad) { return wrap360(radToDeg(rad)); }

TEST(Inverse, ThesisHomePoseGivesTheVb6Answer) {
    const Robot robot = Robot::thesis();
    const IkModeResult r = solveInverse(robot, {0, 1000, degToRad(150)}, *WorkingMode::parse("+++"));
    ASSERT_EQ(r.status, Status::Ok);
    EXPECT_NEAR(deg360(r.solution.angles.crank[0]), 9.602, 5e-4);
    EXPECT_NEAR(deg360(r.solution.angles.crank[1]), 115.369, 5e-4);
    EXPECT_NEAR(deg360(r.solution.angles.crank[2]), 235.772, 5e-4);
    EXPECT_LT(r.solution.residual, 1e-9 * robot.size());
}

TEST(Inverse, EveryModeClosesEveryChainAndHasItsSigns) {
    test::RandomRobots rnd(11);
    for (int trial = 0; trial < 300; ++trial) {
        const auto [robot, pose] = rnd.robotAndPose();
        const IkResult all = solveInverse(robot, pose);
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
            // One-mode call agrees with the all-modes call.
            const IkModeResult one = solveInverse(robot, pose, s.mode);
            EXPECT_EQ(one.solution.angles.crank, s.angles.crank);
            EXPECT_EQ(one.solution.angles.link, s.angles.link);
        }
    }
}

TEST(Inverse, UnreachablePoseNamesChainAndDistance) {
    const Robot robot = Robot::thesis();
    // Far beyond chain reach: every chain too far.
    IkResult far = solveInverse(robot, {0, 5000, 0});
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
    const IkModeResult one = solveInverse(robot, pose, WorkingMode{});
    ASSERT_EQ(one.status, Status::Unreachable);
    bool sawChain2 = false;
    for (const ChainFailure& f : one.unreachable)
        if (f.chain == 1) {
            sawChain2 = true;
            EXPECT_NEAR(f.excess, 12.5, 1e-9);
        }
    EXPECT_TRUE(sawChain2);
}

TEST(Inverse, TooCloseIsNegativeExcess) {
    // Crank 800, link 300: the joint must stay at least 500 from the ground joint.
    const Robot robot("short", "u", {Vec2(0, 0), Vec2(2000, 0), Vec2(1000, 1700)}, {800, 800, 800}, {300, 300, 300},
                      {Vec2(-100, 0), Vec2(100, 0), Vec2(0, 100)});
    const Pose pose{100 + 200, 0, 0};  // B_0 at (200, 0): 300 inside the fold limit
    const IkModeResult r = solveInverse(robot, pose, WorkingMode{});
    ASSERT_EQ(r.status, Status::Unreachable);
    ASSERT_GE(r.unreachable.size(), 1);
    EXPECT_EQ(r.unreachable[0].chain, 0);
    EXPECT_NEAR(r.unreachable[0].excess, -300.0, 1e-9);
}

TEST(Inverse, NonFiniteInputIsInvalid) {
    const Robot robot = Robot::thesis();
    EXPECT_EQ(solveInverse(robot, {std::nan(""), 1000, 0}).status, Status::InvalidInput);
    EXPECT_EQ(solveInverse(robot, {0, INFINITY, 0}, WorkingMode{}).status, Status::InvalidInput);
    EXPECT_EQ(solveInverse(robot, {0, 1000, -INFINITY}).status, Status::InvalidInput);
}

TEST(Inverse, StretchedChainOnTheLimitIsDegradedTypeOne) {
    const Robot robot = Robot::thesis();
    const Pose pose = test::stretchedChainOnePose(robot);
    const Vec2 dir = (robot.platformJoint(pose, 0) - robot.base(0)).normalized();
    EXPECT_NEAR((robot.platformJoint(pose, 0) - robot.base(0)).norm(), 1600.0, 1e-9);
    const IkModeResult r = solveInverse(robot, pose, WorkingMode{});
    ASSERT_EQ(r.status, Status::Degraded);
    EXPECT_EQ(r.solution.singular, SingularityKind::TypeI);
    EXPECT_EQ(r.solution.measure.typeIChain, 0);
    EXPECT_LT(r.solution.measure.typeI, 1e-6);
    const double expected = std::atan2(dir.y(), dir.x());
    EXPECT_NEAR(wrapPi(r.solution.angles.crank[0] - expected), 0, 1e-7);
    EXPECT_NEAR(wrapPi(r.solution.angles.link[0] - expected), 0, 1e-7);
    // A hair further is out of reach, by that hair.
    const Pose beyond{pose.x + 1e-3 * dir.x(), pose.y + 1e-3 * dir.y(), pose.phi};
    const IkModeResult u = solveInverse(robot, beyond, WorkingMode{});
    ASSERT_EQ(u.status, Status::Unreachable);
    EXPECT_NEAR(u.unreachable[0].excess, 1e-3, 1e-9);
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

}  // namespace

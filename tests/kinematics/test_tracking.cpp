#include "kinematics/tracking.h"

#include "kinematics/inverse.h"
#include "random_robots.h"

#include <Eigen/LU>
#include <gtest/gtest.h>

using namespace rrr;

namespace {

const Cranks kHome{{degToRad(9), degToRad(115), degToRad(235)}};

Configuration homeAssembly(int which) {
    const FkResult r = solveForward(Robot::thesis(), kHome);
    return {r.solutions[which].pose, r.solutions[which].angles};
}

TEST(Tracking, FollowsTheSameAssemblyAsTheExactSolver) {
    const Robot robot = Robot::thesis();
    for (int which = 0; which < 2; ++which) {
        Configuration cfg = homeAssembly(which);
        for (int k = 1; k <= 40; ++k) {
            const Cranks c{{kHome.theta[0] + degToRad(0.25 * k), kHome.theta[1] - degToRad(0.1 * k), kHome.theta[2]}};
            const TrackResult t = trackForward(robot, cfg, c);
            ASSERT_TRUE(t.status == Status::Ok || t.status == Status::Degraded) << k;
            EXPECT_LT(t.solution.residual, 1e-9 * robot.size());
            // It is one of the exact solutions, and the nearest one to where it came from.
            const FkResult exact = solveForward(robot, c);
            int nearest = -1;
            double best = 1e9;
            for (int s = 0; s < exact.solutions.size(); ++s) {
                const double d = test::poseDistance(robot, exact.solutions[s].pose, cfg.pose);
                if (d < best) best = d, nearest = s;
            }
            ASSERT_GE(nearest, 0);
            EXPECT_LT(test::poseDistance(robot, exact.solutions[nearest].pose, t.solution.pose), 1e-9);
            cfg = {t.solution.pose, t.solution.angles};
        }
    }
}

TEST(Tracking, ALargeCrankJumpStillStaysOnTheBranch) {
    const Robot robot = Robot::thesis();
    const Configuration cfg = homeAssembly(1);
    const Cranks c{{kHome.theta[0] + degToRad(6), kHome.theta[1] + degToRad(4), kHome.theta[2] - degToRad(5)}};
    const TrackResult t = trackForward(robot, cfg, c);
    ASSERT_EQ(t.status, Status::Ok);
    // Walking there in small steps lands on the same pose.
    Configuration walk = cfg;
    for (int k = 1; k <= 100; ++k) {
        Cranks m;
        for (int i = 0; i < 3; ++i) m.theta[i] = kHome.theta[i] + (c.theta[i] - kHome.theta[i]) * k / 100.0;
        const TrackResult s = trackForward(robot, walk, m);
        ASSERT_EQ(s.status, Status::Ok);
        walk = {s.solution.pose, s.solution.angles};
    }
    EXPECT_LT(test::poseDistance(robot, walk.pose, t.solution.pose), 1e-9);
}

TEST(Tracking, RefusesToCrossATypeTwoSingularity) {
    const Robot robot = Robot::thesis();
    Configuration cfg = homeAssembly(0);
    const int n0 = solveForward(robot, kHome).solutions.size();
    // Turn crank 1 until the exact solver loses assembly modes; tracking must stop with a
    // reason before or there, never jump to another branch.
    bool refused = false;
    for (int k = 1; k <= 1440 && !refused; ++k) {
        const Cranks c{{kHome.theta[0] + degToRad(0.25 * k), kHome.theta[1], kHome.theta[2]}};
        const TrackResult t = trackForward(robot, cfg, c);
        if (t.status == Status::Unreachable) {
            refused = true;
            EXPECT_NE(t.reason, TrackResult::Reason::None);
            EXPECT_NE(t.reason, TrackResult::Reason::InvalidInput);
            break;
        }
        const double detBefore = jacobians(robot, cfg).A.determinant();
        const double detAfter = jacobians(robot, {t.solution.pose, t.solution.angles}).A.determinant();
        EXPECT_GT(detBefore * detAfter, 0) << "crossed a type-II singularity at step " << k;
        cfg = {t.solution.pose, t.solution.angles};
    }
    EXPECT_TRUE(refused);
    EXPECT_EQ(n0, 2);
}

TEST(Tracking, NonFiniteInputIsInvalid) {
    const TrackResult t = trackForward(Robot::thesis(), homeAssembly(0), {{std::nan(""), 0, 0}});
    EXPECT_EQ(t.status, Status::InvalidInput);
    EXPECT_EQ(t.reason, TrackResult::Reason::InvalidInput);
}

TEST(Tracking, CranksWithNoAssemblyAreUnreachable) {
    const TrackResult t =
        trackForward(Robot::thesis(), homeAssembly(0), {{degToRad(240), degToRad(30), degToRad(150)}});
    EXPECT_EQ(t.status, Status::Unreachable);
    EXPECT_EQ(t.reason, TrackResult::Reason::NoConvergence);
}

}  // namespace

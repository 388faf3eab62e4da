#include "kinematics/workspace.h"

#include "kinematics/geometry.h"
#include "kinematics/inverse.h"
#include "random_robots.h"

#include <gtest/gtest.h>

using namespace rrr;

namespace {

// Area by counting grid cells whose centre is in the workspace.
double gridArea(const Robot& robot, double phi, int n) {
    const double R = 2.0 * robot.size() + 2000;
    const Vec2 c = (robot.base(0) + robot.base(1) + robot.base(2)) / 3.0;
    const double cell = 2 * R / n;
    long inside = 0;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            inside += inWorkspace(robot, {c.x() - R + (i + 0.5) * cell, c.y() - R + (j + 0.5) * cell, phi});
    return inside * cell * cell;
}

TEST(Workspace, AreaMatchesAGridCountOnRandomRobots) {
    test::RandomRobots rnd(9);
    int nonEmpty = 0;
    for (int trial = 0; trial < 12; ++trial) {
        const Robot robot = rnd.robot();
        const double phi = rnd.uniform(-kPi, kPi);
        const Workspace ws = constantOrientationWorkspace(robot, phi);
        const double grid = gridArea(robot, phi, 800);
        const double cell = (4.0 * robot.size() + 4000) / 800;
        // Grid error is about the perimeter times a cell.
        double perimeter = 0;
        for (const Arc& a : ws.boundary) perimeter += a.radius * std::abs(a.sweep);
        EXPECT_NEAR(ws.area, grid, perimeter * cell + 1e-6) << "trial " << trial;
        nonEmpty += ws.area > 0;
    }
    EXPECT_GT(nonEmpty, 6);
}

TEST(Workspace, BoundaryIsAClosedChainOfArcsOnTheLimits) {
    const Robot robot = Robot::thesis();
    const Workspace ws = constantOrientationWorkspace(robot, degToRad(150));
    ASSERT_FALSE(ws.boundary.empty());
    EXPECT_GT(ws.area, 0);
    for (const Arc& a : ws.boundary) {
        const Vec2 s = a.center + a.radius * unit(a.start);
        const Vec2 e = a.center + a.radius * unit(a.start + a.sweep);
        // Each arc ends where another starts.
        int joins = 0;
        for (const Arc& b : ws.boundary)
            joins += ((b.center + b.radius * unit(b.start)) - e).norm() < 1e-6 * robot.size();
        EXPECT_EQ(joins, 1);
        // Points on the arc are reachable poses, just at the chain's limit.
        const Vec2 mid = a.center + a.radius * unit(a.start + 0.5 * a.sweep);
        EXPECT_TRUE(inWorkspace(robot, {mid.x(), mid.y(), ws.phi}));
        const Vec2 outward = (mid - a.center).normalized() * (a.outer ? 1.0 : -1.0);
        const Vec2 beyond = mid + 1e-6 * robot.size() * outward;
        EXPECT_FALSE(inWorkspace(robot, {beyond.x(), beyond.y(), ws.phi}));
        (void)s;
    }
}

TEST(Workspace, InWorkspaceAgreesWithInverseReachability) {
    test::RandomRobots rnd(10);
    const Robot robot = rnd.robot();
    for (int k = 0; k < 20000; ++k) {
        const Pose p{rnd.uniform(-2000, 2000), rnd.uniform(-2000, 2000), rnd.uniform(-kPi, kPi)};
        EXPECT_EQ(inWorkspace(robot, p), solveInverse(robot, p).status != Status::Unreachable);
    }
}

TEST(Workspace, SingleDiskWhenOneChainLimitsEverything) {
    // Chain 1 short (reach 200), chains 2 and 3 long and close: the workspace is chain 1's
    // disk of radius 200 (crank = link, so no inner hole), area π·200².
    const Robot robot("disk", "u", {Vec2(0, 0), Vec2(100, 0), Vec2(0, 100)}, {100, 1000, 1000}, {100, 1000, 1000},
                      {Vec2(0, 0), Vec2(50, 0), Vec2(0, 50)});
    const Workspace ws = constantOrientationWorkspace(robot, 0);
    EXPECT_NEAR(ws.area, kPi * 200 * 200, 1e-6);
    ASSERT_EQ(ws.boundary.size(), 1u);
    EXPECT_TRUE(ws.boundary[0].outer);
    EXPECT_NEAR(ws.boundary[0].sweep, 2 * kPi, 1e-12);
}

TEST(Workspace, AnnulusHoleIsSubtracted) {
    // Crank 300, link 100 on chain 1: annulus 200..400 around the origin; other chains reach far.
    const Robot robot("ring", "u", {Vec2(0, 0), Vec2(10, 0), Vec2(0, 10)}, {300, 2000, 2000}, {100, 2000, 2000},
                      {Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)});
    const Workspace ws = constantOrientationWorkspace(robot, 0.3);
    EXPECT_NEAR(ws.area, kPi * (400.0 * 400 - 200.0 * 200), 1e-6);
}

TEST(Workspace, EmptyAndNonFinite) {
    const Robot robot("apart", "u", {Vec2(0, 0), Vec2(10000, 0), Vec2(0, 10000)}, {100, 100, 100}, {100, 100, 100},
                      {Vec2(0, 0), Vec2(50, 0), Vec2(0, 50)});
    EXPECT_EQ(constantOrientationWorkspace(robot, 0).area, 0.0);
    EXPECT_TRUE(constantOrientationWorkspace(robot, 0).boundary.empty());
    EXPECT_TRUE(constantOrientationWorkspace(Robot::thesis(), std::nan("")).boundary.empty());
}

}  // namespace

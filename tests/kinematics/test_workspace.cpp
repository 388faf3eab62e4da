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

namespace {

// The thesis robot with P moved `offset` (platform frame) away from the platform: the same
// workspace, translated by R(φ)·offset. Its area cannot exceed the smallest disc a chain
// allows, π·(crank + link)²; with the platform joints 4e13 from P the arcs' area terms
// (centres 4e13 out) cancelled and gave 1.9e11 for a physical maximum of 8.0e6.
TEST(Workspace, AreaDoesNotDependOnWhereThePointPIs) {
    const Robot thesis = Robot::thesis();
    for (double phi : {0.0, degToRad(150), degToRad(-73)}) {
        const double ref = constantOrientationWorkspace(thesis, phi).area;
        ASSERT_GT(ref, 1e5);
        for (const double d : {4e13, -3e9, 1e6}) {
            SCOPED_TRACE(testing::Message() << "phi " << phi << ", offset " << d);
            const Vec2 offset(d, 0.7 * d);
            std::array<Vec2, 3> base, platform;
            std::array<double, 3> crank, link;
            for (int i = 0; i < 3; ++i) {
                base[i] = thesis.base(i);
                platform[i] = thesis.platform(i) + offset;
                crank[i] = thesis.crank(i);
                link[i] = thesis.link(i);
            }
            const Robot far("far P", "units", base, crank, link, platform);
            const Workspace ws = constantOrientationWorkspace(far, phi);
            EXPECT_LE(ws.area, kPi * std::pow(thesis.crank(0) + thesis.link(0), 2));
            // Rounding of the joints' coordinates (ulp 0.008 at 4e13) moves the circles by that
            // much: the area by about the perimeter times it.
            EXPECT_NEAR(ws.area, ref, 1e-15 * std::abs(d) * 4 * kPi * 1600 + 1e-9 * ref);
            // The arcs are where the chains' circles are: centre A_i − R(φ)·b_i.
            for (const Arc& a : ws.boundary) {
                const Vec2 centre = far.base(a.chain) - rotate(far.platform(a.chain), std::cos(phi), std::sin(phi));
                EXPECT_LE((a.center - centre).norm(), 1e-15 * std::abs(d) + 1e-9);
            }
        }
    }
}

}  // namespace

TEST(Workspace, BoundaryLoopsAreClosedAndHoldEveryArc) {
    // The robot whose overlay was filled wrongly (inner limits: crank 700, link 900), and
    // random ones.
    const Robot thesis = Robot::thesis();
    std::vector<std::pair<Robot, double>> cases{
        {Robot("trial", "units", {Vec2(0, 0), Vec2(900, 1558.85), Vec2(-900, 1558.85)}, {700, 700, 700},
               {900, 900, 900}, {thesis.platform(0), thesis.platform(1), thesis.platform(2)}),
         degToRad(150)}};
    test::RandomRobots rnd(31);
    for (int k = 0; k < 30; ++k) {
        Robot r = rnd.robot();
        cases.emplace_back(r, rnd.uniform(-kPi, kPi));
    }
    int withInner = 0;
    for (const auto& [robot, phi] : cases) {
        const Workspace ws = constantOrientationWorkspace(robot, phi);
        const std::vector<std::vector<Arc>> loops = boundaryLoops(ws);
        std::size_t arcs = 0;
        for (const std::vector<Arc>& loop : loops) {
            arcs += loop.size();
            for (std::size_t i = 0; i < loop.size(); ++i) {
                const Arc& a = loop[i];
                const Arc& b = loop[(i + 1) % loop.size()];
                const Vec2 end = a.center + a.radius * unit(a.start + a.sweep);
                const Vec2 next = b.center + b.radius * unit(b.start);
                EXPECT_LT((end - next).norm(), 1e-6 * robot.size()) << robot.name();
            }
        }
        EXPECT_EQ(arcs, ws.boundary.size());
        withInner += std::any_of(ws.boundary.begin(), ws.boundary.end(), [](const Arc& a) { return !a.outer; });
    }
    EXPECT_GT(withInner, 3);
}

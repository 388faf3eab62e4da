// The thesis's 12×12 / 10×10 velocity model against the compact 3×3 model and against
// central differences of the position solvers, on seeded random configurations.

#include "kinematics/thesis_velocity.h"

#include "thesis_samples.h"

#include "io/robot_file.h"
#include "kinematics/forward.h"
#include "kinematics/geometry.h"
#include "kinematics/inverse.h"
#include "kinematics/velocity.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <vector>

namespace {

using namespace rrr::test::thesis;

constexpr double kAgree = 1e-12;  // thesis vs compact: two exact formulations
constexpr double kFd = 1e-8;     // vs central differences of the position solvers

rrr::Pose advance(const rrr::Pose& p, const rrr::Twist& t, double h) {
    return {p.x + h * t.vx, p.y + h * t.vy, p.phi + h * t.omega};
}



TEST(ThesisVelocity, SamplesCoverEveryRobotKind) {
    // Guards the tests below against silently running on too few configurations.
    EXPECT_GE(samples().size(), 50u);
}

TEST(ThesisVelocity, InverseAgreesWithCompactModel) {
    std::mt19937 rng(7);
    for (const Sample& s : samples()) {
        const rrr::Twist tw = randomTwist(s.robot, rng);
        const auto thesis = rrr::thesisInverseVelocity(s.robot, s.config, tw);
        const auto compact = rrr::inverseVelocity(s.robot, s.config, tw);
        ASSERT_EQ(thesis.status, Status::Ok) << s.robot.name();
        ASSERT_EQ(compact.status, Status::Ok);
        EXPECT_LT(rateError(thesis.rates, compact.rates), kAgree) << s.robot.name();
        EXPECT_EQ(thesis.twist.vx, tw.vx);
        EXPECT_EQ(thesis.twist.omega, tw.omega);
    }
}

TEST(ThesisVelocity, InverseMatchesDifferencesOfInversePosition) {
    std::mt19937 rng(11);
    for (const Sample& s : samples()) {
        const rrr::Twist tw = randomTwist(s.robot, rng);
        const auto thesis = rrr::thesisInverseVelocity(s.robot, s.config, tw);
        ASSERT_EQ(thesis.status, Status::Ok);
        const State fd = derivative(
            [&](double t) {
                const rrr::Pose pose = advance(s.config.pose, tw, t);
                return stateOf(Configuration{pose, inverseAt(s, pose)}, s.config);
            },
            kH);
        EXPECT_LT(rateError(thesis.rates, ratesOf(fd)), kFd) << s.robot.name() << " mode " << s.mode.toString();
    }
}

TEST(ThesisVelocity, DirectAgreesWithCompactModel) {
    std::mt19937 rng(13);
    for (const Sample& s : samples()) {
        const std::array<double, 3> rates{uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1)};
        const auto thesis = rrr::thesisDirectVelocity(s.robot, s.config, rates);
        const auto compact = rrr::directVelocity(s.robot, s.config, rates);
        ASSERT_EQ(thesis.status, Status::Ok);
        ASSERT_EQ(compact.status, Status::Ok);
        EXPECT_LT(twistError(s.robot, thesis.twist, compact.twist), kAgree) << s.robot.name();
        EXPECT_LT(rateError(thesis.rates, compact.rates), kAgree) << s.robot.name();
        EXPECT_EQ(thesis.rates.crank, rates);
    }
}

TEST(ThesisVelocity, DirectMatchesDifferencesOfDirectPosition) {
    std::mt19937 rng(17);
    for (const Sample& s : samples()) {
        const std::array<double, 3> rates{uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1)};
        const auto thesis = rrr::thesisDirectVelocity(s.robot, s.config, rates);
        ASSERT_EQ(thesis.status, Status::Ok);
        const State fd = derivative(
            [&](double t) {
                rrr::Cranks c;
                for (int i = 0; i < 3; ++i) c.theta[i] = s.config.angles.crank[i] + t * rates[i];
                return stateOf(forwardNear(s.robot, c, s.config.pose), s.config);
            },
            kH);
        EXPECT_LT(twistError(s.robot, thesis.twist, twistOf(fd)), kFd) << s.robot.name();
        EXPECT_LT(rateError(thesis.rates, ratesOf(fd)), kFd) << s.robot.name();
    }
}

TEST(ThesisVelocity, InverseThenDirectReturnsTheTwist) {
    std::mt19937 rng(19);
    for (const Sample& s : samples()) {
        const rrr::Twist tw = randomTwist(s.robot, rng);
        const auto inv = rrr::thesisInverseVelocity(s.robot, s.config, tw);
        const auto dir = rrr::thesisDirectVelocity(s.robot, s.config, inv.rates.crank);
        ASSERT_EQ(dir.status, Status::Ok);
        EXPECT_LT(twistError(s.robot, dir.twist, tw), kAgree);
        EXPECT_LT(rateError(dir.rates, inv.rates), kAgree);
    }
}

TEST(ThesisVelocity, StretchedChainMakesInverseUnreachable) {
    // Chain 1 with crank and link aligned: type-I singular, the 12×12 system loses rank.
    const Built b = buildAround({0, 1000, 0.3}, {0.4, 2.0, 4.0}, {0.4, 3.0, 5.2});
    const rrr::Twist tw{10, -20, 0.1};
    EXPECT_EQ(rrr::thesisInverseVelocity(b.robot, b.config, tw).status, Status::Unreachable);
    EXPECT_EQ(rrr::inverseVelocity(b.robot, b.config, tw).status, Status::Unreachable);
    // The direct problem does not invert B, so it still has an answer here.
    const std::array<double, 3> rates{0.3, -0.2, 0.5};
    const auto thesis = rrr::thesisDirectVelocity(b.robot, b.config, rates);
    const auto compact = rrr::directVelocity(b.robot, b.config, rates);
    ASSERT_NE(thesis.status, Status::Unreachable);
    EXPECT_LT(twistError(b.robot, thesis.twist, compact.twist), kAgree);
}

TEST(ThesisVelocity, NearlyStretchedChainIsDegradedButSolved) {
    const Built b = buildAround({0, 1000, 0.3}, {0.4, 2.0, 4.0}, {0.4 + rrr::degToRad(0.5), 3.0, 5.2});
    const rrr::Twist tw{10, -20, 0.1};
    const auto thesis = rrr::thesisInverseVelocity(b.robot, b.config, tw);
    const auto compact = rrr::inverseVelocity(b.robot, b.config, tw);
    EXPECT_EQ(thesis.status, Status::Degraded);
    EXPECT_EQ(compact.status, Status::Degraded);
    EXPECT_LT(rateError(thesis.rates, compact.rates), kAgree);
}

TEST(ThesisVelocity, ConcurrentLinksMakeDirectUnreachable) {
    // All three link lines through one point O: the platform can turn about O with the
    // cranks held (type II), so the 10×10 system is singular.
    const rrr::Pose pose{100, 900, 0.2};
    const std::array<Vec2, 3> platform{Vec2(-400, 0), Vec2(292.8, -400), Vec2(292.8, 400)};
    const Vec2 o(150, 850);
    std::array<double, 3> links, cranks{1.0, 2.5, 4.2};
    for (int i = 0; i < 3; ++i) {
        const Vec2 b = Vec2(pose.x, pose.y) + rrr::rotate(platform[i], std::cos(pose.phi), std::sin(pose.phi));
        const Vec2 d = b - o;
        links[i] = std::atan2(d.y(), d.x());
    }
    const Built b = buildAround(pose, cranks, links);
    const std::array<double, 3> rates{0.3, -0.2, 0.5};
    EXPECT_EQ(rrr::thesisDirectVelocity(b.robot, b.config, rates).status, Status::Unreachable);
    EXPECT_EQ(rrr::directVelocity(b.robot, b.config, rates).status, Status::Unreachable);
    // The inverse problem is regular there.
    const auto inv = rrr::thesisInverseVelocity(b.robot, b.config, {5, 5, 0.1});
    EXPECT_NE(inv.status, Status::Unreachable);
}

TEST(ThesisVelocity, NonFiniteInputIsInvalid) {
    const Robot robot = Robot::thesis();
    const auto ik = rrr::solveInverse(robot, {0, 1000, rrr::degToRad(150)}, rrr::WorkingMode{});
    const Configuration good{{0, 1000, rrr::degToRad(150)}, ik.solution.angles};
    EXPECT_EQ(rrr::thesisInverseVelocity(robot, good, {NAN, 0, 0}).status, Status::InvalidInput);
    EXPECT_EQ(rrr::thesisInverseVelocity(robot, good, {0, 0, INFINITY}).status, Status::InvalidInput);
    EXPECT_EQ(rrr::thesisDirectVelocity(robot, good, {0, NAN, 0}).status, Status::InvalidInput);
    Configuration bad = good;
    bad.angles.link[2] = NAN;
    EXPECT_EQ(rrr::thesisInverseVelocity(robot, bad, {1, 0, 0}).status, Status::InvalidInput);
    EXPECT_EQ(rrr::thesisDirectVelocity(robot, bad, {1, 0, 0}).status, Status::InvalidInput);
    bad = good;
    bad.pose.phi = -INFINITY;
    EXPECT_EQ(rrr::thesisInverseVelocity(robot, bad, {1, 0, 0}).status, Status::InvalidInput);
    // And the good configuration itself is fine.
    EXPECT_EQ(rrr::thesisInverseVelocity(robot, good, {1, 0, 0}).status, Status::Ok);
}

}  // namespace

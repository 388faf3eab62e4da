// The thesis's acceleration model (ch. 3) against the compact model, against central
// differences of the thesis velocity model along a trajectory, and against second
// differences of the position solvers.

#include "kinematics/thesis_acceleration.h"

#include "thesis_samples.h"

#include "io/robot_file.h"
#include "kinematics/forward.h"
#include "kinematics/geometry.h"
#include "kinematics/inverse.h"
#include "kinematics/thesis_velocity.h"
#include "kinematics/velocity.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <vector>

namespace {

using namespace rrr::test::thesis;
using rrr::test::thesis::stateOf;  // overloaded below for velocity results

constexpr double kAgree = 1e-12;  // thesis vs compact: two exact formulations
constexpr double kFd = 1e-8;     // vs central differences of the thesis velocity model




// Fourth-order second difference (−f(2h) + 16 f(h) − 30 f(0) + 16 f(−h) − f(−2h)) / 12h².
template <typename F>
State secondDerivative(F f, double h) {
    const State a = f(2 * h), b = f(h), o = f(0.0), c = f(-h), d = f(-2 * h);
    State out;
    for (std::size_t k = 0; k < out.size(); ++k)
        out[k] = (-a[k] + 16 * b[k] - 30 * o[k] + 16 * c[k] - d[k]) / (12 * h * h);
    return out;
}

State stateOf(const rrr::VelocityResult& v) {
    State s{v.twist.vx, v.twist.vy, v.twist.omega};
    for (int i = 0; i < 3; ++i) {
        s[3 + i] = v.rates.crank[i];
        s[6 + i] = v.rates.link[i];
    }
    return s;
}

// Pose along a trajectory with constant acceleration: pose + ẋ·t + ẍ·t²/2.
rrr::Pose along(const rrr::Pose& p, const rrr::Twist& v, const rrr::Twist& a, double t) {
    return {p.x + t * v.vx + 0.5 * t * t * a.vx, p.y + t * v.vy + 0.5 * t * t * a.vy,
            p.phi + t * v.omega + 0.5 * t * t * a.omega};
}

rrr::Twist plus(const rrr::Twist& v, const rrr::Twist& a, double t) {
    return {v.vx + t * a.vx, v.vy + t * a.vy, v.omega + t * a.omega};
}

rrr::Twist randomAccel(const Robot& robot, std::mt19937& rng) {
    const double a = 0.3 * robot.size();
    return {uniform(rng, -a, a), uniform(rng, -a, a), uniform(rng, -1.0, 1.0)};
}

std::array<double, 3> random3(std::mt19937& rng, double r) {
    return {uniform(rng, -r, r), uniform(rng, -r, r), uniform(rng, -r, r)};
}

TEST(ThesisAcceleration, InverseAgreesWithCompactModel) {
    std::mt19937 rng(23);
    const auto all = samples();
    ASSERT_GE(all.size(), 50u);
    for (const Sample& s : all) {
        const rrr::Twist tw = randomTwist(s.robot, rng), acc = randomAccel(s.robot, rng);
        const auto thesis = rrr::thesisInverseAcceleration(s.robot, s.config, tw, acc);
        const auto compact = rrr::inverseAcceleration(s.robot, s.config, tw, acc);
        ASSERT_EQ(thesis.status, Status::Ok);
        ASSERT_EQ(compact.status, Status::Ok);
        EXPECT_LT(rateError(thesis.accels, compact.accels), kAgree) << s.robot.name();
        EXPECT_EQ(thesis.accel.vy, acc.vy);
    }
}

TEST(ThesisAcceleration, InverseMatchesDifferencesOfThesisVelocity) {
    std::mt19937 rng(29);
    for (const Sample& s : samples()) {
        const rrr::Twist tw = randomTwist(s.robot, rng), acc = randomAccel(s.robot, rng);
        const auto thesis = rrr::thesisInverseAcceleration(s.robot, s.config, tw, acc);
        ASSERT_EQ(thesis.status, Status::Ok);
        const State fd = derivative(
            [&](double t) {
                const rrr::Pose pose = along(s.config.pose, tw, acc, t);
                const auto v = rrr::thesisInverseVelocity(s.robot, {pose, inverseAt(s, pose)}, plus(tw, acc, t));
                EXPECT_EQ(v.status, Status::Ok);
                return stateOf(v);
            },
            kH);
        EXPECT_LT(rateError(thesis.accels, ratesOf(fd)), kFd) << s.robot.name() << " mode " << s.mode.toString();
    }
}

TEST(ThesisAcceleration, InverseMatchesSecondDifferencesOfPosition) {
    // Independent of every velocity model. A second difference loses more digits
    // (rounding grows as ε/h²), hence the looser bound.
    constexpr double tol = 1e-6, h2 = 3e-4;
    std::mt19937 rng(31);
    for (const Sample& s : samples()) {
        const rrr::Twist tw = randomTwist(s.robot, rng), acc = randomAccel(s.robot, rng);
        const auto thesis = rrr::thesisInverseAcceleration(s.robot, s.config, tw, acc);
        ASSERT_EQ(thesis.status, Status::Ok);
        const State fd = secondDerivative(
            [&](double t) {
                const rrr::Pose pose = along(s.config.pose, tw, acc, t);
                return stateOf(Configuration{pose, inverseAt(s, pose)}, s.config);
            },
            h2);
        EXPECT_LT(rateError(thesis.accels, ratesOf(fd)), tol) << s.robot.name();
    }
}

TEST(ThesisAcceleration, DirectAgreesWithCompactModel) {
    std::mt19937 rng(37);
    for (const Sample& s : samples()) {
        const auto rates = random3(rng, 1.0), accels = random3(rng, 2.0);
        const auto thesis = rrr::thesisDirectAcceleration(s.robot, s.config, rates, accels);
        const auto compact = rrr::directAcceleration(s.robot, s.config, rates, accels);
        ASSERT_EQ(thesis.status, Status::Ok);
        ASSERT_EQ(compact.status, Status::Ok);
        EXPECT_LT(twistError(s.robot, thesis.accel, compact.accel), kAgree) << s.robot.name();
        EXPECT_LT(rateError(thesis.accels, compact.accels), kAgree) << s.robot.name();
        EXPECT_EQ(thesis.accels.crank, accels);
    }
}

TEST(ThesisAcceleration, DirectMatchesDifferencesOfThesisVelocity) {
    std::mt19937 rng(41);
    for (const Sample& s : samples()) {
        const auto rates = random3(rng, 1.0), accels = random3(rng, 2.0);
        const auto thesis = rrr::thesisDirectAcceleration(s.robot, s.config, rates, accels);
        ASSERT_EQ(thesis.status, Status::Ok);
        const State fd = derivative(
            [&](double t) {
                rrr::Cranks c;
                std::array<double, 3> r;
                for (int i = 0; i < 3; ++i) {
                    c.theta[i] = s.config.angles.crank[i] + t * rates[i] + 0.5 * t * t * accels[i];
                    r[i] = rates[i] + t * accels[i];
                }
                const auto v = rrr::thesisDirectVelocity(s.robot, forwardNear(s.robot, c, s.config.pose), r);
                EXPECT_EQ(v.status, Status::Ok);
                return stateOf(v);
            },
            kH);
        EXPECT_LT(twistError(s.robot, thesis.accel, twistOf(fd)), kFd) << s.robot.name();
        EXPECT_LT(rateError(thesis.accels, ratesOf(fd)), kFd) << s.robot.name();
    }
}

TEST(ThesisAcceleration, AtRestOnlyTheCommandedAccelerationActs) {
    // With zero velocity the quadratic terms vanish and acceleration maps like velocity.
    std::mt19937 rng(43);
    for (const Sample& s : samples()) {
        const rrr::Twist acc = randomAccel(s.robot, rng);
        const auto a = rrr::thesisInverseAcceleration(s.robot, s.config, {}, acc);
        const auto v = rrr::thesisInverseVelocity(s.robot, s.config, acc);
        EXPECT_LT(rateError(a.accels, v.rates), kAgree);
    }
}

TEST(ThesisAcceleration, SingularConfigurationsAreUnreachable) {
    const Built stretched = buildAround({0, 1000, 0.3}, {0.4, 2.0, 4.0}, {0.4, 3.0, 5.2});
    EXPECT_EQ(rrr::thesisInverseAcceleration(stretched.robot, stretched.config, {1, 2, 0.1}, {0, 0, 0}).status,
              Status::Unreachable);
    const auto direct = rrr::thesisDirectAcceleration(stretched.robot, stretched.config, {0.1, 0.2, 0.3}, {1, 0, 0});
    EXPECT_NE(direct.status, Status::Unreachable);

    const rrr::Pose pose{100, 900, 0.2};
    const std::array<Vec2, 3> platform{Vec2(-400, 0), Vec2(292.8, -400), Vec2(292.8, 400)};
    const Vec2 o(150, 850);
    std::array<double, 3> links;
    for (int i = 0; i < 3; ++i) {
        const Vec2 d = Vec2(pose.x, pose.y) + rrr::rotate(platform[i], std::cos(pose.phi), std::sin(pose.phi)) - o;
        links[i] = std::atan2(d.y(), d.x());
    }
    const Built concurrent = buildAround(pose, {1.0, 2.5, 4.2}, links);
    EXPECT_EQ(rrr::thesisDirectAcceleration(concurrent.robot, concurrent.config, {0.1, 0.2, 0.3}, {1, 0, 0}).status,
              Status::Unreachable);
    EXPECT_NE(rrr::thesisInverseAcceleration(concurrent.robot, concurrent.config, {1, 2, 0.1}, {0, 0, 1}).status,
              Status::Unreachable);
}

TEST(ThesisAcceleration, NonFiniteInputIsInvalid) {
    const Robot robot = Robot::thesis();
    const rrr::Pose home{0, 1000, rrr::degToRad(150)};
    const Configuration good{home, rrr::solveInverse(robot, home, rrr::WorkingMode{}).solution.angles};
    EXPECT_EQ(rrr::thesisInverseAcceleration(robot, good, {1, 0, 0}, {0, NAN, 0}).status, Status::InvalidInput);
    EXPECT_EQ(rrr::thesisInverseAcceleration(robot, good, {INFINITY, 0, 0}, {0, 0, 0}).status, Status::InvalidInput);
    EXPECT_EQ(rrr::thesisDirectAcceleration(robot, good, {0, 0, 0}, {0, 0, NAN}).status, Status::InvalidInput);
    EXPECT_EQ(rrr::thesisDirectAcceleration(robot, good, {NAN, 0, 0}, {0, 0, 0}).status, Status::InvalidInput);
    Configuration bad = good;
    bad.angles.crank[1] = INFINITY;
    EXPECT_EQ(rrr::thesisDirectAcceleration(robot, bad, {0, 0, 0}, {1, 0, 0}).status, Status::InvalidInput);
    EXPECT_EQ(rrr::thesisInverseAcceleration(robot, good, {1, 0, 0}, {0, 1, 0}).status, Status::Ok);
}

}  // namespace

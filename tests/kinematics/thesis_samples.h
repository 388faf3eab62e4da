#pragma once
// Seeded samples and error measures shared by the thesis-model tests: random robots, poses
// well away from singularities, and relative errors of rates and twists.

#include "io/robot_file.h"
#include "kinematics/forward.h"
#include "kinematics/geometry.h"
#include "kinematics/inverse.h"
#include "kinematics/velocity.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <random>
#include <vector>

namespace rrr::test::thesis {

using rrr::Configuration;
using rrr::Robot;
using rrr::Status;
using rrr::Vec2;

constexpr double kH = 1e-4;       // [s] difference step

struct Sample {
    Robot robot;
    Configuration config;
    rrr::WorkingMode mode;
};

inline double uniform(std::mt19937& rng, double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }

// Bases near a circle, a random triangle platform, random crank and link lengths.
inline Robot randomRobot(std::mt19937& rng) {
    std::array<Vec2, 3> base, platform;
    std::array<double, 3> crank, link;
    const double baseR = uniform(rng, 600.0, 1200.0), platR = uniform(rng, 150.0, 400.0);
    for (int i = 0; i < 3; ++i) {
        const double a = rrr::degToRad(90.0 + 120.0 * i + uniform(rng, -20.0, 20.0));
        base[i] = baseR * uniform(rng, 0.8, 1.2) * rrr::unit(a);
        const double b = rrr::degToRad(-90.0 + 120.0 * i + uniform(rng, -25.0, 25.0));
        platform[i] = platR * uniform(rng, 0.7, 1.3) * rrr::unit(b) + Vec2(uniform(rng, -50, 50), uniform(rng, -50, 50));
        crank[i] = uniform(rng, 0.4, 0.9) * baseR;
        link[i] = uniform(rng, 0.4, 0.9) * baseR;
    }
    return Robot("random", "units", base, crank, link, platform);
}

// A pose and mode the inverse solver closes well away from both singularities, so that
// differences are well conditioned.
inline std::optional<Sample> randomSample(const Robot& robot, std::mt19937& rng) {
    Vec2 centre = (robot.base(0) + robot.base(1) + robot.base(2)) / 3.0;
    for (int attempt = 0; attempt < 500; ++attempt) {
        const double r = 0.4 * robot.size();
        const rrr::Pose pose{centre.x() + uniform(rng, -r, r), centre.y() + uniform(rng, -r, r),
                             uniform(rng, -rrr::kPi, rrr::kPi)};
        const auto mode = rrr::WorkingMode::fromIndex(std::uniform_int_distribution<int>(0, 7)(rng));
        const auto ik = rrr::solveInverse(robot, pose, mode);
        if (ik.status != Status::Ok) continue;
        if (ik.solution.measure.typeI < 0.1 || ik.solution.measure.typeII < 0.1) continue;
        return Sample{robot, Configuration{pose, ik.solution.angles}, mode};
    }
    return std::nullopt;
}

inline std::vector<Sample> samples() {
    std::mt19937 rng(20040624);
    std::vector<Sample> out;
    const std::vector<Robot> fixed{Robot::thesis(), rrr::presetRobot("prototype")};
    for (const Robot& robot : fixed)
        for (int k = 0; k < 15; ++k)
            if (auto s = randomSample(robot, rng)) out.push_back(*s);
    for (int k = 0; k < 30; ++k) {
        const Robot robot = randomRobot(rng);
        if (auto s = randomSample(robot, rng)) out.push_back(*s);
    }
    return out;
}

inline rrr::Twist randomTwist(const Robot& robot, std::mt19937& rng) {
    const double v = 0.2 * robot.size();
    return {uniform(rng, -v, v), uniform(rng, -v, v), uniform(rng, -0.5, 0.5)};
}

inline double maxAbs(const rrr::JointRates& r) {
    double m = 0.0;
    for (int i = 0; i < 3; ++i) m = std::max({m, std::abs(r.crank[i]), std::abs(r.link[i])});
    return m;
}

// max |a − b| over the six rates, relative to the larger rate (at least 1 rad/s).
inline double rateError(const rrr::JointRates& a, const rrr::JointRates& b) {
    double e = 0.0;
    for (int i = 0; i < 3; ++i)
        e = std::max({e, std::abs(a.crank[i] - b.crank[i]), std::abs(a.link[i] - b.link[i])});
    return e / std::max({1.0, maxAbs(a), maxAbs(b)});
}

inline double twistError(const Robot& robot, const rrr::Twist& a, const rrr::Twist& b) {
    const double s = robot.size();
    const double e = std::max({std::abs(a.vx - b.vx) / s, std::abs(a.vy - b.vy) / s, std::abs(a.omega - b.omega)});
    const double m = std::max({1.0, std::abs(a.vx) / s, std::abs(a.vy) / s, std::abs(a.omega)});
    return e / m;
}

inline rrr::ChainAngles inverseAt(const Sample& s, const rrr::Pose& pose) {
    const auto ik = rrr::solveInverse(s.robot, pose, s.mode);
    EXPECT_NE(ik.status, Status::Unreachable);
    return ik.solution.angles;
}

// The assembly of solveForward closest to a reference configuration.
inline Configuration forwardNear(const Robot& robot, const rrr::Cranks& cranks, const rrr::Pose& ref) {
    const auto fk = rrr::solveForward(robot, cranks);
    EXPECT_FALSE(fk.solutions.empty());
    Configuration best{};
    double bestD = INFINITY;
    for (const auto& sol : fk.solutions) {
        const double d = std::hypot(sol.pose.x - ref.x, sol.pose.y - ref.y) / robot.size() +
                         std::abs(rrr::wrapPi(sol.pose.phi - ref.phi));
        if (d < bestD) {
            bestD = d;
            best = Configuration{sol.pose, sol.angles};
        }
    }
    return best;
}

// Pose and joint angles (or their rates) as one vector: x, y, φ, cranks, links.
using State = std::array<double, 9>;

// Angles are taken relative to a reference configuration so differences never wrap.
inline State stateOf(const Configuration& c, const Configuration& ref) {
    State s{c.pose.x, c.pose.y, rrr::wrapPi(c.pose.phi - ref.pose.phi)};
    for (int i = 0; i < 3; ++i) {
        s[3 + i] = rrr::wrapPi(c.angles.crank[i] - ref.angles.crank[i]);
        s[6 + i] = rrr::wrapPi(c.angles.link[i] - ref.angles.link[i]);
    }
    return s;
}

// Fourth-order central difference (8(f(h) − f(−h)) − (f(2h) − f(−2h))) / 12h. The random
// robots move fast enough that 1e-3 s steps leave ~1e-6 truncation error; 1e-4 s leaves
// ~1e-10, still well above the ε/h rounding.
template <typename F>
inline State derivative(F f, double h) {
    const State a = f(2 * h), b = f(h), c = f(-h), d = f(-2 * h);
    State out;
    for (std::size_t k = 0; k < out.size(); ++k) out[k] = (8 * (b[k] - c[k]) - (a[k] - d[k])) / (12 * h);
    return out;
}

inline rrr::Twist twistOf(const State& s) { return {s[0], s[1], s[2]}; }

inline rrr::JointRates ratesOf(const State& s) {
    rrr::JointRates r;
    for (int i = 0; i < 3; ++i) {
        r.crank[i] = s[3 + i];
        r.link[i] = s[6 + i];
    }
    return r;
}

// A robot built around a chosen closed configuration: the bases are placed where the
// chosen crank and link angles put them, so any angles (singular ones included) close.
struct Built {
    Robot robot;
    Configuration config;
};

inline Built buildAround(const rrr::Pose& pose, const std::array<double, 3>& crankAngles,
                  const std::array<double, 3>& linkAngles) {
    const std::array<Vec2, 3> platform{Vec2(-400, 0), Vec2(292.8, -400), Vec2(292.8, 400)};
    std::array<Vec2, 3> base;
    const double c = std::cos(pose.phi), s = std::sin(pose.phi);
    for (int i = 0; i < 3; ++i) {
        const Vec2 b = Vec2(pose.x, pose.y) + rrr::rotate(platform[i], c, s);
        base[i] = b - 800.0 * rrr::unit(linkAngles[i]) - 700.0 * rrr::unit(crankAngles[i]);
    }
    Robot robot("built", "units", base, {700, 700, 700}, {800, 800, 800}, platform);
    return {robot, Configuration{pose, rrr::ChainAngles{crankAngles, linkAngles}}};
}

}  // namespace rrr::test::thesis

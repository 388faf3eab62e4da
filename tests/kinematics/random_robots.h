#pragma once
// Seeded random robots, poses and cranks for the kinematics tests.

#include "kinematics/inverse.h"
#include "kinematics/robot.h"

#include <optional>
#include <random>
#include <utility>

namespace rrr::test {

class RandomRobots {
public:
    explicit RandomRobots(unsigned seed) : m_gen(seed) {}

    double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(m_gen); }

    //! A random, non-degenerate robot of size ~1000 units.
    Robot robot() {
        std::array<Vec2, 3> base, platform;
        std::array<double, 3> crank, link;
        for (int i = 0; i < 3; ++i) {
            const double a = 2.0 * kPi * i / 3.0 + uniform(-0.6, 0.6);
            base[i] = uniform(600, 1200) * Vec2(std::cos(a), std::sin(a));
            crank[i] = uniform(300, 900);
            link[i] = uniform(300, 900);
            const double b = 2.0 * kPi * i / 3.0 + uniform(-0.5, 0.5);
            platform[i] = uniform(150, 450) * Vec2(std::cos(b), std::sin(b)) + Vec2(uniform(-80, 80), uniform(-80, 80));
        }
        return Robot("random", "units", base, crank, link, platform);
    }

    //! A random pose the robot reaches, by rejection sampling around the base centre;
    //! nullopt when a few thousand tries find none (the robot may have no workspace).
    std::optional<Pose> reachablePose(const Robot& robot) {
        const Vec2 centre = (robot.base(0) + robot.base(1) + robot.base(2)) / 3.0;
        for (int k = 0; k < 4000; ++k) {
            Pose p{centre.x() + uniform(-600, 600), centre.y() + uniform(-600, 600), uniform(-kPi, kPi)};
            if (solveInverse(robot, p).status != Status::Unreachable) return p;
        }
        return std::nullopt;
    }

    //! A random robot together with a pose it reaches.
    std::pair<Robot, Pose> robotAndPose() {
        for (;;) {
            Robot r = robot();
            if (const auto p = reachablePose(r)) return {r, *p};
        }
    }

    Cranks cranks() { return {{uniform(-kPi, kPi), uniform(-kPi, kPi), uniform(-kPi, kPi)}}; }

private:
    std::mt19937_64 m_gen;
};

//! Largest closure error | |B_i − C_i| − link_i | of a configuration.
inline double closureError(const Robot& robot, const Pose& pose, const std::array<double, 3>& cranks) {
    double e = 0.0;
    for (int i = 0; i < 3; ++i)
        e = std::max(e, std::abs((robot.platformJoint(pose, i) - robot.crankTip(i, cranks[i])).norm() - robot.link(i)));
    return e;
}

//! The thesis home pose slid along A_1→B_1 until chain 1 is fully stretched (type I);
//! the other chains still reach.
inline Pose stretchedChainOnePose(const Robot& robot) {
    const Pose home{0, 1000, degToRad(150)};
    const Vec2 b0 = robot.platformJoint(home, 0);
    const Vec2 dir = (b0 - robot.base(0)).normalized();
    const double slide = robot.crank(0) + robot.link(0) - (b0 - robot.base(0)).norm();
    return {home.x + slide * dir.x(), home.y + slide * dir.y(), home.phi};
}

inline double poseDistance(const Robot& robot, const Pose& a, const Pose& b) {
    return std::hypot(a.x - b.x, a.y - b.y) / robot.size() + std::abs(wrapPi(a.phi - b.phi));
}

}  // namespace rrr::test

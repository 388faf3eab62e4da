#include "velocity.h"

#include "geometry.h"

#include <Eigen/LU>

namespace rrr {

namespace {

// Below this normalised closeness the matrix to invert is treated as singular: the rates
// are unbounded there, so no number is returned.
constexpr double kSolvable = 1e-10;

Vec2 perp(const Vec2& v) { return {-v.y(), v.x()}; }

Status statusOf(const SingularityMeasure& m) {
    return classify(m) == SingularityKind::None ? Status::Ok : Status::Degraded;
}

// Link angular rates from the platform twist and crank rates: L̇_i = Ḃ_i − Ċ_i.
void linkRates(const ChainVectors& v, const Robot& robot, const Twist& tw, JointRates& rates) {
    for (int i = 0; i < 3; ++i) {
        const Vec2 rel = Vec2(tw.vx, tw.vy) + tw.omega * perp(v.arm[i]) - rates.crank[i] * perp(v.crank[i]);
        rates.link[i] = cross(v.link[i], rel) / (robot.link(i) * robot.link(i));
    }
}

// Quadratic velocity terms of the differentiated closure: A·ẍ − B·θ̈ = q.
Eigen::Vector3d quadraticTerms(const ChainVectors& v, const Robot& robot, const Twist& tw,
                               const JointRates& rates) {
    Eigen::Vector3d q;
    for (int i = 0; i < 3; ++i) {
        const double linkSpeedSq = std::pow(rates.link[i] * robot.link(i), 2);  // |L̇_i|²
        q[i] = -linkSpeedSq + tw.omega * tw.omega * v.link[i].dot(v.arm[i]) -
               rates.crank[i] * rates.crank[i] * v.link[i].dot(v.crank[i]);
    }
    return q;
}

void linkAccels(const ChainVectors& v, const Robot& robot, const Twist& tw, const Twist& acc,
                const JointRates& rates, JointRates& accels) {
    for (int i = 0; i < 3; ++i) {
        const Vec2 bdd = Vec2(acc.vx, acc.vy) + acc.omega * perp(v.arm[i]) - tw.omega * tw.omega * v.arm[i];
        const Vec2 cdd = accels.crank[i] * perp(v.crank[i]) - rates.crank[i] * rates.crank[i] * v.crank[i];
        accels.link[i] = cross(v.link[i], bdd - cdd) / (robot.link(i) * robot.link(i));
    }
}

}  // namespace

VelocityResult inverseVelocity(const Robot& robot, const Configuration& config, const Twist& twist) {
    VelocityResult r;
    if (!isFinite(config) || !isFinite(twist)) return r;
    const ChainVectors v = chainVectors(robot, config);
    const Jacobians j = jacobians(v.crank, v.link, v.arm);
    const SingularityMeasure m = singularityMeasure(robot, j);
    if (m.typeI < kSolvable) {
        r.status = Status::Unreachable;
        return r;
    }
    const Eigen::Vector3d ax = j.A * Eigen::Vector3d(twist.vx, twist.vy, twist.omega);
    for (int i = 0; i < 3; ++i) r.rates.crank[i] = ax[i] / j.B(i, i);
    r.twist = twist;
    linkRates(v, robot, twist, r.rates);
    r.status = statusOf(m);
    return r;
}

VelocityResult directVelocity(const Robot& robot, const Configuration& config,
                              const std::array<double, 3>& crankRates) {
    VelocityResult r;
    if (!isFinite(config) || !isFinite(crankRates)) return r;
    const ChainVectors v = chainVectors(robot, config);
    const Jacobians j = jacobians(v.crank, v.link, v.arm);
    const SingularityMeasure m = singularityMeasure(robot, j);
    if (m.typeII < kSolvable) {
        r.status = Status::Unreachable;
        return r;
    }
    const Eigen::Vector3d x = platformRate(j, Eigen::Vector3d(crankRates[0], crankRates[1], crankRates[2]));
    r.twist = {x[0], x[1], x[2]};
    r.rates.crank = crankRates;
    linkRates(v, robot, r.twist, r.rates);
    r.status = statusOf(m);
    return r;
}

AccelerationResult inverseAcceleration(const Robot& robot, const Configuration& config,
                                       const Twist& twist, const Twist& accel) {
    AccelerationResult r;
    const VelocityResult vel = inverseVelocity(robot, config, twist);
    if (vel.status == Status::InvalidInput || !isFinite(accel)) return r;
    if (vel.status == Status::Unreachable) {
        r.status = Status::Unreachable;
        return r;
    }
    const ChainVectors v = chainVectors(robot, config);
    const Jacobians j = jacobians(v.crank, v.link, v.arm);
    const Eigen::Vector3d rhs =
        j.A * Eigen::Vector3d(accel.vx, accel.vy, accel.omega) - quadraticTerms(v, robot, twist, vel.rates);
    for (int i = 0; i < 3; ++i) r.accels.crank[i] = rhs[i] / j.B(i, i);
    r.accel = accel;
    linkAccels(v, robot, twist, accel, vel.rates, r.accels);
    r.status = vel.status;
    return r;
}

AccelerationResult directAcceleration(const Robot& robot, const Configuration& config,
                                      const std::array<double, 3>& crankRates,
                                      const std::array<double, 3>& crankAccels) {
    AccelerationResult r;
    const VelocityResult vel = directVelocity(robot, config, crankRates);
    if (vel.status == Status::InvalidInput || !isFinite(crankAccels)) return r;
    if (vel.status == Status::Unreachable) {
        r.status = Status::Unreachable;
        return r;
    }
    const ChainVectors v = chainVectors(robot, config);
    const Jacobians j = jacobians(v.crank, v.link, v.arm);
    const Eigen::Vector3d rhs = j.B * Eigen::Vector3d(crankAccels[0], crankAccels[1], crankAccels[2]) +
                                quadraticTerms(v, robot, vel.twist, vel.rates);
    const Eigen::Vector3d x = j.A.partialPivLu().solve(rhs);
    r.accel = {x[0], x[1], x[2]};
    r.accels.crank = crankAccels;
    linkAccels(v, robot, vel.twist, r.accel, vel.rates, r.accels);
    r.status = vel.status;
    return r;
}

}  // namespace rrr

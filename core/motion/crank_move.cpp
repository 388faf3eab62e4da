#include "crank_move.h"

#include "kinematics/geometry.h"
#include "kinematics/tracking.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace rrr {

namespace {

constexpr double kMaxCrankStep = degToRad(1.0);  // [rad] per step, every crank
constexpr double kMaxPositionStep = 0.01;        // predicted platform motion per step [robot sizes]
constexpr double kMaxPhiStep = degToRad(1.0);    // predicted platform rotation per step [rad]
// Smallest crank motion a step or a bisection goes down to [rad]: far below any machine's
// resolution, and still many ulps of a multi-turn angle.
constexpr double kResolution = 1e-9;
// Below this crank motion per step [rad] a step is not split further to look for a
// singularity hiding between its ends: nothing can move enough in between to matter.
constexpr double kQuietStep = 1e-6;
// How much more than the straight change between two samples a quantity may move in between
// (the steps are small, so the path between samples is nearly straight).
constexpr double kBendAllowance = 1.5;
// A tracked step may miss its first-order prediction by at most this share of the predicted
// motion: on a smooth branch the miss shrinks with the step, after a jump it does not.
constexpr double kPredictionMiss = 0.5;

double sign(double v) { return v > 0.0 ? 1.0 : v < 0.0 ? -1.0 : 0.0; }

bool finite(const Pose& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.phi); }

// One configuration on the path with what the checks need of it.
struct Point {
    double t = 0.0;
    Configuration config;
    Jacobians jac;
    SingularityMeasure measure;
    std::array<double, 3> sinElbow{};         // signed sin of the crank–link angle per chain
    std::array<Eigen::Vector3d, 3> rows;      // rows of A, moment over size, unit length
};

Point makePoint(const Robot& robot, double t, const Configuration& config) {
    Point p;
    p.t = t;
    p.config = config;
    p.jac = jacobians(robot, config);
    p.measure = singularityMeasure(robot, p.jac);
    for (int i = 0; i < 3; ++i) {
        p.sinElbow[i] = p.jac.B(i, i) * robot.table().invCrankLink[i];
        const Eigen::Vector3d row(p.jac.A(i, 0), p.jac.A(i, 1), p.jac.A(i, 2) * robot.invSize());
        p.rows[i] = row / row.norm();
    }
    return p;
}

void keepClosest(SingularityMeasure& closest, const SingularityMeasure& m) {
    if (m.typeI < closest.typeI) {
        closest.typeI = m.typeI;
        closest.typeIChain = m.typeIChain;
    }
    closest.typeII = std::min(closest.typeII, m.typeII);
}

struct Fault {
    MoveStatus status = MoveStatus::Ok;
    int chain = -1;
};

// The walk along one crank move.
class Walk {
public:
    Walk(const Robot& robot, const Point& start, const Cranks& target) : m_robot(robot) {
        for (int i = 0; i < 3; ++i) {
            m_from[i] = start.config.angles.crank[i];
            m_delta[i] = target.theta[i] - m_from[i];
            m_maxDelta = std::max(m_maxDelta, std::abs(m_delta[i]));
            m_elbowSign[i] = sign(start.sinElbow[i]);
        }
        // A move that starts within the type II threshold may only move away from it.
        m_typeIILimit = std::min(kSingularThreshold, start.measure.typeII);
    }

    double maxDelta() const { return m_maxDelta; }
    double typeIILimit() const { return m_typeIILimit; }

    Cranks cranksAt(double t) const {
        Cranks c;
        for (int i = 0; i < 3; ++i) c.theta[i] = t >= 1.0 ? m_from[i] + m_delta[i] : m_from[i] + t * m_delta[i];
        return c;
    }

    // Platform velocity per unit of t at a point: A·ẋ = B·θ̇ with θ̇ = the crank change.
    Eigen::Vector3d rate(const Point& p) const {
        const Eigen::Vector3d dTheta(m_delta[0], m_delta[1], m_delta[2]);
        return platformRate(p.jac, dTheta);
    }

    // Largest step in t from p allowed by the crank and the predicted platform motion.
    double stepLimit(const Point& p) const {
        double h = kMaxCrankStep / m_maxDelta;
        const Eigen::Vector3d v = rate(p);
        if (v.allFinite()) {
            const double position = std::hypot(v[0], v[1]) * m_robot.invSize();
            if (position > 0.0) h = std::min(h, kMaxPositionStep / position);
            if (v[2] != 0.0) h = std::min(h, kMaxPhiStep / std::abs(v[2]));
        }
        return h;
    }

    // The configuration at t, followed from `from`; nullopt when tracking fails or its
    // answer is not where the first-order prediction says the branch goes.
    std::optional<Point> track(const Point& from, double t) const {
        const TrackResult r = trackForward(m_robot, from.config, cranksAt(t));
        if (r.status != Status::Ok && r.status != Status::Degraded) return std::nullopt;
        Point next = makePoint(m_robot, t, Configuration{r.solution.pose, r.solution.angles});
        const Eigen::Vector3d v = rate(from) * (t - from.t);
        if (v.allFinite()) {
            const Pose& a = from.config.pose;
            const Pose& b = next.config.pose;
            const double predicted = std::hypot(v[0], v[1]) * m_robot.invSize() + std::abs(v[2]);
            const double miss = std::hypot(b.x - a.x - v[0], b.y - a.y - v[1]) * m_robot.invSize() +
                                std::abs(wrapPi(b.phi - a.phi - v[2]));
            if (!(miss <= kPredictionMiss * predicted + 1e-9)) return std::nullopt;
        }
        return next;
    }

    // What is wrong at a point reached by tracking, if anything.
    Fault fault(const Point& p) const {
        for (int i = 0; i < 3; ++i)
            if (m_elbowSign[i] != 0.0 && sign(p.sinElbow[i]) == -m_elbowSign[i]) return {MoveStatus::ChangesWorkingMode, i};
        if (p.measure.typeII < m_typeIILimit) return {MoveStatus::TypeIISingularity, -1};
        return {};
    }

    // Whether a fault could hide between two good points. det A with unit rows changes by at
    // most the sum of the rows' changes (expand the difference row by row; Hadamard bounds
    // each term), and sin of an elbow angle by at most the change of the angle.
    bool mayHide(const Point& a, const Point& b) const {
        double rowChange = 0.0;
        for (int i = 0; i < 3; ++i) rowChange += (b.rows[i] - a.rows[i]).norm();
        if ((a.measure.typeII - m_typeIILimit) + (b.measure.typeII - m_typeIILimit) <= kBendAllowance * rowChange)
            return true;
        for (int i = 0; i < 3; ++i) {
            const double elbowChange =
                std::abs(wrapPi((b.config.angles.crank[i] - b.config.angles.link[i]) -
                                (a.config.angles.crank[i] - a.config.angles.link[i])));
            if (std::abs(a.sinElbow[i]) + std::abs(b.sinElbow[i]) <= kBendAllowance * elbowChange) return true;
        }
        return false;
    }

    // A chain that started exactly stretched or folded takes the sign it first leaves with.
    void settleElbowSigns(const Point& p) {
        for (int i = 0; i < 3; ++i)
            if (m_elbowSign[i] == 0.0) m_elbowSign[i] = sign(p.sinElbow[i]);
    }

private:
    const Robot& m_robot;
    std::array<double, 3> m_from{}, m_delta{}, m_elbowSign{};
    double m_maxDelta = 0.0;
    double m_typeIILimit = kSingularThreshold;
};

CrankMoveCheck refusal(MoveStatus status, int chain, const Point& at, const SingularityMeasure& closest) {
    CrankMoveCheck r;
    r.status = status;
    r.chain = chain;
    r.fraction = at.t;
    r.configuration = at.config;
    r.closest = closest;
    return r;
}

bool validInput(const Robot& robot, const Configuration& present, const Cranks& target, const CrankLimits& limits) {
    if (!finite(present.pose)) return false;
    for (int i = 0; i < 3; ++i) {
        if (!std::isfinite(present.angles.crank[i]) || !std::isfinite(present.angles.link[i]) ||
            !std::isfinite(target.theta[i]))
            return false;
        if (std::isnan(limits.min[i]) || std::isnan(limits.max[i]) || !(limits.min[i] <= limits.max[i])) return false;
    }
    // The configuration must close: each chain's link ends at its platform joint.
    for (int i = 0; i < 3; ++i) {
        const Vec2 end = robot.crankTip(i, present.angles.crank[i]) + robot.link(i) * unit(present.angles.link[i]);
        if (!((end - robot.platformJoint(present.pose, i)).norm() <= 1e-8 * robot.size())) return false;
    }
    return true;
}

}  // namespace

CrankMoveCheck checkCrankMove(const Robot& robot, const Configuration& present, const Cranks& target,
                              const CrankLimits& limits) {
    if (!validInput(robot, present, target, limits)) {
        CrankMoveCheck r;
        r.configuration = present;
        return r;
    }
    Point cur = makePoint(robot, 0.0, present);
    SingularityMeasure closest = cur.measure;
    Walk walk(robot, cur, target);

    // Limits: the crank path is a straight line, so where it leaves them is exact. A crank
    // already beyond a limit may move back, not further out.
    bool startsOutside = false;
    double end = 1.0;
    int limitCrank = -1;
    for (int i = 0; i < 3; ++i) {
        const double from = present.angles.crank[i], to = target.theta[i];
        const double lo = std::min(limits.min[i], from), hi = std::max(limits.max[i], from);
        startsOutside = startsOutside || from < limits.min[i] || from > limits.max[i];
        double t = 1.0;
        if (to > hi) t = (hi - from) / (to - from);
        if (to < lo) t = (lo - from) / (to - from);
        if (t < end) end = t, limitCrank = i;
    }

    double tryStep = 1.0;
    while (cur.t < end) {
        const double h = std::min({tryStep, walk.stepLimit(cur), end - cur.t});
        const double t = end - cur.t <= h ? end : cur.t + h;
        const double crankMotion = (t - cur.t) * walk.maxDelta();
        const std::optional<Point> next = walk.track(cur, t);
        if (!next) {
            if (crankMotion > kResolution) {
                tryStep = 0.5 * (t - cur.t);
                continue;
            }
            return refusal(MoveStatus::LosesBranch, -1, cur, closest);
        }
        Fault f = walk.fault(*next);
        if (f.status != MoveStatus::Ok) {
            // Narrow the fault down between the last good point and this one.
            Point good = cur;
            double bad = next->t;
            while ((bad - good.t) * walk.maxDelta() > kResolution) {
                const double mid = 0.5 * (good.t + bad);
                const std::optional<Point> m = walk.track(good, mid);
                if (!m) {
                    bad = mid;
                    f = {MoveStatus::LosesBranch, -1};
                    continue;
                }
                const Fault mf = walk.fault(*m);
                if (mf.status != MoveStatus::Ok) {
                    bad = mid;
                    f = mf;
                } else {
                    good = *m;
                    keepClosest(closest, good.measure);
                }
            }
            return refusal(f.status, f.chain, good, closest);
        }
        if (crankMotion > kQuietStep && walk.mayHide(cur, *next)) {
            tryStep = 0.5 * (t - cur.t);
            continue;
        }
        cur = *next;
        keepClosest(closest, cur.measure);
        walk.settleElbowSigns(cur);
        tryStep = 2.0 * h;
    }
    if (end < 1.0) return refusal(MoveStatus::OutsideLimits, limitCrank, cur, closest);

    CrankMoveCheck r;
    const bool uneasy =
        startsOutside || closest.typeI < kSingularThreshold || walk.typeIILimit() < kSingularThreshold;
    r.status = uneasy ? MoveStatus::Degraded : MoveStatus::Ok;
    r.fraction = 1.0;
    r.configuration = cur.config;
    r.closest = closest;
    return r;
}

}  // namespace rrr

#include "inverse.h"

#include "geometry.h"

#include <algorithm>

namespace rrr {

namespace {

//! One chain's geometry at a pose, shared by its two elbow solutions.
struct ChainSetup {
    Vec2 joint;    // B_i
    Vec2 arm;      // R(φ)·b_i
    Vec2 dirUnit;  // (B_i − A_i)/|B_i − A_i|
    double cosG;   // cosine and sine of the angle between A_i→B_i and the crank
    double sinG;
};

struct ChainSolution {
    double crank, link;  // [rad]
    double residual;
    double aRow[3];      // this chain's row of A: [L_x, L_y, e × L]
    double b;            // this chain's entry of B: c × L
};

// Returns false and fills `failure` when the joint is out of the chain's annulus.
bool setupChain(const Robot& robot, int i, const Vec2& P, double c, double s, ChainSetup& out,
                ChainFailure& failure) {
    out.arm = rotate(robot.platform(i), c, s);
    out.joint = P + out.arm;
    const Vec2 d = out.joint - robot.base(i);
    const double dist = d.norm();
    const double excess = robot.reachExcess(i, dist);
    if (excess != 0.0) {
        failure.chain = i;
        failure.excess = excess;
        return false;
    }
    const double r = robot.crank(i), l = robot.link(i);
    if (dist <= 1e-12 * robot.size()) {
        // B_i on the ground joint (only possible when crank = link): any crank angle closes
        // the chain; take the world x axis.
        out.dirUnit = Vec2(1.0, 0.0);
        out.cosG = 1.0;
        out.sinG = 0.0;
        return true;
    }
    out.dirUnit = d / dist;
    const double cg = (r * r + dist * dist - l * l) / (2.0 * r * dist);
    out.cosG = std::clamp(cg, -1.0, 1.0);  // absorbs the rounding slack reachExcess accepts
    out.sinG = std::sqrt(1.0 - out.cosG * out.cosG);
    return true;
}

// sign +1: crank turned clockwise from A→B by the angle G, so that crank × link > 0.
ChainSolution solveChain(const Robot& robot, int i, const ChainSetup& cs, int sign) {
    ChainSolution out;
    const Vec2 u = rotate(cs.dirUnit, cs.cosG, -sign * cs.sinG);
    const Vec2 crankVec = robot.crank(i) * u;
    const Vec2 linkVec = cs.joint - (robot.base(i) + crankVec);
    out.crank = fastAtan2(u.y(), u.x());
    out.link = fastAtan2(linkVec.y(), linkVec.x());
    // | |L| − l | without a square root: (|L|² − l²)/(|L| + l) with |L| ≈ l.
    out.residual = std::abs(linkVec.squaredNorm() - robot.link(i) * robot.link(i)) / (2.0 * robot.link(i));
    out.aRow[0] = linkVec.x();
    out.aRow[1] = linkVec.y();
    out.aRow[2] = cross(cs.arm, linkVec);
    out.b = cross(crankVec, linkVec);
    return out;
}

bool finite(const Pose& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.phi);
}

IkSolution assemble(const Robot& robot, const WorkingMode& mode, const ChainSolution* chains[3]) {
    IkSolution sol;
    sol.mode = mode;
    Jacobians j;
    j.B.setZero();
    for (int i = 0; i < 3; ++i) {
        sol.angles.crank[i] = chains[i]->crank;
        sol.angles.link[i] = chains[i]->link;
        sol.residual = std::max(sol.residual, chains[i]->residual);
        j.A(i, 0) = chains[i]->aRow[0];
        j.A(i, 1) = chains[i]->aRow[1];
        j.A(i, 2) = chains[i]->aRow[2];
        j.B(i, i) = chains[i]->b;
    }
    sol.measure = singularityMeasure(robot, j);
    sol.singular = classify(sol.measure);
    return sol;
}

// Sets up the three chains; false (with the failures) when a chain cannot reach.
template <typename Result>
bool setupAll(const Robot& robot, const Pose& pose, ChainSetup setups[3], Result& result) {
    if (!finite(pose)) return false;  // status stays InvalidInput
    double s, c;
    fastSinCos(pose.phi, s, c);
    const Vec2 P(pose.x, pose.y);
    for (int i = 0; i < 3; ++i) {
        ChainFailure f;
        if (!setupChain(robot, i, P, c, s, setups[i], f)) result.unreachable.push_back(f);
    }
    if (!result.unreachable.empty()) {
        result.status = Status::Unreachable;
        return false;
    }
    return true;
}

}  // namespace

WorkingMode workingModeOf(const ChainAngles& angles) {
    WorkingMode m;
    for (int i = 0; i < 3; ++i) m.sign[i] = std::sin(angles.link[i] - angles.crank[i]) > 0 ? 1 : -1;
    return m;
}

IkModeResult solveInverse(const Robot& robot, const Pose& pose, const WorkingMode& mode) {
    IkModeResult result;
    ChainSetup setups[3];
    if (!setupAll(robot, pose, setups, result)) return result;
    ChainSolution chains[3];
    const ChainSolution* ptrs[3];
    for (int i = 0; i < 3; ++i) {
        chains[i] = solveChain(robot, i, setups[i], mode.sign[i]);
        ptrs[i] = &chains[i];
    }
    result.solution = assemble(robot, mode, ptrs);
    result.status = result.solution.singular == SingularityKind::None ? Status::Ok : Status::Degraded;
    return result;
}

IkResult solveInverse(const Robot& robot, const Pose& pose) {
    IkResult result;
    ChainSetup setups[3];
    if (!setupAll(robot, pose, setups, result)) return result;
    ChainSolution chains[3][2];  // [chain][0: '+', 1: '-']
    for (int i = 0; i < 3; ++i) {
        chains[i][0] = solveChain(robot, i, setups[i], 1);
        chains[i][1] = solveChain(robot, i, setups[i], -1);
    }
    bool degraded = false;
    for (int k = 0; k < 8; ++k) {
        const ChainSolution* ptrs[3];
        for (int i = 0; i < 3; ++i) ptrs[i] = &chains[i][(k >> i) & 1];
        result.solutions.push_back(assemble(robot, WorkingMode::fromIndex(k), ptrs));
        degraded |= result.solutions[k].singular != SingularityKind::None;
    }
    result.status = degraded ? Status::Degraded : Status::Ok;
    return result;
}

}  // namespace rrr

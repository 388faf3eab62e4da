// The position solvers on fuzzed robots, poses and cranks. Invalid robots are refused with a
// RobotError; for the rest, every reported solution must close its loops, hold no NaN, and
// survive a round trip through the other solver:
//   solveInverse: 8 solutions or a true reach failure; each closes A_i → C_i → B_i;
//                 its cranks through solveForward give back the pose (away from type II);
//                 the scalar and AVX2 kernels agree;
//   solveForward: each assembly closes with the given cranks; through solveInverse in its
//                 working mode it gives back the cranks (away from type I).
//
// Input layout (missing bytes read as zero):
//   byte 0: bit 0 set: raw little-endian doubles follow (any value, NaN and Inf included);
//           clear: byte 1 is a scale exponent and 16-bit fixed-point values follow.
//   then 18 values of geometry (base x,y ×3; crank ×3; link ×3; platform x,y ×3),
//   3 of pose (x, y, φ [rad]) and 3 cranks [rad].

#include "kinematics/forward.h"
#include "kinematics/inverse.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>

namespace {

using namespace rrr;

// A violated property stops the fuzzer, saying which one.
[[noreturn]] void fail(int line, const char* what) {
    std::fprintf(stderr, "fuzz_solvers.cpp:%d: %s does not hold\n", line, what);
    std::abort();
}
#define check(ok) ((ok) ? void() : fail(__LINE__, #ok))

class Reader {
public:
    Reader(const std::uint8_t* data, std::size_t size) : m_data(data), m_size(size) {}
    std::uint8_t byte() { return m_pos < m_size ? m_data[m_pos++] : 0; }
    double raw() {
        std::uint8_t b[8];
        for (auto& x : b) x = byte();
        double v;
        std::memcpy(&v, b, sizeof v);
        return v;
    }
    //! In [-1, 1).
    double unit() {
        const auto lo = byte();
        const auto hi = byte();
        return static_cast<std::int16_t>(lo | (hi << 8)) / 32768.0;
    }

private:
    const std::uint8_t* m_data;
    std::size_t m_size;
    std::size_t m_pos = 0;
};

struct Input {
    std::array<Vec2, 3> base, platform;
    std::array<double, 3> crank{}, link{};
    Pose pose;
    Cranks cranks;
};

Input decode(const std::uint8_t* data, std::size_t size) {
    Reader in(data, size);
    Input v;
    const bool raw = in.byte() & 1;
    // Fixed point: coordinates within ±1.5·scale, lengths in (0, 1.5·scale], scale 1e-12..1e12.
    const double scale = raw ? 1.0 : std::pow(10.0, static_cast<std::int8_t>(in.byte()) % 13);
    auto coordinate = [&] { return raw ? in.raw() : 1.5 * scale * in.unit(); };
    auto length = [&] { return raw ? in.raw() : 1.5 * scale * (std::abs(in.unit()) + 1.0 / 32768); };
    auto angle = [&] { return raw ? in.raw() : 4.0 * kPi * in.unit(); };
    for (auto& b : v.base) b = Vec2(coordinate(), coordinate());
    for (auto& c : v.crank) c = length();
    for (auto& l : v.link) l = length();
    for (auto& p : v.platform) p = Vec2(coordinate(), coordinate());
    v.pose.x = coordinate();
    v.pose.y = coordinate();
    v.pose.phi = angle();
    for (auto& t : v.cranks.theta) t = angle();
    return v;
}

Vec2 unitVec(double a) { return Vec2(std::cos(a), std::sin(a)); }

//! |e^{ia} − e^{ib}|: the angle between a and b for small ones, whatever turns either has
//! (a − b would lose the smaller angle next to one of 1e48 rad).
double angleGap(double a, double b) { return std::hypot(std::cos(a) - std::cos(b), std::sin(a) - std::sin(b)); }

//! B_i for a pose, with the library's sin and cos (the solvers use their own).
Vec2 platformJoint(const Robot& robot, const Pose& pose, int i) {
    const Vec2& b = robot.platform(i);
    const double c = std::cos(pose.phi), s = std::sin(pose.phi);
    return Vec2(pose.x + c * b.x() - s * b.y(), pose.y + s * b.x() + c * b.y());
}

//! The magnitude that rounding is relative to: the robot's size, or its coordinates and the
//! pose's where they are larger (a small robot far from the origin).
double magnitude(const Robot& robot, const Pose& pose) {
    double m = std::max({robot.size(), std::abs(pose.x), std::abs(pose.y)});
    for (int i = 0; i < 3; ++i) m = std::max({m, robot.base(i).norm(), robot.platform(i).norm()});
    return m;
}

//! Largest gap of the loops A_i + crank·u(θ_i) + link·u(θ'_i) = B_i, computed here with the
//! library's sin and cos, independently of the solvers.
double loopGap(const Robot& robot, const Pose& pose, const ChainAngles& a) {
    double gap = 0.0;
    for (int i = 0; i < 3; ++i) {
        const Vec2 joint = platformJoint(robot, pose, i);
        const Vec2 end = robot.base(i) + robot.crank(i) * unitVec(a.crank[i]) + robot.link(i) * unitVec(a.link[i]);
        gap = std::max(gap, (end - joint).norm());
    }
    return gap;
}

bool solved(Status s) { return s == Status::Ok || s == Status::Degraded; }

bool validMeasure(const SingularityMeasure& m) {
    return m.typeI >= 0.0 && m.typeI <= 1.0 && m.typeII >= 0.0 && m.typeII <= 1.0 && m.typeIChain >= 0 &&
           m.typeIChain < 3;
}

//! Whether two inverse solutions of one pose have the same crank tips, but for rounding:
//! within 1e-9 of the magnitude, or of what the chains' conditioning makes of the residuals
//! (an error e at B moves a tip by about e / closeness to type I, as in checkForward; with a
//! link 2e4 times shorter than its crank, folded, 3e-4 of closeness is all rounding leaves).
//! True right at type I, where the tips move as the square root of the rounding.
bool sameTips(const Robot& robot, const IkSolution& a, const IkSolution& b, double mag) {
    const double closeness = std::min(a.measure.typeI, b.measure.typeI);
    if (closeness < 1e-4) return true;
    const double tol = std::max(1e-9 * mag, 10.0 * (a.residual + b.residual + 1e-12 * mag) / closeness);
    for (int i = 0; i < 3; ++i)
        if (!((robot.crankTip(i, a.angles.crank[i]) - robot.crankTip(i, b.angles.crank[i])).norm() <= tol))
            return false;
    return true;
}

//! Checks one inverse solution.
void checkIkSolution(const Robot& robot, const Pose& pose, const IkSolution& s, double mag) {
    check(isFinite(s.angles) && std::isfinite(s.residual) && validMeasure(s.measure));
    check(s.singular == classify(s.measure));
    check(s.residual <= 1e-9 * mag);
    check(loopGap(robot, pose, s.angles) <= 1e-9 * mag);
    // The elbow signs say the mode, where the chain is not (nearly) stretched or folded.
    if (s.measure.typeI > 1e-6) check(workingModeOf(s.angles) == s.mode);
}

//! Base and platform triangles similar, vertex for vertex (|A_i A_j| / |b_i b_j| the same for
//! every pair), to within 1 %: the architecture singular robots, whose direct problem
//! degenerates (assemblies can form continua, and the solver then reports InvalidInput),
//! and those near them.
bool similarTriangles(const Robot& robot) {
    double ratio[3];
    for (int k = 0; k < 3; ++k) {
        const int i = k, j = (k + 1) % 3;
        ratio[k] = (robot.base(i) - robot.base(j)).norm() / (robot.platform(i) - robot.platform(j)).norm();
    }
    const auto [lo, hi] = std::minmax({ratio[0], ratio[1], ratio[2]});
    return hi <= lo * 1.01;
}

//! Inverse solution → its cranks through the direct solver: one assembly is the pose.
void ikThenFk(const Robot& robot, const Pose& pose, const IkSolution& s, double mag) {
    const FkResult fk = solveForward(robot, Cranks{s.angles.crank});
    // Only away from both singularities (the project's own line, kSingularThreshold): near
    // them two assemblies can merge within rounding (e.g. closeness 0.003 and 0.009 with a
    // link of 4e-5 sizes), and the pose is found only to that conditioning.
    if (s.singular != SingularityKind::None) return;
    // A continuum of assemblies is reported as InvalidInput, without a list of assemblies.
    if (fk.status == Status::InvalidInput && similarTriangles(robot)) return;
    check(solved(fk.status));
    double best = INFINITY;
    for (const FkSolution& f : fk.solutions)
        best = std::min(best, std::hypot(f.pose.x - pose.x, f.pose.y - pose.y) +
                                  robot.size() * angleGap(f.pose.phi, pose.phi));
    check(best <= 1e-6 * mag);
}

void checkInverse(const Robot& robot, const Pose& pose) {
    const IkResult ik = solveInverse(robot, pose);
    if (!isFinite(pose)) {
        check(ik.status == Status::InvalidInput && ik.solutions.empty());
        return;
    }
    const double mag = magnitude(robot, pose);
    // Reach of each chain, judged here from the distance alone, with a margin for rounding.
    bool surelyReachable = true, surelyUnreachable = false;
    for (int i = 0; i < 3; ++i) {
        const Vec2 joint = platformJoint(robot, pose, i);
        const double d = (joint - robot.base(i)).norm();
        const double outer = robot.crank(i) + robot.link(i), inner = std::abs(robot.crank(i) - robot.link(i));
        const double margin = 1e-9 * mag;
        if (d > outer + margin || d < inner - margin) surelyUnreachable = true;
        if (!(d < outer - margin && d > inner + margin)) surelyReachable = false;
    }
    check(ik.status != Status::InvalidInput);
    if (ik.status == Status::Unreachable) {
        check(!surelyReachable && ik.solutions.empty() && !ik.unreachable.empty());
        // The solver works in units of the robot size: a pose beyond DBL_MAX sizes away is
        // reported as infinitely far (still "too far"); nearer ones get a finite excess.
        const bool beyondDoubles = !std::isfinite(std::max(std::abs(pose.x), std::abs(pose.y)) * robot.invSize());
        for (const ChainFailure& f : ik.unreachable)
            check(f.chain >= 0 && f.chain < 3 && f.excess != 0.0 &&
                  (std::isfinite(f.excess) || (beyondDoubles && f.excess > 0)));
        return;
    }
    check(!surelyUnreachable && ik.solutions.size() == 8 && ik.unreachable.empty());
    bool degraded = false;
    for (int m = 0; m < 8; ++m) {
        const IkSolution& s = ik.solutions[m];
        check(s.mode == WorkingMode::fromIndex(m));
        checkIkSolution(robot, pose, s, mag);
        degraded |= s.singular != SingularityKind::None;
        ikThenFk(robot, pose, s, mag);
        // One mode alone gives the same solution.
        const IkModeResult one = solveInverse(robot, pose, s.mode);
        check(solved(one.status) && sameTips(robot, one.solution, s, mag));
    }
    check((ik.status == Status::Degraded) == degraded);

    // The two kernels differ by rounding only.
    const IkResult scalar = detail::solveInverse(detail::InverseKernel::Scalar, robot, pose);
    check(scalar.solutions.size() == 8);
    for (int m = 0; m < 8; ++m) check(sameTips(robot, ik.solutions[m], scalar.solutions[m], mag));
}

void checkForward(const Robot& robot, const Cranks& cranks) {
    const FkResult fk = solveForward(robot, cranks);
    if (!isFinite(cranks)) {
        check(fk.status == Status::InvalidInput && fk.solutions.empty());
        return;
    }
    if (fk.status == Status::InvalidInput) return;  // a continuum of assemblies
    check(solved(fk.status) == !fk.solutions.empty());
    check(fk.solutions.size() <= 6);
    bool degraded = false;
    for (int k = 0; k < fk.solutions.size(); ++k) {
        const FkSolution& s = fk.solutions[k];
        check(isFinite(s.pose) && isFinite(s.angles) && std::isfinite(s.residual) && validMeasure(s.measure));
        check(s.angles.crank == cranks.theta);
        check(s.pose.phi >= 0.0 && s.pose.phi < 2 * kPi);
        if (k > 0) check(s.pose.phi >= fk.solutions[k - 1].pose.phi);
        check(s.singular == classify(s.measure));
        degraded |= s.singular != SingularityKind::None;
        const double mag = magnitude(robot, s.pose);
        check(s.residual <= 1e-9 * robot.size());
        check(loopGap(robot, s.pose, s.angles) <= 1e-9 * mag);
        if (s.measure.typeI > 1e-6) check(workingModeOf(s.angles) == s.mode);

        // Back through the inverse solver in the same working mode: the same crank tips, up
        // to the loop residual magnified by the chain's closeness to type I.
        if (s.measure.typeI < 1e-4) continue;
        const IkModeResult ik = solveInverse(robot, s.pose, s.mode);
        // An assembly closes to its residual only: next to a type II singularity Newton stops
        // short (5.7e-11 of a size 0.375 at closeness 1e-10), and a chain may then be beyond
        // its reach by as much, where the inverse solver allows only 1e-12 of the size.
        if (ik.status == Status::Unreachable) {
            check(!ik.unreachable.empty());
            for (const ChainFailure& f : ik.unreachable) check(std::abs(f.excess) <= 2.0 * s.residual + 1e-12 * mag);
            continue;
        }
        check(solved(ik.status));
        const double tol = 10.0 * (s.residual + 1e-12 * mag) / s.measure.typeI;
        for (int i = 0; i < 3; ++i)
            check((robot.crankTip(i, ik.solution.angles.crank[i]) - robot.crankTip(i, cranks.theta[i])).norm() <= tol);
    }
    check((fk.status == Status::Degraded) == degraded);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const Input in = decode(data, size);
    std::optional<Robot> robot;
    try {
        robot.emplace("fuzz", "units", in.base, in.crank, in.link, in.platform);
    } catch (const RobotError&) {
        return 0;  // refused, as documented; any other exception is a crash
    }
    checkInverse(*robot, in.pose);
    checkForward(*robot, in.cranks);
    return 0;
}

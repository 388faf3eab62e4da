#include "inverse.h"

#include "cpu_features.h"
#include "geometry.h"

#include <algorithm>

namespace rrr {

namespace {

using simd::D4;

// Chain i in the triangle A_i, C_i (crank tip), B_i with e = B_i − A_i, D² = |e|²,
// r = crank, l = link. With k = (D² + r² − l²)/2 = r·D·cos γ and h = √(r²D² − k²) = r·D·sin γ
// (γ the angle at A_i between e and the crank), the crank vector is c = (k·e ∓ h·e⊥)/D² and
// the link vector is L = e − c = ((D² − k)·e ± h·e⊥)/D². Angles are scale-free, so both come
// from the numerators without a square root of D or a normalisation; c × L = ±h exactly.
//
// The code below is written over T: a double holds one chain, a D4 the three (simd.h). A
// "group" is one T's worth of chains: three groups of one, or one group of three. Lengths are
// in units of the robot size (Robot::ChainTable): D² and the products below stay normal
// doubles for a robot in any units, and the angles do not depend on the scale.

template <typename T>
constexpr int kGroups = 3 / simd::kLanes<T>;

//! The chains' geometry at a pose, shared by the two elbow solutions of each.
template <typename T>
struct Chains {
    T armX, armY;  // R(φ)·b_i
    T eX, eY;      // B_i − A_i
    T dX, dY;      // the direction the crank is measured from (e, or +x when B_i is on A_i)
    T scale;       // D² (1 in the degenerate case): c = (k·d ∓ h·d⊥)/scale, L = e − c
    T k, h;
};

//! One elbow solution per chain.
template <typename T>
struct ChainSolutions {
    T crank, link;  // [rad]
    T residual;     // | |L| − l |
    T aX, aY, aM;   // the chain's row of A times D²: [L_x, L_y, e × L]·D²
    T b;            // the chain's entry of B: c × L
};

// Sets up the group whose first chain is `first`; false (with the failures added) when one of
// its chains cannot reach.
// `px`, `py`: P in units of the size.
template <typename T>
RRR_SIMD_INLINE bool setupGroup(const Robot& robot, double px, double py, double c, double s, int first,
                                Chains<T>& ch, SmallVec<ChainFailure, 3>& failures) {
    using simd::load;
    const Robot::ChainTable& t = robot.table();
    const T bx = load<T>(t.platformX, first), by = load<T>(t.platformY, first);
    const T ax = load<T>(t.baseX, first), ay = load<T>(t.baseY, first);
    const T r = load<T>(t.crank, first);
    ch.armX = c * bx - s * by;
    ch.armY = s * bx + c * by;
    ch.eX = px + ch.armX - ax;
    ch.eY = py + ch.armY - ay;
    const T d2 = ch.eX * ch.eX + ch.eY * ch.eY;
    ch.dX = ch.eX;
    ch.dY = ch.eY;
    ch.scale = d2;
    ch.k = 0.5 * (d2 + load<T>(t.crankSqMinusLinkSq, first));
    const T disc = r * r * d2 - ch.k * ch.k;
    // B_i within 1e-12·size of A_i counts as on it (below).
    constexpr double tiny = 1e-12;
    const auto inside = (disc > 0.0) & (d2 > tiny * tiny);
    ch.h = simd::sqrt(simd::select(inside, disc, T{}));
    if (simd::allChains(inside)) return true;
    bool reachable = true;
    for (int k = 0; k < simd::kLanes<T>; ++k) {
        if (simd::isSet(inside, k)) continue;
        const int i = first + k;
        // On or outside a limit of the annulus (or rounding says so): decide with the distance.
        // hypot, not √d2: d2 overflows for a pose 1e155 sizes away, the distance does not.
        const double dist = std::hypot(simd::lane(ch.eX, k), simd::lane(ch.eY, k));
        const double excess = robot.reachExcess(i, dist * robot.size());
        if (excess != 0.0) {
            failures.push_back({i, excess});
            reachable = false;
            continue;
        }
        // A stretched or folded chain within the rounding slack: h = 0.
        if (dist <= tiny) {
            // B_i on the ground joint (only possible when crank = link): any crank angle
            // closes the chain; take the world x axis.
            simd::lane(ch.dX, k) = 1.0;
            simd::lane(ch.dY, k) = 0.0;
            simd::lane(ch.scale, k) = 1.0;
            simd::lane(ch.k, k) = t.crank[i];
        } else {
            // Crank along ±(B_i − A_i), as long as the crank: k·|B_i − A_i| = crank·d².
            // k itself, from crank² − link², keeps only the rounding of the table's lengths
            // when the two nearly cancel: folded at 1e-10 sizes, that made the crank and
            // link vectors 1e-5 too long (their angles stayed right, the residual did not).
            simd::lane(ch.k, k) = std::copysign(t.crank[i] * dist, simd::lane(ch.k, k));
        }
    }
    return reachable;
}

// sign +1 in a lane: that chain's crank turned clockwise from A→B by γ, so that
// crank × link > 0.
template <typename T>
RRR_SIMD_INLINE void solveGroup(const Robot& robot, const Chains<T>& ch, T sign, int first,
                                ChainSolutions<T>& out) {
    const T sh = sign * ch.h;
    // Numerators: crank vector · scale and link vector · scale.
    const T cnX = ch.k * ch.dX + sh * ch.dY, cnY = ch.k * ch.dY - sh * ch.dX;
    const T lnX = ch.scale * ch.eX - cnX, lnY = ch.scale * ch.eY - cnY;
    out.crank = fastAtan2T(cnY, cnX);
    out.link = fastAtan2T(lnY, lnX);
    // | |L| − l | without a square root: (|L|² − l²)/(|L| + l) with |L| ≈ l.
    const Robot::ChainTable& t = robot.table();
    const T l = simd::load<T>(t.link, first);
    const T inv = 1.0 / ch.scale;
    out.residual =
        simd::abs((lnX * lnX + lnY * lnY) * inv * inv - l * l) * simd::load<T>(t.halfInvLink, first) * robot.size();
    out.aX = lnX;
    out.aY = lnY;
    out.aM = ch.armX * lnY - ch.armY * lnX;
    out.b = sh;
}

// Fills `sol` with the solution whose chain i is taken from *perChain[i].
template <typename T>
RRR_SIMD_INLINE void assemble(const Robot& robot, const WorkingMode& mode, const ChainSolutions<T>* const perChain[3],
                              IkSolution& sol) {
    sol.mode = mode;
    Eigen::Matrix3d A;
    Eigen::Vector3d b;
    sol.residual = 0.0;
    for (int i = 0; i < 3; ++i) {
        const ChainSolutions<T>& c = *perChain[i];
        const int k = i % simd::kLanes<T>;
        sol.angles.crank[i] = simd::lane(c.crank, k);
        sol.angles.link[i] = simd::lane(c.link, k);
        sol.residual = std::max(sol.residual, simd::lane(c.residual, k));
        A(i, 0) = simd::lane(c.aX, k);
        A(i, 1) = simd::lane(c.aY, k);
        A(i, 2) = simd::lane(c.aM, k);
        b[i] = simd::lane(c.b, k);
    }
    // In units of the size, A's rows scaled by D² (which the measure ignores) and b = c × L.
    sol.measure = detail::singularityMeasure(robot.table(), A, b);
    sol.singular = classify(sol.measure);
}

// Sets up every chain; false (status and failures filled) when one cannot reach.
template <typename T, typename Result>
RRR_SIMD_INLINE bool setupAll(const Robot& robot, const Pose& pose, Chains<T> (&ch)[kGroups<T>], Result& result) {
    if (!isFinite(pose)) return false;  // status stays InvalidInput
    double s, c;
    fastSinCos(pose.phi, s, c);
    const double px = pose.x * robot.invSize(), py = pose.y * robot.invSize();
    bool reachable = true;
    for (int g = 0; g < kGroups<T>; ++g)
        reachable &= setupGroup(robot, px, py, c, s, g * simd::kLanes<T>, ch[g], result.unreachable);
    if (!reachable) result.status = Status::Unreachable;
    return reachable;
}

template <typename T>
RRR_SIMD_INLINE IkModeResult solveOne(const Robot& robot, const Pose& pose, const WorkingMode& mode) {
    IkModeResult result;
    Chains<T> ch[kGroups<T>];
    if (!setupAll(robot, pose, ch, result)) return result;
    ChainSolutions<T> sols[kGroups<T>];
    const ChainSolutions<T>* perChain[3];
    for (int g = 0; g < kGroups<T>; ++g) {
        const int first = g * simd::kLanes<T>;
        const T sign = simd::chains<T>(mode.sign[0], mode.sign[1], mode.sign[2], first);
        solveGroup(robot, ch[g], sign, first, sols[g]);
    }
    for (int i = 0; i < 3; ++i) perChain[i] = &sols[i / simd::kLanes<T>];
    assemble(robot, mode, perChain, result.solution);
    result.status = result.solution.singular == SingularityKind::None ? Status::Ok : Status::Degraded;
    return result;
}

template <typename T>
RRR_SIMD_INLINE IkResult solveAll(const Robot& robot, const Pose& pose) {
    IkResult result;
    Chains<T> ch[kGroups<T>];
    if (!setupAll(robot, pose, ch, result)) return result;
    ChainSolutions<T> sols[2][kGroups<T>];  // [0: '+', 1: '-'][group]
    for (int g = 0; g < kGroups<T>; ++g) {
        solveGroup(robot, ch[g], T{} + 1.0, g * simd::kLanes<T>, sols[0][g]);
        solveGroup(robot, ch[g], T{} - 1.0, g * simd::kLanes<T>, sols[1][g]);
    }
    bool degraded = false;
    for (int m = 0; m < 8; ++m) {
        const ChainSolutions<T>* perChain[3];
        for (int i = 0; i < 3; ++i) perChain[i] = &sols[(m >> i) & 1][i / simd::kLanes<T>];
        result.solutions.push_back({});
        assemble(robot, WorkingMode::fromIndex(m), perChain, result.solutions[m]);
        degraded |= result.solutions[m].singular != SingularityKind::None;
    }
    result.status = degraded ? Status::Degraded : Status::Ok;
    return result;
}

#if defined(__x86_64__) && defined(__GNUC__)
#define RRR_HAVE_AVX2_KERNEL 1
// The same templates compiled for AVX2 + FMA; called only where the CPU has both.
[[gnu::target("avx2,fma")]] IkModeResult solveOneAvx2(const Robot& robot, const Pose& pose,
                                                     const WorkingMode& mode) {
    return solveOne<D4>(robot, pose, mode);
}
[[gnu::target("avx2,fma")]] IkResult solveAllAvx2(const Robot& robot, const Pose& pose) {
    return solveAll<D4>(robot, pose);
}
#endif

bool useAvx2() {
#ifdef RRR_HAVE_AVX2_KERNEL
    return detail::cpuHasAvx2();
#else
    return false;
#endif
}

}  // namespace

WorkingMode workingModeOf(const ChainAngles& angles) {
    WorkingMode m;
    // sin(link − crank) expanded: the difference itself loses the smaller angle when the
    // other is many turns large (beyond 2^53 ulps nothing of it is left).
    for (int i = 0; i < 3; ++i) {
        const double l = angles.link[i], c = angles.crank[i];
        m.sign[i] = std::sin(l) * std::cos(c) - std::cos(l) * std::sin(c) > 0 ? 1 : -1;
    }
    return m;
}

IkModeResult solveInverse(const Robot& robot, const Pose& pose, const WorkingMode& mode) {
    return detail::solveInverse(detail::InverseKernel::Avx2, robot, pose, mode);  // scalar without AVX2
}

IkResult solveInverse(const Robot& robot, const Pose& pose) {
    return detail::solveInverse(detail::InverseKernel::Avx2, robot, pose);
}

namespace detail {

bool kernelAvailable(InverseKernel kernel) { return kernel == InverseKernel::Scalar || useAvx2(); }

IkModeResult solveInverse(InverseKernel kernel, const Robot& robot, const Pose& pose, const WorkingMode& mode) {
#ifdef RRR_HAVE_AVX2_KERNEL
    if (kernel == InverseKernel::Avx2 && useAvx2()) return solveOneAvx2(robot, pose, mode);
#endif
    return solveOne<double>(robot, pose, mode);
}

IkResult solveInverse(InverseKernel kernel, const Robot& robot, const Pose& pose) {
#ifdef RRR_HAVE_AVX2_KERNEL
    if (kernel == InverseKernel::Avx2 && useAvx2()) return solveAllAvx2(robot, pose);
#endif
    return solveAll<double>(robot, pose);
}

}  // namespace detail

}  // namespace rrr

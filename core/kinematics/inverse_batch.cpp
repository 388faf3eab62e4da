#include "inverse_batch.h"

#include "chain_rates.h"
#include "cpu_features.h"
#include "fast_math.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rrr {

namespace {

using simd::D4;
using simd::D8;

template <typename T>
constexpr int kWidth = 1;
template <>
constexpr int kWidth<D4> = 4;
template <>
constexpr int kWidth<D8> = 8;

template <typename T>
RRR_SIMD_INLINE T loadLanes(const double* p);
template <>
RRR_SIMD_INLINE double loadLanes<double>(const double* p) { return *p; }
template <>
RRR_SIMD_INLINE D4 loadLanes<D4>(const double* p) {
    D4 v;
    __builtin_memcpy(&v, p, sizeof v);
    return v;
}

template <>
RRR_SIMD_INLINE D8 loadLanes<D8>(const double* p) {
    D8 v;
    __builtin_memcpy(&v, p, sizeof v);
    return v;
}

template <typename T>
RRR_SIMD_INLINE void storeLanes(double* p, T v) {
    __builtin_memcpy(p, &v, sizeof v);
}

template <typename T>
RRR_SIMD_INLINE T broadcast(double v) {
    return T{} + v;
}

// Lane masks combined: `&&`/`||` for one pose, bit operations for a vector's lanes.
RRR_SIMD_INLINE bool both(bool a, bool b) { return a && b; }
RRR_SIMD_INLINE simd::M4 both(simd::M4 a, simd::M4 b) { return a & b; }
RRR_SIMD_INLINE bool either(bool a, bool b) { return a || b; }
RRR_SIMD_INLINE simd::M4 either(simd::M4 a, simd::M4 b) { return a | b; }
RRR_SIMD_INLINE simd::M8 both(simd::M8 a, simd::M8 b) { return a & b; }
RRR_SIMD_INLINE simd::M8 either(simd::M8 a, simd::M8 b) { return a | b; }

// sin and cos lane by lane, as fastSinCos (the same reduction and polynomials) for |x| ≤ 1e5;
// larger or non-finite lanes go to the library.
template <typename T>
RRR_SIMD_INLINE void sinCosT(T x, T& sinOut, T& cosOut) {
    using simd::select;
    constexpr double kRound = 6755399441055744.0;
    T k, s, c;
    sinCosReduced(x, k, s, c);
    // Quadrant k mod 4 without integers: for an integer k, (k − 1.5)/4 is never halfway
    // between two integers, so rounding it gives ⌊k/4⌋.
    const T q = k - 4.0 * (((k - 1.5) * 0.25 + kRound) - kRound);
    const auto odd = either(q == 1.0, q == 3.0);
    const T sn = select(odd, c, s), cs = select(odd, s, c);
    sinOut = select(either(q == 2.0, q == 3.0), -sn, sn);
    cosOut = select(either(q == 1.0, q == 2.0), -cs, cs);
    if (simd::allLanes(simd::abs(x) <= 1e5)) return;
    for (int lane = 0; lane < kWidth<T>; ++lane) {
        const double v = simd::lane(x, lane);
        if (!(std::abs(v) <= 1e5)) {
            simd::lane(sinOut, lane) = std::sin(v);
            simd::lane(cosOut, lane) = std::cos(v);
        }
    }
}

// Crank rates are computed when every derivative input and rate output is given.
bool wantsRates(const PoseArrays& poses, const IkBatchOutput& out) {
    for (int i = 0; i < 3; ++i)
        if (!poses.d1[i] || !poses.d2[i] || !out.crankD1[i] || !out.crankD2[i]) return false;
    return true;
}

// The block of poses starting at `first` (kWidth<T> of them).
template <typename T>
RRR_SIMD_INLINE void solveBlock(const Robot& robot, const PoseArrays& poses, const int (&sign)[3], std::size_t first,
                                const IkBatchOutput& out) {
    using simd::abs;
    using simd::select;
    using Mask = decltype(T{} < T{});
    const Robot::ChainTable& t = robot.table();
    const double inv = robot.invSize();
    const T px = loadLanes<T>(poses.x + first) * inv, py = loadLanes<T>(poses.y + first) * inv;
    T s, c;
    if (poses.phi) {
        sinCosT(loadLanes<T>(poses.phi + first), s, c);
    } else {
        double ss, cc;
        fastSinCos(poses.fixedPhi, ss, cc);
        s = broadcast<T>(ss), c = broadcast<T>(cc);
    }
    // NaN and infinities fail every comparison below except this one.
    Mask ok = both(both(abs(px) < 1e150, abs(py) < 1e150), s == s);
    T aX[3], aY[3], aM[3], b[3], d2[3], rate1[3], rate2[3];
    const bool rates = wantsRates(poses, out);
    const T nan = broadcast<T>(std::numeric_limits<double>::quiet_NaN());
    T typeI = broadcast<T>(2.0);
    for (int i = 0; i < 3; ++i) {
        const double bx = t.platformX[i], by = t.platformY[i], r = t.crank[i];
        const T armX = c * bx - s * by, armY = s * bx + c * by;
        const T eX = px + armX - t.baseX[i], eY = py + armY - t.baseY[i];
        const T dd = eX * eX + eY * eY;
        const T k = 0.5 * (dd + t.crankSqMinusLinkSq[i]);
        const T disc = (r * r) * dd - k * k;
        constexpr double tiny = 1e-12;  // B_i on A_i: no crank direction (see inverse.cpp)
        ok = both(ok, both(disc >= 0.0, dd > tiny * tiny));
        const T sh = static_cast<double>(sign[i]) * simd::sqrt(select(disc > 0.0, disc, T{}));
        const T cnX = k * eX + sh * eY, cnY = k * eY - sh * eX;
        const T lnX = dd * eX - cnX, lnY = dd * eY - cnY;
        if (out.crank[i]) storeLanes(out.crank[i] + first, fastAtan2T(cnY, cnX));
        if (out.link[i]) storeLanes(out.link[i] + first, fastAtan2T(lnY, lnX));
        aX[i] = lnX, aY[i] = lnY, aM[i] = armX * lnY - armY * lnX, b[i] = sh, d2[i] = dd;
        const T v = abs(sh) * t.invCrankLink[i];
        typeI = select(v < typeI, v, typeI);
        if (rates) {
            // In units of the size: c = cn/D², l = ln/D², c × l = sh; p′ and p″ scaled alike.
            const T invD2 = 1.0 / dd;
            T r1, r2;
            chainRates(cnX * invD2, cnY * invD2, lnX * invD2, lnY * invD2, armX, armY, broadcast<T>(2.0 * t.halfInvLink[i]),
                       1.0 / sh, loadLanes<T>(poses.d1[0] + first) * inv, loadLanes<T>(poses.d1[1] + first) * inv,
                       loadLanes<T>(poses.d1[2] + first), loadLanes<T>(poses.d2[0] + first) * inv,
                       loadLanes<T>(poses.d2[1] + first) * inv, loadLanes<T>(poses.d2[2] + first), r1, r2);
            // A chain at a type I singularity has no finite rate.
            const auto solvable = v >= 1e-10;
            rate1[i] = select(solvable, r1, nan);
            rate2[i] = select(solvable, r2, nan);
        }
    }
    if (out.typeI) storeLanes(out.typeI + first, select(ok, select(typeI < 1.0, typeI, broadcast<T>(1.0)), nan));
    // det A of the rows as computed (each scaled by D_i², which the normalised measure ignores).
    const T det = aX[0] * (aY[1] * aM[2] - aM[1] * aY[2]) - aY[0] * (aX[1] * aM[2] - aM[1] * aX[2]) +
                  aM[0] * (aX[1] * aY[2] - aY[1] * aX[2]);
    if (out.typeII || out.typeIISigned) {
        T norms = broadcast<T>(1.0);
        for (int i = 0; i < 3; ++i) norms = norms * (aX[i] * aX[i] + aY[i] * aY[i] + aM[i] * aM[i]);
        T m = select(norms > 0.0, det / simd::sqrt(select(norms > 0.0, norms, broadcast<T>(1.0))), T{});
        m = select(m > 1.0, broadcast<T>(1.0), select(m < -1.0, broadcast<T>(-1.0), m));
        if (out.typeII) storeLanes(out.typeII + first, select(ok, abs(m), nan));
        if (out.typeIISigned) storeLanes(out.typeIISigned + first, select(ok, m, nan));
    }
    if (rates) {
        for (int i = 0; i < 3; ++i) {
            storeLanes(out.crankD1[i] + first, select(ok, rate1[i], nan));
            storeLanes(out.crankD2[i] + first, select(ok, rate2[i], nan));
        }
    }
    if (out.reachable) {
        for (int lane = 0; lane < kWidth<T>; ++lane) out.reachable[first + lane] = simd::isSet(ok, lane) ? 1 : 0;
    }
    if (!simd::allLanes(ok) &&
        (out.crank[0] || out.crank[1] || out.crank[2] || out.link[0] || out.link[1] || out.link[2])) {
        for (int lane = 0; lane < kWidth<T>; ++lane) {
            if (simd::isSet(ok, lane)) continue;
            for (int i = 0; i < 3; ++i) {
                if (out.crank[i]) out.crank[i][first + lane] = std::numeric_limits<double>::quiet_NaN();
                if (out.link[i]) out.link[i][first + lane] = std::numeric_limits<double>::quiet_NaN();
            }
        }
    }
    if (out.dexterity) {
        // The inverse Jacobian B⁻¹A (twist → crank rates) has rows A_i / b_i, A_i = aX… / D_i²;
        // its condition number is the Jacobian's. G = M·Mᵀ from the rows' dot products.
        T u[3];
        for (int i = 0; i < 3; ++i) u[i] = 1.0 / (d2[i] * b[i]);
        // Written out, not as a lambda: clang compiles a lambda without the enclosing function's
        // target("avx2"), and a 256-bit vector returned from it then crosses an ABI boundary.
        T g[3][3];
        for (int i = 0; i < 3; ++i)
            for (int j = i; j < 3; ++j) g[i][j] = (aX[i] * aX[j] + aY[i] * aY[j] + aM[i] * aM[j]) * (u[i] * u[j]);
        const T g00 = g[0][0], g01 = g[0][1], g02 = g[0][2], g11 = g[1][1], g12 = g[1][2], g22 = g[2][2];
        const T detM = det * (u[0] * u[1] * u[2]);
        for (int lane = 0; lane < kWidth<T>; ++lane) {
            double d = std::numeric_limits<double>::quiet_NaN();
            if (simd::isSet(ok, lane)) {
                d = inverseConditionNumber(simd::lane(g00, lane), simd::lane(g01, lane), simd::lane(g02, lane),
                                           simd::lane(g11, lane), simd::lane(g12, lane), simd::lane(g22, lane),
                                           simd::lane(detM, lane));
            }
            out.dexterity[first + lane] = d;
        }
    }
}

// Blocks of `Wide`, then of `Narrow`, then one pose at a time.
template <typename Wide, typename Narrow = double>
RRR_SIMD_INLINE void solveAll(const Robot& robot, const PoseArrays& poses, const WorkingMode& mode,
                              const IkBatchOutput& out) {
    const int sign[3] = {mode.sign[0], mode.sign[1], mode.sign[2]};
    std::size_t i = 0;
    for (; i + kWidth<Wide> <= poses.count; i += kWidth<Wide>) solveBlock<Wide>(robot, poses, sign, i, out);
    for (; i + kWidth<Narrow> <= poses.count; i += kWidth<Narrow>) solveBlock<Narrow>(robot, poses, sign, i, out);
    for (; i < poses.count; ++i) solveBlock<double>(robot, poses, sign, i, out);
}

#if defined(__x86_64__) && defined(__GNUC__)
#define RRR_HAVE_VECTOR_BATCH 1
// The same templates compiled for AVX2 + FMA and for AVX-512; called only where the CPU has them.
[[gnu::target("avx2,fma")]] void solveAllAvx2(const Robot& robot, const PoseArrays& poses, const WorkingMode& mode,
                                              const IkBatchOutput& out) {
    solveAll<D4>(robot, poses, mode, out);
}
// Eight lanes need AVX-512's masks: without them the compiler takes a comparison of two D8 apart
// lane by lane (six times slower than D4 with AVX2).
[[gnu::target("avx512f,avx512dq,avx512vl,avx2,fma")]] void solveAllAvx512(const Robot& robot, const PoseArrays& poses,
                                                                          const WorkingMode& mode, const IkBatchOutput& out) {
    solveAll<D8, D4>(robot, poses, mode, out);
}
#endif

}  // namespace

double inverseConditionNumber(double g00, double g01, double g02, double g11, double g12, double g22, double detM) {
    if (!std::isfinite(g00 + g01 + g02 + g11 + g12 + g22 + detM)) return 0.0;  // a zero row of B: singular
    // Scaled to trace 1, so that nothing overflows; eigenvalues λ of G are then in [0, 1].
    const double trace = g00 + g11 + g22;
    if (!(trace > 0.0)) return 0.0;
    const double inv = 1.0 / trace;
    g00 *= inv, g01 *= inv, g02 *= inv, g11 *= inv, g12 *= inv, g22 *= inv;
    const double det = detM * detM * inv * inv * inv;  // det G = (det M)²
    // Largest eigenvalue in closed form (the trigonometric solution of the characteristic
    // cubic of a symmetric matrix).
    const double q = 1.0 / 3.0;
    const double off = g01 * g01 + g02 * g02 + g12 * g12;
    const double p2 = (g00 - q) * (g00 - q) + (g11 - q) * (g11 - q) + (g22 - q) * (g22 - q) + 2.0 * off;
    double largest = q;
    if (p2 > 1e-30) {
        const double p = std::sqrt(p2 / 6.0);
        const double b00 = (g00 - q) / p, b11 = (g11 - q) / p, b22 = (g22 - q) / p;
        const double b01 = g01 / p, b02 = g02 / p, b12 = g12 / p;
        const double r = 0.5 * (b00 * (b11 * b22 - b12 * b12) - b01 * (b01 * b22 - b12 * b02) +
                                b02 * (b01 * b12 - b11 * b02));
        const double angle = std::acos(std::clamp(r, -1.0, 1.0)) / 3.0;
        largest = q + 2.0 * p * std::cos(angle);
    }
    // The two others from their sum and product: λmid + λmin = 1 − λmax, λmid·λmin = det/λmax;
    // the smaller root of that quadratic in the form that does not cancel.
    const double sum = std::max(0.0, 1.0 - largest), product = std::max(0.0, det / largest);
    const double root = std::sqrt(std::max(0.0, sum * sum - 4.0 * product));
    const double smallest = sum + root > 0.0 ? 2.0 * product / (sum + root) : 0.0;
    return std::clamp(std::sqrt(smallest / largest), 0.0, 1.0);
}

void solveInverseBatch(const Robot& robot, const PoseArrays& poses, const WorkingMode& mode, const IkBatchOutput& out) {
    static const detail::BatchKernel widest = detail::widestKernel();
    detail::solveInverseBatch(widest, robot, poses, mode, out);
}

namespace detail {

bool kernelAvailable(BatchKernel kernel) {
    if (kernel == BatchKernel::Scalar) return true;
#ifdef RRR_HAVE_VECTOR_BATCH
    return kernel == BatchKernel::Avx2 ? cpuHasAvx2() : cpuHasAvx512();
#else
    return false;
#endif
}

BatchKernel widestKernel() {
    for (BatchKernel k : {BatchKernel::Avx512, BatchKernel::Avx2})
        if (kernelAvailable(k)) return k;
    return BatchKernel::Scalar;
}

const char* kernelName(BatchKernel kernel) {
    switch (kernel) {
    case BatchKernel::Scalar: return "scalar";
    case BatchKernel::Avx2: return "AVX2";
    case BatchKernel::Avx512: return "AVX-512";
    }
    return "?";
}

void solveInverseBatch(BatchKernel kernel, const Robot& robot, const PoseArrays& poses, const WorkingMode& mode,
                       const IkBatchOutput& out) {
#ifdef RRR_HAVE_VECTOR_BATCH
    if (kernel == BatchKernel::Avx512 && kernelAvailable(BatchKernel::Avx512)) return solveAllAvx512(robot, poses, mode, out);
    if (kernel != BatchKernel::Scalar && kernelAvailable(BatchKernel::Avx2)) return solveAllAvx2(robot, poses, mode, out);
#endif
    solveAll<double>(robot, poses, mode, out);
}

}  // namespace detail

}  // namespace rrr

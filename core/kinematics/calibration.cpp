#include "calibration.h"

#include "forward.h"

#include <Eigen/Dense>
#include <unsupported/Eigen/LevenbergMarquardt>

#include <algorithm>
#include <cmath>
#include <utility>

namespace rrr {

namespace {

using Params = Eigen::Matrix<double, kCalibrationParameters, 1>;

// Parameter layout: δ 0..2, crank 3..5, link 6..8, base 9..14 (x, y per chain),
// platform 15..20 (x, y per chain).
int offsetIx(int i) { return i; }
int crankIx(int i) { return 3 + i; }
int linkIx(int i) { return 6 + i; }
int baseIx(int i) { return 9 + 2 * i; }
int platformIx(int i) { return 15 + 2 * i; }

Params fromRobot(const Robot& r) {
    Params p;
    for (int i = 0; i < 3; ++i) {
        p[offsetIx(i)] = 0.0;
        p[crankIx(i)] = r.crank(i);
        p[linkIx(i)] = r.link(i);
        p[baseIx(i)] = r.base(i).x();
        p[baseIx(i) + 1] = r.base(i).y();
        p[platformIx(i)] = r.platform(i).x();
        p[platformIx(i) + 1] = r.platform(i).y();
    }
    return p;
}

Robot toRobot(const Robot& like, const Params& p) {
    std::array<Vec2, 3> base, platform;
    std::array<double, 3> crank{}, link{};
    for (int i = 0; i < 3; ++i) {
        base[i] = Vec2(p[baseIx(i)], p[baseIx(i) + 1]);
        platform[i] = Vec2(p[platformIx(i)], p[platformIx(i) + 1]);
        crank[i] = p[crankIx(i)];
        link[i] = p[linkIx(i)];
    }
    return Robot(like.name(), like.units(), base, crank, link, platform);
}

// Whitening of each sample's three residuals (see the header); empty for none.
using Weights = std::vector<Eigen::Matrix3d>;

// Residuals and their Jacobian over the full parameter vector (in robot units and radians),
// whitened by `weights` when given.
void evaluate(const Params& p, const std::vector<CalibrationSample>& samples, Eigen::VectorXd& e, Eigen::MatrixXd* jac,
              const Weights& weights = {}) {
    const auto n = static_cast<Eigen::Index>(samples.size());
    e.resize(3 * n);
    if (jac) jac->setZero(3 * n, kCalibrationParameters);
    for (Eigen::Index s = 0; s < n; ++s) {
        const CalibrationSample& smp = samples[static_cast<std::size_t>(s)];
        const double c = std::cos(smp.measured.phi), sn = std::sin(smp.measured.phi);
        for (int i = 0; i < 3; ++i) {
            const double th = smp.commanded.theta[i] + p[offsetIx(i)];
            const Vec2 u(std::cos(th), std::sin(th));
            const Vec2 a(p[baseIx(i)], p[baseIx(i) + 1]), b(p[platformIx(i)], p[platformIx(i) + 1]);
            const Vec2 tip = a + p[crankIx(i)] * u;
            const Vec2 joint = Vec2(smp.measured.x, smp.measured.y) + Vec2(c * b.x() - sn * b.y(), sn * b.x() + c * b.y());
            const Vec2 d = joint - tip;
            const double len = d.norm();
            const Eigen::Index row = 3 * s + i;
            e[row] = len - p[linkIx(i)];
            if (!jac) continue;
            const Vec2 nrm = len > 0 ? Vec2(d / len) : Vec2(1, 0);
            auto& J = *jac;
            J(row, offsetIx(i)) = -nrm.dot(p[crankIx(i)] * Vec2(-u.y(), u.x()));
            J(row, crankIx(i)) = -nrm.dot(u);
            J(row, linkIx(i)) = -1.0;
            J(row, baseIx(i)) = -nrm.x();
            J(row, baseIx(i) + 1) = -nrm.y();
            // ∂B/∂b = R(φ): the residual's gradient is Rᵀ·n.
            J(row, platformIx(i)) = c * nrm.x() + sn * nrm.y();
            J(row, platformIx(i) + 1) = -sn * nrm.x() + c * nrm.y();
        }
        if (weights.empty()) continue;
        const Eigen::Matrix3d& w = weights[static_cast<std::size_t>(s)];
        e.segment<3>(3 * s) = w * e.segment<3>(3 * s);
        if (jac) jac->middleRows<3>(3 * s) = w * jac->middleRows<3>(3 * s);
    }
}

// W = L⁻¹ with L·Lᵀ = J_p·Σ·J_pᵀ of one sample at parameters p [1/robot units]; nullopt when
// the factor fails.
std::optional<Eigen::Matrix3d> whiteningOf(const Params& p, const CalibrationSample& smp, const Eigen::Matrix3d& covariance, double size) {
    const double c = std::cos(smp.measured.phi), sn = std::sin(smp.measured.phi);
    Eigen::Matrix3d jp;
    for (int i = 0; i < 3; ++i) {
        const double th = smp.commanded.theta[i] + p[offsetIx(i)];
        const Vec2 tip = Vec2(p[baseIx(i)], p[baseIx(i) + 1]) + p[crankIx(i)] * Vec2(std::cos(th), std::sin(th));
        const Vec2 b(p[platformIx(i)], p[platformIx(i) + 1]);
        const Vec2 rb(c * b.x() - sn * b.y(), sn * b.x() + c * b.y());
        const Vec2 d = Vec2(smp.measured.x, smp.measured.y) + rb - tip;
        const Vec2 nrm = d.norm() > 0 ? Vec2(d.normalized()) : Vec2(1, 0);
        // ∂B/∂φ = R(φ)·J·b, J the quarter turn.
        jp.row(i) << nrm.x(), nrm.y(), nrm.dot(Vec2(-rb.y(), rb.x()));
    }
    // A floor far below any camera's noise keeps the factor defined for exact samples.
    const double floor = 1e-9 * size;
    const Eigen::Matrix3d cov = jp * covariance * jp.transpose() + floor * floor * Eigen::Matrix3d::Identity();
    const Eigen::LLT<Eigen::Matrix3d> llt(cov);
    if (llt.info() != Eigen::Success) return std::nullopt;
    return Eigen::Matrix3d(llt.matrixL().solve(Eigen::Matrix3d::Identity()));
}

// The whitening of every sample at parameters p, scaled by one common factor so that the
// whitened residuals stay near robot units. Empty when a sample has no covariance.
Weights whitening(const Params& p, const std::vector<CalibrationSample>& samples, double size) {
    Weights out;
    double meanScale = 0;
    for (const CalibrationSample& smp : samples) {
        if (!smp.covariance) return {};
        const auto w = whiteningOf(p, smp, *smp.covariance, size);
        if (!w) return {};
        meanScale += std::cbrt(std::abs(w->determinant()));
        out.push_back(*w);
    }
    meanScale /= static_cast<double>(out.size());
    for (Eigen::Matrix3d& w : out) w /= meanScale;
    return out;
}

// Column scale: lengths in units of the robot's size, angles as they are, so that the
// Jacobian of residual/size is unit-free.
Params columnScale(double size) {
    Params s;
    for (int k = 0; k < kCalibrationParameters; ++k) s[k] = k < 3 ? 1.0 : size;
    return s;
}

// The free (identified) parameters in scaled form, for Eigen's Levenberg–Marquardt.
struct Functor : Eigen::DenseFunctor<double> {
    Functor(const std::vector<CalibrationSample>& s, const Params& fixedAt, const std::vector<int>& free, const Params& scale, double size,
            Weights w = {})
        : Eigen::DenseFunctor<double>(static_cast<int>(free.size()), static_cast<int>(3 * s.size())),
          samples(s), base(fixedAt), freeIx(free), colScale(scale), invSize(1.0 / size), weights(std::move(w)) {}
    Params full(const InputType& x) const {
        Params p = base;
        for (std::size_t k = 0; k < freeIx.size(); ++k) p[freeIx[k]] = x[static_cast<Eigen::Index>(k)] * colScale[freeIx[k]];
        return p;
    }
    int operator()(const InputType& x, ValueType& fvec) const {
        Eigen::VectorXd e;
        evaluate(full(x), samples, e, nullptr, weights);
        fvec = e * invSize;
        return 0;
    }
    int df(const InputType& x, JacobianType& fjac) const {
        Eigen::VectorXd e;
        Eigen::MatrixXd J;
        evaluate(full(x), samples, e, &J, weights);
        fjac.resize(J.rows(), static_cast<Eigen::Index>(freeIx.size()));
        for (std::size_t k = 0; k < freeIx.size(); ++k)
            fjac.col(static_cast<Eigen::Index>(k)) = J.col(freeIx[k]) * (colScale[freeIx[k]] * invSize);
        return 0;
    }
    const std::vector<CalibrationSample>& samples;
    Params base;
    std::vector<int> freeIx;
    Params colScale;
    double invSize;
    Weights weights;
};

// Levenberg–Marquardt from x (the free parameters, scaled) in place; returns the iterations.
int minimise(const Functor& f, Eigen::VectorXd& x) {
    Functor copy = f;
    Eigen::LevenbergMarquardt<Functor> lm(copy);
    lm.setXtol(1e-14);
    lm.setFtol(1e-14);
    lm.setMaxfev(2000);
    lm.minimize(x);
    return static_cast<int>(lm.iterations());
}

double rms(const Eigen::VectorXd& e) { return e.size() ? std::sqrt(e.squaredNorm() / static_cast<double>(e.size())) : 0.0; }

std::string paramName(int k) {
    const char* xy[2] = {".x", ".y"};
    if (k < 3) return "offset" + std::to_string(k + 1);
    if (k < 6) return "crank" + std::to_string(k - 2);
    if (k < 9) return "link" + std::to_string(k - 5);
    if (k < 15) return "base" + std::to_string((k - 9) / 2 + 1) + xy[(k - 9) % 2];
    return "platform" + std::to_string((k - 15) / 2 + 1) + xy[(k - 15) % 2];
}

}  // namespace

Eigen::Matrix<double, 3, kCalibrationParameters> whitenedJacobian(const Robot& robot, const CalibrationSample& sample,
                                                                  const Eigen::Matrix3d& covariance) {
    const Params p = fromRobot(robot);
    Eigen::VectorXd e;
    Eigen::MatrixXd J;
    evaluate(p, {sample}, e, &J);
    const double size = robot.size();
    const Params scale = columnScale(size);
    const Eigen::Matrix3d w = whiteningOf(p, sample, covariance, size).value_or(Eigen::Matrix3d::Zero());
    Eigen::Matrix<double, 3, kCalibrationParameters> g = w * J;
    for (int k = 0; k < kCalibrationParameters; ++k) g.col(k) *= scale[k];
    return g;
}

PoseErrorStats poseErrors(const Robot& robot, const std::array<double, 3>& offsets, const std::vector<CalibrationSample>& samples) {
    PoseErrorStats st;
    double sumPos = 0, sumPhi = 0;
    int n = 0;
    for (const CalibrationSample& s : samples) {
        Cranks c = s.commanded;
        for (int i = 0; i < 3; ++i) c.theta[i] += offsets[i];
        const FkResult fk = solveForward(robot, c);
        if (fk.solutions.empty()) {
            ++st.unsolved;
            continue;
        }
        double bestPos = 0, bestPhi = 0, best = 1e300;
        for (const FkSolution& sol : fk.solutions) {
            const double dp = std::hypot(sol.pose.x - s.measured.x, sol.pose.y - s.measured.y);
            const double dphi = std::abs(wrapPi(sol.pose.phi - s.measured.phi));
            const double score = dp + robot.size() * dphi;
            if (score < best) {
                best = score;
                bestPos = dp;
                bestPhi = dphi;
            }
        }
        sumPos += bestPos * bestPos;
        sumPhi += bestPhi * bestPhi;
        st.maxPosition = std::max(st.maxPosition, bestPos);
        st.maxPhi = std::max(st.maxPhi, bestPhi);
        ++n;
    }
    if (n > 0) {
        st.rmsPosition = std::sqrt(sumPos / n);
        st.rmsPhi = std::sqrt(sumPhi / n);
    }
    return st;
}

RobotCalibration calibrateRobot(const Robot& nominal, const std::vector<CalibrationSample>& samples) {
    RobotCalibration out;
    if (static_cast<int>(samples.size()) < kMinCalibrationSamples) {
        out.message = "needs at least " + std::to_string(kMinCalibrationSamples) + " samples, has " + std::to_string(samples.size());
        return out;
    }
    for (std::size_t s = 0; s < samples.size(); ++s)
        if (!isFinite(samples[s].commanded) || !isFinite(samples[s].measured)) {
            out.message = "sample " + std::to_string(s + 1) + " is not finite";
            return out;
        }
    const double size = nominal.size();
    const Params start = fromRobot(nominal);
    const Params scale = columnScale(size);

    // Identifiability at the nominal geometry.
    Eigen::VectorXd e;
    Eigen::MatrixXd J;
    evaluate(start, samples, e, &J);
    out.residualBefore = rms(e);
    Eigen::MatrixXd Js = J / size;
    for (int k = 0; k < kCalibrationParameters; ++k) Js.col(k) *= scale[k];
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(Js);
    qr.setThreshold(kIdentifiableThreshold);
    out.rank = static_cast<int>(qr.rank());
    std::vector<int> freeIx;
    for (int k = 0; k < out.rank; ++k) freeIx.push_back(static_cast<int>(qr.colsPermutation().indices()[k]));
    std::sort(freeIx.begin(), freeIx.end());

    const Functor f(samples, start, freeIx, scale, size);
    Eigen::VectorXd x(static_cast<Eigen::Index>(freeIx.size()));
    for (std::size_t k = 0; k < freeIx.size(); ++k) x[static_cast<Eigen::Index>(k)] = start[freeIx[k]] / scale[freeIx[k]];
    out.iterations = minimise(f, x);
    Params solved = f.full(x);
    // The weighted fit, its weights taken at the unweighted solution, then once more at its own.
    for (int pass = 0; pass < 2 && solved.allFinite(); ++pass) {
        Weights w = whitening(solved, samples, size);
        if (w.empty()) break;
        const Functor fw(samples, start, freeIx, scale, size, std::move(w));
        out.iterations += minimise(fw, x);
        solved = fw.full(x);
        out.weighted = true;
    }

    evaluate(solved, samples, e, &J);
    out.residualAfter = rms(e);
    Eigen::MatrixXd Jf(J.rows(), static_cast<Eigen::Index>(freeIx.size()));
    for (std::size_t k = 0; k < freeIx.size(); ++k)
        Jf.col(static_cast<Eigen::Index>(k)) = J.col(freeIx[k]) * (scale[freeIx[k]] / size);
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(Jf);
    const auto& sv = svd.singularValues();
    out.condition = sv.size() && sv[sv.size() - 1] > 0 ? sv[0] / sv[sv.size() - 1] : INFINITY;

    for (int k = 0; k < kCalibrationParameters; ++k) {
        CalibrationParameter prm;
        prm.name = paramName(k);
        prm.angle = k < 3;
        prm.nominal = start[k];
        prm.calibrated = solved[k];
        prm.identified = std::find(freeIx.begin(), freeIx.end(), k) != freeIx.end();
        out.parameters.push_back(prm);
    }
    for (int i = 0; i < 3; ++i) out.crankOffsets[i] = wrapPi(solved[offsetIx(i)]);
    if (!solved.allFinite()) {
        out.message = "the identification diverged";
        return out;
    }
    try {
        out.robot = toRobot(nominal, solved);
    } catch (const RobotError& err) {
        out.message = std::string("the identified geometry is not a valid robot (") + err.what() + ")";
        return out;
    }
    out.before = poseErrors(nominal, {0, 0, 0}, samples);
    out.after = poseErrors(*out.robot, out.crankOffsets, samples);
    out.ok = true;
    return out;
}

}  // namespace rrr

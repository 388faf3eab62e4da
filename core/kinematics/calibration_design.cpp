#include "calibration_design.h"

#include "calibration.h"
#include "inverse.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace rrr {

namespace {

using Info = Eigen::Matrix<double, kCalibrationParameters, kCalibrationParameters>;
using Rows = Eigen::Matrix<double, 3, kCalibrationParameters>;

struct Candidate {
    CalibrationPose at;
    Rows g;
};

// One of the turns of `theta` lies inside [lo, hi].
bool insideLimits(double theta, double lo, double hi) {
    const double turn = 2 * std::numbers::pi;
    const double k = std::ceil((lo - theta) / turn);
    return theta + k * turn <= hi;
}

std::vector<double> orientations(const CalibrationDesignOptions& o) {
    std::vector<double> out;
    const double range = o.phiMax - o.phiMin;
    const bool fullTurn = range >= 2 * std::numbers::pi - 1e-9;
    const int n = std::max(1, o.gridPhi);
    for (int k = 0; k < n; ++k) {
        if (fullTurn) out.push_back(o.phiMin + k * (2 * std::numbers::pi / n));
        else out.push_back(n == 1 ? 0.5 * (o.phiMin + o.phiMax) : o.phiMin + k * range / (n - 1));
    }
    return out;
}

std::vector<Candidate> candidates(const Robot& robot, const WorkingMode& mode, const CalibrationDesignOptions& o) {
    // P lies within crank + link + |b_i| of every ground joint.
    double x0 = -1e300, x1 = 1e300, y0 = -1e300, y1 = 1e300;
    for (int i = 0; i < 3; ++i) {
        const double r = robot.crank(i) + robot.link(i) + robot.platform(i).norm();
        x0 = std::max(x0, robot.base(i).x() - r);
        x1 = std::min(x1, robot.base(i).x() + r);
        y0 = std::max(y0, robot.base(i).y() - r);
        y1 = std::min(y1, robot.base(i).y() + r);
    }
    const Eigen::Matrix3d cov = Eigen::Vector3d(o.sigmaPosition * o.sigmaPosition, o.sigmaPosition * o.sigmaPosition, o.sigmaPhi * o.sigmaPhi).asDiagonal();
    const int n = std::max(2, o.gridXY);
    std::vector<Candidate> out;
    for (double phi : orientations(o))
        for (int ix = 0; ix < n; ++ix)
            for (int iy = 0; iy < n; ++iy) {
                const Pose pose{x0 + (x1 - x0) * ix / (n - 1), y0 + (y1 - y0) * iy / (n - 1), phi};
                const IkModeResult ik = solveInverse(robot, pose, mode);
                if (ik.status != Status::Ok) continue;
                const SingularityMeasure& m = ik.solution.measure;
                if (m.typeI < o.minCloseness || m.typeII < o.minCloseness) continue;
                Cranks cranks;
                bool inside = true;
                for (int i = 0; i < 3; ++i) {
                    cranks.theta[i] = ik.solution.angles.crank[i];
                    inside = inside && insideLimits(cranks.theta[i], o.crankLimits[i][0], o.crankLimits[i][1]);
                }
                if (!inside || (o.admissible && !o.admissible(pose))) continue;
                CalibrationSample s;
                s.commanded = cranks;
                s.measured = pose;
                out.push_back({{pose, cranks}, whitenedJacobian(robot, s, cov)});
            }
    return out;
}

Info inverseOf(const Info& m) { return m.llt().solve(Info::Identity()); }

// Every candidate's rows stacked, for one product per step instead of one per candidate.
using Stack = Eigen::Matrix<double, Eigen::Dynamic, kCalibrationParameters>;

// log det(M + GᵀG) − log det(M) = log det(I + G·M⁻¹·Gᵀ), for the rows g of one candidate.
double gain(const Info& mInv, const Rows& g) {
    const Eigen::Matrix3d s = Eigen::Matrix3d::Identity() + g * mInv * g.transpose();
    return std::log(std::max(s.determinant(), std::numeric_limits<double>::min()));
}

// The candidate (not in `taken`) that gains most, or -1; its gain in `best`.
int bestCandidate(const Stack& all, const std::vector<char>& taken, const Info& mInv, double& best) {
    const Stack t = all * mInv;
    int pick = -1;
    best = -std::numeric_limits<double>::infinity();
    for (Eigen::Index c = 0; c < all.rows() / 3; ++c) {
        if (taken[static_cast<std::size_t>(c)]) continue;
        const Eigen::Matrix3d s = Eigen::Matrix3d::Identity() + t.middleRows<3>(3 * c) * all.middleRows<3>(3 * c).transpose();
        const double v = std::log(std::max(s.determinant(), std::numeric_limits<double>::min()));
        if (v > best) {
            best = v;
            pick = static_cast<int>(c);
        }
    }
    return pick;
}

double crankDistance(const Cranks& a, const Cranks& b) {
    double d = 0;
    for (int i = 0; i < 3; ++i) d = std::max(d, std::abs(wrapPi(a.theta[i] - b.theta[i])));
    return d;
}

}  // namespace

CalibrationDesign designCalibrationPoses(const Robot& robot, const WorkingMode& mode, const CalibrationDesignOptions& o) {
    CalibrationDesign out;
    if (o.count < kMinCalibrationSamples) {
        out.message = "needs at least " + std::to_string(kMinCalibrationSamples) + " poses, " + std::to_string(o.count) + " asked";
        return out;
    }
    if (o.gridXY < 2 || o.gridPhi < 1 || static_cast<long long>(o.gridXY) * o.gridXY * o.gridPhi > 4'000'000) {
        out.message = "the candidate grid must have 2..2000 points along x and y and at least one orientation, at most 4e6 in all";
        return out;
    }
    if (!(o.sigmaPosition > 0) || !(o.sigmaPhi > 0) || !(o.minCloseness >= 0) || !(o.phiMax >= o.phiMin)) {
        out.message = "the expected noise must be positive, the closeness not negative and phiMin <= phiMax";
        return out;
    }
    const std::vector<Candidate> cands = candidates(robot, mode, o);
    out.candidates = static_cast<int>(cands.size());
    if (out.candidates < o.count) {
        out.message = "only " + std::to_string(out.candidates) + " admissible poses on the candidate grid in working mode " +
                      mode.toString() + ", " + std::to_string(o.count) + " wanted";
        return out;
    }
    // The ridge: far below any one pose's information, so that it only breaks ties early on.
    double meanDiag = 0;
    for (const Candidate& c : cands) meanDiag += c.g.colwise().squaredNorm().sum();
    const double ridge = 1e-9 * meanDiag / (static_cast<double>(cands.size()) * kCalibrationParameters);
    Stack all(3 * static_cast<Eigen::Index>(cands.size()), kCalibrationParameters);
    for (std::size_t c = 0; c < cands.size(); ++c) all.middleRows<3>(3 * static_cast<Eigen::Index>(c)) = cands[c].g;
    Info m = ridge * Info::Identity();
    std::vector<char> taken(cands.size(), 0);
    std::vector<int> chosen;
    for (int k = 0; k < o.count; ++k) {
        double g = 0;
        const int c = bestCandidate(all, taken, inverseOf(m), g);
        taken[static_cast<std::size_t>(c)] = 1;
        chosen.push_back(c);
        m += cands[static_cast<std::size_t>(c)].g.transpose() * cands[static_cast<std::size_t>(c)].g;
    }
    // Exchanges: each chosen pose is replaced by the best candidate when that gains more.
    for (int pass = 0; pass < 10; ++pass) {
        bool changed = false;
        for (int& c : chosen) {
            const Rows& mine = cands[static_cast<std::size_t>(c)].g;
            const Info without = m - mine.transpose() * mine;
            const Info wInv = inverseOf(without);
            double g = 0;
            const int other = bestCandidate(all, taken, wInv, g);
            if (other < 0 || g <= gain(wInv, mine) + 1e-9) continue;
            taken[static_cast<std::size_t>(c)] = 0;
            taken[static_cast<std::size_t>(other)] = 1;
            c = other;
            m = without + cands[static_cast<std::size_t>(c)].g.transpose() * cands[static_cast<std::size_t>(c)].g;
            changed = true;
        }
        if (!changed) break;
    }
    const Info info = m - ridge * Info::Identity();
    const Eigen::SelfAdjointEigenSolver<Info> eig(info);
    const auto& ev = eig.eigenvalues();
    out.rank = static_cast<int>((ev.array() > 1e-12 * ev.maxCoeff()).count());
    out.logDetInformation = ev.array().max(std::numeric_limits<double>::min()).log().sum();

    // Visiting order: nearest neighbour in crank space, from the first pose picked.
    std::vector<int> order{chosen.front()};
    std::vector<int> left(chosen.begin() + 1, chosen.end());
    while (!left.empty()) {
        const Cranks& from = cands[static_cast<std::size_t>(order.back())].at.cranks;
        auto next = std::min_element(left.begin(), left.end(), [&](int a, int b) {
            return crankDistance(from, cands[static_cast<std::size_t>(a)].at.cranks) < crankDistance(from, cands[static_cast<std::size_t>(b)].at.cranks);
        });
        order.push_back(*next);
        left.erase(next);
    }
    for (int c : order) out.poses.push_back(cands[static_cast<std::size_t>(c)].at);
    out.ok = true;
    return out;
}

}  // namespace rrr

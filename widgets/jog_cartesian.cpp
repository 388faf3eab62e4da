#include "jog_cartesian.h"

#include <QCoreApplication>

#include <Eigen/LU>

#include <algorithm>
#include <cmath>

namespace rrr {

namespace {
QString tr(const char* text) { return QCoreApplication::translate("rrr::JogPanel", text); }

// Larger crank changes between neighbouring samples mean the solution jumped branches.
constexpr double kMaxCrankJump = degToRad(15.0);
}  // namespace

CartesianPlan planCartesianJog(const Robot& robot, const Configuration& from, const Pose& to,
                               const WorkingMode& mode, int samples) {
    CartesianPlan plan;
    const WorkingMode current = workingModeOf(from.angles);
    if (!(current == mode)) {
        plan.refusal = tr("refused: it would change the working mode (machine %1, model %2)")
                           .arg(QString::fromStdString(current.toString()), QString::fromStdString(mode.toString()));
        return plan;
    }
    double prevDet = jacobians(robot, from).A.determinant();
    std::array<double, 3> prevCranks = from.angles.crank;
    const double dphi = wrapPi(to.phi - from.pose.phi);
    // Fine enough that neighbouring samples are close (1 % of the robot size, 1°), so a
    // branch jump between them means a real one.
    const double dist = std::hypot(to.x - from.pose.x, to.y - from.pose.y);
    const double needed = std::ceil(dist / (0.01 * robot.size())) + std::ceil(std::abs(dphi) / degToRad(1.0));
    samples = std::clamp(static_cast<int>(std::min(needed, 5000.0)), std::max(1, samples), 5000);
    for (int k = 1; k <= samples; ++k) {
        const double s = static_cast<double>(k) / samples;
        const Pose p{from.pose.x + s * (to.x - from.pose.x), from.pose.y + s * (to.y - from.pose.y),
                     from.pose.phi + s * dphi};
        const IkModeResult r = solveInverse(robot, p, mode);
        if (r.status == Status::InvalidInput) {
            plan.refusal = tr("refused: the target pose is not valid");
            return plan;
        }
        if (r.status == Status::Unreachable) {
            const int chain = r.unreachable.empty() ? 0 : r.unreachable[0].chain;
            plan.refusal = tr("refused: it would leave the workspace (chain %1 cannot reach)").arg(chain + 1);
            return plan;
        }
        if (r.status == Status::Degraded) {
            plan.refusal = r.solution.singular == SingularityKind::TypeII
                               ? tr("refused: it would cross a singularity (type II, platform)")
                               : tr("refused: it would cross a singularity (type I, chain %1 stretched or folded)")
                                     .arg(r.solution.measure.typeIChain + 1);
            return plan;
        }
        const double det = jacobians(robot, Configuration{p, r.solution.angles}).A.determinant();
        if (det * prevDet < 0.0) {
            plan.refusal = tr("refused: it would cross a singularity (type II, platform)");
            return plan;
        }
        for (int i = 0; i < 3; ++i) {
            if (std::abs(wrapPi(r.solution.angles.crank[i] - prevCranks[i])) > kMaxCrankJump) {
                plan.refusal = tr("refused: crank %1 would jump; the path changes branch").arg(i + 1);
                return plan;
            }
        }
        prevDet = det;
        prevCranks = r.solution.angles.crank;
        if (k == samples) plan.cranks = Cranks{r.solution.angles.crank};
    }
    return plan;
}

}  // namespace rrr

#include "camera_zero.h"

#include "camera_feed.h"

#include "kinematics/inverse.h"

#include <cmath>

namespace rrr {

std::variant<drive::CrankDegrees, QString> CameraZero::cranksFor(const Robot& robot, const WorkingMode& mode,
                                                                 const Pose& measured) {
    const IkModeResult ik = solveInverse(robot, measured, mode);
    const QString where = tr("(%1, %2, %3°)")
                              .arg(QString::number(measured.x, 'f', 2), QString::number(measured.y, 'f', 2),
                                   QString::number(wrap360(radToDeg(measured.phi)), 'f', 2));
    if (ik.status == Status::Unreachable) {
        QString why = tr("the measured pose %1 is out of reach in working mode %2")
                          .arg(where, QString::fromStdString(mode.toString()));
        if (!ik.unreachable.empty()) {
            const ChainFailure& f = ik.unreachable[0];
            const QString by = QString::number(std::abs(f.excess), 'f', 2);
            why += f.excess > 0 ? tr(": B%1 lies %2 beyond the reach of chain %1").arg(f.chain + 1).arg(by)
                                : tr(": B%1 lies %2 too close to A%1 for chain %1").arg(f.chain + 1).arg(by);
        }
        return why;
    }
    if (ik.status != Status::Ok && ik.status != Status::Degraded) {
        return tr("the measured pose %1 cannot be solved").arg(where);
    }
    drive::CrankDegrees deg{};
    for (int i = 0; i < 3; ++i) deg[i] = radToDeg(wrapTwoPi(ik.solution.angles.crank[i]));
    return deg;
}

std::optional<QString> CameraZero::unavailable(const control::MachineController& controller, const CameraFeed& feed,
                                               const Robot& robot) {
    const drive::Machine* machine = controller.machine();
    if (!machine || !machine->isConnected()) return tr("connect a machine first");
    if (!feed.measuredPose()) {
        return feed.latest() ? tr("the latest frame has no measurement (see the camera's status)")
                             : tr("there is no camera measurement: start the camera");
    }
    if (!feed.freshPose()) return tr("the measurement is older than %1 s").arg(CameraFeed::kFreshFor.count() / 1000.0);
    const vision::AverageCheck check = feed.averageCheck(robot.size(), robot.units());
    if (check.verdict != vision::AverageVerdict::Ok) return QString::fromStdString(check.message);
    return std::nullopt;
}

std::optional<QString> CameraZero::apply(control::MachineController& controller, const CameraFeed& feed,
                                         const Robot& robot, const WorkingMode& mode) {
    if (const std::optional<QString> why = unavailable(controller, feed, robot)) return why;
    const auto cranks = cranksFor(robot, mode, feed.averagedPose()->pose);
    if (const QString* why = std::get_if<QString>(&cranks)) return *why;
    if (const drive::Refused refused = controller.setZero(std::get<drive::CrankDegrees>(cranks))) return refused->text;
    return std::nullopt;
}

}  // namespace rrr

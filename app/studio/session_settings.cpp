#include "session_settings.h"

#include "robot_model.h"

#include "io/robot_file.h"

namespace rrr::studio {

namespace {
const QString kSource = QStringLiteral("robot/source");
const QString kX = QStringLiteral("pose/x");
const QString kY = QStringLiteral("pose/y");
const QString kPhi = QStringLiteral("pose/phiDeg");
const QString kMode = QStringLiteral("pose/mode");
}  // namespace

void saveSession(QSettings& settings, const RobotModel& model, const QString& robotSource) {
    const Pose p = model.pose();
    settings.setValue(kSource, robotSource);
    settings.setValue(kX, p.x);
    settings.setValue(kY, p.y);
    settings.setValue(kPhi, radToDeg(p.phi));
    settings.setValue(kMode, QString::fromStdString(model.workingMode().toString()));
}

QString restoreSession(const QSettings& settings, RobotModel& model) {
    QString source = settings.value(kSource, QStringLiteral("thesis")).toString();
    try {
        if (!model.setRobot(resolveRobot(source.toStdString()))) throw RobotError("robot", RRR_TRANSLATE_NOOP("rrr::RobotError", "cannot be assembled"));
    } catch (const std::exception&) {
        source = QStringLiteral("thesis");
        model.setRobot(presetRobot("thesis"));
    }
    if (const auto mode = WorkingMode::parse(settings.value(kMode).toString().toStdString())) model.setWorkingMode(*mode);
    bool okX = false, okY = false, okPhi = false;
    const Pose last{settings.value(kX).toDouble(&okX), settings.value(kY).toDouble(&okY),
                    degToRad(settings.value(kPhi).toDouble(&okPhi))};
    if (okX && okY && okPhi) model.setPose(last);
    return source;
}

}  // namespace rrr::studio

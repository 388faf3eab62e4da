#include "session_settings.h"

#include "robot_model.h"

#include <QGuiApplication>
#include <QScreen>
#include <QWidget>

#include <algorithm>

namespace rrr::studio {

namespace {
const QString kSource = QStringLiteral("robot/source");
const QString kX = QStringLiteral("pose/x");
const QString kY = QStringLiteral("pose/y");
const QString kPhi = QStringLiteral("pose/phiDeg");
const QString kMode = QStringLiteral("pose/mode");
const QString kTool = QStringLiteral("pose/tool");
}  // namespace

void saveSession(QSettings& settings, const RobotModel& model) {
    const Pose p = model.pose();
    settings.setValue(kSource, model.source().nameOrPath);
    settings.setValue(kX, p.x);
    settings.setValue(kY, p.y);
    settings.setValue(kPhi, radToDeg(p.phi));
    settings.setValue(kMode, QString::fromStdString(model.workingMode().toString()));
    settings.setValue(kTool, QString::fromStdString(model.tool()));
}

void restoreSession(const QSettings& settings, RobotModel& model) {
    const QString source = settings.value(kSource, QStringLiteral("thesis")).toString();
    if (model.loadRobot(source).has_value()) {
        // Refused (a file that has gone or changed): the thesis robot. That preset always
        // loads; were it refused too, the model would keep the robot it has.
        static_cast<void>(model.loadRobot(QStringLiteral("thesis")));
    }
    if (const auto mode = WorkingMode::parse(settings.value(kMode).toString().toStdString())) model.setWorkingMode(*mode);
    bool okX = false, okY = false, okPhi = false;
    const Pose last{settings.value(kX).toDouble(&okX), settings.value(kY).toDouble(&okY),
                    degToRad(settings.value(kPhi).toDouble(&okPhi))};
    if (okX && okY && okPhi) model.setPose(last);
    // A tool the robot no longer has stays P.
    const std::string tool = settings.value(kTool, QStringLiteral("P")).toString().toStdString();
    if (model.robot().tool(tool)) static_cast<void>(model.setTool(tool));
}

void placeLike(QWidget& window, const QWidget& previous) {
    const Qt::WindowStates state = previous.windowState();
    // The normal geometry, so that un-maximising the new window gives the old one's place.
    const QRect normal = state & (Qt::WindowMaximized | Qt::WindowFullScreen) ? previous.normalGeometry()
                                                                             : previous.geometry();
    window.setGeometry(normal);
    window.setWindowState(state);
    keepOnScreen(window);
}

void keepOnScreen(QWidget& window) {
    if (window.windowState() & (Qt::WindowMaximized | Qt::WindowFullScreen)) return;
    const QRect client = window.geometry();
    QScreen* screen = QGuiApplication::screenAt(client.center());
    if (!screen) screen = QGuiApplication::primaryScreen();
    if (!screen) return;
    const QRect area = screen->availableGeometry();
    // Before the window is shown the frame is unknown: allow a title bar's worth above.
    const QRect frame = window.frameGeometry();
    const QMargins margins = frame == client && !window.isVisible() ? QMargins(0, 32, 0, 0)
                                                                     : QMargins(client.left() - frame.left(),
                                                                                client.top() - frame.top(),
                                                                                frame.right() - client.right(),
                                                                                frame.bottom() - client.bottom());
    const QRect room = area.marginsRemoved(margins);
    if (room.width() <= 0 || room.height() <= 0) return;
    QRect fitted(client.topLeft(), client.size().boundedTo(room.size()));
    fitted.moveLeft(std::clamp(fitted.left(), room.left(), room.right() - fitted.width() + 1));
    fitted.moveTop(std::clamp(fitted.top(), room.top(), room.bottom() - fitted.height() + 1));
    if (fitted != client) window.setGeometry(fitted);
}

}  // namespace rrr::studio

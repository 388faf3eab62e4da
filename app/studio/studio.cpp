#include "studio.h"

#include "session_settings.h"

#include "drive/path_limits.h"

#include <QApplication>

namespace rrr::studio {

Studio::Studio(RobotModel* model, Options options)
    : m_model(model),
      m_installLanguage(std::move(options.installLanguage)),
      m_log(options.machineLog),
      m_session(nullptr, options.persistSession),
      m_controller(&m_session, std::move(options.memory)),
      // Esc and one action that stop the machine from every window, dock, dialog, menu and
      // editor of the studio, whichever window is built in whichever language.
      m_estop(&m_controller),
      m_path(model),
      m_player(&m_path),
      m_ink(&m_path, &m_player),
      m_run(&m_controller),
      m_runInk(&m_run, &m_path, &m_ink),
      m_history(model, &m_path) {
    // Paused at an M0, a run is still under way: Esc stops it from any window or dialog too.
    m_estop.watchRun(&m_run);
    m_log.attach(&m_controller);
    // The model shows where the machine reports its cranks.
    const auto report = [this] { m_model->setMachineCranks(m_session.reportedCranks()); };
    QObject::connect(&m_session, &control::MachineSession::positionChanged, m_model, report);
    QObject::connect(&m_session, &control::MachineSession::stateChanged, m_model, report);
    QObject::connect(&m_session, &control::MachineSession::machineChanged, m_model, report);
    // The path's crank limits are the motor settings'.
    const auto motorLimits = [this] {
        m_path.setRateLimits(drive::rateLimitsOf(m_session.motors()));
        m_path.setCrankLimits(drive::crankLimitsOf(m_session.motors()));
    };
    motorLimits();
    QObject::connect(&m_session, &control::MachineSession::motorsChanged, &m_path, motorLimits);
    // The history ends a gesture on every click, focus change and Return, and records nothing
    // while a path plays.
    qApp->installEventFilter(&m_history);
    QObject::connect(&m_player, &PathPlayer::phaseChanged, &m_history,
                     [this](PathPlayer::Phase phase) { m_history.setRecording(phase != PathPlayer::Phase::Playing); });
}

Studio::~Studio() {
    for (const QPointer<MainWindow>& w : m_retired) delete w.data();
    delete m_window.data();
    qApp->removeEventFilter(&m_history);
}

WindowDocuments Studio::documents() {
    return {.path = &m_path, .player = &m_player, .ink = &m_ink, .history = &m_history, .poses = &m_poses, .camera = &m_camera};
}

WindowMachine Studio::machine() {
    return {.controller = &m_controller, .log = &m_log, .emergencyStop = &m_estop, .run = &m_run};
}

MainWindow* Studio::openWindow(const QString& language) {
    const QPointer<MainWindow> previous = m_window;
    if (previous) {
        previous->deleteLater();
        m_retired.push_back(previous);
    }
    if (m_installLanguage) m_installLanguage(language);
    m_estop.retranslate();
    m_window = new MainWindow(m_model, language, documents(), machine());
    m_window->setAttribute(Qt::WA_DeleteOnClose);
    m_window->restoreLayout();
    // In the old window's place, not the saved frame's (a window manager would put it a title
    // bar lower at each switch).
    if (previous) placeLike(*m_window, *previous);
    QObject::connect(m_window, &MainWindow::languageRequested, m_window, [this](const QString& l) { openWindow(l)->show(); });
    return m_window;
}

}  // namespace rrr::studio

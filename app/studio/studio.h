#pragma once
//! The studio's composition root: the documents beside the robot model (path and timeline,
//! the ink, named poses, undo history), the machine (session, controller, log, the path runs
//! and the ink they draw) with its E-stop, the camera feed, and the main window over them,
//! wired once. main() makes one for the window;
//! the window tests make one too, so that they run the program's own wiring.

#include "main_window.h"

#include "camera_feed.h"
#include "document_history.h"
#include "emergency_stop.h"
#include "ink_model.h"
#include "named_poses.h"
#include "path_model.h"
#include "path_player.h"
#include "paused_run.h"
#include "robot_model.h"
#include "run_ink.h"

#include "control/machine_log.h"
#include "control/machine_controller.h"
#include "control/machine_memory.h"
#include "control/machine_session.h"

#include <QPointer>
#include <QString>

#include <functional>
#include <optional>
#include <vector>

namespace rrr::studio {

class Studio {
public:
    struct Options {
        //! Where the machine log is kept (MachineLog::defaultPath() for the program).
        QString machineLog = control::MachineLog::defaultPath();
        //! Whether the machine session keeps its backend and settings between runs.
        bool persistSession = true;
        //! What the controller remembers of each port; none: nothing kept (tests).
        std::optional<control::MachineMemoryStore> memory = control::MachineMemoryStore{};
        //! Installs a language's translations before a window is built in it; none: nothing.
        std::function<void(const QString&)> installLanguage;
    };

    //! Over a model that the caller owns and that outlives the studio.
    Studio(RobotModel* model, Options options);
    ~Studio();
    Studio(const Studio&) = delete;
    Studio& operator=(const Studio&) = delete;

    //! A new main window in `language`, not shown yet, in the place of the one before (which
    //! is deleted later: it may be the one asking); a language asked for in the window opens
    //! and shows another through the same call.
    MainWindow* openWindow(const QString& language);
    MainWindow* window() const { return m_window; }
    //! The documents and the machine as a window takes them (openWindow()'s), for a window of
    //! one's own (a test leaving a part out).
    WindowDocuments documents();
    WindowMachine machine();

    RobotModel& model() const { return *m_model; }
    control::MachineLog& machineLog() { return m_log; }
    control::MachineSession& session() { return m_session; }
    control::MachineController& controller() { return m_controller; }
    EmergencyStop& emergencyStop() { return m_estop; }
    PathModel& path() { return m_path; }
    PathPlayer& player() { return m_player; }
    InkModel& ink() { return m_ink; }
    PausedRun& run() { return m_run; }
    NamedPoseList& poses() { return m_poses; }
    CameraFeed& camera() { return m_camera; }
    DocumentHistory& history() { return m_history; }

private:
    RobotModel* m_model;
    std::function<void(const QString&)> m_installLanguage;
    // The machine log first, so that it hears the machine's last words when the session goes.
    control::MachineLog m_log;
    control::MachineSession m_session;
    control::MachineController m_controller;
    EmergencyStop m_estop;
    PathModel m_path;
    PathPlayer m_player;
    InkModel m_ink;
    PausedRun m_run;
    RunInk m_runInk;
    NamedPoseList m_poses;
    CameraFeed m_camera;
    DocumentHistory m_history;
    QPointer<MainWindow> m_window;
    std::vector<QPointer<MainWindow>> m_retired;  //!< windows replaced, to be deleted
};

}  // namespace rrr::studio

#pragma once
//! The machine link shared by `rrr machine`, `rrr jog` and `rrr run`: the backend named on
//! the command line (--port, --parport or --simulated), a MachineController over it with
//! the per-port memory, and waits that always have a deadline.

#include "args.h"

#include "control/machine_log.h"
#include "control/machine_controller.h"
#include "control/machine_session.h"

#include <QStringList>

#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <utility>

namespace rrr::cli {

//! How messages on stderr start ("rrr jog").
extern std::string g_prefix;

//! A QCoreApplication with the studio's settings names, made once.
void ensureApplication();
//! Runs the event loop until `done()` holds or `timeout_ms` passes; returns done().
bool runUntil(const std::function<bool()>& done, int timeout_ms);

//! The machine the command talks to, the controller over it and the machine log.
struct Link {
    Link();
    // First made, last gone: the log hears the machine's last words.
    control::MachineLog log{control::MachineLog::defaultPath()};
    control::MachineSession session{nullptr, true};
    // Commanded positions, the E-stop latch and the zero state, kept per port between runs.
    control::MachineController controller{&session, control::MachineMemoryStore{}};
    QStringList errors;
    std::string backend;
    std::string where;
};

//! Builds the backend named on the command line (exactly one of --port, --parport,
//! --simulated; --baud and --keep-dtr with --port).
void chooseBackend(const Args& a, Link& link);
//! Connects and waits for the first report; false (message printed) when it fails.
bool connectMachine(Link& link);
nlohmann::json motorsJson(const control::MachineSession& session, const drive::Steps& steps);
nlohmann::json degreesJson(const drive::CrankDegrees& d);
//! State, positions and commanded angles, as text or JSON (`extra` merged in).
void printPositions(const Link& link, bool asJson, nlohmann::json extra);
//! Prints `reason` (and the JSON answer) and returns `code`.
int refuse(bool asJson, const std::string& reason, int code, const char* outcome = nullptr);
//! Exit status and name of a motion outcome.
std::pair<int, const char*> exitOf(drive::MotionEnd end);
//! Gives the controller a moment to write what it still has before the port closes.
void settle();

}  // namespace rrr::cli

// The machine link shared by `rrr machine`, `rrr jog` and `rrr run`: the backend named on
// the command line, a controller over it, and deadline waits on a private event loop.
#include "machine_link.h"

#include "drive/parport.h"

#include <QCoreApplication>
#include <QEventLoop>
#include <QTimer>

#include <cstdio>
#include <iostream>

namespace rrr::cli {

std::string g_prefix = "rrr";

using nlohmann::json;
using drive::Machine;
using drive::MachineState;
using drive::Steps;

void ensureApplication() {
    if (QCoreApplication::instance()) return;
    static int argc = 1;
    static char name[] = "rrr";
    static char* argv[] = {name, nullptr};
    static QCoreApplication app(argc, argv);
    // The studio's settings: the motor settings saved there apply here too.
    QCoreApplication::setOrganizationName(QStringLiteral("RRR Studio"));
    QCoreApplication::setApplicationName(QStringLiteral("rrr-studio"));
}

//! Runs the event loop until `done()` holds or `timeout_ms` passes; returns done().
bool runUntil(const std::function<bool()>& done, int timeout_ms) {
    if (done()) return true;
    QEventLoop loop;
    QTimer check;
    QTimer deadline;
    deadline.setSingleShot(true);
    QObject::connect(&check, &QTimer::timeout, &loop, [&] {
        if (done()) loop.quit();
    });
    QObject::connect(&deadline, &QTimer::timeout, &loop, &QEventLoop::quit);
    check.start(2);
    deadline.start(timeout_ms);
    loop.exec();
    return done();
}



Link::Link() {
    log.attach(&controller);
    // Said once; the command goes on without its log.
    QObject::connect(&log, &control::MachineLog::writeFailed,
                     [](const QString& why) { std::cerr << g_prefix << ": warning: " << why.toStdString() << "\n"; });
}

//! Builds the backend named on the command line (exactly one of --port, --parport,
//! --simulated).
void chooseBackend(const Args& a, Link& link) {
    const int given = int(a.has("port")) + int(a.has("parport")) + int(a.has("simulated"));
    if (given != 1) throw UsageError("give exactly one of --port PATH, --parport DEV or --simulated");
    if (a.has("baud") && !a.has("port")) throw UsageError("--baud applies only to --port");
    if (a.has("keep-dtr") && !a.has("port")) throw UsageError("--keep-dtr applies only to --port");
    if (a.has("pen-settle") && !a.has("port")) throw UsageError("--pen-settle applies only to --port (the parallel port has its own)");
    if (a.has("port")) {
        drive::GrblOptions options = link.session.grblOptions();
        if (a.has("pen-settle")) {
            const double s = a.number("pen-settle");
            if (!(s >= 0.0 && s <= drive::kMaxPenSettle_s))
                throw UsageError("--pen-settle: expected 0 to 5 s, got " + cli::quoted(a.required("pen-settle")));
            options.penSettle_s = s;
        }
        if (a.has("baud")) {
            const long baud = a.integer("baud");
            if (baud < 300 || baud > 4000000) throw UsageError("--baud: expected 300..4000000, got " + std::to_string(baud));
            options.baud = static_cast<qint32>(baud);
        }
        options.keepDtr = a.has("keep-dtr");
        link.where = a.required("port");
        if (link.where.empty()) throw UsageError("--port: empty path");
        link.backend = "grbl";
        link.session.useGrbl(QString::fromStdString(link.where), options);
    } else if (a.has("parport")) {
        // Pins and timing as set up in the studio; the device from the command line.
        drive::ParportConfig config = link.session.parportConfig();
        config.device = a.required("parport");
        if (config.device.empty()) throw UsageError("--parport: empty device path");
        link.where = config.device;
        link.backend = "parport";
        link.session.useParport(config);
    } else {
        link.backend = "simulated";
        link.session.useSimulated();
    }
    QObject::connect(&link.session, &control::MachineSession::error, [&link](const QString& e) {
        link.errors << e;
        std::cerr << g_prefix << ": " << e.toStdString() << "\n";
    });
    QObject::connect(&link.controller, &control::MachineController::notice, [](const drive::Notice& notice) {
        std::cerr << g_prefix << ": " << notice.text.toStdString() << "\n";
    });
}

//! Connects and waits for the first report; false (message printed) when it fails.
bool connectMachine(Link& link) {
    Machine* m = link.session.machine();
    if (!m->isConnected()) m->connectMachine();
    // Banner wait, one soft reset, and the answer timeout, with a margin.
    const bool up = runUntil([&] { return m->isConnected() || (m->state() == MachineState::Disconnected && !link.errors.isEmpty()); },
                             8000);
    if (up && m->isConnected()) return true;
    if (link.errors.isEmpty()) std::cerr << g_prefix << ": no answer from the machine within 8 s\n";
    return false;
}

json motorsJson(const control::MachineSession& session, const Steps& steps) {
    json out = json::array();
    for (int i = 0; i < 3; ++i)
        out.push_back({{"motor", i + 1}, {"degrees", session.motors()[i].toDegrees(steps[i])}, {"steps", steps[i]}});
    return out;
}

json degreesJson(const drive::CrankDegrees& d) { return json::array({d[0], d[1], d[2]}); }

void printPositions(const Link& link, bool asJson, json extra) {
    const Machine* m = link.session.machine();
    const control::MachineController& c = link.controller;
    if (asJson) {
        json out = std::move(extra);
        out["backend"] = link.backend;
        if (!link.where.empty()) out["port"] = link.where;
        out["state"] = drive::stateName(m->state()).toStdString();
        out["motors"] = motorsJson(link.session, m->position());
        out["commanded_deg"] = degreesJson(c.commanded());
        out["zeroed"] = c.zeroed();
        out["estop"] = c.estopLatched();
        std::cout << out.dump(2) << "\n";
        return;
    }
    std::cout << "state: " << drive::stateName(m->state()).toStdString() << (c.estopLatched() ? "  E-STOP latched" : "")
              << (c.zeroed() ? "" : "  not zeroed") << "\n";
    for (int i = 0; i < 3; ++i) {
        char line[160];
        std::snprintf(line, sizeof line, "M%d: %10.3f deg  %8lld steps  (commanded %.4f deg)\n", i + 1,
                      link.session.motors()[i].toDegrees(m->position()[i]), static_cast<long long>(m->position()[i]),
                      c.commanded()[i]);
        std::cout << line;
    }
}

int refuse(bool asJson, const std::string& reason, int code, const char* outcome) {
    std::cerr << g_prefix << ": " << reason << "\n";
    if (asJson) {
        json out{{"ok", false}, {"reason", reason}};
        if (outcome) out["outcome"] = outcome;
        std::cout << out.dump(2) << "\n";
    }
    return code;
}

//! Exit status and name of a motion outcome.
std::pair<int, const char*> exitOf(drive::MotionEnd end) {
    switch (end) {
    case drive::MotionEnd::Done: return {kOk, "done"};
    case drive::MotionEnd::Cancelled: return {kNoSolution, "cancelled"};
    case drive::MotionEnd::Stopped: return {kNoSolution, "stopped"};
    case drive::MotionEnd::Aborted: return {kNoSolution, "aborted"};
    case drive::MotionEnd::Lost: return {kMachineLost, "lost"};
    }
    return {kInternal, "unknown"};
}

//! Gives the controller a moment to write what it still has (a reset, the last bytes)
//! before the port closes.
void settle() { runUntil([] { return false; }, 50); }

}  // namespace rrr::cli

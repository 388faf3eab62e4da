// rrr machine | jog: the drive module at the command line, with its own event loop.
// Never hangs: every wait has a deadline, and a lost machine ends the command (exit 4).
#include "args.h"
#include "commands.h"

#include "machine_link.h"

#include "io/robot_file.h"
#include "kinematics/inverse.h"

#include <QCoreApplication>
#include <QEventLoop>
#include <QTimer>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>

namespace rrr::cli {

namespace {

using nlohmann::json;
using drive::Machine;
using drive::MachineState;
using drive::Steps;

// Crank speeds a jog may ask for [deg/s]: slower would take hours, faster than any motor.
constexpr double kMinSpeed = 0.1;
constexpr double kMaxSpeed = 10000.0;


//! "θ1,θ3,θ5" or "home".
drive::CrankDegrees zeroAngles(const Args& a) {
    const std::string text = a.required("set-zero");
    if (text == "home") return control::MachineController::homeCranks();
    const auto v = parseNumbers(text, 3, "--set-zero");
    for (std::size_t i = 0; i < 3; ++i)
        checkMagnitude(v[i], kMaxAngleDeg, "--set-zero (value " + std::to_string(i + 1) + ")", "1e6 degrees");
    return {v[0] + 0.0, v[1] + 0.0, v[2] + 0.0};
}

}  // namespace

int runMachine(const ArgList& args) {
    g_prefix = "rrr machine";
    const Args a(args, {"port", "baud", "parport", "set-zero"},
                 {"status", "configure", "json", "simulated", "estop", "clear-estop", "unlock", "keep-dtr", "reset"});
    const bool anyAction = a.has("status") || a.has("configure") || a.has("estop") || a.has("clear-estop") ||
                           a.has("unlock") || a.has("set-zero") || a.has("reset");
    if (!anyAction)
        throw UsageError("give at least one of --status, --configure, --estop, --clear-estop, --unlock, --set-zero, --reset");
    if (a.has("estop") && (a.has("clear-estop") || a.has("set-zero") || a.has("configure") || a.has("unlock") || a.has("reset")))
        throw UsageError("--estop goes alone (with --status at most): clear it with --clear-estop in a later call");
    if (a.has("reset") && !a.has("simulated"))
        throw UsageError("--reset applies only to --simulated (real motors stand where they are: use --set-zero)");
    std::optional<drive::CrankDegrees> zero;
    if (a.has("set-zero")) zero = zeroAngles(a);
    ensureApplication();
    Link link;
    chooseBackend(a, link);
    const bool asJson = a.has("json");
    Machine* m = link.session.machine();
    control::MachineController& c = link.controller;
    json extra = json::object();

    if (a.has("estop")) {
        // Stop first, talk later: the stop sequence goes out as soon as the port is open.
        bool finished = false;
        bool confirmed = false;
        QString detail;
        QObject::connect(&c, &control::MachineController::emergencyStopFinished, [&](const drive::RequestOutcome& outcome) {
            finished = true;
            confirmed = outcome.confirmed();
            detail = outcome.detail;
        });
        m->connectMachine();
        if (m->state() == MachineState::Disconnected) return refuse(asJson, "machine not available: the stop could not be sent", kMachineLost);
        c.emergencyStop();
        runUntil([&] { return finished || m->state() == MachineState::Disconnected; }, 8000);
        if (!finished || !confirmed)
            return refuse(asJson, "E-stop sent but not confirmed: " + (detail.isEmpty() ? std::string("no answer") : detail.toStdString()),
                          kMachineLost);
        if (!connectMachine(link)) return refuse(asJson, "E-stop confirmed, but the machine did not report afterwards", kMachineLost);
        extra["estop_confirmed"] = true;
        if (!asJson) std::cout << "E-stop: " << detail.toStdString() << "; latched until rrr machine --clear-estop\n";
        printPositions(link, asJson, extra);
        settle();
        m->disconnectMachine();
        return kOk;
    }

    if (!connectMachine(link)) return refuse(asJson, "machine not available", kMachineLost);
    if (a.has("reset")) {
        // Before the other actions: they act on the fresh machine.
        if (auto why = c.startAfresh()) return refuse(asJson, "reset refused: " + why->text.toStdString(), kNoSolution);
        extra["reset"] = true;
        if (!asJson) std::cout << "simulated machine started afresh: at the home cranks, zeroed, E-stop clear\n";
    }
    if (a.has("clear-estop")) {
        c.clearEstop();
        extra["estop_cleared"] = true;
        if (!asJson) std::cout << "E-stop cleared\n";
    }
    if (a.has("unlock")) {
        c.unlock();
        if (!runUntil([&] { return m->state() != MachineState::Alarm || !m->isConnected(); }, 3000) || !m->isConnected())
            return refuse(asJson, m->isConnected() ? "the controller stayed in alarm after unlock" : "machine lost while unlocking",
                          m->isConnected() ? kNoSolution : kMachineLost);
        extra["unlocked"] = true;
    }
    if (zero) {
        bool finished = false;
        bool ok = false;
        QString reason;
        QObject::connect(&c, &control::MachineController::zeroFinished, [&](const drive::RequestOutcome& outcome) {
            finished = true;
            ok = outcome.confirmed();
            reason = outcome.detail;
        });
        if (auto why = c.setZero(*zero)) return refuse(asJson, "set zero refused: " + why->text.toStdString(), kNoSolution);
        if (!runUntil([&] { return finished || !m->isConnected(); }, 5000) || !m->isConnected())
            return refuse(asJson, m->isConnected() ? "set zero not confirmed within 5 s" : "machine lost while setting zero", kMachineLost);
        if (!ok) return refuse(asJson, "set zero failed: " + reason.toStdString(), kNoSolution);
        extra["zero_set"] = degreesJson(*zero);
        if (!asJson) std::cout << "zero set: the machine now reads the given crank angles\n";
    }
    if (a.has("configure")) {
        bool done = false;
        bool ok = false;
        QString reason;
        QObject::connect(m, &Machine::configured, [&](const drive::RequestOutcome& outcome) {
            done = true;
            ok = outcome.confirmed();
            reason = outcome.detail;
        });
        m->configure();
        if (!runUntil([&] { return done || !m->isConnected(); }, 15000) || !m->isConnected())
            return refuse(asJson, "machine lost while configuring", kMachineLost);
        if (!ok) return refuse(asJson, "configuration refused: " + reason.toStdString(), kNoSolution);
        extra["configured"] = true;
        if (!asJson) std::cout << "configured: $100..$132 written from the motor settings\n";
    }
    printPositions(link, asJson, extra);
    settle();
    m->disconnectMachine();
    return kOk;
}

int runJog(const ArgList& args) {
    g_prefix = "rrr jog";
    const Args a(args, {"port", "baud", "parport", "move", "pose", "mode", "speed", "robot"},
                 {"relative", "json", "simulated", "keep-dtr"});
    const bool asJson = a.has("json");
    if (a.has("move") == a.has("pose")) throw UsageError("give exactly one of --move T1,T3,T5 or --pose X,Y,PHI");
    if (a.has("relative") && !a.has("move")) throw UsageError("--relative applies only to --move");
    if ((a.has("mode") || a.has("robot")) && !a.has("pose")) throw UsageError("--mode and --robot apply only to --pose");
    std::optional<double> speed;
    if (a.has("speed")) {
        speed = a.number("speed");
        if (!(*speed >= kMinSpeed && *speed <= kMaxSpeed))
            throw UsageError("--speed: expected a crank speed from 0.1 to 10000 deg/s, got " + quoted(a.required("speed")));
    }
    std::vector<double> move;
    std::optional<Pose> targetPose;
    std::optional<Robot> robot;
    WorkingMode mode;
    std::string degradedNote;
    if (a.has("move")) {
        move = a.bounded("move", 3, kMaxAngleDeg, "1e6 degrees");
    } else {
        const Pose pose = a.pose();
        mode = parseMode(a.optional("mode").value_or("+++"));
        robot = resolveRobot(a.optional("robot").value_or("thesis"));
        const IkModeResult ik = solveInverse(*robot, pose, mode);
        if (ik.status == Status::InvalidInput) throw UsageError("--pose: not a valid pose");
        if (ik.status == Status::Unreachable) {
            std::string why = "pose unreachable:";
            for (const ChainFailure& f : ik.unreachable)
                why += " chain " + std::to_string(f.chain + 1) + (f.excess > 0 ? " too far" : " too close") + " by " +
                       std::to_string(std::abs(f.excess)) + " " + printable(robot->units()) + ";";
            why.pop_back();
            return refuse(asJson, why, kNoSolution);
        }
        if (ik.status == Status::Degraded) degradedNote = "near a singularity";
        targetPose = pose;
    }

    ensureApplication();
    Link link;
    chooseBackend(a, link);
    if (!degradedNote.empty()) std::cerr << g_prefix << ": warning: the target pose is " << degradedNote << "\n";
    if (!connectMachine(link)) return refuse(asJson, "machine not available", kMachineLost);
    Machine* m = link.session.machine();
    control::MachineController& c = link.controller;
    const drive::MotorSet& motors = link.session.motors();
    double maxSpeed = motors[0].maxSpeed_deg_s;
    for (const auto& mo : motors) maxSpeed = std::min(maxSpeed, mo.maxSpeed_deg_s);
    const double speed_deg_s = speed.value_or(maxSpeed);

    std::optional<drive::MotionOutcome> outcome;
    QObject::connect(&c, &control::MachineController::motionFinished, [&](const drive::MotionOutcome& o) { outcome = o; });
    drive::CrankDegrees target{};
    drive::Refused refused;
    if (targetPose) {
        // The machine moves its cranks: the move is checked along the crank path it takes,
        // from the present configuration in the asked working mode.
        const std::optional<Configuration> present = c.presentConfiguration(*robot, *targetPose, mode);
        if (!present) {
            settle();
            m->disconnectMachine();
            return refuse(asJson, "refused: the machine's cranks do not assemble the robot in working mode " + mode.toString() +
                                      " (set zero first)", kNoSolution, "refused");
        }
        refused = c.movePlatform(*robot, present->pose, *targetPose, speed_deg_s);
        target = c.commanded();
    } else if (a.has("relative")) {
        const drive::CrankDegrees delta{move[0] + 0.0, move[1] + 0.0, move[2] + 0.0};
        for (int i = 0; i < 3; ++i) target[i] = c.commanded()[i] + delta[i];
        refused = c.moveBy(delta, speed_deg_s);
    } else {
        target = {move[0] + 0.0, move[1] + 0.0, move[2] + 0.0};
        refused = c.moveTo(target, speed_deg_s);
    }
    if (refused) {
        settle();
        m->disconnectMachine();
        return refuse(asJson, "refused: " + refused->text.toStdString(), kNoSolution, "refused");
    }
    // The machine supervises the move (its own deadline and stall checks); this bound only
    // keeps the command from waiting for ever if that failed.
    const Steps targetSteps = drive::stepsFor(motors, target);
    const int bound_ms = drive::Machine::deadlineFor(m->position(), targetSteps, speed_deg_s, motors) + 10000;
    if (!runUntil([&] { return outcome.has_value(); }, bound_ms)) {
        c.emergencyStop();
        settle();
        m->disconnectMachine();
        return refuse(asJson, "the machine did not finish the move within " + std::to_string(bound_ms / 1000) + " s", kMachineLost,
                      "lost");
    }
    const auto [code, name] = exitOf(outcome->end);
    if (code != kOk) {
        std::string why = outcome->detail.toStdString();
        // The driver's own wording already says "Machine lost: …"; say it once.
        const std::string lostPrefix = "Machine lost: ";
        if (why.rfind(lostPrefix, 0) == 0) why.erase(0, lostPrefix.size());
        settle();
        m->disconnectMachine();
        return refuse(asJson, std::string("move ") + name + ": " + (why.empty() ? std::string("no reason given") : why), code, name);
    }
    json extra = {{"ok", true}, {"outcome", name}};
    json t = json::array();
    for (int i = 0; i < 3; ++i) t.push_back(targetSteps[i]);
    extra["target_steps"] = t;
    printPositions(link, asJson, extra);
    settle();
    m->disconnectMachine();
    return kOk;
}

}  // namespace rrr::cli

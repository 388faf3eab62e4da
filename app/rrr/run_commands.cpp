// rrr run: a path file timed within the machine's motor limits, checked, and run on the
// machine through the MachineController (the same rules as rrr jog).
#include "args.h"
#include "commands.h"
#include "machine_link.h"
#include "path_timing.h"

#include "drive/path_limits.h"

#include "io/robot_file.h"

#include <QElapsedTimer>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>

namespace rrr::cli {

namespace {

using nlohmann::json;
using drive::Machine;
using drive::MachineState;

// Progress lines on stderr: at most one per this many seconds, or per tenth of the run.
constexpr double kProgressEvery_s = 2.0;

std::string progressText(const control::RunProgress& p) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%3.0f %% (%.1f s of %.1f s, path segment %d%s%s)", 100.0 * p.fraction, p.t_s, p.duration_s,
                  p.pathSegment + 1, p.sourceLine > 0 ? ", line " : "", p.sourceLine > 0 ? std::to_string(p.sourceLine).c_str() : "");
    return buf;
}

}  // namespace

int runRun(const ArgList& args) {
    g_prefix = "rrr run";
    const Args a(args, {"port", "baud", "parport", "file", "robot", "tool", "mode", "timing", "feed", "rate", "start-phi", "pen", "speed-scale", "segment-ms", "pen-settle",
                         "place", "scale", "margin", "rotation", "order", "tolerance", "layers"},
                 {"json", "simulated", "keep-dtr", "fit"});
    const bool asJson = a.has("json");
    const Robot robot = robotOption(a);
    PathRequest request = pathRequest(a);
    double scale = 1.0;
    if (a.has("speed-scale")) {
        scale = a.number("speed-scale");
        if (!(scale >= 0.01 && scale <= 1.0)) throw UsageError("--speed-scale: expected 0.01 to 1 (of the motors' limits), got " + cli::quoted(a.required("speed-scale")));
    }
    double segment_ms = drive::kRunSegment_s * 1000.0;
    if (a.has("segment-ms")) {
        segment_ms = a.number("segment-ms");
        if (!(segment_ms >= 5.0 && segment_ms <= 1000.0)) throw UsageError("--segment-ms: expected 5 to 1000 ms, got " + cli::quoted(a.required("segment-ms")));
    }

    ensureApplication();
    Link link;
    chooseBackend(a, link);
    if (!connectMachine(link)) return refuse(asJson, "machine not available", kMachineLost);
    Machine* m = link.session.machine();
    control::MachineController& c = link.controller;
    auto leave = [&](const std::string& why, int code, const char* outcome, json extra = json::object()) {
        settle();
        m->disconnectMachine();
        if (asJson) {
            extra["ok"] = false;
            extra["reason"] = why;
            extra["outcome"] = outcome;
            std::cerr << g_prefix << ": " << why << "\n";
            std::cout << extra.dump(2) << "\n";
            return code;
        }
        return refuse(false, why, code, outcome);
    };
    // The limits are the machine's: its motors' speeds and accelerations (scaled: a uniform
    // slow-down) and its soft limits, with the cranks on the turns the machine stands on.
    const drive::MotorSet& motors = link.session.motors();
    const CrankRateLimits rates = drive::rateLimitsOf(motors, scale);
    for (int i = 0; i < 3; ++i) {
        request.speed_deg_s[i] = radToDeg(rates.speed[i]);
        request.accel_deg_s2[i] = radToDeg(rates.accel[i]);
    }
    request.crankLimits = drive::crankLimitsOf(motors);
    Cranks present;
    for (int i = 0; i < 3; ++i) present.theta[i] = degToRad(c.commanded()[i]);
    request.startCranks = present;
    TimedPath timed;
    try {
        timed = timePath(robot, request);
    } catch (...) {
        settle();
        m->disconnectMachine();
        throw;
    }
    printWarnings(timed.loaded, "run");
    if (!timed.placed) return leave("the drawing fits nowhere: " + fitText(*timed.layout.fit, request.crankLimits), kNoSolution, "refused");
    const Path& path = timed.path();
    json out = {{"robot", robot.name()}, {"file", request.file}, {"format", timed.loaded.format}, {"mode", path.mode().toString()},
                {"backend", link.backend}, {"segments", path.segments().size()}, {"speed_scale", scale}};
    out["warnings"] = warningsJson(timed.loaded);
    out["placement"] = placementJson(timed.layout.placement);
    if (!link.where.empty()) out["port"] = link.where;
    if (!timed.check.ok) {
        out["failure"] = failureJson(timed.check);
        return leave("the path fails its check " + whereText(timed.check.first) + ": " + reasonText(timed.check.first), kNoSolution,
                     "refused", out);
    }
    const auto& samples = timed.sampling.samples;
    out["duration"] = timed.timing.duration;
    out["samples"] = samples.size();

    std::optional<drive::MotionOutcome> outcome;
    control::RunProgress at;
    QObject::connect(&c, &control::MachineController::runFinished, [&](const drive::MotionOutcome& o, const control::RunProgress& p) {
        outcome = o;
        at = p;
    });
    QElapsedTimer lastPrint;
    double lastFraction = -1.0;
    bool approaching = false;
    QObject::connect(&c, &control::MachineController::runProgress, [&](const control::RunProgress& p) {
        if (p.phase == control::RunProgress::Phase::Approach) {
            if (!approaching) std::cerr << g_prefix << ": moving to the path's start\n";
            approaching = true;
            return;
        }
        if (lastPrint.isValid() && lastPrint.elapsed() < kProgressEvery_s * 1000.0 && p.fraction < lastFraction + 0.1) return;
        lastPrint.start();
        lastFraction = p.fraction;
        std::cerr << g_prefix << ": " << progressText(p) << "\n";
    });
    control::RunOptions options;
    options.segment_s = segment_ms / 1000.0;
    if (auto why = c.runPath(robot, path, samples, options)) return leave("refused: " + why->text.toStdString(), kNoSolution, "refused", out);

    // The machine supervises the run (its deadline, stalls, the link's watchdog); this
    // bound only keeps the command from waiting for ever if that failed.
    const int bound_ms = static_cast<int>(std::min(24.0 * 3600.0, timed.timing.duration * 2.0 + 120.0) * 1000.0);
    if (!runUntil([&] { return outcome.has_value(); }, bound_ms)) {
        c.emergencyStop();
        return leave("the run did not end within " + std::to_string(bound_ms / 1000) + " s: E-stop sent", kMachineLost, "lost", out);
    }
    out["run_segments"] = at.segments;
    out["reached_segment"] = at.segment;
    out["path_segment"] = at.pathSegment + 1;
    out["line"] = at.sourceLine > 0 ? json(at.sourceLine) : json(nullptr);
    const auto [code, name] = exitOf(outcome->end);
    if (code != kOk) {
        const std::string why = outcome->detail.toStdString();
        return leave(std::string("run ") + name + ": " + (why.empty() ? std::string("no reason given") : why), code, name, out);
    }
    out["ok"] = true;
    out["outcome"] = name;
    json t = json::array();
    for (std::int64_t s : c.commandedSteps()) t.push_back(s);
    out["target_steps"] = t;
    if (!asJson) std::cout << "run done: " << request.file << ", " << samples.size() << " samples, " << timed.timing.duration << " s\n";
    printPositions(link, asJson, out);
    settle();
    m->disconnectMachine();
    return kOk;
}

}  // namespace rrr::cli

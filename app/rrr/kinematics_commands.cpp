// rrr ik | fk | vel | acc | workspace: the solver core at the command line.
#include "args.h"
#include "commands.h"

#include "io/robot_file.h"
#include "kinematics/forward.h"
#include "kinematics/inverse.h"
#include "kinematics/thesis_acceleration.h"
#include "kinematics/thesis_velocity.h"
#include "kinematics/velocity.h"
#include "kinematics/workspace.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <optional>

namespace rrr::cli {

namespace {

using nlohmann::json;

const std::vector<std::string> kCommon = {"robot", "tool"};
const std::vector<std::string> kFlags = {"json"};

std::vector<std::string> with(std::vector<std::string> extra) {
    extra.insert(extra.end(), kCommon.begin(), kCommon.end());
    return extra;
}

// Rates and accelerations beyond this would overflow the derivatives near a singularity and
// print as numbers nobody can read; no mechanism turns at 10⁹ degrees per second.
std::vector<double> ratesFrom(const Args& a, const std::string& key) { return a.bounded(key, 3, 1e9, "1e9"); }

Robot robotFrom(const Args& a) { return robotOption(a); }

Cranks cranksFrom(const Args& a) {
    const auto v = a.bounded("cranks", 3, kMaxAngleDeg, "1e6 degrees");
    return {{degToRad(v[0]), degToRad(v[1]), degToRad(v[2])}};
}

std::array<double, 3> degreesToRadians(const std::vector<double>& v) {
    return {degToRad(v[0]), degToRad(v[1]), degToRad(v[2])};
}

WorkingMode modeFrom(const Args& a) {
    return parseMode(a.required("mode"));
}

double deg360(double rad) { return wrap360(radToDeg(rad)); }

json angles3(const std::array<double, 3>& rad) { return {deg360(rad[0]), deg360(rad[1]), deg360(rad[2])}; }
json rates3(const std::array<double, 3>& rad) { return {radToDeg(rad[0]), radToDeg(rad[1]), radToDeg(rad[2])}; }

json poseJson(const Pose& p) { return {{"x", p.x}, {"y", p.y}, {"phi", deg360(p.phi)}}; }

json closeness(const SingularityMeasure& m) { return {{"type1", m.typeI}, {"type2", m.typeII}}; }

json failuresJson(const SmallVec<ChainFailure, 3>& failures) {
    json out = json::array();
    for (const ChainFailure& f : failures)
        out.push_back({{"chain", f.chain + 1},
                       {"excess", f.excess},
                       {"reason", f.excess > 0 ? "too far (beyond crank + link)" : "too close (inside |crank - link|)"}});
    return out;
}

std::string fixed(double v, int decimals = 4) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}

// Right-aligned in a column of `width`.
std::string col(double v, int width = 10, int decimals = 4) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%*.*f", width, decimals, v);
    return buf;
}

std::string sci(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1e", v);
    return buf;
}

void printHeader(const Robot& robot) {
    std::cout << "robot: " << printable(robot.name()) << " (" << printable(robot.units()) << ")\n";
}

void printFailures(const SmallVec<ChainFailure, 3>& failures) {
    for (const ChainFailure& f : failures)
        std::cout << "  chain " << f.chain + 1 << " cannot reach its platform joint: "
                  << (f.excess > 0 ? "too far by " : "too close by ") << fixed(std::abs(f.excess)) << "\n";
}

void printDifferential(const std::string& label, const JointRates& r, const std::string& unit) {
    std::cout << "  " << label << "  cranks θ1 θ3 θ5 [" << unit << "]: " << fixed(radToDeg(r.crank[0]), 6) << "  "
              << fixed(radToDeg(r.crank[1]), 6) << "  " << fixed(radToDeg(r.crank[2]), 6) << "\n"
              << "  " << std::string(label.size(), ' ') << "  links  θ2 θ4 θ6 [" << unit << "]: "
              << fixed(radToDeg(r.link[0]), 6) << "  " << fixed(radToDeg(r.link[1]), 6) << "  "
              << fixed(radToDeg(r.link[2]), 6) << "\n";
}

double maxDiff(const JointRates& a, const JointRates& b) {
    double m = 0.0;
    for (int i = 0; i < 3; ++i)
        m = std::max({m, std::abs(a.crank[i] - b.crank[i]), std::abs(a.link[i] - b.link[i])});
    return radToDeg(m);
}

double maxDiff(const Twist& a, const Twist& b) {
    return std::max({std::abs(a.vx - b.vx), std::abs(a.vy - b.vy), std::abs(radToDeg(a.omega - b.omega))});
}

// The differential solvers answer Unreachable where the configuration (reached by the
// position solver) is singular: the matrix to invert has no inverse there and the rates are
// unbounded. Said so: "singular"; which kind and how close go beside it.
std::string differentialStatus(Status st) {
    return st == Status::Unreachable ? "singular" : std::string(toString(st));
}

// A line for the table when the configuration is at or near a singularity: the rates are
// ill-conditioned there (or not finite), whatever their digits look like.
void printSingularityWarning(const SingularityMeasure& m) {
    const SingularityKind kind = classify(m);
    if (kind == SingularityKind::None) return;
    std::cout << "  warning: " << (kind == SingularityKind::TypeI ? "type-I" : "type-II")
              << " singularity, closeness type1 " << sci(m.typeI) << ", type2 " << sci(m.typeII) << " (below "
              << kSingularThreshold << "): "
              << (kind == SingularityKind::TypeI ? "a chain is stretched or folded"
                                                 : "the platform has a free motion")
              << "; rates grow without bound there\n";
}

json ratesJson(Status st, const JointRates& r, const char* crankKey, const char* linkKey) {
    json j = {{"status", differentialStatus(st)}};
    if (st == Status::Ok || st == Status::Degraded) {
        j[crankKey] = rates3(r.crank);
        j[linkKey] = rates3(r.link);
    }
    return j;
}

json twistJson(const Twist& t, const char* a, const char* b, const char* c) {
    return {{a, t.vx}, {b, t.vy}, {c, radToDeg(t.omega)}};
}

bool solved(Status s) { return s == Status::Ok || s == Status::Degraded; }

// The closed configuration for an inverse differential command, or nullopt after
// reporting why the pose cannot be reached.
std::optional<Configuration> inverseConfiguration(const Robot& robot, const Pose& pose,
                                                  const WorkingMode& mode, json& out, bool asJson) {
    const IkModeResult ik = solveInverse(robot, pose, mode);
    if (ik.status != Status::Unreachable) return Configuration{pose, ik.solution.angles};
    if (asJson) {
        out["unreachable"] = failuresJson(ik.unreachable);
        std::cout << out.dump(2) << "\n";
    } else {
        std::cout << "pose unreachable:\n";
        printFailures(ik.unreachable);
    }
    return std::nullopt;
}

}  // namespace

int runIk(const ArgList& args) {
    const Args a(args, with({"pose", "mode"}), kFlags);
    const Robot robot = robotFrom(a);
    const Pose pose = a.pose();
    const bool asJson = a.has("json");
    SmallVec<IkSolution, 8> solutions;
    SmallVec<ChainFailure, 3> failures;
    Status status;
    if (a.has("mode")) {
        const IkModeResult r = solveInverse(robot, pose, modeFrom(a));
        status = r.status;
        failures = r.unreachable;
        if (solved(r.status)) solutions.push_back(r.solution);
    } else {
        const IkResult r = solveInverse(robot, pose);
        status = r.status;
        failures = r.unreachable;
        solutions = r.solutions;
    }
    if (asJson) {
        json out = {{"robot", robot.name()}, {"pose", poseJson(pose)}, {"status", toString(status)}};
        out["solutions"] = json::array();
        for (const IkSolution& s : solutions)
            out["solutions"].push_back({{"mode", s.mode.toString()},
                                        {"cranks", angles3(s.angles.crank)},
                                        {"links", angles3(s.angles.link)},
                                        {"residual", s.residual},
                                        {"singular", toString(s.singular)},
                                        {"closeness", closeness(s.measure)}});
        out["unreachable"] = failuresJson(failures);
        std::cout << out.dump(2) << "\n";
    } else {
        printHeader(robot);
        std::cout << "pose: x=" << fixed(pose.x) << " y=" << fixed(pose.y) << " phi=" << fixed(deg360(pose.phi))
                  << "°\n";
        if (!failures.empty()) {
            std::cout << "no solution:\n";
            printFailures(failures);
        } else {
            std::cout << "mode    θ1 crank   θ2 link  θ3 crank   θ4 link  θ5 crank   θ6 link  residual  singular\n";
            for (const IkSolution& s : solutions) {
                std::cout << s.mode.toString() << " ";
                for (int i = 0; i < 3; ++i) std::cout << col(deg360(s.angles.crank[i])) << col(deg360(s.angles.link[i]));
                std::cout << "   " << sci(s.residual) << "  " << toString(s.singular) << "\n";
            }
        }
    }
    if (status == Status::InvalidInput) throw UsageError("--pose: invalid pose");
    return solutions.empty() ? kNoSolution : kOk;
}

int runFk(const ArgList& args) {
    const Args a(args, with({"cranks"}), kFlags);
    const Robot robot = robotFrom(a);
    const Cranks cranks = cranksFrom(a);
    const FkResult r = solveForward(robot, cranks);
    if (r.status == Status::InvalidInput)
        throw UsageError("--cranks: these cranks give a degenerate robot (a continuum of assemblies)");
    if (a.has("json")) {
        json out = {{"robot", robot.name()}, {"cranks", angles3(cranks.theta)}, {"status", toString(r.status)}};
        out["solutions"] = json::array();
        for (const FkSolution& s : r.solutions)
            out["solutions"].push_back({{"x", s.pose.x},
                                        {"y", s.pose.y},
                                        {"phi", deg360(s.pose.phi)},
                                        {"links", angles3(s.angles.link)},
                                        {"mode", s.mode.toString()},
                                        {"residual", s.residual},
                                        {"singular", toString(s.singular)},
                                        {"closeness", closeness(s.measure)}});
        std::cout << out.dump(2) << "\n";
    } else {
        printHeader(robot);
        std::cout << "cranks: θ1=" << fixed(deg360(cranks.theta[0])) << "° θ3=" << fixed(deg360(cranks.theta[1]))
                  << "° θ5=" << fixed(deg360(cranks.theta[2])) << "°\n";
        if (r.solutions.empty()) std::cout << "no assembly mode: the platform cannot be closed with these cranks\n";
        else
            std::cout << r.solutions.size() << " assembly mode(s):\n"
                      << " #          x           y       phi   θ2 link   θ4 link   θ6 link  mode  residual  singular\n";
        int k = 1;
        for (const FkSolution& s : r.solutions) {
            std::cout << " " << k++ << col(s.pose.x, 11) << col(s.pose.y, 12) << col(deg360(s.pose.phi))
                      << col(deg360(s.angles.link[0])) << col(deg360(s.angles.link[1])) << col(deg360(s.angles.link[2]))
                      << "  " << s.mode.toString() << "   " << sci(s.residual) << "   " << toString(s.singular) << "\n";
        }
    }
    return r.solutions.empty() ? kNoSolution : kOk;
}

namespace {

// Shared by vel and acc: inverse when --pose is given, direct when --cranks is.
int runDifferential(const ArgList& args, bool acceleration) {
    std::vector<std::string> known = {"pose", "mode", "twist", "cranks", "rates"};
    if (acceleration) {
        known.push_back("accel");
        known.push_back("crank-accels");
    }
    const Args a(args, with(known), kFlags);
    const bool inverse = a.has("pose");
    if (inverse == a.has("cranks")) throw UsageError("give either --pose (inverse) or --cranks (direct)");
    const Robot robot = robotFrom(a);
    const bool asJson = a.has("json");
    const std::string rateUnit = acceleration ? "deg/s²" : "deg/s";

    if (inverse) {
        if (a.has("rates") || a.has("crank-accels")) throw UsageError("--rates/--crank-accels belong to the direct form (--cranks)");
        const Pose pose = a.pose();
        const WorkingMode mode = modeFrom(a);
        const auto tw = ratesFrom(a, "twist");
        const Twist twist{tw[0], tw[1], degToRad(tw[2])};
        Twist accel;
        if (acceleration) {
            const auto ac = ratesFrom(a, "accel");
            accel = {ac[0], ac[1], degToRad(ac[2])};
        }
        json out = {{"robot", robot.name()}, {"pose", poseJson(pose)}, {"mode", mode.toString()}};
        const std::optional<Configuration> found = inverseConfiguration(robot, pose, mode, out, asJson);
        if (!found) return kNoSolution;
        const Configuration& config = *found;
        const SingularityMeasure measure = singularityMeasure(robot, jacobians(robot, config));
        Status sc, st;
        JointRates rc, rt;
        if (acceleration) {
            const AccelerationResult c = inverseAcceleration(robot, config, twist, accel);
            const AccelerationResult t = thesisInverseAcceleration(robot, config, twist, accel);
            sc = c.status, st = t.status, rc = c.accels, rt = t.accels;
        } else {
            const VelocityResult c = inverseVelocity(robot, config, twist);
            const VelocityResult t = thesisInverseVelocity(robot, config, twist);
            sc = c.status, st = t.status, rc = c.rates, rt = t.rates;
        }
        const char* ck = acceleration ? "crank_accels" : "crank_rates";
        const char* lk = acceleration ? "link_accels" : "link_rates";
        if (asJson) {
            out["twist"] = twistJson(twist, "vx", "vy", "omega");
            if (acceleration) out["accel"] = twistJson(accel, "ax", "ay", "alpha");
            out["singular"] = toString(classify(measure));
            out["closeness"] = closeness(measure);
            out["compact"] = ratesJson(sc, rc, ck, lk);
            out["thesis"] = ratesJson(st, rt, ck, lk);
            if (solved(sc) && solved(st)) out["max_difference"] = maxDiff(rc, rt);
            std::cout << out.dump(2) << "\n";
        } else {
            printHeader(robot);
            std::cout << "inverse " << (acceleration ? "acceleration" : "velocity") << " at x=" << fixed(pose.x)
                      << " y=" << fixed(pose.y) << " phi=" << fixed(deg360(pose.phi)) << "° mode " << mode.toString() << "\n";
            printSingularityWarning(measure);
            const char* noRates = " (type I: a chain is stretched or folded, no finite crank rates)\n";
            if (solved(sc)) printDifferential("compact 3×3 ", rc, rateUnit);
            else std::cout << "  compact 3×3: " << differentialStatus(sc) << noRates;
            if (solved(st)) printDifferential("thesis 12×12", rt, rateUnit);
            else std::cout << "  thesis 12×12: " << differentialStatus(st) << noRates;
            if (solved(sc) && solved(st)) std::cout << "  max difference: " << sci(maxDiff(rc, rt)) << " " << rateUnit << "\n";
        }
        return solved(sc) ? kOk : kNoSolution;
    }

    if (a.has("mode") || a.has("twist") || a.has("accel"))
        throw UsageError("--mode/--twist/--accel belong to the inverse form (--pose)");
    const Cranks cranks = cranksFrom(a);
    const auto rates = degreesToRadians(ratesFrom(a, "rates"));
    std::array<double, 3> crankAccels{};
    if (acceleration) crankAccels = degreesToRadians(ratesFrom(a, "crank-accels"));
    const FkResult fk = solveForward(robot, cranks);
    json out = {{"robot", robot.name()}, {"cranks", angles3(cranks.theta)}, {"rates", rates3(rates)}};
    if (acceleration) out["crank_accels"] = rates3(crankAccels);
    out["solutions"] = json::array();
    if (!asJson) {
        printHeader(robot);
        std::cout << "direct " << (acceleration ? "acceleration" : "velocity") << " for cranks " << fixed(deg360(cranks.theta[0]))
                  << "°, " << fixed(deg360(cranks.theta[1])) << "°, " << fixed(deg360(cranks.theta[2])) << "°\n";
        if (fk.solutions.empty()) std::cout << "no assembly mode for these cranks\n";
    }
    bool any = false;
    int k = 1;
    for (const FkSolution& s : fk.solutions) {
        const Configuration config{s.pose, s.angles};
        Status sc, st;
        Twist tc, tt;
        JointRates rc, rt;
        if (acceleration) {
            const AccelerationResult c = directAcceleration(robot, config, rates, crankAccels);
            const AccelerationResult t = thesisDirectAcceleration(robot, config, rates, crankAccels);
            sc = c.status, st = t.status, tc = c.accel, tt = t.accel, rc = c.accels, rt = t.accels;
        } else {
            const VelocityResult c = directVelocity(robot, config, rates);
            const VelocityResult t = thesisDirectVelocity(robot, config, rates);
            sc = c.status, st = t.status, tc = c.twist, tt = t.twist, rc = c.rates, rt = t.rates;
        }
        any |= solved(sc);
        const char* tk = acceleration ? "accel" : "twist";
        const char* a1 = acceleration ? "ax" : "vx";
        const char* a2 = acceleration ? "ay" : "vy";
        const char* a3 = acceleration ? "alpha" : "omega";
        const char* lk = acceleration ? "link_accels" : "link_rates";
        auto formulation = [&](Status st2, const Twist& t, const JointRates& r) {
            json j = {{"status", differentialStatus(st2)}};
            if (solved(st2)) {
                j[tk] = twistJson(t, a1, a2, a3);
                j[lk] = rates3(r.link);
            }
            return j;
        };
        json sj = {{"pose", poseJson(s.pose)},          {"mode", s.mode.toString()},
                   {"singular", toString(s.singular)}, {"closeness", closeness(s.measure)},
                   {"compact", formulation(sc, tc, rc)}, {"thesis", formulation(st, tt, rt)}};
        if (solved(sc) && solved(st)) sj["max_difference"] = std::max(maxDiff(tc, tt), maxDiff(rc, rt));
        out["solutions"].push_back(sj);
        if (!asJson) {
            std::cout << "assembly " << k++ << ": x=" << fixed(s.pose.x) << " y=" << fixed(s.pose.y)
                      << " phi=" << fixed(deg360(s.pose.phi)) << "° mode " << s.mode.toString() << "\n";
            printSingularityWarning(s.measure);
            auto show = [&](const char* label, Status st2, const Twist& t, const JointRates& r) {
                if (!solved(st2)) {
                    std::cout << "  " << label << ": " << differentialStatus(st2)
                              << " (type II: the platform has a free motion, no finite twist)\n";
                    return;
                }
                std::cout << "  " << label << ": " << a1 << "=" << fixed(t.vx, 6) << " " << a2 << "=" << fixed(t.vy, 6)
                          << " " << a3 << "=" << fixed(radToDeg(t.omega), 6) << " " << rateUnit << "; links "
                          << fixed(radToDeg(r.link[0]), 6) << " " << fixed(radToDeg(r.link[1]), 6) << " "
                          << fixed(radToDeg(r.link[2]), 6) << "\n";
            };
            show("compact 3×3 ", sc, tc, rc);
            show("thesis 10×10", st, tt, rt);
        }
    }
    if (asJson) std::cout << out.dump(2) << "\n";
    return any ? kOk : kNoSolution;
}

}  // namespace

int runVel(const ArgList& args) { return runDifferential(args, false); }
int runAcc(const ArgList& args) { return runDifferential(args, true); }

int runWorkspace(const ArgList& args) {
    const Args a(args, with({"phi"}), kFlags);
    const Robot robot = robotFrom(a);
    const double phi = degToRad(checkMagnitude(a.number("phi"), kMaxAngleDeg, "--phi", "1e6 degrees"));
    const Workspace ws = constantOrientationWorkspace(robot, phi);
    if (a.has("json")) {
        json out = {{"robot", robot.name()}, {"phi", deg360(phi)}, {"area", ws.area}};
        out["arcs"] = json::array();
        for (const Arc& arc : ws.boundary)
            out["arcs"].push_back({{"chain", arc.chain + 1},
                                   {"limit", arc.outer ? "outer" : "inner"},
                                   {"center", {arc.center.x(), arc.center.y()}},
                                   {"radius", arc.radius},
                                   {"start", deg360(arc.start)},
                                   {"sweep", radToDeg(arc.sweep)}});
        std::cout << out.dump(2) << "\n";
    } else {
        printHeader(robot);
        std::cout << "constant-orientation workspace at phi=" << fixed(deg360(phi)) << "°: area " << fixed(ws.area, 3)
                  << " " << printable(robot.units()) << "², " << ws.boundary.size() << " boundary arc(s)\n";
        for (const Arc& arc : ws.boundary)
            std::cout << "  chain " << arc.chain + 1 << (arc.outer ? " outer" : " inner") << " circle centre ("
                      << fixed(arc.center.x()) << ", " << fixed(arc.center.y()) << ") r=" << fixed(arc.radius)
                      << "  from " << fixed(deg360(arc.start)) << "° sweep " << fixed(radToDeg(arc.sweep)) << "°\n";
    }
    return ws.area > 0.0 ? kOk : kNoSolution;
}

}  // namespace rrr::cli

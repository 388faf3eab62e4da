// rrr calibrate: the robot's real geometry identified from samples (commanded cranks,
// measured poses), written as a robot file (core/kinematics/calibration).
#include "args.h"
#include "calibrate_samples.h"
#include "commands.h"

#include "io/robot_file.h"
#include "kinematics/calibration.h"

#include <nlohmann/json.hpp>

#include <Eigen/Core>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>

namespace rrr::cli {

namespace {

using nlohmann::json;

std::string fixed(double v, int decimals) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v + 0.0);
    return buf;
}

}  // namespace

// Samples CSV: header t1,t3,t5,x,y,phi, optionally followed by sx,sy,sphi; cranks as
// commanded [deg], pose as measured [robot units, deg], its standard deviations [robot units,
// deg]. Blank lines and lines starting with # are skipped.
std::vector<CalibrationSample> readSamples(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw UsageError("--samples: cannot open " + cli::quoted(path));
    std::vector<CalibrationSample> out;
    std::string line;
    int lineNo = 0;
    std::size_t columns = 0;
    while (std::getline(in, line)) {
        ++lineNo;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty() || line[0] == '#') continue;
        std::string compact;
        for (char c : line)
            if (c != ' ' && c != '\t') compact += c;
        if (columns == 0) {
            if (compact == "t1,t3,t5,x,y,phi") columns = 6;
            else if (compact == "t1,t3,t5,x,y,phi,sx,sy,sphi") columns = 9;
            else
                throw UsageError("--samples: line " + std::to_string(lineNo) +
                                 ": the header must be t1,t3,t5,x,y,phi (and optionally ,sx,sy,sphi), got " + cli::quoted(line));
            continue;
        }
        if (out.size() >= 100000) throw UsageError("--samples: more than 100000 samples");
        const std::string where = "--samples: line " + std::to_string(lineNo);
        const std::vector<double> v = parseNumbers(compact, columns, where);
        CalibrationSample s;
        for (int i = 0; i < 3; ++i) s.commanded.theta[i] = degToRad(checkMagnitude(v[i], kMaxAngleDeg, where, "1e6°"));
        s.measured = Pose{checkMagnitude(v[3], 1e12, where, "1e12"), checkMagnitude(v[4], 1e12, where, "1e12"),
                          degToRad(checkMagnitude(v[5], kMaxAngleDeg, where, "1e6°"))};
        if (columns == 9) {
            const double sx = v[6], sy = v[7], sphi = degToRad(v[8]);
            if (!(sx > 0 && sy > 0 && sphi > 0 && sx < 1e12 && sy < 1e12 && v[8] < 360))
                throw UsageError(where + ": sx, sy and sphi must be positive (and sphi below 360°)");
            s.covariance = Eigen::Vector3d(sx * sx, sy * sy, sphi * sphi).asDiagonal();
        }
        out.push_back(s);
    }
    if (columns == 0) throw UsageError("--samples: " + cli::quoted(path) + " is empty (header t1,t3,t5,x,y,phi expected)");
    return out;
}

void writeSamples(const std::string& path, const std::vector<CalibrationSample>& samples, const std::string& comment) {
    auto deg = [](double rad) { return fixed(radToDeg(rad), 6); };
    std::string text = "# " + comment + "\nt1,t3,t5,x,y,phi,sx,sy,sphi\n";
    for (const CalibrationSample& s : samples) {
        const Eigen::Matrix3d c = s.covariance.value_or(Eigen::Matrix3d::Zero());
        text += deg(s.commanded.theta[0]) + "," + deg(s.commanded.theta[1]) + "," + deg(s.commanded.theta[2]) + "," +
                fixed(s.measured.x, 6) + "," + fixed(s.measured.y, 6) + "," + deg(s.measured.phi) + "," + fixed(std::sqrt(c(0, 0)), 6) +
                "," + fixed(std::sqrt(c(1, 1)), 6) + "," + fixed(radToDeg(std::sqrt(c(2, 2))), 8) + "\n";
    }
    {
        std::ofstream f(path, std::ios::binary | std::ios::trunc);
        f << text;
        f.close();
        if (!f) throw UsageError("--out: cannot write " + cli::quoted(path));
    }
    // Read back: the file must hold as many samples as were collected.
    if (readSamples(path).size() != samples.size()) throw std::runtime_error("the written samples file does not read back");
}

namespace {

json statsJson(const PoseErrorStats& s) {
    return {{"rms_position", s.rmsPosition}, {"max_position", s.maxPosition}, {"rms_phi", radToDeg(s.rmsPhi)},
            {"max_phi", radToDeg(s.maxPhi)}, {"unsolved", s.unsolved}};
}

}  // namespace

int runCalibrate(const ArgList& args) {
    if (!args.empty() && args[0] == "collect") return runCalibrateCollect(ArgList(args.begin() + 1, args.end()));
    const Args a(args, {"robot", "samples", "out"}, {"json"});
    const Robot nominal = resolveRobot(a.optional("robot").value_or("thesis"));
    const auto samples = readSamples(a.required("samples"));
    const std::string& out = a.required("out");
    const RobotCalibration cal = calibrateRobot(nominal, samples);
    if (!cal.ok) {
        if (a.has("json")) std::cout << json{{"status", "failed"}, {"message", cal.message}}.dump(2) << "\n";
        std::cerr << "rrr calibrate: " << cal.message << "\n";
        return kNoSolution;
    }
    {
        std::ofstream f(out, std::ios::binary | std::ios::trunc);
        f << robotToJson(*cal.robot);
        f.close();
        if (!f) throw UsageError("--out: cannot write " + cli::quoted(out));
    }
    // Read back: the file must load and hold the identified geometry.
    const Robot back = loadRobotFile(out);
    for (int i = 0; i < 3; ++i)
        if (back.crank(i) != cal.robot->crank(i) || back.link(i) != cal.robot->link(i) || back.base(i) != cal.robot->base(i) ||
            back.platform(i) != cal.robot->platform(i))
            throw std::runtime_error("the written robot file does not read back as identified");

    if (a.has("json")) {
        json params = json::array();
        for (const auto& p : cal.parameters)
            params.push_back({{"name", p.name},
                              {"nominal", p.angle ? radToDeg(p.nominal) : p.nominal},
                              {"calibrated", p.angle ? radToDeg(p.calibrated) : p.calibrated},
                              {"identified", p.identified}});
        std::cout << json{{"status", "ok"},
                          {"samples", samples.size()},
                          {"rank", cal.rank},
                          {"condition", cal.condition},
                          {"weighted", cal.weighted},
                          {"parameters", params},
                          {"crank_offsets", {radToDeg(cal.crankOffsets[0]), radToDeg(cal.crankOffsets[1]), radToDeg(cal.crankOffsets[2])}},
                          {"residual", {{"before", cal.residualBefore}, {"after", cal.residualAfter}}},
                          {"pose_error", {{"before", statsJson(cal.before)}, {"after", statsJson(cal.after)}}},
                          {"file", out}}
                         .dump(2)
                  << "\n";
        return kOk;
    }
    const std::string u = printable(nominal.units());
    std::cout << samples.size() << " samples; " << cal.rank << " of " << kCalibrationParameters
              << " parameters identified (condition " << fixed(cal.condition, 1) << ")"
              << (cal.weighted ? "; weighted by the samples' pose covariance" : "") << "\n";
    for (const auto& p : cal.parameters) {
        const double nom = p.angle ? radToDeg(p.nominal) : p.nominal, now = p.angle ? radToDeg(p.calibrated) : p.calibrated;
        char line[160];
        std::snprintf(line, sizeof line, "  %-12s %14.4f -> %14.4f %s%s\n", p.name.c_str(), nom, now, p.angle ? "°" : u.c_str(),
                      p.identified ? "" : "  (not identifiable: kept)");
        std::cout << line;
    }
    std::cout << "closure residual rms: " << fixed(cal.residualBefore, 4) << " -> " << fixed(cal.residualAfter, 4) << " " << u << "\n"
              << "pose error rms: " << fixed(cal.before.rmsPosition, 4) << " " << u << ", " << fixed(radToDeg(cal.before.rmsPhi), 4)
              << "° -> " << fixed(cal.after.rmsPosition, 4) << " " << u << ", " << fixed(radToDeg(cal.after.rmsPhi), 4) << "° (max "
              << fixed(cal.after.maxPosition, 4) << " " << u << ", " << fixed(radToDeg(cal.after.maxPhi), 4) << "°)\n"
              << "crank zero offsets (real = commanded + offset): " << fixed(radToDeg(cal.crankOffsets[0]), 4) << "°, "
              << fixed(radToDeg(cal.crankOffsets[1]), 4) << "°, " << fixed(radToDeg(cal.crankOffsets[2]), 4) << "°\n"
              << "wrote " << printable(out) << "\n";
    return kOk;
}

}  // namespace rrr::cli

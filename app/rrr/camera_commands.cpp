// rrr camera: measure the platform in a picture, print marker sheets and boards, calibrate
// the camera from ChArUco pictures (core/vision).
#include "args.h"
#include "commands.h"

#include "kinematics/number_text.h"
#include "vision/camera_calibration.h"
#include "vision/camera_file.h"
#include "vision/frame_source.h"
#include "vision/image.h"
#include "vision/measure.h"
#include "vision/sheet.h"
#include "vision/sheet_check.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <set>

namespace rrr::cli {

namespace {

using nlohmann::json;
using namespace rrr::vision;

CameraSetup setupArg(const Args& a) {
    try {
        return loadSetupFile(a.required("setup"));
    } catch (const SetupError& e) {
        throw UsageError(std::string("--setup: ") + e.what());
    }
}

// "7x5" → {7, 5}.
std::pair<int, int> boardArg(const Args& a) {
    const std::string& text = a.required("board");
    const auto x = text.find_first_of("xX");
    auto part = [&](const std::string& s) {
        if (s.empty() || s.size() > 3 || !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }))
            throw UsageError("--board: must be COLSxROWS such as 7x5, got " + quoted(text));
        return std::stoi(s);
    };
    if (x == std::string::npos) throw UsageError("--board: must be COLSxROWS such as 7x5, got " + quoted(text));
    return {part(text.substr(0, x)), part(text.substr(x + 1))};
}

double positiveArg(const Args& a, const std::string& key, double max) {
    const double v = a.number(key);
    if (!(v > 0) || v > max) throw UsageError("--" + key + ": must be above 0 and at most " + numberText(max, 0));
    return v;
}

json idsJson(const std::vector<int>& ids) { return json(ids); }

int measure(const ArgList& args) {
    const Args a(args, {"image", "setup"}, {"json"});
    const CameraSetup setup = setupArg(a);
    const std::string& file = a.required("image");
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) throw UsageError("--image: " + quoted(file) + " is not a file");
    const Image image = readImage(file, ReadAs::Grey);
    if (image.empty()) throw UsageError("--image: cannot read " + quoted(file) + " as an image");
    const Measurement m = measureImage(setup, image);
    if (m.status == MeasureStatus::WrongImageSize) throw UsageError("--image: " + m.message);

    std::set<int> base, platform;
    for (const auto& b : setup.baseMarkers) base.insert(b.id);
    for (const auto& p : setup.platformMarkers) platform.insert(p.id);
    const bool ok = m.status == MeasureStatus::Ok;
    if (a.has("json")) {
        json out;
        out["status"] = std::string(toString(m.status));
        if (!ok) out["message"] = m.message;
        out["markers"] = json::array();
        for (const auto& d : m.markers) {
            json corners = json::array();
            for (const auto& c : d.corners) corners.push_back({c.x(), c.y()});
            out["markers"].push_back({{"id", d.id},
                                      {"role", base.count(d.id) ? "base" : platform.count(d.id) ? "platform" : "other"},
                                      {"corners", corners}});
        }
        out["quality"] = {{"sharpness", m.quality.sharpness},
                          {"contrast", m.quality.contrast},
                          {"clipped_fraction", m.quality.clippedFraction}};
        out["dropped"] = json::array();
        for (const auto& d : m.dropped) out["dropped"].push_back({{"id", d.id}, {"rms_px", d.rmsPx}});
        if (!m.note.empty()) out["note"] = m.note;
        out["base"] = {{"seen", idsJson(m.base.seen)}, {"missing", idsJson(m.base.missing)}};
        if (m.base.ok) out["base"]["rms_px"] = m.base.rmsPx;
        if (ok) {
            const auto& p = m.platform;
            out["platform"] = {{"seen", idsJson(p.seen)}, {"missing", idsJson(p.missing)}};
            out["pose"] = {{"x", p.pose.x}, {"y", p.pose.y}, {"phi", wrap360(radToDeg(p.pose.phi))}};
            out["error"] = {{"rms", p.error.rms},           {"max", p.error.max},
                            {"rms_px", p.error.rmsPx},      {"sigma_x", p.error.sigmaX},
                            {"sigma_y", p.error.sigmaY},    {"sigma_phi", radToDeg(p.error.sigmaPhi)},
                            {"base_rms_px", m.base.rmsPx}};
        } else if (m.base.ok) {
            out["platform"] = {{"seen", idsJson(m.platform.seen)}, {"missing", idsJson(m.platform.missing)}};
        }
        std::cout << out.dump(2) << "\n";
    } else if (ok) {
        const auto& p = m.platform;
        std::cout << "pose: x " << numberText(p.pose.x, 4) << "  y " << numberText(p.pose.y, 4) << "  phi "
                  << numberText(wrap360(radToDeg(p.pose.phi)), 4) << "°\n"
                  << "  σ: x " << numberText(p.error.sigmaX, 4) << "  y " << numberText(p.error.sigmaY, 4) << "  phi "
                  << numberText(radToDeg(p.error.sigmaPhi), 4) << "°; corner residual rms " << numberText(p.error.rms, 4)
                  << ", max " << numberText(p.error.max, 4) << " (" << numberText(p.error.rmsPx, 3) << " px)\n"
                  << "  base markers seen: " << idList(m.base.seen) << " (reprojection rms " << numberText(m.base.rmsPx, 3)
                  << " px)";
        if (!m.base.missing.empty()) std::cout << "; not seen: " << idList(m.base.missing);
        std::cout << "\n  platform markers seen: " << idList(p.seen);
        if (!p.missing.empty()) std::cout << "; not seen: " << idList(p.missing);
        std::cout << "\n";
        if (!m.note.empty()) std::cout << "  " << m.note << "\n";
    }
    if (!ok) {
        std::cerr << "rrr camera measure: " << m.message << "\n";
        return kNoSolution;
    }
    return kOk;
}

int sheet(const ArgList& args) {
    const Args a(args, {"setup", "out", "dpi", "unit-mm", "board", "square", "marker"}, {"json"});
    const std::string& out = a.required("out");
    const double dpi = a.optional("dpi") ? positiveArg(a, "dpi", 2400) : 300;
    if (dpi < 72) throw UsageError("--dpi: must be at least 72");
    Sheet s;
    std::string what;
    if (a.has("board")) {
        if (a.has("setup")) throw UsageError("--board and --setup: give one (a ChArUco board or the setup's markers)");
        const auto [cols, rows] = boardArg(a);
        try {
            s = charucoSheet(cols, rows, positiveArg(a, "square", 1000), positiveArg(a, "marker", 1000));
        } catch (const std::invalid_argument& e) {
            throw UsageError(std::string("--") + e.what());
        }
        what = "ChArUco board " + std::to_string(cols) + "x" + std::to_string(rows);
    } else {
        const CameraSetup setup = setupArg(a);
        const double mm = a.optional("unit-mm") ? positiveArg(a, "unit-mm", 1e6) : 1.0;
        try {
            s = markerSheet(setup, mm);
        } catch (const SetupError& e) {
            throw UsageError(std::string("--setup: ") + e.what());
        }
        what = std::to_string(setup.baseMarkers.size() + setup.platformMarkers.size()) + " markers";
    }
    const auto dot = out.rfind('.');
    std::string ext = dot == std::string::npos ? "" : out.substr(dot);
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext != ".pdf" && ext != ".png") throw UsageError("--out: must end in .pdf or .png, got " + quoted(out));
    std::vector<std::string> files;
    try {
        files = writeSheet(s, out, dpi);
    } catch (const std::runtime_error& e) {
        throw UsageError(std::string("--out: ") + e.what());
    }
    verifySheet(files, s, dpi);
    if (a.has("json")) {
        std::cout << json{{"files", files}, {"pages", s.pages.size()}, {"width_mm", s.widthMm}, {"height_mm", s.heightMm},
                          {"dpi", ext == ".png" ? json(dpi) : json(nullptr)}}
                         .dump(2)
                  << "\n";
    } else {
        std::cout << "wrote " << what << " at true scale (" << numberText(s.widthMm, 1) << " x " << numberText(s.heightMm, 1) << " mm";
        if (ext == ".png") std::cout << ", " << numberText(dpi, 0) << " dpi";
        std::cout << "): ";
        for (std::size_t i = 0; i < files.size(); ++i) std::cout << (i ? ", " : "") << printable(files[i]);
        std::cout << "\n";
    }
    return kOk;
}

int calibrate(const ArgList& args) {
    const Args a(args, {"images", "board", "square", "marker", "out"}, {"json"});
    const std::string& dir = a.required("images");
    const auto [cols, rows] = boardArg(a);
    const CharucoBoardSpec spec{cols, rows, positiveArg(a, "square", 1e6), positiveArg(a, "marker", 1e6)};
    if (cols < 3 || rows < 3 || cols * rows / 2 > kDictionaryMarkers) throw UsageError("--board: 3x3 up to 50 markers (DICT_4X4_50)");
    if (spec.marker >= spec.square) throw UsageError("--marker: must be smaller than --square");
    const std::string& out = a.required("out");
    std::string why;
    const std::vector<std::string> names = FrameSource::folderImages(dir, &why);
    if (names.empty()) throw UsageError("--images: " + why);
    std::vector<std::pair<std::string, Image>> images;
    for (const auto& n : names) {
        Image img = readImage(n, ReadAs::Grey);
        if (img.empty()) throw UsageError("--images: cannot read " + quoted(n) + " as an image");
        images.emplace_back(std::filesystem::path(n).filename().string(), std::move(img));
    }
    const CameraCalibration cal = calibrateCharuco(images, spec);
    json perImage = json::array();
    for (const auto& img : cal.images)
        perImage.push_back({{"file", img.name}, {"corners", img.corners}, {"used", img.corners >= kMinCharucoCorners}, {"rms_px", img.rmsPx}});
    if (cal.status != CalibrationStatus::Ok) {
        if (a.has("json")) std::cout << json{{"status", "failed"}, {"message", cal.message}, {"images", perImage}}.dump(2) << "\n";
        std::cerr << "rrr camera calibrate: " << cal.message << "\n";
        return kNoSolution;
    }
    const json report = {{"calibration",
                          {{"rms_px", cal.rmsPx},
                           {"images_used", cal.imagesUsed},
                           {"images", names.size()},
                           {"board", std::to_string(cols) + "x" + std::to_string(rows)},
                           {"square", spec.square},
                           {"marker", spec.marker}}}};
    const CameraWrite written = writeCameraFile(out, cal.camera, report.dump());
    if (written.status == CameraWriteStatus::CannotWrite) throw UsageError("--out: cannot write " + quoted(out));
    if (written.status != CameraWriteStatus::Written) throw std::runtime_error(written.message);
    if (a.has("json")) {
        json doc = json::parse(cameraToJson(cal.camera, report.dump()));
        doc["status"] = "ok";
        doc["file"] = out;
        doc["calibration"]["per_image"] = perImage;
        std::cout << doc.dump(2) << "\n";
    } else {
        for (const auto& img : cal.images)
            std::cout << "  " << printable(img.name) << ": " << img.corners << " corners"
                      << (img.corners >= kMinCharucoCorners ? ", rms " + numberText(img.rmsPx, 3) + " px" : " (not used)") << "\n";
        const auto& k = cal.camera.matrix;
        std::cout << "camera " << cal.camera.width << "x" << cal.camera.height << ": fx " << numberText(k(0, 0), 2) << "  fy "
                  << numberText(k(1, 1), 2) << "  cx " << numberText(k(0, 2), 2) << "  cy " << numberText(k(1, 2), 2) << "\n  distortion";
        for (double d : cal.camera.distortion) std::cout << " " << numberText(d, 6);
        std::cout << "\nreprojection error: " << numberText(cal.rmsPx, 4) << " px rms over " << cal.imagesUsed << " of "
                  << names.size() << " pictures\nwrote " << printable(out) << " (the \"camera\" section of a setup file)\n";
    }
    return kOk;
}

}  // namespace

int runCamera(const ArgList& args) {
    if (args.empty()) throw UsageError("camera: give measure, sheet or calibrate");
    const std::string& sub = args[0];
    const ArgList rest(args.begin() + 1, args.end());
    if (sub == "measure") return measure(rest);
    if (sub == "sheet") return sheet(rest);
    if (sub == "calibrate") return calibrate(rest);
    throw UsageError("camera: unknown subcommand " + quoted(sub) + " (measure, sheet, calibrate)");
}

}  // namespace rrr::cli

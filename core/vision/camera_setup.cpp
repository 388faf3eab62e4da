#include "camera_setup.h"

#include "io/json_fields.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>
#include <tuple>

namespace rrr::vision {

namespace {

using nlohmann::json;
using json_fields::array;
using json_fields::boolean;
using json_fields::integer;
using json_fields::member;
using json_fields::onlyKeys;
using json_fields::FieldError;
using json_fields::parseStrict;
using json_fields::child;
using json_fields::item;

constexpr double kPi = std::numbers::pi;
// Positions and sizes beyond this are typing mistakes, not a robot under a camera.
constexpr double kMaxCoordinate = 1e9;

// A setup's own readers on top of the shared ones: numbers bounded, so that a typing mistake
// is not taken for a robot under a camera.
double number(const json& v, const std::string& field, double limit = kMaxCoordinate) {
    const double d = json_fields::number(v, field);
    if (std::abs(d) > limit) throw SetupError(field, "must be at most " + json(limit).dump() + " in size");
    return d;
}

double positive(const json& v, const std::string& field) {
    const double d = number(v, field);
    if (!(d > 0)) throw SetupError(field, "must be positive");
    return d;
}

Eigen::Vector2d point(const json& v, const std::string& field) {
    const json& a = array(v, field, 2);
    return {number(a[0], item(field, 0)), number(a[1], item(field, 1))};
}

CameraModel camera(const json& obj, const std::string& field) {
    onlyKeys(obj, field, {"matrix", "distortion", "size"});
    CameraModel cam;
    const std::string mf = child(field, "matrix");
    const json& m = array(member(obj, field, "matrix"), mf, 3);
    for (std::size_t r = 0; r < 3; ++r) {
        const json& row = array(m[r], item(mf, r), 3);
        for (std::size_t c = 0; c < 3; ++c) cam.matrix(r, c) = number(row[c], item(item(mf, r), c));
    }
    if (!(cam.matrix(0, 0) > 0)) throw SetupError(item(item(mf, 0), 0), "fx must be positive");
    if (!(cam.matrix(1, 1) > 0)) throw SetupError(item(item(mf, 1), 1), "fy must be positive");
    static constexpr std::array<std::tuple<int, int, double>, 4> kFixed{{{1, 0, 0.0}, {2, 0, 0.0}, {2, 1, 0.0}, {2, 2, 1.0}}};
    for (const auto& [r, c, want] : kFixed)
        if (cam.matrix(r, c) != want)
            throw SetupError(item(item(mf, r), c), "must be " + std::to_string(static_cast<int>(want)));
    const std::string df = child(field, "distortion");
    const json& d = array(member(obj, field, "distortion"), df, 5);
    for (std::size_t i = 0; i < 5; ++i) cam.distortion[i] = number(d[i], item(df, i), 1e6);
    const std::string sf = child(field, "size");
    const json& s = array(member(obj, field, "size"), sf, 2);
    cam.width = integer(s[0], item(sf, 0), 1, 100000);
    cam.height = integer(s[1], item(sf, 1), 1, 100000);
    return cam;
}

double bounded(const json& v, const std::string& field, double lo, double hi) {
    const double d = number(v, field);
    if (d < lo || d > hi) throw SetupError(field, "must be between " + json(lo).dump() + " and " + json(hi).dump());
    return d;
}

constexpr std::array<CornerRefinement, 4> kRefinements{CornerRefinement::None, CornerRefinement::Subpixel,
                                                       CornerRefinement::Contour, CornerRefinement::AprilTag};

DetectorSettings detector(const json& obj, const std::string& field) {
    onlyKeys(obj, field,
             {"threshold_window_min", "threshold_window_max", "threshold_window_step", "threshold_constant",
              "corner_refinement", "corner_window", "min_marker_perimeter_px", "bit_cell_margin", "edge_refinement", "min_sharpness",
              "max_clipped_fraction", "min_contrast"});
    DetectorSettings d;
    const auto f = [&field](const char* key) { return child(field, key); };
    if (obj.contains("threshold_window_min"))
        d.thresholdWindowMin = integer(obj.at("threshold_window_min"), f("threshold_window_min"), 3, 255);
    if (obj.contains("threshold_window_max"))
        d.thresholdWindowMax = integer(obj.at("threshold_window_max"), f("threshold_window_max"), 3, 255);
    if (obj.contains("threshold_window_step"))
        d.thresholdWindowStep = integer(obj.at("threshold_window_step"), f("threshold_window_step"), 1, 255);
    if (d.thresholdWindowMax < d.thresholdWindowMin)
        throw SetupError(f("threshold_window_max"),
                         "must be at least threshold_window_min (" + std::to_string(d.thresholdWindowMin) + ")");
    if (obj.contains("threshold_constant"))
        d.thresholdConstant = bounded(obj.at("threshold_constant"), f("threshold_constant"), -255, 255);
    if (obj.contains("corner_refinement")) {
        const json& v = obj.at("corner_refinement");
        const auto it = std::find_if(kRefinements.begin(), kRefinements.end(),
                                     [&v](CornerRefinement r) { return v.is_string() && v.get<std::string>() == toString(r); });
        if (it == kRefinements.end())
            throw SetupError(f("corner_refinement"), "must be \"none\", \"subpixel\", \"contour\" or \"apriltag\"");
        d.cornerRefinement = *it;
    }
    if (obj.contains("corner_window")) d.cornerWindow = integer(obj.at("corner_window"), f("corner_window"), 1, 50);
    if (obj.contains("min_marker_perimeter_px"))
        d.minMarkerPerimeterPx = bounded(obj.at("min_marker_perimeter_px"), f("min_marker_perimeter_px"), 16, 100000);
    if (obj.contains("bit_cell_margin")) d.bitCellMargin = bounded(obj.at("bit_cell_margin"), f("bit_cell_margin"), 0, 0.45);
    if (obj.contains("edge_refinement")) d.edgeRefinement = boolean(obj.at("edge_refinement"), f("edge_refinement"));
    if (obj.contains("min_sharpness")) d.minSharpness = bounded(obj.at("min_sharpness"), f("min_sharpness"), 0, 1e6);
    if (obj.contains("max_clipped_fraction"))
        d.maxClippedFraction = bounded(obj.at("max_clipped_fraction"), f("max_clipped_fraction"), 0, 1);
    if (obj.contains("min_contrast")) d.minContrast = bounded(obj.at("min_contrast"), f("min_contrast"), 0, 255);
    return d;
}

json detectorJson(const DetectorSettings& d) {
    return {{"threshold_window_min", d.thresholdWindowMin},
            {"threshold_window_max", d.thresholdWindowMax},
            {"threshold_window_step", d.thresholdWindowStep},
            {"threshold_constant", d.thresholdConstant},
            {"corner_refinement", std::string(toString(d.cornerRefinement))},
            {"corner_window", d.cornerWindow},
            {"min_marker_perimeter_px", d.minMarkerPerimeterPx},
            {"bit_cell_margin", d.bitCellMargin},
            {"edge_refinement", d.edgeRefinement},
            {"min_sharpness", d.minSharpness},
            {"max_clipped_fraction", d.maxClippedFraction},
            {"min_contrast", d.minContrast}};
}

json cameraJson(const CameraModel& cam) {
    json m = json::array();
    for (int r = 0; r < 3; ++r) m.push_back({cam.matrix(r, 0), cam.matrix(r, 1), cam.matrix(r, 2)});
    return {{"matrix", m}, {"distortion", cam.distortion}, {"size", {cam.width, cam.height}}};
}

// The shared readers' error as a setup file's, the same text.
SetupError setupError(const FieldError& e) { return SetupError(e.field(), e.filledProblem()); }

CameraSetup parseSetupDocument(const std::string& jsonText) {
    const json doc = parseStrict(jsonText);
    onlyKeys(doc, "", {"camera", "dictionary", "detector", "base_markers", "platform_markers"});
    CameraSetup setup;
    setup.camera = camera(member(doc, "", "camera"), "camera");
    if (doc.contains("detector")) setup.detector = detector(doc.at("detector"), "detector");
    if (doc.contains("dictionary")) {
        const json& d = doc.at("dictionary");
        if (!d.is_string() || d.get<std::string>() != "4X4_50")
            throw SetupError("dictionary", "must be \"4X4_50\" (the only dictionary supported)");
    }
    std::set<int> ids;
    auto checkId = [&ids](const json& v, const std::string& field) {
        const int id = integer(v, field, 0, kDictionaryMarkers - 1);
        if (!ids.insert(id).second) throw SetupError(field, "marker " + std::to_string(id) + " is used twice");
        return id;
    };
    const json& base = member(doc, "", "base_markers");
    if (!base.is_array()) throw SetupError("base_markers", "must be an array");
    if (base.size() < 3) throw SetupError("base_markers", "needs at least 3 markers, has " + std::to_string(base.size()));
    for (std::size_t i = 0; i < base.size(); ++i) {
        const std::string f = item("base_markers", i);
        onlyKeys(base[i], f, {"id", "center", "size"});
        BaseMarker m;
        m.id = checkId(member(base[i], f, "id"), f + ".id");
        m.center = point(member(base[i], f, "center"), f + ".center");
        m.size = positive(member(base[i], f, "size"), f + ".size");
        setup.baseMarkers.push_back(m);
    }
    const json& plat = member(doc, "", "platform_markers");
    if (!plat.is_array()) throw SetupError("platform_markers", "must be an array");
    if (plat.empty()) throw SetupError("platform_markers", "needs at least 1 marker");
    for (std::size_t i = 0; i < plat.size(); ++i) {
        const std::string f = item("platform_markers", i);
        onlyKeys(plat[i], f, {"id", "center", "angle", "size", "height"});
        PlatformMarker m;
        m.id = checkId(member(plat[i], f, "id"), f + ".id");
        m.center = point(member(plat[i], f, "center"), f + ".center");
        if (plat[i].contains("angle")) m.angle = number(plat[i].at("angle"), f + ".angle", 1e6) * kPi / 180.0;
        m.size = positive(member(plat[i], f, "size"), f + ".size");
        if (plat[i].contains("height")) m.height = number(plat[i].at("height"), f + ".height");
        setup.platformMarkers.push_back(m);
    }
    return setup;
}

}  // namespace

std::string_view toString(CornerRefinement refinement) {
    switch (refinement) {
    case CornerRefinement::None: return "none";
    case CornerRefinement::Subpixel: return "subpixel";
    case CornerRefinement::Contour: return "contour";
    case CornerRefinement::AprilTag: return "apriltag";
    }
    return "unknown";
}

CameraSetup parseSetup(const std::string& jsonText) {
    try {
        return parseSetupDocument(jsonText);
    } catch (const FieldError& e) {
        throw setupError(e);
    }
}

CameraModel parseCameraSection(const std::string& jsonText) {
    try {
        const json doc = parseStrict(jsonText);
        if (!doc.is_object()) throw SetupError("file", "must hold a JSON object");
        // Either a camera file (camera plus the calibration's report) or a whole setup file.
        return camera(member(doc, "", "camera"), "camera");
    } catch (const FieldError& e) {
        throw setupError(e);
    }
}

std::string setupToJson(const CameraSetup& setup) {
    json doc;
    doc["camera"] = cameraJson(setup.camera);
    doc["dictionary"] = setup.dictionary;
    // Only when it is not the defaults, so that files written before it existed read the same.
    if (!(setup.detector == DetectorSettings{})) doc["detector"] = detectorJson(setup.detector);
    doc["base_markers"] = json::array();
    for (const BaseMarker& m : setup.baseMarkers)
        doc["base_markers"].push_back({{"id", m.id}, {"center", {m.center.x(), m.center.y()}}, {"size", m.size}});
    doc["platform_markers"] = json::array();
    for (const PlatformMarker& m : setup.platformMarkers)
        doc["platform_markers"].push_back({{"id", m.id},
                                           {"center", {m.center.x(), m.center.y()}},
                                           {"angle", m.angle * 180.0 / kPi},
                                           {"size", m.size},
                                           {"height", m.height}});
    return doc.dump(2) + "\n";
}

std::string cameraToJson(const CameraModel& camera, const std::string& extraJsonObject) {
    json doc;
    doc["camera"] = cameraJson(camera);
    if (!extraJsonObject.empty()) {
        const json extra = json::parse(extraJsonObject);
        for (auto it = extra.begin(); it != extra.end(); ++it) doc[it.key()] = it.value();
    }
    return doc.dump(2) + "\n";
}

std::string withCameraSection(const std::string& existingJsonText, const CameraModel& camera) {
    using ordered = nlohmann::ordered_json;
    const ordered section = ordered::parse(cameraJson(camera).dump());
    if (existingJsonText.find_first_not_of(" \t\r\n") == std::string::npos) return ordered{{"camera", section}}.dump(2) + "\n";
    ordered doc;
    try {
        doc = json_fields::parseStrictOrdered(existingJsonText);
    } catch (const FieldError& e) {
        throw setupError(e);
    }
    if (!doc.is_object()) throw SetupError("file", "must hold a JSON object");
    if (doc.contains("camera")) {
        doc["camera"] = section;  // in its place
        return doc.dump(2) + "\n";
    }
    ordered out{{"camera", section}};  // first, as the README shows it
    for (auto it = doc.begin(); it != doc.end(); ++it) out[it.key()] = it.value();
    return out.dump(2) + "\n";
}

std::string readSmallFile(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw SetupError("file", "'" + path + "' is a directory");
    const auto status = std::filesystem::status(path, ec);
    if (!ec && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
        throw SetupError("file", "'" + path + "' is not a regular file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw SetupError("file", "cannot open '" + path + "'");
    constexpr std::size_t kMaxBytes = 1 << 20;
    std::string text(kMaxBytes + 1, '\0');
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    if (in.bad()) throw SetupError("file", "cannot read '" + path + "'");
    text.resize(static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxBytes) throw SetupError("file", "'" + path + "' is larger than 1 MiB");
    return text;
}

CameraSetup loadSetupFile(const std::string& path) {
    const std::string text = readSmallFile(path);
    try {
        return parseSetup(text);
    } catch (const SetupError& e) {
        throw SetupError(e.field(), e.problem(), path);
    }
}

CameraModel loadCameraFile(const std::string& path) {
    const std::string text = readSmallFile(path);
    try {
        return parseCameraSection(text);
    } catch (const SetupError& e) {
        throw SetupError(e.field(), e.problem(), path);
    }
}

}  // namespace rrr::vision

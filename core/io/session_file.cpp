#include "session_file.h"

#include "robot_file.h"
#include "json_fields.h"
#include "text_file.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace rrr {

namespace {

using nlohmann::json;
using namespace json_fields;

constexpr const char* kFormatName = "rrr-studio session";
// A session holds a few dozen poses; these bound what a damaged or hostile file can ask for.
constexpr std::size_t kMaxNamedPoses = 10000;
constexpr std::size_t kMaxWaypoints = 1000000;
constexpr std::size_t kMaxNameLength = 1000;

// [x, y, φ in degrees].
Pose pose(const json& v, const std::string& field) {
    const json& a = array(v, field, 3);
    return {number(a[0], item(field, 0)), number(a[1], item(field, 1)), degToRad(number(a[2], item(field, 2)))};
}

json poseJson(const Pose& p) { return json::array({p.x, p.y, radToDeg(p.phi)}); }

WorkingMode mode(const json& v, const std::string& field) {
    const std::optional<WorkingMode> m = v.is_string() ? WorkingMode::parse(v.get<std::string>()) : std::nullopt;
    if (!m) throw RobotError(field, RRR_TRANSLATE_NOOP("rrr::RobotError", "must be a working mode such as \"+-+\""));
    return *m;
}

const char* const kShapeKinds[] = {"line", "arc", "circle", "rectangle", "polygon"};

SessionShape shape(const json& v, const std::string& field) {
    onlyKeys(v, field, {"kind", "center", "radius", "width", "height", "sides", "start", "sweep", "rotation", "ccw",
                        "from", "to", "phi"});
    SessionShape s;
    s.kind = text(member(v, field, "kind"), child(field, "kind"));
    bool known = false;
    for (const char* k : kShapeKinds) known = known || s.kind == k;
    if (!known)
        throw RobotError(child(field, "kind"),
                         RRR_TRANSLATE_NOOP("rrr::RobotError", "must be line, arc, circle, rectangle or polygon, not '%1'"),
                         {s.kind});
    s.centre = point(member(v, field, "center"), child(field, "center"));
    s.radius = positive(member(v, field, "radius"), child(field, "radius"));
    s.width = positive(member(v, field, "width"), child(field, "width"));
    s.height = positive(member(v, field, "height"), child(field, "height"));
    const json& sides = member(v, field, "sides");
    if (!sides.is_number_integer() || sides.get<long long>() < 3 || sides.get<long long>() > 1000)
        throw RobotError(child(field, "sides"), RRR_TRANSLATE_NOOP("rrr::RobotError", "must be a whole number from 3 to 1000"));
    s.sides = static_cast<int>(sides.get<long long>());
    s.start = degToRad(number(member(v, field, "start"), child(field, "start")));
    s.sweep = degToRad(number(member(v, field, "sweep"), child(field, "sweep")));
    s.rotation = degToRad(number(member(v, field, "rotation"), child(field, "rotation")));
    s.ccw = boolean(member(v, field, "ccw"), child(field, "ccw"));
    s.from = point(member(v, field, "from"), child(field, "from"));
    s.to = point(member(v, field, "to"), child(field, "to"));
    const Vec2 phi = point(member(v, field, "phi"), child(field, "phi"));
    s.phi0 = degToRad(phi.x());
    s.phi1 = degToRad(phi.y());
    return s;
}

json shapeJson(const SessionShape& s) {
    return json{{"kind", s.kind},
                {"center", {s.centre.x(), s.centre.y()}},
                {"radius", s.radius},
                {"width", s.width},
                {"height", s.height},
                {"sides", s.sides},
                {"start", radToDeg(s.start)},
                {"sweep", radToDeg(s.sweep)},
                {"rotation", radToDeg(s.rotation)},
                {"ccw", s.ccw},
                {"from", {s.from.x(), s.from.y()}},
                {"to", {s.to.x(), s.to.y()}},
                {"phi", {radToDeg(s.phi0), radToDeg(s.phi1)}}};
}

const char* sourceName(SessionPath::Source s) {
    switch (s) {
        case SessionPath::Source::Shape: return "shape";
        case SessionPath::Source::Waypoints: return "waypoints";
        case SessionPath::Source::File: return "file";
        case SessionPath::Source::None: break;
    }
    return "none";
}

SessionPlacement placement(const json& v, const std::string& field) {
    if (!v.is_object()) throw RobotError(field, RRR_TRANSLATE_NOOP("rrr::RobotError", "must be a JSON object"));
    onlyKeys(v, field, {"x", "y", "rotation", "scale"});
    SessionPlacement p;
    p.x = number(member(v, field, "x"), child(field, "x"));
    p.y = number(member(v, field, "y"), child(field, "y"));
    const double rotation_deg = number(member(v, field, "rotation"), child(field, "rotation"));
    // Bounded so that it comes back from radians as the same finite number of degrees.
    if (std::abs(rotation_deg) > 1e6)
        throw RobotError(child(field, "rotation"), RRR_TRANSLATE_NOOP("rrr::RobotError", "must be from -1e6 to 1e6 degrees"));
    p.rotation = degToRad(rotation_deg);
    p.scale = positive(member(v, field, "scale"), child(field, "scale"));
    return p;
}

SessionPath path(const json& v, const std::string& field) {
    onlyKeys(v, field, {"source", "shape", "waypoints", "file", "mode", "timing", "feed", "pen", "placement"});
    SessionPath p;
    const std::string source = text(member(v, field, "source"), child(field, "source"));
    if (source == "shape") {
        p.source = SessionPath::Source::Shape;
        p.shape = shape(member(v, field, "shape"), child(field, "shape"));
    } else if (source == "waypoints") {
        p.source = SessionPath::Source::Waypoints;
        const std::string f = child(field, "waypoints");
        const json& w = member(v, field, "waypoints");
        if (!w.is_array()) throw RobotError(f, RRR_TRANSLATE_NOOP("rrr::RobotError", "must be an array of [x, y, phi]"));
        if (w.size() > kMaxWaypoints) throw RobotError(f, RRR_TRANSLATE_NOOP("rrr::RobotError", "has more than %1 entries"), {std::to_string(kMaxWaypoints)});
        for (std::size_t i = 0; i < w.size(); ++i) p.waypoints.push_back(pose(w[i], item(f, i)));
    } else if (source == "file") {
        p.source = SessionPath::Source::File;
        p.file = text(member(v, field, "file"), child(field, "file"));
        if (p.file.empty()) throw RobotError(child(field, "file"), RRR_TRANSLATE_NOOP("rrr::RobotError", "must not be empty"));
    } else if (source != "none") {
        throw RobotError(child(field, "source"), RRR_TRANSLATE_NOOP("rrr::RobotError", "must be none, shape, waypoints or file, not '%1'"),
                         {source});
    }
    // Keys that belong to another source are refused: they would be silently ignored.
    for (const auto& [key, owner] : {std::pair{"shape", SessionPath::Source::Shape},
                                     std::pair{"waypoints", SessionPath::Source::Waypoints},
                                     std::pair{"file", SessionPath::Source::File},
                                     std::pair{"placement", SessionPath::Source::File}}) {
        if (v.contains(key) && p.source != owner)
            throw RobotError(child(field, key), RRR_TRANSLATE_NOOP("rrr::RobotError", "not used by the source '%1'"), {source});
    }
    if (v.contains("mode") && !v.at("mode").is_null()) p.mode = mode(v.at("mode"), child(field, "mode"));
    if (v.contains("timing")) {
        const std::string timing = text(v.at("timing"), child(field, "timing"));
        if (timing != "optimal" && timing != "feed")
            throw RobotError(child(field, "timing"), RRR_TRANSLATE_NOOP("rrr::RobotError", "must be optimal or feed, not '%1'"), {timing});
        p.feedTiming = timing == "feed";
    }
    if (v.contains("feed") && !v.at("feed").is_null()) p.feed_units_per_min = positive(v.at("feed"), child(field, "feed"));
    if (v.contains("pen")) {
        const std::string pen = text(v.at("pen"), child(field, "pen"));
        if (pen != "m" && pen != "z")
            throw RobotError(child(field, "pen"), RRR_TRANSLATE_NOOP("rrr::RobotError", "must be m (M3/M5) or z (Z too), not '%1'"), {pen});
        p.penFromZ = pen == "z";
    }
    if (v.contains("placement")) p.placement = placement(v.at("placement"), child(field, "placement"));
    return p;
}

json pathJson(const SessionPath& p) {
    json out{{"source", sourceName(p.source)}};
    if (p.source == SessionPath::Source::Shape) out["shape"] = shapeJson(p.shape);
    if (p.source == SessionPath::Source::Waypoints) {
        out["waypoints"] = json::array();
        for (const Pose& w : p.waypoints) out["waypoints"].push_back(poseJson(w));
    }
    if (p.source == SessionPath::Source::File) {
        out["file"] = p.file;
        if (!(p.placement == SessionPlacement{})) {
            out["placement"] = json{{"x", p.placement.x},
                                    {"y", p.placement.y},
                                    {"rotation", radToDeg(p.placement.rotation)},
                                    {"scale", p.placement.scale}};
        }
    }
    out["mode"] = p.mode ? json(p.mode->toString()) : json(nullptr);
    out["timing"] = p.feedTiming ? "feed" : "optimal";
    out["feed"] = p.feed_units_per_min ? json(*p.feed_units_per_min) : json(nullptr);
    out["pen"] = p.penFromZ ? "z" : "m";
    return out;
}

std::string name(const json& v, const std::string& field) {
    std::string n = text(v, field);
    if (n.empty()) throw RobotError(field, RRR_TRANSLATE_NOOP("rrr::RobotError", "must not be empty"));
    if (n.size() > kMaxNameLength)
        throw RobotError(field, RRR_TRANSLATE_NOOP("rrr::RobotError", "is longer than %1 bytes"), {std::to_string(kMaxNameLength)});
    return n;
}

Session parseSessionDocument(std::string_view bytes) {
    if (bytes.size() > kMaxSessionBytes)
        throw RobotError("file", RRR_TRANSLATE_NOOP("rrr::RobotError", "is larger than %1 bytes"), {std::to_string(kMaxSessionBytes)});
    const json doc = parseStrict(bytes);
    onlyKeys(doc, "", {"format", "version", "robot", "robotSource", "pose", "mode", "tool", "overlays", "namedPoses", "path", "view"});
    if (text(member(doc, "", "format"), "format") != kFormatName)
        throw RobotError("format", RRR_TRANSLATE_NOOP("rrr::RobotError", "must be \"%1\": this is not a session file"), {kFormatName});
    const json& version = member(doc, "", "version");
    if (!version.is_number_integer() || version.get<long long>() < 1)
        throw RobotError("version", RRR_TRANSLATE_NOOP("rrr::RobotError", "must be a whole number from 1"));
    if (version.get<long long>() > Session::kFormatVersion)
        throw RobotError("version", RRR_TRANSLATE_NOOP("rrr::RobotError", "%1 is newer than this program reads (%2)"),
                         {std::to_string(version.get<long long>()), std::to_string(Session::kFormatVersion)});

    Session s;
    // The robot in the robot-file format, checked by the robot-file reader itself.
    const json& robot = member(doc, "", "robot");
    if (!robot.is_object()) throw RobotError("robot", RRR_TRANSLATE_NOOP("rrr::RobotError", "must be a JSON object"));
    try {
        s.robot = parseRobot(robot.dump());
    } catch (const RobotError& e) {
        throw RobotError(e.field() == "file" ? std::string("robot") : "robot." + e.field(), e.problem(), e.args());
    }
    if (doc.contains("robotSource")) s.robotSource = text(doc.at("robotSource"), "robotSource");
    s.pose = pose(member(doc, "", "pose"), "pose");
    s.mode = mode(member(doc, "", "mode"), "mode");
    if (doc.contains("tool")) {
        s.tool = text(doc.at("tool"), "tool");
        if (s.tool.empty()) throw RobotError("tool", RRR_TRANSLATE_NOOP("rrr::RobotError", "must not be empty"));
        if (s.tool != "P" && !s.robot.tool(s.tool)) {
            std::string names = "P";
            for (const ToolPoint& t : s.robot.tools()) names.append(", ").append(t.name);
            throw RobotError("tool", RRR_TRANSLATE_NOOP("rrr::RobotError", "the robot has no tool point '%1' (it has: %2)"),
                             {s.tool, names});
        }
    }
    if (doc.contains("overlays")) {
        const json& o = doc.at("overlays");
        if (!o.is_object()) throw RobotError("overlays", RRR_TRANSLATE_NOOP("rrr::RobotError", "must be a JSON object"));
        for (auto it = o.begin(); it != o.end(); ++it) s.overlays.emplace_back(it.key(), boolean(it.value(), child("overlays", it.key())));
    }
    if (doc.contains("namedPoses")) {
        const json& list = doc.at("namedPoses");
        if (!list.is_array()) throw RobotError("namedPoses", RRR_TRANSLATE_NOOP("rrr::RobotError", "must be an array"));
        if (list.size() > kMaxNamedPoses)
            throw RobotError("namedPoses", RRR_TRANSLATE_NOOP("rrr::RobotError", "has more than %1 entries"), {std::to_string(kMaxNamedPoses)});
        for (std::size_t i = 0; i < list.size(); ++i) {
            const std::string f = item("namedPoses", i);
            onlyKeys(list[i], f, {"name", "pose", "mode"});
            s.namedPoses.push_back(NamedPose{name(member(list[i], f, "name"), child(f, "name")), pose(member(list[i], f, "pose"), child(f, "pose")),
                                             mode(member(list[i], f, "mode"), child(f, "mode"))});
        }
    }
    if (doc.contains("path")) s.path = path(doc.at("path"), "path");
    if (doc.contains("view") && !doc.at("view").is_null()) {
        const json& v = doc.at("view");
        onlyKeys(v, "view", {"center", "scale"});
        SessionView view;
        view.centre = point(member(v, "view", "center"), "view.center");
        view.scale_px_per_unit = positive(member(v, "view", "scale"), "view.scale");
        s.view = view;
    }
    return s;
}

}  // namespace

Session parseSession(std::string_view bytes) {
    try {
        return parseSessionDocument(bytes);
    } catch (const FieldError& e) {
        throw RobotError(e.field(), e.problem(), e.args());
    }
}

std::string sessionToJson(const Session& s) {
    json doc;
    doc["format"] = kFormatName;
    doc["version"] = Session::kFormatVersion;
    doc["robot"] = json::parse(robotToJson(s.robot));
    doc["robotSource"] = s.robotSource;
    doc["pose"] = poseJson(s.pose);
    doc["mode"] = s.mode.toString();
    doc["tool"] = s.tool;
    doc["overlays"] = json::object();
    for (const auto& [key, on] : s.overlays) doc["overlays"][key] = on;
    doc["namedPoses"] = json::array();
    for (const NamedPose& p : s.namedPoses)
        doc["namedPoses"].push_back(json{{"name", p.name}, {"pose", poseJson(p.pose)}, {"mode", p.mode.toString()}});
    doc["path"] = pathJson(s.path);
    doc["view"] = s.view ? json{{"center", {s.view->centre.x(), s.view->centre.y()}}, {"scale", s.view->scale_px_per_unit}}
                         : json(nullptr);
    // Invalid UTF-8 in a name is written with replacement characters rather than refused.
    return doc.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

Session loadSessionFile(const std::string& path) {
    const std::string bytes = readTextFile(path, kMaxSessionBytes, "a session file");
    try {
        return parseSession(bytes);
    } catch (const RobotError& e) {
        throw RobotError(e.field(), e.problem(), e.args(), path);
    }
}

void saveSessionFile(const std::string& path, const Session& session) {
    const std::string bytes = sessionToJson(session);
    writeTextFileVerified(path, bytes);
    try {
        static_cast<void>(parseSession(bytes));
    } catch (const RobotError& e) {
        throw RobotError("file", RRR_TRANSLATE_NOOP("rrr::RobotError", "'%1' was written but does not read back: %2"),
                         {path, e.what()});
    }
}

}  // namespace rrr

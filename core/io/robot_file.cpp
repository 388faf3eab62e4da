#include "robot_file.h"

#include "json_error.h"
#include "presets_data.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace rrr {

namespace {

using nlohmann::json;

const json& member(const json& doc, const char* key) {
    if (!doc.contains(key)) throw RobotError(key, RRR_TRANSLATE_NOOP("rrr::RobotError", "missing"));
    return doc.at(key);
}

// A key as a field name: an empty key would leave the message without one.
std::string keyField(const std::string& key) { return key.empty() ? "\"\"" : key; }

double number(const json& v, const std::string& field) {
    if (!v.is_number()) throw RobotError(field, RRR_TRANSLATE_NOOP("rrr::RobotError", "must be a number, got %1"), {v.type_name()});
    const double d = v.get<double>();
    if (!std::isfinite(d)) throw RobotError(field, RRR_TRANSLATE_NOOP("rrr::RobotError", "must be finite"));
    return d;
}

const json& array(const json& v, const std::string& field, std::size_t n) {
    if (!v.is_array()) throw RobotError(field, RRR_TRANSLATE_NOOP("rrr::RobotError", "must be an array of %1"), {std::to_string(n)});
    if (v.size() != n)
        throw RobotError(field, RRR_TRANSLATE_NOOP("rrr::RobotError", "must have %1 entries, has %2"),
                         {std::to_string(n), std::to_string(v.size())});
    return v;
}

std::array<double, 3> lengths(const json& doc, const char* key) {
    const json& a = array(member(doc, key), key, 3);
    std::array<double, 3> out{};
    for (int i = 0; i < 3; ++i) out[i] = number(a[i], std::string(key) + "[" + std::to_string(i) + "]");
    return out;
}

std::array<Vec2, 3> points(const json& doc, const char* key) {
    const json& a = array(member(doc, key), key, 3);
    std::array<Vec2, 3> out;
    for (int i = 0; i < 3; ++i) {
        const std::string field = std::string(key) + "[" + std::to_string(i) + "]";
        const json& p = array(a[i], field, 2);
        out[i] = Vec2(number(p[0], field + "[0]"), number(p[1], field + "[1]"));
    }
    return out;
}

std::string text(const json& doc, const char* key, const std::string& fallback) {
    if (!doc.contains(key)) return fallback;
    if (!doc.at(key).is_string()) throw RobotError(key, RRR_TRANSLATE_NOOP("rrr::RobotError", "must be a string"));
    return doc.at(key).get<std::string>();
}

// "tools": {"pen": [x, y], ...}, in the platform frame relative to P.
std::vector<ToolPoint> tools(const json& v) {
    if (!v.is_object()) throw RobotError("tools", RRR_TRANSLATE_NOOP("rrr::RobotError", "must be an object of named [x, y] points"));
    std::vector<ToolPoint> out;
    for (auto it = v.begin(); it != v.end(); ++it) {
        const std::string field = "tools." + keyField(it.key());
        const json& p = array(it.value(), field, 2);
        out.push_back({it.key(), Vec2(number(p[0], field + "[0]"), number(p[1], field + "[1]"))});
    }
    return out;
}

}  // namespace

Robot parseRobot(const std::string& jsonText) {
    json doc;
    // JSON allows a key twice and the parser keeps the last one; in a robot file that is
    // almost certainly a mistake, so it is reported.
    std::vector<std::set<std::string>> keysAtDepth;
    const json::parser_callback_t noDuplicates = [&](int, json::parse_event_t event, json& parsed) {
        if (event == json::parse_event_t::object_start) keysAtDepth.emplace_back();
        else if (event == json::parse_event_t::object_end && !keysAtDepth.empty()) keysAtDepth.pop_back();
        else if (event == json::parse_event_t::key && !keysAtDepth.empty()) {
            const std::string key = parsed.get<std::string>();
            if (!keysAtDepth.back().insert(key).second)
                throw RobotError(keyField(key), RRR_TRANSLATE_NOOP("rrr::RobotError", "given twice"));
        }
        return true;
    };
    try {
        doc = json::parse(jsonText, noDuplicates);
    } catch (const json::exception& e) {  // syntax errors and out-of-range numbers
        throw RobotError("file", RRR_TRANSLATE_NOOP("rrr::RobotError", "not valid JSON (%1)"),
                         {io_detail::jsonErrorText(e)});
    }
    if (!doc.is_object()) throw RobotError("file", RRR_TRANSLATE_NOOP("rrr::RobotError", "must hold a JSON object"));
    static const std::set<std::string> known = {"name", "units", "base", "crank", "link", "platform", "tools"};
    for (auto it = doc.begin(); it != doc.end(); ++it)
        if (!known.count(it.key())) throw RobotError(keyField(it.key()), RRR_TRANSLATE_NOOP("rrr::RobotError", "unknown key"));
    Robot robot(text(doc, "name", "unnamed"), text(doc, "units", "units"), points(doc, "base"), lengths(doc, "crank"),
                lengths(doc, "link"), points(doc, "platform"));
    if (doc.contains("tools")) robot.setTools(tools(doc.at("tools")));
    return robot;
}

std::string robotToJson(const Robot& robot) {
    json doc;
    doc["name"] = robot.name();
    doc["units"] = robot.units();
    for (int i = 0; i < 3; ++i) {
        doc["base"].push_back({robot.base(i).x(), robot.base(i).y()});
        doc["crank"].push_back(robot.crank(i));
        doc["link"].push_back(robot.link(i));
        doc["platform"].push_back({robot.platform(i).x(), robot.platform(i).y()});
    }
    for (const ToolPoint& t : robot.tools()) doc["tools"][t.name] = {t.offset.x(), t.offset.y()};
    return doc.dump(2) + "\n";
}

Robot loadRobotFile(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw RobotError("file", RRR_TRANSLATE_NOOP("rrr::RobotError", "'%1' is a directory, not a robot file"), {path});
    // Devices and pipes (/dev/zero, a FIFO) would be read forever or block: only files.
    const auto status = std::filesystem::status(path, ec);
    if (!ec && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
        throw RobotError("file", RRR_TRANSLATE_NOOP("rrr::RobotError", "'%1' is not a regular file"), {path});
    std::ifstream in(path, std::ios::binary);
    if (!in) throw RobotError("file", RRR_TRANSLATE_NOOP("rrr::RobotError", "cannot open '%1'"), {path});
    // A robot file is a few hundred bytes; anything past 1 MiB is not one.
    constexpr std::size_t kMaxBytes = 1 << 20;
    std::string text(kMaxBytes + 1, '\0');
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    if (in.bad()) throw RobotError("file", RRR_TRANSLATE_NOOP("rrr::RobotError", "cannot read '%1'"), {path});
    text.resize(static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxBytes)
        throw RobotError("file", RRR_TRANSLATE_NOOP("rrr::RobotError", "'%1' is larger than 1 MiB, too large for a robot file"),
                         {path});
    try {
        return parseRobot(text);
    } catch (const RobotError& e) {
        throw RobotError(e.field(), e.problem(), e.args(), path);
    }
}

std::vector<std::string> presetNames() {
    std::vector<std::string> names;
    for (const auto& [name, text] : detail::presetTexts()) names.push_back(name);
    return names;
}

Robot presetRobot(const std::string& name) {
    for (const auto& [preset, text] : detail::presetTexts())
        if (preset == name) return parseRobot(text);
    std::string list;
    for (const auto& n : presetNames()) list += (list.empty() ? "" : ", ") + n;
    throw RobotError("robot", RRR_TRANSLATE_NOOP("rrr::RobotError", "unknown preset '%1' (presets: %2; or give a .json file path)"), {name, list});
}

Robot resolveRobot(const std::string& nameOrPath) {
    const bool isPath = nameOrPath.find('/') != std::string::npos ||
                        (nameOrPath.size() > 5 && nameOrPath.ends_with(".json"));
    return isPath ? loadRobotFile(nameOrPath) : presetRobot(nameOrPath);
}

}  // namespace rrr

#include "robot_file.h"

#include "json_fields.h"
#include "presets_data.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace rrr {

namespace {

using nlohmann::json;
using namespace json_fields;

std::array<double, 3> lengths(const json& doc, const char* key) {
    const json& a = array(member(doc, "", key), key, 3);
    std::array<double, 3> out{};
    for (std::size_t i = 0; i < 3; ++i) out[i] = number(a[i], item(key, i));
    return out;
}

std::array<Vec2, 3> points(const json& doc, const char* key) {
    const json& a = array(member(doc, "", key), key, 3);
    std::array<Vec2, 3> out;
    for (std::size_t i = 0; i < 3; ++i) out[i] = point(a[i], item(key, i));
    return out;
}

std::string textOr(const json& doc, const char* key, const std::string& fallback) {
    return doc.contains(key) ? text(doc.at(key), key) : fallback;
}

// "tools": {"pen": [x, y], ...}, in the platform frame relative to P.
std::vector<ToolPoint> tools(const json& v) {
    if (!v.is_object()) throw RobotError("tools", RRR_TRANSLATE_NOOP("rrr::RobotError", "must be an object of named [x, y] points"));
    std::vector<ToolPoint> out;
    for (auto it = v.begin(); it != v.end(); ++it) out.push_back({it.key(), point(it.value(), "tools." + keyField(it.key()))});
    return out;
}

Robot parseRobotDocument(const std::string& jsonText) {
    // JSON allows a key twice and the parser keeps the last one; in a robot file that is
    // almost certainly a mistake, so it is reported.
    const json doc = parseStrict(jsonText);
    onlyKeys(doc, "", {"name", "units", "base", "crank", "link", "platform", "tools"});
    Robot robot(textOr(doc, "name", "unnamed"), textOr(doc, "units", "units"), points(doc, "base"), lengths(doc, "crank"),
                lengths(doc, "link"), points(doc, "platform"));
    if (doc.contains("tools")) robot.setTools(tools(doc.at("tools")));
    return robot;
}

}  // namespace

Robot parseRobot(const std::string& jsonText) {
    try {
        return parseRobotDocument(jsonText);
    } catch (const FieldError& e) {
        throw RobotError(e.field(), e.problem(), e.args());
    }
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

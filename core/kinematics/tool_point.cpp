#include "tool_point.h"

#include <cmath>

namespace rrr {

namespace {

Vec2 rotated(const Vec2& v, double phi) {
    const double c = std::cos(phi), s = std::sin(phi);
    return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

}  // namespace

Pose toolPose(const Pose& pose, const Vec2& offset) {
    const Vec2 d = rotated(offset, pose.phi);
    return Pose{pose.x + d.x(), pose.y + d.y(), pose.phi};
}

Pose platformPose(const Pose& tool, const Vec2& offset) {
    const Vec2 d = rotated(offset, tool.phi);
    return Pose{tool.x - d.x(), tool.y - d.y(), tool.phi};
}

Vec2 toolOffset(const Robot& robot, const std::string& name) {
    if (name.empty() || name == "P") return Vec2(0.0, 0.0);
    if (const ToolPoint* t = robot.tool(name)) return t->offset;
    std::string list = "P";
    for (const ToolPoint& t : robot.tools()) list.append(", ").append(t.name);
    throw RobotError("tool", RRR_TRANSLATE_NOOP("rrr::RobotError", "the robot has no tool point '%1' (it has: %2)"), {name, list});
}

Robot robotAtTool(const Robot& robot, const std::string& name) {
    const Vec2 t = toolOffset(robot, name);
    if (name.empty() || name == "P") return robot;
    std::array<Vec2, 3> base, platform;
    std::array<double, 3> crank{}, link{};
    for (int i = 0; i < 3; ++i) {
        base[i] = robot.base(i);
        crank[i] = robot.crank(i);
        link[i] = robot.link(i);
        platform[i] = robot.platform(i) - t;
    }
    Robot moved(robot.name(), robot.units(), base, crank, link, platform);
    std::vector<ToolPoint> tools;
    for (const ToolPoint& p : robot.tools()) tools.push_back({p.name, p.offset - t});
    moved.setTools(std::move(tools));
    return moved;
}

}  // namespace rrr

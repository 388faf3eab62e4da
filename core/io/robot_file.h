#pragma once
//! Robot description files (JSON) and the built-in presets.

#include "kinematics/robot.h"

#include <string>
#include <vector>

namespace rrr {

//! Parses a robot from JSON text; throws RobotError naming the field that is wrong
//! (missing, wrong count, non-numeric, NaN/Inf, non-positive, degenerate, unknown key).
Robot parseRobot(const std::string& jsonText);

//! JSON text of a robot (the same format parseRobot reads), full double precision.
std::string robotToJson(const Robot& robot);

//! Reads a robot file; throws RobotError (field "file") when it cannot be read.
Robot loadRobotFile(const std::string& path);

//! Names of the built-in presets: "thesis", "prototype".
std::vector<std::string> presetNames();

//! A preset by name; throws RobotError (field "robot") for an unknown name.
Robot presetRobot(const std::string& name);

//! A preset name or a file path (anything with '/' or ending in ".json" is a path).
Robot resolveRobot(const std::string& nameOrPath);

}  // namespace rrr

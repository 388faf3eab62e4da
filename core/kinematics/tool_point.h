#pragma once
//! Tool points: the pose of a platform point other than P, and a robot whose reference
//! point is moved there, so that every solver, path, check and view works at the tool
//! without knowing about it.
//!
//! With t the tool's offset in the platform frame, the tool is at T = P + R(φ)·t with the
//! platform's φ. A robot whose platform joints are b_i − t has its P at T: B_i = T + R(φ)·(b_i − t)
//! = P + R(φ)·b_i. Its cranks for a tool pose are the original robot's for the P pose.

#include "robot.h"

#include <string>

namespace rrr {

//! The pose of the point at `offset` (platform frame) when P is at `pose` (same φ).
Pose toolPose(const Pose& pose, const Vec2& offset);
//! P's pose when the point at `offset` is at `tool` (the inverse of toolPose).
Pose platformPose(const Pose& tool, const Vec2& offset);

//! `robot` with its reference point at tool `name` ("" or "P": `robot` itself): the platform
//! joints and the other tool points are given relative to the tool. Throws RobotError (field
//! "tool") naming the tools the robot has for an unknown name.
Robot robotAtTool(const Robot& robot, const std::string& name);

//! The offset of tool `name` of `robot` ("" or "P": zero); throws as robotAtTool.
Vec2 toolOffset(const Robot& robot, const std::string& name);

}  // namespace rrr

#pragma once
//! Where a marker's four corners are, in OpenCV's order: 0 top-left, 1 top-right,
//! 2 bottom-right, 3 bottom-left, seen with the marker's x axis to the right and its top
//! edge (+y side) up.

#include "camera_setup.h"
#include "kinematics/types.h"

#include <Eigen/Core>

#include <array>

namespace rrr::vision {

//! Corners of a square of side `size` centred at `center` with its x axis at `angle` [rad].
std::array<Eigen::Vector2d, 4> squareCorners(const Eigen::Vector2d& center, double angle, double size);

//! Base marker corners in the base frame (z = 0).
std::array<Eigen::Vector3d, 4> baseCorners(const BaseMarker& marker);
//! Platform marker corners in the platform frame (relative to P at φ = 0).
std::array<Eigen::Vector2d, 4> platformCorners(const PlatformMarker& marker);
//! Platform marker corners in the base frame for a platform pose, at the marker's height.
std::array<Eigen::Vector3d, 4> platformCorners(const PlatformMarker& marker, const Pose& pose);

}  // namespace rrr::vision

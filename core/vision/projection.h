#pragma once
//! The camera's projection: base-frame points to image pixels and back.

#include "camera_setup.h"

#include <Eigen/Core>

#include <vector>

namespace rrr::vision {

//! Where the camera stands: X_camera = rotation · X_base + translation.
struct CameraPose {
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    Eigen::Vector3d translation = Eigen::Vector3d::Zero();
    //! The camera's centre in the base frame.
    Eigen::Vector3d center() const { return -rotation.transpose() * translation; }
};

//! Pixel (distorted, as the camera sees it) of base-frame points.
std::vector<Eigen::Vector2d> projectPoints(const CameraModel& camera, const CameraPose& pose,
                                           const std::vector<Eigen::Vector3d>& points);

//! Pixels to undistorted normalised image coordinates (x/z, y/z in the camera frame).
std::vector<Eigen::Vector2d> normalisePixels(const CameraModel& camera, const std::vector<Eigen::Vector2d>& pixels);

//! The base-frame point where the ray of a normalised image point meets the plane z = height;
//! false when the ray runs parallel to it or meets it behind the camera.
bool intersectPlane(const CameraPose& pose, const Eigen::Vector2d& normalised, double height, Eigen::Vector3d& point);

}  // namespace rrr::vision

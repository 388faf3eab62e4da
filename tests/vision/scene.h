#pragma once
// A camera over the prototype robot (mm) for the vision tests and the benchmark: four base
// markers around the workspace, three platform markers 15 mm above the base plane.

#include "vision/camera_setup.h"
#include "vision/synthetic.h"

#include <Eigen/Geometry>

#include <cmath>
#include <random>

namespace rrr::vision::testing {

inline CameraModel sceneCamera() {
    CameraModel cam;
    cam.width = 1280;
    cam.height = 720;
    cam.matrix << 820, 0, 645.5, 0, 818, 356.25, 0, 0, 1;
    cam.distortion = {-0.11, 0.045, 0.0006, -0.0004, -0.004};
    return cam;
}

inline CameraSetup sceneSetup() {
    CameraSetup s;
    s.camera = sceneCamera();
    s.baseMarkers = {{0, {-250, -40}, 40}, {1, {250, -40}, 40}, {2, {250, 400}, 40}, {3, {-250, 400}, 40}};
    s.platformMarkers = {{10, {-55, 0}, 0.0, 30, 15},
                         {11, {32, -48}, 90 * std::numbers::pi / 180, 30, 15},
                         {12, {32, 48}, -30 * std::numbers::pi / 180, 30, 15}};
    return s;
}

//! Where the scene is looked at from: the workspace centre.
inline Eigen::Vector3d sceneTarget() { return {0, 180, 0}; }

//! A camera `distance` from the target, tilted by `tilt` [rad] from the vertical towards the
//! azimuth `azimuth` [rad].
inline CameraPose tiltedCamera(double tilt, double azimuth, double distance = 1000) {
    const Eigen::Vector3d dir(std::sin(tilt) * std::cos(azimuth), std::sin(tilt) * std::sin(azimuth), std::cos(tilt));
    return lookAt(sceneTarget() + distance * dir, sceneTarget());
}

//! A random platform pose around the workspace centre.
inline Pose randomPose(std::mt19937& rng) {
    std::uniform_real_distribution<double> x(-70, 70), y(120, 250), phi(-0.8, 0.8);
    return {x(rng), y(rng), phi(rng)};
}

}  // namespace rrr::vision::testing

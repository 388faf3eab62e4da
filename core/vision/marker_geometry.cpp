#include "marker_geometry.h"

#include <Eigen/Geometry>

#include <cmath>

namespace rrr::vision {

std::array<Eigen::Vector2d, 4> squareCorners(const Eigen::Vector2d& center, double angle, double size) {
    const double h = size / 2;
    const Eigen::Vector2d ux(std::cos(angle), std::sin(angle)), uy(-std::sin(angle), std::cos(angle));
    return {center - h * ux + h * uy, center + h * ux + h * uy, center + h * ux - h * uy, center - h * ux - h * uy};
}

std::array<Eigen::Vector3d, 4> baseCorners(const BaseMarker& marker) {
    std::array<Eigen::Vector3d, 4> out;
    const auto c = squareCorners(marker.center, 0.0, marker.size);
    for (int k = 0; k < 4; ++k) out[k] = Eigen::Vector3d(c[k].x(), c[k].y(), 0.0);
    return out;
}

std::array<Eigen::Vector2d, 4> platformCorners(const PlatformMarker& marker) {
    return squareCorners(marker.center, marker.angle, marker.size);
}

std::array<Eigen::Vector3d, 4> platformCorners(const PlatformMarker& marker, const Pose& pose) {
    const Eigen::Rotation2Dd rot(pose.phi);
    std::array<Eigen::Vector3d, 4> out;
    const auto c = platformCorners(marker);
    for (int k = 0; k < 4; ++k) {
        const Eigen::Vector2d p = Eigen::Vector2d(pose.x, pose.y) + rot * c[k];
        out[k] = Eigen::Vector3d(p.x(), p.y(), marker.height);
    }
    return out;
}

}  // namespace rrr::vision

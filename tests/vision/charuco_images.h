#pragma once
// Synthetic pictures of a ChArUco board for the camera calibration tests.

#include "scene.h"

#include "vision/image_cv.h"
#include "vision/markers.h"

#include <opencv2/aruco/charuco.hpp>

#include <string>
#include <utility>
#include <vector>

namespace rrr::vision::testing {

//! `count` views of a cols × rows board of `square` mm squares, lying in the base plane with
//! its top-left corner at the origin, from tilted cameras around it.
inline std::vector<std::pair<std::string, Image>> charucoViews(const CameraModel& camera, int cols, int rows, double square,
                                                               double marker, int count) {
    const auto board = cv::aruco::CharucoBoard::create(cols, rows, static_cast<float>(square), static_cast<float>(marker),
                                                       markerDictionary());
    constexpr int kPx = 80;  // per square
    PlanarTexture tex;
    board->draw(cv::Size(cols * kPx, rows * kPx), tex.image, 0, 1);
    const double pixel = square / kPx;
    tex.origin = Eigen::Vector3d(0, 0, 0);
    tex.du = Eigen::Vector3d(pixel, 0, 0);
    tex.dv = Eigen::Vector3d(0, -pixel, 0);
    const Eigen::Vector3d centre(cols * square / 2, -rows * square / 2, 0);
    const SyntheticCamera synth(camera);
    std::vector<std::pair<std::string, Image>> out;
    for (int i = 0; i < count; ++i) {
        const double tilt = degToRad(12.0 + 28.0 * (i % 4) / 3.0), azimuth = 2 * kPi * i / count;
        const double distance = 1.15 * cols * square;
        const Eigen::Vector3d dir(std::sin(tilt) * std::cos(azimuth), std::sin(tilt) * std::sin(azimuth), std::cos(tilt));
        // Aim off the centre now and then, so the board also covers the image's edges.
        const Eigen::Vector3d aim = centre + Eigen::Vector3d(1.6 * square * ((i % 3) - 1), 0.9 * square * ((i % 5) - 2), 0);
        RenderOptions opt;
        opt.seed = static_cast<unsigned>(100 + i);
        out.emplace_back("view" + std::to_string(i) + ".png", imageOf(synth.render(lookAt(aim + distance * dir, aim), {tex}, opt)));
    }
    return out;
}

}  // namespace rrr::vision::testing

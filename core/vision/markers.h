#pragma once
//! ArUco marker detection (DICT_4X4_50) with sub-pixel corners.

#include <Eigen/Core>
#include <opencv2/aruco/dictionary.hpp>
#include <opencv2/core.hpp>

#include <array>
#include <vector>

namespace rrr::vision {

//! One detected marker: its id and corners in image pixels, distorted (as seen), OpenCV's order.
struct DetectedMarker {
    int id = 0;
    std::array<Eigen::Vector2d, 4> corners;
};

//! Detects the markers of DICT_4X4_50 in an 8-bit grey or BGR image, corners refined to
//! sub-pixel accuracy. A marker id seen twice is dropped altogether (it cannot be told apart).
std::vector<DetectedMarker> detectMarkers(const cv::Mat& image);

//! The dictionary as OpenCV's type, for drawing sheets and boards.
cv::Ptr<cv::aruco::Dictionary> markerDictionary();

}  // namespace rrr::vision

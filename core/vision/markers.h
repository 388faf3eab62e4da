#pragma once
//! ArUco marker detection (DICT_4X4_50) with sub-pixel corners and each corner's σ.

#include "camera_setup.h"
#include "detected_marker.h"

#include <opencv2/aruco/dictionary.hpp>
#include <opencv2/core.hpp>

#include <vector>

namespace rrr::vision {

//! Detects the markers of DICT_4X4_50 in an 8-bit grey or BGR image with `settings`, corners
//! refined to sub-pixel accuracy. A marker id seen twice is dropped altogether (it cannot be
//! told apart).
std::vector<DetectedMarker> detectMarkers(const cv::Mat& image, const DetectorSettings& settings = {});

//! An 8-bit grey view of an 8-bit grey, BGR or BGRA image; empty for anything else.
cv::Mat greyOf(const cv::Mat& image);

//! The dictionary as OpenCV's type, for drawing sheets and boards.
cv::Ptr<cv::aruco::Dictionary> markerDictionary();

}  // namespace rrr::vision

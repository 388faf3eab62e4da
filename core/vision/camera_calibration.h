#pragma once
//! Camera intrinsics from pictures of a ChArUco board (cv::aruco::calibrateCameraCharuco).

#include "camera_setup.h"

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace rrr::vision {

struct CharucoBoardSpec {
    int cols = 0, rows = 0;  //!< squares
    double square = 0;       //!< side of a square (any unit; the intrinsics do not depend on it)
    double marker = 0;       //!< side of a marker, same unit
};

struct ImageCorners {
    std::string name;
    int corners = 0;      //!< ChArUco corners found (used when at least kMinCharucoCorners)
    double rmsPx = 0.0;   //!< its reprojection error after calibration (0 when not used)
};

struct CameraCalibration {
    bool ok = false;
    std::string message;  //!< why it failed
    CameraModel camera;
    double rmsPx = 0.0;   //!< overall reprojection error
    int imagesUsed = 0;
    std::vector<ImageCorners> images;
};

//! Fewest corners a picture must show to take part: fewer fix no homography reliably.
constexpr int kMinCharucoCorners = 8;

//! A reprojection error above this [px] means the pictures are not of the board described
//! (a good calibration stays well below 1 px).
constexpr double kMaxCalibrationRmsPx = 3.0;

//! Calibrates from named pictures (all one size) of the board; needs at least three usable.
CameraCalibration calibrateCharuco(const std::vector<std::pair<std::string, cv::Mat>>& images, const CharucoBoardSpec& board);

}  // namespace rrr::vision

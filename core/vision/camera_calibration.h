#pragma once
//! Camera intrinsics from pictures of a ChArUco board (cv::aruco::calibrateCameraCharuco).

#include "camera_setup.h"

#include "image.h"

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace rrr::vision {

struct CharucoBoardSpec {
    int cols = 0, rows = 0;  //!< squares
    double square = 0;       //!< side of a square (any unit; the intrinsics do not depend on it)
    double marker = 0;       //!< side of a marker, same unit
};

//! The board printed and calibrated with unless another is given: 7 × 5 squares of 30 mm,
//! markers of 22 mm (17 markers; fits an A4 page with its margins).
inline constexpr CharucoBoardSpec kDefaultCharucoBoard{7, 5, 30.0, 22.0};

//! What is wrong with a board description ("board: ...", "square: ...", "marker: ..."), or
//! nothing: 3..40 squares a side, at most 50 markers, marker below the square.
std::optional<std::string> charucoBoardProblem(const CharucoBoardSpec& board);

struct ImageCorners {
    std::string name;
    int markers = 0;      //!< board markers detected in it
    int corners = 0;      //!< ChArUco corners found (used when at least kMinCharucoCorners)
    double rmsPx = 0.0;   //!< its reprojection error after calibration (0 when not used)
};

//! How a calibration ended.
enum class CalibrationStatus {
    Ok,
    BadBoard,        //!< the board description is wrong (message names the value)
    MixedSizes,      //!< a picture is not the size of the first
    TooFewViews,     //!< fewer than three pictures show the board well enough
    NotConverged,    //!< the solver gave no finite camera
    NotTheBoard,     //!< the reprojection error is above kMaxCalibrationRmsPx
    Cancelled,       //!< the progress callback asked to stop
};

//! A calibration's outcome: `status` alone says how it ended; the camera and its error are
//! the result when it is Ok (and what was reached, for the report, when NotTheBoard).
struct [[nodiscard]] CameraCalibration {
    CalibrationStatus status = CalibrationStatus::BadBoard;
    std::string message;     //!< why it failed
    CameraModel camera;
    double rmsPx = 0.0;      //!< overall reprojection error
    int imagesUsed = 0;
    std::vector<ImageCorners> images;
    //! Standard deviations of fx, fy, cx, cy [px] as OpenCV estimates them from the residuals.
    std::array<double, 4> sigmaIntrinsics{};
};

//! Fewest corners a picture must show to take part: fewer fix no homography reliably.
constexpr int kMinCharucoCorners = 8;

//! A reprojection error above this [px] means the pictures are not of the board described
//! (a good calibration stays well below 1 px).
constexpr double kMaxCalibrationRmsPx = 3.0;

//! Called after each picture is searched (done of total) and once more before the solve
//! (total of total); returning false stops the calibration (status Cancelled).
using CalibrationProgress = std::function<bool(int done, int total)>;

//! Calibrates from named pictures (all one size) of the board; needs at least three usable.
CameraCalibration calibrateCharuco(const std::vector<std::pair<std::string, Image>>& images, const CharucoBoardSpec& board,
                                   const CalibrationProgress& progress = {});

}  // namespace rrr::vision

#include "camera_calibration.h"

#include "image_cv.h"
#include "markers.h"

#include <opencv2/aruco/charuco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>

namespace rrr::vision {

std::optional<std::string> charucoBoardProblem(const CharucoBoardSpec& b) {
    if (b.cols < 3 || b.rows < 3 || b.cols > 40 || b.rows > 40) return "board: COLS and ROWS must be 3..40";
    if (b.cols * b.rows / 2 > kDictionaryMarkers)
        return "board: " + std::to_string(b.cols) + "x" + std::to_string(b.rows) + " needs " + std::to_string(b.cols * b.rows / 2) +
               " markers, DICT_4X4_50 has 50";
    if (!(b.square > 0) || !std::isfinite(b.square)) return "square: must be positive";
    if (!(b.marker > 0) || !(b.marker < b.square)) return "marker: must be positive and smaller than the square";
    return std::nullopt;
}

CameraCalibration calibrateCharuco(const std::vector<std::pair<std::string, Image>>& images, const CharucoBoardSpec& spec,
                                   const CalibrationProgress& progress) {
    CameraCalibration out;
    if (std::optional<std::string> problem = charucoBoardProblem(spec)) {
        out.message = *problem;
        out.status = CalibrationStatus::BadBoard;
        return out;
    }
    const int total = static_cast<int>(images.size());
    const auto carryOn = [&](int done) {
        if (!progress || progress(done, total)) return true;
        out.status = CalibrationStatus::Cancelled;
        out.message = "cancelled";
        return false;
    };
    const auto board = cv::aruco::CharucoBoard::create(spec.cols, spec.rows, static_cast<float>(spec.square),
                                                       static_cast<float>(spec.marker), markerDictionary());
    std::vector<cv::Mat> allCorners, allIds;
    std::vector<std::size_t> used;
    cv::Size size;
    auto params = cv::aruco::DetectorParameters::create();
    for (std::size_t i = 0; i < images.size(); ++i) {
        const auto& [name, picture] = images[i];
        const cv::Mat image = matOf(picture);
        ImageCorners info;
        info.name = name;
        cv::Mat grey;
        if (image.empty()) {  // nothing to search; counted as a picture without the board
            out.images.push_back(info);
            if (!carryOn(static_cast<int>(i) + 1)) return out;
            continue;
        }
        if (image.channels() == 3) cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
        else if (image.channels() == 4) cv::cvtColor(image, grey, cv::COLOR_BGRA2GRAY);
        else grey = image;
        if (size.empty()) size = grey.size();
        if (grey.size() != size) {
            out.message = "'" + name + "' is " + std::to_string(grey.cols) + "x" + std::to_string(grey.rows) +
                          ", the first picture " + std::to_string(size.width) + "x" + std::to_string(size.height);
            out.status = CalibrationStatus::MixedSizes;
            return out;
        }
        std::vector<std::vector<cv::Point2f>> markerCorners;
        std::vector<int> ids;
        cv::aruco::detectMarkers(grey, markerDictionary(), markerCorners, ids, params);
        info.markers = static_cast<int>(ids.size());
        if (!ids.empty()) {
            cv::Mat corners, cornerIds;
            cv::aruco::interpolateCornersCharuco(markerCorners, ids, grey, board, corners, cornerIds);
            info.corners = corners.rows;
            if (corners.rows >= kMinCharucoCorners) {
                allCorners.push_back(corners);
                allIds.push_back(cornerIds);
                used.push_back(i);
            }
        }
        out.images.push_back(info);
        if (!carryOn(static_cast<int>(i) + 1)) return out;
    }
    out.imagesUsed = static_cast<int>(used.size());
    if (used.size() < 3) {
        out.message = "only " + std::to_string(used.size()) + " of " + std::to_string(images.size()) +
                      " pictures show at least " + std::to_string(kMinCharucoCorners) +
                      " board corners; at least 3 are needed (check --board, --square and --marker)";
        out.status = CalibrationStatus::TooFewViews;
        return out;
    }
    if (!carryOn(total)) return out;
    cv::Mat k, dist;
    std::vector<cv::Mat> rvecs, tvecs;
    cv::Mat stdIn, stdEx, perView;
    try {
        out.rmsPx = cv::aruco::calibrateCameraCharuco(allCorners, allIds, board, size, k, dist, rvecs, tvecs, stdIn, stdEx, perView);
    } catch (const cv::Exception& e) {
        // Degenerate views (the board seen edge on, all from one place) leave the solve singular.
        out.status = CalibrationStatus::NotConverged;
        out.message = std::string("the calibration did not converge (") + e.err + ")";
        return out;
    }
    for (std::size_t j = 0; j < used.size(); ++j) out.images[used[j]].rmsPx = perView.at<double>(static_cast<int>(j));
    for (int i = 0; i < 4 && i < static_cast<int>(stdIn.total()); ++i)
        out.sigmaIntrinsics[static_cast<std::size_t>(i)] = stdIn.at<double>(i);
    cv::cv2eigen(k, out.camera.matrix);
    for (int i = 0; i < 5; ++i) out.camera.distortion[static_cast<std::size_t>(i)] = static_cast<std::size_t>(i) < dist.total() ? dist.at<double>(i) : 0.0;
    out.camera.width = size.width;
    out.camera.height = size.height;
    if (!std::isfinite(out.rmsPx) || !out.camera.matrix.allFinite()) {
        out.status = CalibrationStatus::NotConverged;
        out.message = "the calibration did not converge";
    } else if (out.rmsPx > kMaxCalibrationRmsPx) {
        out.status = CalibrationStatus::NotTheBoard;
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.2f", out.rmsPx);
        out.message = std::string("reprojection error ") + buf +
                      " px: the pictures do not match the board (check --board, --square and --marker)";
    } else {
        out.status = CalibrationStatus::Ok;
    }
    return out;
}

}  // namespace rrr::vision

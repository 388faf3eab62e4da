#include "base_plane.h"

#include "marker_geometry.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include <algorithm>
#include <cmath>

namespace rrr::vision {

BasePlaneFit fitBasePlane(const CameraSetup& setup, const std::vector<DetectedMarker>& detected) {
    BasePlaneFit fit;
    std::vector<cv::Point3d> obj;
    std::vector<Eigen::Vector3d> objEigen;
    std::vector<Eigen::Vector2d> pixels;
    for (const BaseMarker& m : setup.baseMarkers) {
        const auto it = std::find_if(detected.begin(), detected.end(), [&m](const DetectedMarker& d) { return d.id == m.id; });
        if (it == detected.end()) {
            fit.missing.push_back(m.id);
            continue;
        }
        fit.seen.push_back(m.id);
        const auto corners = baseCorners(m);
        for (int k = 0; k < 4; ++k) {
            obj.emplace_back(corners[k].x(), corners[k].y(), 0.0);
            objEigen.push_back(corners[k]);
            pixels.push_back(it->corners[k]);
        }
    }
    if (static_cast<int>(fit.seen.size()) < kMinBaseMarkers) return fit;
    // PnP on undistorted normalised points: the same undistortion the platform uses.
    const auto norm = normalisePixels(setup.camera, pixels);
    std::vector<cv::Point2d> img;
    for (const auto& n : norm) img.emplace_back(n.x(), n.y());
    const cv::Mat k = cv::Mat::eye(3, 3, CV_64F);
    cv::Mat rvec, tvec;
    if (!cv::solvePnP(obj, img, k, cv::noArray(), rvec, tvec, false, cv::SOLVEPNP_IPPE)) return fit;
    cv::solvePnPRefineLM(obj, img, k, cv::noArray(), rvec, tvec,
                         cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 50, 1e-12));
    cv::Mat r;
    cv::Rodrigues(rvec, r);
    cv::cv2eigen(r, fit.pose.rotation);
    cv::cv2eigen(tvec, fit.pose.translation);
    // The markers face the camera: it must stand on their +z side.
    if (!(fit.pose.center().z() > 0)) return fit;
    const auto back = projectPoints(setup.camera, fit.pose, objEigen);
    double sum = 0;
    for (std::size_t i = 0; i < back.size(); ++i) sum += (back[i] - pixels[i]).squaredNorm();
    fit.rmsPx = std::sqrt(sum / static_cast<double>(back.size()));
    fit.ok = std::isfinite(fit.rmsPx);
    return fit;
}

}  // namespace rrr::vision

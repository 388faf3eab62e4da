#include "projection.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

namespace rrr::vision {

namespace {

cv::Mat cameraMatrix(const CameraModel& camera) {
    cv::Mat k;
    cv::eigen2cv(camera.matrix, k);
    return k;
}

cv::Mat distortion(const CameraModel& camera) {
    return cv::Mat(camera.distortion.size(), 1, CV_64F, const_cast<double*>(camera.distortion.data())).clone();
}

}  // namespace

std::vector<Eigen::Vector2d> projectPoints(const CameraModel& camera, const CameraPose& pose,
                                           const std::vector<Eigen::Vector3d>& points) {
    if (points.empty()) return {};
    std::vector<cv::Point3d> obj;
    obj.reserve(points.size());
    for (const auto& p : points) obj.emplace_back(p.x(), p.y(), p.z());
    cv::Mat r, rvec, tvec;
    cv::eigen2cv(pose.rotation, r);
    cv::Rodrigues(r, rvec);
    cv::eigen2cv(pose.translation, tvec);
    std::vector<cv::Point2d> img;
    cv::projectPoints(obj, rvec, tvec, cameraMatrix(camera), distortion(camera), img);
    std::vector<Eigen::Vector2d> out;
    out.reserve(img.size());
    for (const auto& q : img) out.emplace_back(q.x, q.y);
    return out;
}

std::vector<Eigen::Vector2d> normalisePixels(const CameraModel& camera, const std::vector<Eigen::Vector2d>& pixels) {
    if (pixels.empty()) return {};
    std::vector<cv::Point2d> in, out;
    in.reserve(pixels.size());
    for (const auto& p : pixels) in.emplace_back(p.x(), p.y());
    // More iterations than the default five: strong barrel distortion at the image corners
    // needs them to converge below a hundredth of a pixel.
    cv::undistortPoints(in, out, cameraMatrix(camera), distortion(camera), cv::noArray(), cv::noArray(),
                        cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 40, 1e-12));
    std::vector<Eigen::Vector2d> result;
    result.reserve(out.size());
    for (const auto& q : out) result.emplace_back(q.x, q.y);
    return result;
}

bool intersectPlane(const CameraPose& pose, const Eigen::Vector2d& normalised, double height, Eigen::Vector3d& point) {
    const Eigen::Vector3d origin = pose.center();
    const Eigen::Vector3d dir = pose.rotation.transpose() * Eigen::Vector3d(normalised.x(), normalised.y(), 1.0);
    if (std::abs(dir.z()) < 1e-12) return false;
    const double s = (height - origin.z()) / dir.z();
    if (!(s > 0)) return false;
    point = origin + s * dir;
    return true;
}

}  // namespace rrr::vision

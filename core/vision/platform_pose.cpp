#include "platform_pose.h"

#include "marker_geometry.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace rrr::vision {

PlatformFit fitPlatform(const CameraSetup& setup, const CameraPose& camera, const std::vector<DetectedMarker>& detected) {
    PlatformFit fit;
    std::vector<Eigen::Vector2d> model, pixels;
    std::vector<double> heights;
    std::vector<const PlatformMarker*> owners;
    for (const PlatformMarker& m : setup.platformMarkers) {
        const auto it = std::find_if(detected.begin(), detected.end(), [&m](const DetectedMarker& d) { return d.id == m.id; });
        if (it == detected.end()) {
            fit.missing.push_back(m.id);
            continue;
        }
        fit.seen.push_back(m.id);
        const auto corners = platformCorners(m);
        for (int k = 0; k < 4; ++k) {
            model.push_back(corners[k]);
            pixels.push_back(it->corners[k]);
            heights.push_back(m.height);
        }
    }
    if (fit.seen.empty()) return fit;
    const auto norm = normalisePixels(setup.camera, pixels);
    const std::size_t n = model.size();
    std::vector<Eigen::Vector2d> measured(n);
    for (std::size_t i = 0; i < n; ++i) {
        Eigen::Vector3d p;
        if (!intersectPlane(camera, norm[i], heights[i], p)) return fit;
        measured[i] = p.head<2>();
    }
    // Rigid 2-D fit: measured ≈ P + R(φ)·model.
    Eigen::Vector2d qMean = Eigen::Vector2d::Zero(), pMean = Eigen::Vector2d::Zero();
    for (std::size_t i = 0; i < n; ++i) {
        qMean += model[i];
        pMean += measured[i];
    }
    qMean /= static_cast<double>(n);
    pMean /= static_cast<double>(n);
    double sxx = 0, sxy = 0, spread = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector2d q = model[i] - qMean, p = measured[i] - pMean;
        sxx += q.dot(p);
        sxy += q.x() * p.y() - q.y() * p.x();
        spread += q.squaredNorm();
    }
    const double phi = std::atan2(sxy, sxx);
    const Eigen::Matrix2d rot = Eigen::Rotation2Dd(phi).toRotationMatrix();
    const Eigen::Vector2d origin = pMean - rot * qMean;
    fit.pose = Pose{origin.x(), origin.y(), wrapPi(phi)};

    double sum = 0, worst = 0;
    std::vector<Eigen::Vector3d> fitted(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector2d f = origin + rot * model[i];
        const double r2 = (f - measured[i]).squaredNorm();
        sum += r2;
        worst = std::max(worst, std::sqrt(r2));
        fitted[i] = Eigen::Vector3d(f.x(), f.y(), heights[i]);
    }
    const auto back = projectPoints(setup.camera, camera, fitted);
    double sumPx = 0;
    for (std::size_t i = 0; i < n; ++i) sumPx += (back[i] - pixels[i]).squaredNorm();
    const double dof = std::max(1.0, 2.0 * static_cast<double>(n) - 3.0);
    const double sigma = std::sqrt(sum / dof);
    fit.error.rms = std::sqrt(sum / static_cast<double>(n));
    fit.error.max = worst;
    fit.error.rmsPx = std::sqrt(sumPx / static_cast<double>(n));
    const double sigmaCentroid = sigma / std::sqrt(static_cast<double>(n));
    const double sigmaPhi = spread > 0 ? sigma / std::sqrt(spread) : 0.0;
    const Eigen::Vector2d g = rot * Eigen::Vector2d(-qMean.y(), qMean.x());
    Eigen::Matrix3d& cov = fit.error.covariance;
    cov.setZero();
    cov.topLeftCorner<2, 2>() = sigmaCentroid * sigmaCentroid * Eigen::Matrix2d::Identity() + sigmaPhi * sigmaPhi * g * g.transpose();
    cov.block<2, 1>(0, 2) = -sigmaPhi * sigmaPhi * g;
    cov.block<1, 2>(2, 0) = -sigmaPhi * sigmaPhi * g.transpose();
    cov(2, 2) = sigmaPhi * sigmaPhi;
    fit.error.sigmaX = std::sqrt(cov(0, 0));
    fit.error.sigmaY = std::sqrt(cov(1, 1));
    fit.error.sigmaPhi = sigmaPhi;
    fit.ok = std::isfinite(fit.pose.x) && std::isfinite(fit.pose.y) && std::isfinite(fit.pose.phi);
    return fit;
}

}  // namespace rrr::vision

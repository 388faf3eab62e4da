// The platform fit's covariance against the scatter of many noisy fits of one pose.
#include "scene.h"

#include "vision/marker_geometry.h"
#include "vision/platform_pose.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

namespace rrr::vision {
namespace {

TEST(PoseCovariance, MatchesTheScatterOfNoisyFits) {
    CameraSetup setup = testing::sceneSetup();
    // Markers off P, so that x, y and φ correlate.
    for (auto& m : setup.platformMarkers) m.center += Eigen::Vector2d(40, 40);
    const CameraPose cam = testing::tiltedCamera(degToRad(10), 0.3);
    const Pose truth{20, 190, 0.6};
    std::mt19937 rng(17);
    std::normal_distribution<double> noise(0.0, 0.3);
    const int n = 2000;
    std::vector<Eigen::Vector3d> poses;
    Eigen::Matrix3d predicted = Eigen::Matrix3d::Zero();
    for (int k = 0; k < n; ++k) {
        std::vector<DetectedMarker> seen;
        for (const auto& m : setup.platformMarkers) {
            const auto corners = platformCorners(m, truth);
            const auto px = projectPoints(setup.camera, cam, {corners.begin(), corners.end()});
            DetectedMarker d;
            d.id = m.id;
            for (int c = 0; c < 4; ++c) d.corners[c] = px[c] + Eigen::Vector2d(noise(rng), noise(rng));
            seen.push_back(d);
        }
        const PlatformFit fit = fitPlatform(setup, cam, seen);
        ASSERT_TRUE(fit.ok);
        poses.emplace_back(fit.pose.x, fit.pose.y, fit.pose.phi);
        predicted += fit.error.covariance / n;
        EXPECT_DOUBLE_EQ(fit.error.sigmaX * fit.error.sigmaX, fit.error.covariance(0, 0));
        EXPECT_DOUBLE_EQ(fit.error.sigmaPhi * fit.error.sigmaPhi, fit.error.covariance(2, 2));
    }
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& p : poses) mean += p / n;
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    for (const auto& p : poses) scatter += (p - mean) * (p - mean).transpose() / (n - 1);
    // Variances within 25 % (the fit treats the points on the plane as equally noisy, which a
    // tilted camera does not quite make them), and the x–φ, y–φ correlations' signs and sizes.
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(predicted(i, i) / scatter(i, i), 1.0, 0.25) << i;
    double correlated = 0;
    for (int i = 0; i < 2; ++i) {
        const double rp = predicted(i, 2) / std::sqrt(predicted(i, i) * predicted(2, 2));
        const double rs = scatter(i, 2) / std::sqrt(scatter(i, i) * scatter(2, 2));
        EXPECT_NEAR(rp, rs, 0.1) << i;
        correlated += rs * rs;
    }
    // The check means something: P and φ are clearly correlated here.
    EXPECT_GT(std::sqrt(correlated), 0.5);
}

}  // namespace
}  // namespace rrr::vision

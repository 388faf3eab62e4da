// The pose from every corner at once: outliers dropped and named, the covariance from the
// residuals against the scatter of many noisy fits.
#include "scene.h"

#include "vision/joint_pose.h"
#include "vision/marker_geometry.h"
#include "vision/markers.h"
#include "vision/measure.h"

#include <gtest/gtest.h>

namespace rrr::vision {
namespace {

using testing::sceneSetup;
using testing::tiltedCamera;

std::vector<DetectedMarker> projected(const CameraSetup& setup, const CameraPose& cam, const Pose& truth) {
    std::vector<DetectedMarker> out;
    const auto add = [&](int id, const std::array<Eigen::Vector3d, 4>& corners) {
        const auto px = projectPoints(setup.camera, cam, {corners.begin(), corners.end()});
        DetectedMarker d;
        d.id = id;
        for (int k = 0; k < 4; ++k) d.corners[k] = px[k];
        out.push_back(d);
    };
    for (const auto& m : setup.baseMarkers) add(m.id, baseCorners(m));
    for (const auto& m : setup.platformMarkers) add(m.id, platformCorners(m, truth));
    return out;
}

TEST(JointPose, AMarkerThatDisagreesIsDroppedAndNamed) {
    const CameraSetup setup = sceneSetup();
    const SyntheticCamera synth(setup.camera);
    const CameraPose cam = tiltedCamera(degToRad(15), 0.4);
    const Pose truth{-20, 190, 0.4};
    const auto found = detectMarkers(synth.render(cam, sceneTextures(setup, truth)));
    ASSERT_EQ(found.size(), 7u);
    for (const int id : {2, 0}) {
        auto moved = found;
        for (auto& d : moved)
            if (d.id == id)
                for (auto& c : d.corners) c += Eigen::Vector2d(4, -3);  // a marker peeled and stuck back askew
        const Measurement m = measureMarkers(setup, moved);
        ASSERT_EQ(m.status, MeasureStatus::Ok) << m.message;
        ASSERT_EQ(m.dropped.size(), 1u) << id << ": " << m.note;
        EXPECT_EQ(m.dropped[0].id, id);
        EXPECT_GT(m.dropped[0].rmsPx, 3.0);
        EXPECT_NE(m.note.find("marker " + std::to_string(id) + " dropped"), std::string::npos) << m.note;
        EXPECT_LT(std::hypot(m.platform.pose.x - truth.x, m.platform.pose.y - truth.y), 0.2) << id;
        EXPECT_LT(std::abs(wrapPi(m.platform.pose.phi - truth.phi)), degToRad(0.1)) << id;
    }
    // Untouched, nothing is dropped.
    const Measurement clean = measureMarkers(setup, found);
    ASSERT_EQ(clean.status, MeasureStatus::Ok);
    EXPECT_TRUE(clean.dropped.empty());
    EXPECT_TRUE(clean.note.empty());
}

TEST(JointPose, PlatformMarkersAreNeverDropped) {
    const CameraSetup setup = sceneSetup();
    const CameraPose cam = tiltedCamera(degToRad(10), 0.2);
    auto seen = projected(setup, cam, Pose{0, 200, 0});
    for (auto& d : seen)
        if (d.id == 10)
            for (auto& c : d.corners) c += Eigen::Vector2d(6, 0);
    const JointFit fit = fitJoint(setup, cam, Pose{0, 200, 0}, seen);
    ASSERT_TRUE(fit.ok);
    for (const auto& d : fit.dropped) EXPECT_LT(d.id, 10) << "platform marker " << d.id << " dropped";
}

TEST(JointPose, CovarianceMatchesTheScatterOfNoisyFits) {
    CameraSetup setup = sceneSetup();
    const CameraPose cam = tiltedCamera(degToRad(20), 0.3);
    const Pose truth{20, 190, 0.6};
    std::mt19937 rng(23);
    const double sigma = 0.3;
    std::normal_distribution<double> noise(0.0, sigma);
    const int n = 400;
    std::vector<Eigen::Vector3d> poses;
    Eigen::Matrix3d predicted = Eigen::Matrix3d::Zero();
    const auto exact = projected(setup, cam, truth);
    for (int k = 0; k < n; ++k) {
        auto seen = exact;
        for (auto& d : seen)
            for (int c = 0; c < 4; ++c) {
                d.corners[c] += Eigen::Vector2d(noise(rng), noise(rng));
                d.sigmaPx[c] = sigma;
            }
        const JointFit fit = fitJoint(setup, cam, truth, seen);
        ASSERT_TRUE(fit.ok);
        ASSERT_TRUE(fit.dropped.empty());
        poses.emplace_back(fit.pose.x, fit.pose.y, fit.pose.phi);
        predicted += fit.error.covariance / n;
        EXPECT_NEAR(fit.error.sigmaX * fit.error.sigmaX, fit.error.covariance(0, 0), 1e-15);
    }
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& p : poses) mean += p / n;
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    for (const auto& p : poses) scatter += (p - mean) * (p - mean).transpose() / (n - 1);
    // The camera's own uncertainty is in the prediction: the variances agree within 25 %.
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(predicted(i, i) / scatter(i, i), 1.0, 0.25) << i;
    // And the mean is on the truth.
    EXPECT_NEAR(mean.x(), truth.x, 4 * std::sqrt(scatter(0, 0) / n));
    EXPECT_NEAR(mean.y(), truth.y, 4 * std::sqrt(scatter(1, 1) / n));
}

}  // namespace
}  // namespace rrr::vision

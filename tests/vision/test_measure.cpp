// Platform pose from synthetic frames: accuracy over random poses and camera tilts, the
// error estimate, and the status when markers are missing.
#include "scene.h"

#include "io/robot_file.h"
#include "vision/image_cv.h"
#include "vision/marker_geometry.h"
#include "vision/markers.h"
#include "vision/measure.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace rrr::vision {
namespace {

using testing::randomPose;
using testing::sceneSetup;
using testing::tiltedCamera;

double angleError(double a, double b) { return std::abs(wrapPi(a - b)); }

bool allInView(const CameraSetup& setup, const CameraPose& cam, const Pose& pose) {
    std::vector<Eigen::Vector3d> pts;
    for (const auto& m : setup.baseMarkers)
        for (const auto& c : baseCorners(m)) pts.push_back(c);
    for (const auto& m : setup.platformMarkers)
        for (const auto& c : platformCorners(m, pose)) pts.push_back(c);
    for (const auto& p : projectPoints(setup.camera, cam, pts))
        if (p.x() < 20 || p.y() < 20 || p.x() > setup.camera.width - 20 || p.y() > setup.camera.height - 20) return false;
    return true;
}

TEST(Measure, SyntheticCornersMatchTheirProjection) {
    // The renderer and the detector agree to a small fraction of a pixel: otherwise the
    // accuracy test below would measure the renderer.
    const CameraSetup setup = sceneSetup();
    const SyntheticCamera synth(setup.camera);
    const CameraPose cam = tiltedCamera(0.3, 1.0);
    const Pose pose{10, 200, 0.2};
    const auto found = detectMarkers(synth.render(cam, sceneTextures(setup, pose)));
    ASSERT_EQ(found.size(), 7u);
    double worst = 0;
    for (const auto& d : found) {
        std::vector<Eigen::Vector3d> corners;
        for (const auto& m : setup.baseMarkers)
            if (m.id == d.id) for (const auto& c : baseCorners(m)) corners.push_back(c);
        for (const auto& m : setup.platformMarkers)
            if (m.id == d.id) for (const auto& c : platformCorners(m, pose)) corners.push_back(c);
        ASSERT_EQ(corners.size(), 4u) << "marker " << d.id;
        const auto expected = projectPoints(setup.camera, cam, corners);
        for (int k = 0; k < 4; ++k) worst = std::max(worst, (expected[k] - d.corners[k]).norm());
    }
    EXPECT_LT(worst, 0.3) << "px";
}

TEST(Measure, AccurateOverRandomPosesAndTilts) {
    const Robot robot = presetRobot("prototype");
    const CameraSetup setup = sceneSetup();
    const SyntheticCamera synth(setup.camera);
    std::mt19937 rng(20261216);
    std::uniform_real_distribution<double> tilt(0.0, degToRad(30.0)), azimuth(-kPi, kPi);
    const double tolPos = 1e-3 * robot.size(), tolPhi = degToRad(0.1);
    double worstPos = 0, worstPhi = 0, maxTilt = 0;
    int frames = 0;
    for (int trial = 0; frames < 40 && trial < 400; ++trial) {
        const double t = trial == 0 ? degToRad(30.0) : tilt(rng);
        const CameraPose cam = tiltedCamera(t, azimuth(rng));
        const Pose truth = randomPose(rng);
        if (!allInView(setup, cam, truth)) continue;
        ++frames;
        maxTilt = std::max(maxTilt, t);
        RenderOptions opt;
        opt.seed = static_cast<unsigned>(trial + 1);
        const Measurement m = measureImage(setup, imageOf(synth.render(cam, sceneTextures(setup, truth), opt)));
        ASSERT_EQ(m.status, MeasureStatus::Ok) << m.message;
        const double ePos = std::hypot(m.platform.pose.x - truth.x, m.platform.pose.y - truth.y);
        const double ePhi = angleError(m.platform.pose.phi, truth.phi);
        EXPECT_LE(ePos, tolPos) << "trial " << trial << " tilt " << radToDeg(t) << "°";
        EXPECT_LE(ePhi, tolPhi) << "trial " << trial << " tilt " << radToDeg(t) << "°";
        worstPos = std::max(worstPos, ePos);
        worstPhi = std::max(worstPhi, ePhi);
        // The estimate is of the order of the true error: within a factor of 10 above it
        // is the useful range; it must not be zero or absurd.
        EXPECT_GT(m.platform.error.sigmaX, 0.0);
        EXPECT_LT(m.platform.error.sigmaX, tolPos);
        EXPECT_LT(m.platform.error.rmsPx, 0.5);
        EXPECT_LT(m.base.rmsPx, 0.5);
    }
    ASSERT_EQ(frames, 40);
    EXPECT_GT(radToDeg(maxTilt), 29.9);
    std::printf("worst over %d frames (tilts to %.1f°): %.4f mm (%.4f %% of size), %.4f°\n", frames, radToDeg(maxTilt),
                worstPos, 100 * worstPos / robot.size(), radToDeg(worstPhi));
}

TEST(Measure, HeightIsCorrected) {
    // The same frame measured with the markers' height ignored is off by the parallax; with
    // it, on the truth.
    CameraSetup setup = sceneSetup();
    const SyntheticCamera synth(setup.camera);
    const CameraPose cam = tiltedCamera(degToRad(25), 0.4);
    const Pose truth{-30, 220, -0.3};
    const cv::Mat frame = synth.render(cam, sceneTextures(setup, truth));
    const Measurement right = measureImage(setup, imageOf(frame));
    ASSERT_EQ(right.status, MeasureStatus::Ok) << right.message;
    for (auto& m : setup.platformMarkers) m.height = 0;
    const Measurement flat = measureImage(setup, imageOf(frame));
    ASSERT_EQ(flat.status, MeasureStatus::Ok) << flat.message;
    const double eRight = std::hypot(right.platform.pose.x - truth.x, right.platform.pose.y - truth.y);
    const double eFlat = std::hypot(flat.platform.pose.x - truth.x, flat.platform.pose.y - truth.y);
    EXPECT_LT(eRight, 0.2);
    EXPECT_GT(eFlat, 2.0);  // 15 mm at a 25° view: several millimetres of parallax
}

TEST(Measure, MissingBaseMarkersAreNamed) {
    CameraSetup setup = sceneSetup();
    const SyntheticCamera synth(setup.camera);
    const Pose truth{0, 200, 0};
    CameraSetup shown = setup;
    shown.baseMarkers = {setup.baseMarkers[2]};  // only marker 2 in the picture
    const cv::Mat frame = synth.render(tiltedCamera(0.1, 0), sceneTextures(shown, truth));
    const Measurement m = measureImage(setup, imageOf(frame));
    EXPECT_EQ(m.status, MeasureStatus::NoBasePlane);
    EXPECT_EQ(m.base.missing, (std::vector<int>{0, 1, 3}));
    EXPECT_NE(m.message.find("base markers not found: 0, 1, 3"), std::string::npos) << m.message;
    EXPECT_EQ(toString(m.status), "base_markers_not_found");
}

TEST(Measure, MissingPlatformMarkersAreNamed) {
    CameraSetup setup = sceneSetup();
    const SyntheticCamera synth(setup.camera);
    CameraSetup shown = setup;
    shown.platformMarkers.clear();
    const cv::Mat frame = synth.render(tiltedCamera(0.1, 0), sceneTextures(shown, Pose{0, 200, 0}));
    const Measurement m = measureImage(setup, imageOf(frame));
    EXPECT_EQ(m.status, MeasureStatus::NoPlatform);
    EXPECT_NE(m.message.find("platform markers not found: 10, 11, 12"), std::string::npos) << m.message;

    // One platform marker is enough for a pose; the others are listed as missing.
    shown.platformMarkers = {setup.platformMarkers[1]};
    const Pose truth{20, 190, 0.5};
    const Measurement one = measureImage(setup, imageOf(synth.render(tiltedCamera(0.1, 0), sceneTextures(shown, truth))));
    ASSERT_EQ(one.status, MeasureStatus::Ok) << one.message;
    EXPECT_EQ(one.platform.missing, (std::vector<int>{10, 12}));
    EXPECT_LT(std::hypot(one.platform.pose.x - truth.x, one.platform.pose.y - truth.y), 0.5);
    EXPECT_LT(angleError(one.platform.pose.phi, truth.phi), degToRad(0.3));
}

TEST(Measure, WrongImageSizeIsRefused) {
    const CameraSetup setup = sceneSetup();
    const Measurement m = measureImage(setup, imageOf(cv::Mat(480, 640, CV_8U, cv::Scalar(128))));
    EXPECT_EQ(m.status, MeasureStatus::WrongImageSize);
    EXPECT_NE(m.message.find("640x480"), std::string::npos);
    EXPECT_NE(m.message.find("1280x720"), std::string::npos);
}

TEST(Measure, BlankFrameFindsNothing) {
    const CameraSetup setup = sceneSetup();
    const Measurement m = measureImage(setup, imageOf(cv::Mat(720, 1280, CV_8U, cv::Scalar(128))));
    EXPECT_EQ(m.status, MeasureStatus::NoBasePlane);
    EXPECT_TRUE(m.markers.empty());
    EXPECT_EQ(m.base.missing.size(), 4u);
}

}  // namespace
}  // namespace rrr::vision

// Camera intrinsics recovered from synthetic ChArUco pictures.
#include "charuco_images.h"

#include "vision/camera_calibration.h"

#include <gtest/gtest.h>

namespace rrr::vision {
namespace {

TEST(CameraCalibration, RecoversTheCamera) {
    const CameraModel truth = testing::sceneCamera();
    const auto views = testing::charucoViews(truth, 7, 5, 30, 22, 20);
    const CameraCalibration cal = calibrateCharuco(views, {7, 5, 30, 22});
    ASSERT_EQ(cal.status, CalibrationStatus::Ok) << cal.message;
    EXPECT_EQ(cal.imagesUsed, 20);
    EXPECT_LT(cal.rmsPx, 0.5);
    std::printf("rms %.3f px, fx %.2f fy %.2f cx %.2f cy %.2f k %.4f %.4f %.5f %.5f %.4f\n", cal.rmsPx, cal.camera.matrix(0, 0),
                cal.camera.matrix(1, 1), cal.camera.matrix(0, 2), cal.camera.matrix(1, 2), cal.camera.distortion[0],
                cal.camera.distortion[1], cal.camera.distortion[2], cal.camera.distortion[3], cal.camera.distortion[4]);
    EXPECT_EQ(cal.camera.width, 1280);
    EXPECT_NEAR(cal.camera.matrix(0, 0), truth.matrix(0, 0), 0.01 * truth.matrix(0, 0));
    EXPECT_NEAR(cal.camera.matrix(1, 1), truth.matrix(1, 1), 0.01 * truth.matrix(1, 1));
    EXPECT_NEAR(cal.camera.matrix(0, 2), truth.matrix(0, 2), 8);
    EXPECT_NEAR(cal.camera.matrix(1, 2), truth.matrix(1, 2), 8);
    for (const auto& img : cal.images) {
        EXPECT_GE(img.corners, kMinCharucoCorners) << img.name;
        EXPECT_GT(img.rmsPx, 0.0) << img.name;
    }
    // What matters downstream (k1, k2, k3 trade off against each other): the calibrated camera
    // undistorts like the true one over the part of the image the board covered.
    std::vector<Eigen::Vector2d> px{{150, 100}, {1130, 100}, {150, 620}, {1130, 620}, {640, 360}};
    const auto a = normalisePixels(truth, px), b = normalisePixels(cal.camera, px);
    for (std::size_t i = 0; i < px.size(); ++i) EXPECT_LT((a[i] - b[i]).norm() * truth.matrix(0, 0), 1.5) << i;
}

TEST(CameraCalibration, TooFewPicturesSaySo) {
    const CameraModel cam = testing::sceneCamera();
    auto views = testing::charucoViews(cam, 7, 5, 30, 22, 2);
    views.emplace_back("blank.png", imageOf(cv::Mat(720, 1280, CV_8U, cv::Scalar(200))));
    const CameraCalibration cal = calibrateCharuco(views, {7, 5, 30, 22});
    EXPECT_EQ(cal.status, CalibrationStatus::TooFewViews);
    EXPECT_EQ(cal.imagesUsed, 2);
    EXPECT_NE(cal.message.find("only 2 of 3 pictures"), std::string::npos) << cal.message;
    EXPECT_EQ(cal.images.back().corners, 0);
}

TEST(CameraCalibration, MixedSizesAreRefused) {
    auto views = testing::charucoViews(testing::sceneCamera(), 7, 5, 30, 22, 1);
    views.emplace_back("small.png", imageOf(cv::Mat(480, 640, CV_8U, cv::Scalar(200))));
    const CameraCalibration cal = calibrateCharuco(views, {7, 5, 30, 22});
    EXPECT_EQ(cal.status, CalibrationStatus::MixedSizes);
    EXPECT_NE(cal.message.find("'small.png' is 640x480"), std::string::npos) << cal.message;
}

}  // namespace
}  // namespace rrr::vision

namespace rrr::vision {
namespace {

TEST(CameraCalibration, ProgressCountsEveryPictureAndCancels) {
    const auto views = testing::charucoViews(testing::sceneCamera(), 7, 5, 30, 22, 4);
    std::vector<int> seen;
    const CameraCalibration cal = calibrateCharuco(views, {7, 5, 30, 22}, [&](int done, int total) {
        EXPECT_EQ(total, 4);
        seen.push_back(done);
        return true;
    });
    ASSERT_EQ(cal.status, CalibrationStatus::Ok) << cal.message;
    EXPECT_EQ(seen, (std::vector<int>{1, 2, 3, 4, 4}));
    for (const auto& img : cal.images) {
        EXPECT_GE(img.markers, 4) << img.name;  // the corners found need markers beside them
        EXPECT_LE(img.markers, 17) << img.name;
    }
    for (double s : cal.sigmaIntrinsics) EXPECT_GT(s, 0.0);

    const CameraCalibration stopped = calibrateCharuco(views, {7, 5, 30, 22}, [](int done, int) { return done < 2; });
    EXPECT_EQ(stopped.status, CalibrationStatus::Cancelled);
    EXPECT_EQ(stopped.message, "cancelled");
    EXPECT_EQ(stopped.images.size(), 2u);
}

TEST(CameraCalibration, BadBoardIsNamed) {
    EXPECT_EQ(charucoBoardProblem(kDefaultCharucoBoard), std::nullopt);
    EXPECT_NE(charucoBoardProblem({2, 5, 30, 22})->find("board:"), std::string::npos);
    EXPECT_NE(charucoBoardProblem({11, 11, 30, 20})->find("needs 60 markers"), std::string::npos);
    EXPECT_NE(charucoBoardProblem({7, 5, 30, 30})->find("marker:"), std::string::npos);
    EXPECT_NE(charucoBoardProblem({7, 5, 0, 0})->find("square:"), std::string::npos);
    const CameraCalibration cal = calibrateCharuco({}, {7, 5, 20, 22});
    EXPECT_EQ(cal.status, CalibrationStatus::BadBoard);
    EXPECT_NE(cal.message.find("marker:"), std::string::npos) << cal.message;
}

}  // namespace
}  // namespace rrr::vision

// The camera in real light: the thesis setup's frames degraded by noise, defocus, JPEG, a
// light gradient and motion blur (tests/vision/light_scene.h), on both robots, with the
// accuracy asserted per condition; and the renderer's degradations themselves.
#include "light_scene.h"

#include "vision/pose_average.h"

#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

namespace rrr::vision {
namespace {

using namespace testing;

struct Case {
    LightRobot robot;
    LightCondition condition;
};

std::string caseName(const ::testing::TestParamInfo<Case>& info) {
    std::string name = info.param.robot.name + "_" + info.param.condition.name;
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return name;
}

std::vector<Case> cases() {
    std::vector<Case> out;
    for (const LightRobot& r : lightRobots())
        for (const LightCondition& c : lightConditions()) out.push_back({r, c});
    return out;
}

class LightCondition8Frames : public ::testing::TestWithParam<Case> {};

TEST_P(LightCondition8Frames, EveryFrameMeasuredAndGood) {
    const Case& c = GetParam();
    const Robot robot = presetRobot(c.robot.name);
    const CameraSetup setup = lightSetup(c.robot.scale);
    const SyntheticCamera synth(setup.camera);
    const auto views = lightViews(setup, c.robot.scale);
    for (const LightView& v : views) ASSERT_TRUE(lightInView(setup, v, 15));
    const LightRow row = lightRow(setup, views, lightFrames(synth, setup, views, c.condition.options), robot.size());
    ASSERT_EQ(row.frames, kLightFrames);
    EXPECT_EQ(row.measured, kLightFrames) << (row.refusals.empty() ? "" : row.refusals.front());
    // All four at once may lose one frame in eight to the tolerance; each single condition none.
    const bool combined = c.condition.name == "all four at once";
    EXPECT_GE(row.good, combined ? kLightFrames - 1 : kLightFrames)
        << "worst " << row.worstPosition << " " << robot.units() << ", " << row.worstAngleDeg << "°";
    // Measured frames are never far off: a refusal is better than a wrong pose.
    EXPECT_LE(row.worstPosition, (combined ? 2.0 : 1.0) * kGoodPositionFraction * robot.size());
    EXPECT_LE(row.worstAngleDeg, (combined ? 2.0 : 1.0) * kGoodAngleDeg);
    std::printf("%s, %s: %d/%d measured, %d/%d good, worst %.3f %s, %.4f°\n", c.robot.name.c_str(), c.condition.name.c_str(),
                row.measured, row.frames, row.good, row.frames, row.worstPosition, robot.units().c_str(), row.worstAngleDeg);
}

INSTANTIATE_TEST_SUITE_P(BothRobots, LightCondition8Frames, ::testing::ValuesIn(cases()), caseName);

TEST(Light, TenNoisyFramesAveragedWithinATenthOfAPercent) {
    for (const LightRobot& r : lightRobots()) {
        const Robot robot = presetRobot(r.name);
        const CameraSetup setup = lightSetup(r.scale);
        const SyntheticCamera synth(setup.camera);
        const auto views = lightViews(setup, r.scale);
        RenderOptions noisy = lightConditions()[1].options;  // sensor noise σ 8
        ASSERT_EQ(noisy.noiseSigma, 8);
        for (const LightView& v : views) {
            PoseAverage average;
            for (int k = 0; k < PoseAverage::kDefaultFrames; ++k) {
                noisy.seed = static_cast<unsigned>(100 + k);
                const Measurement m = measureImage(setup, imageOf(synth.render(v.camera, sceneTextures(setup, v.truth), noisy)));
                ASSERT_EQ(m.status, MeasureStatus::Ok) << m.message;
                EXPECT_NE(average.add(m), PoseAverage::Added::Restarted) << "frame " << k << " of a still platform";
            }
            const auto a = average.average();
            ASSERT_TRUE(a);
            EXPECT_EQ(a->frames, PoseAverage::kDefaultFrames);
            EXPECT_LE(positionError(a->pose, v.truth), 1e-3 * robot.size()) << r.name;
            EXPECT_LE(angleErrorDeg(a->pose, v.truth), 0.1) << r.name;
            EXPECT_EQ(checkAverage(a, PoseAverage::kDefaultFrames, robot.size(), robot.units()).verdict, AverageVerdict::Ok);
        }
    }
}

TEST(Light, BlurredDarkAndBurntFramesAreRefusedNotMismeasured) {
    const CameraSetup setup = lightSetup(1.0);
    const SyntheticCamera synth(setup.camera);
    const LightView v = lightViews(setup, 1.0)[3];
    const auto textures = sceneTextures(setup, v.truth);
    RenderOptions o;
    o.blurSigmaPx = 3;  // some markers still found, their edges too soft to place
    Measurement m = measureImage(setup, imageOf(synth.render(v.camera, textures, o)));
    EXPECT_EQ(m.status, MeasureStatus::TooBlurred) << m.message;
    EXPECT_NE(m.message.find("detector.min_sharpness"), std::string::npos) << m.message;
    EXPECT_EQ(toString(m.status), "too_blurred");
    o = RenderOptions{};
    o.lightStart = o.lightEnd = 0.12;
    m = measureImage(setup, imageOf(synth.render(v.camera, textures, o)));
    EXPECT_EQ(m.status, MeasureStatus::TooDark) << m.message;
    EXPECT_NE(m.message.find("detector.min_contrast"), std::string::npos) << m.message;
    o = RenderOptions{};
    o.lightStart = o.lightEnd = 2.5;
    m = measureImage(setup, imageOf(synth.render(v.camera, textures, o)));
    EXPECT_EQ(m.status, MeasureStatus::Overexposed) << m.message;
    EXPECT_NE(m.message.find("detector.max_clipped_fraction"), std::string::npos) << m.message;
    // The same view in good light is measured.
    m = measureImage(setup, imageOf(synth.render(v.camera, textures)));
    EXPECT_EQ(m.status, MeasureStatus::Ok) << m.message;
    EXPECT_GT(m.quality.sharpness, setup.detector.minSharpness);
    EXPECT_TRUE(m.quality.markerRegions);
}

TEST(Light, DegradationsDoWhatTheySay) {
    cv::Mat flat(200, 300, CV_32F, cv::Scalar(100));
    RenderOptions o;
    o.noiseSigma = 8;
    cv::Scalar mean, dev;
    cv::meanStdDev(degradeFrame(flat, o), mean, dev);
    EXPECT_NEAR(dev[0], 8, 0.3);
    EXPECT_NEAR(mean[0], 100, 0.5);

    o = RenderOptions{};
    o.noiseSigma = 0;
    o.lightStart = 1.10;
    o.lightEnd = 0.45;
    const cv::Mat lit = degradeFrame(flat, o);
    EXPECT_NEAR(lit.at<uchar>(100, 0), 110, 0.6);
    EXPECT_NEAR(lit.at<uchar>(100, 299), 45, 0.6);
    EXPECT_NEAR(lit.at<uchar>(100, 150), 100 * (1.10 + (0.45 - 1.10) * 150 / 299.0), 0.6);

    // A vertical edge: motion along it leaves it sharp, across it smears it over the length.
    cv::Mat edge(100, 100, CV_32F, cv::Scalar(0));
    edge(cv::Rect(50, 0, 50, 100)).setTo(200);
    const auto width = [](const cv::Mat& img) {
        int w = 0;
        for (int u = 0; u < img.cols; ++u) {
            const int g = img.at<uchar>(50, u);
            if (g > 10 && g < 190) ++w;
        }
        return w;
    };
    o = RenderOptions{};
    o.noiseSigma = 0;
    o.motionBlurPx = 8;
    o.motionAngle = std::numbers::pi / 2;
    EXPECT_LE(width(degradeFrame(edge, o)), 2);  // the antialiased kernel's rim
    o.motionAngle = 0;
    EXPECT_GE(width(degradeFrame(edge, o)), 6);
    EXPECT_LE(width(degradeFrame(edge, o)), 9);

    // JPEG changes a noisy picture, a little.
    o = RenderOptions{};
    o.noiseSigma = 8;
    const cv::Mat raw = degradeFrame(flat, o);
    o.jpegQuality = 50;
    const cv::Mat jpeg = degradeFrame(flat, o);
    cv::Mat diff;
    cv::absdiff(raw, jpeg, diff);
    EXPECT_GT(cv::mean(diff)[0], 1.0);
    EXPECT_LT(cv::mean(diff)[0], 8.0);
}

}  // namespace
}  // namespace rrr::vision

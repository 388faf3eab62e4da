// Robot calibration from camera-measured samples: the perturbed geometry recovered, the
// identifiability report, and refusals.
#include "calibration_samples.h"

#include <gtest/gtest.h>

namespace rrr::vision {
namespace {

// A parameter's error as a length: offsets through their crank.
double lengthError(const CalibrationParameter& p, double truth, double crank) {
    return p.angle ? std::abs(wrapPi(p.calibrated - truth)) * crank : std::abs(p.calibrated - truth);
}

std::array<double, kCalibrationParameters> truthOf(const testing::RealRobot& real) {
    std::array<double, kCalibrationParameters> t{};
    for (int i = 0; i < 3; ++i) {
        t[i] = real.offsets[i];
        t[3 + i] = real.robot.crank(i);
        t[6 + i] = real.robot.link(i);
        t[9 + 2 * i] = real.robot.base(i).x();
        t[10 + 2 * i] = real.robot.base(i).y();
        t[15 + 2 * i] = real.robot.platform(i).x();
        t[16 + 2 * i] = real.robot.platform(i).y();
    }
    return t;
}

// Worst parameter error over three perturbed robots, each identified from 30 poses with
// `noisePx` of corner noise, as a length (offsets through their crank) [mm].
double worstRecovery(double noisePx, unsigned seed, bool designed = false) {
    std::mt19937 rng(seed);
    const Robot nominal = presetRobot("prototype");
    const CameraSetup setup = testing::sceneSetup();
    const CameraPose cam = testing::tiltedCamera(degToRad(15), 0.5);
    static const CalibrationDesign design = testing::prototypeDesign(setup, cam, 30);
    double worstAll = 0;
    for (int trial = 0; trial < 3; ++trial) {
        const testing::RealRobot real = testing::perturbedPrototype(rng);
        const auto samples = designed ? testing::designedSamples(real, design, noisePx, rng, setup, cam)
                                      : testing::cameraSamples(real, 30, noisePx, rng);
        // A designed pose the real robot cannot reach near the nominal one is left out.
        EXPECT_GE(samples.size(), designed ? 28u : 30u);
        const RobotCalibration cal = calibrateRobot(nominal, samples);
        EXPECT_TRUE(cal.ok) << cal.message;
        if (!cal.ok) return 1e9;
        EXPECT_EQ(cal.rank, kCalibrationParameters);
        EXPECT_TRUE(std::isfinite(cal.condition));
        const auto truth = truthOf(real);
        double worst = 0;
        std::string worstName;
        for (int k = 0; k < kCalibrationParameters; ++k) {
            const auto& p = cal.parameters[static_cast<std::size_t>(k)];
            EXPECT_TRUE(p.identified) << p.name;
            const double err = lengthError(p, truth[static_cast<std::size_t>(k)], real.robot.crank(k % 3));
            if (err > worst) worstName = p.name;
            worst = std::max(worst, err);
        }
        EXPECT_LT(cal.after.rmsPosition, cal.before.rmsPosition / 5);
        EXPECT_LT(cal.residualAfter, cal.residualBefore / 5);
        EXPECT_EQ(cal.after.unsolved, 0);
        std::printf("%.2f px, trial %d, %zu samples: worst parameter error %.4f mm (%s, %.4f %% of size), cond %.1f, pose rms %.3f -> %.4f mm, "
                    "%.4f -> %.5f deg\n",
                    noisePx, trial, samples.size(), worst, worstName.c_str(), 100 * worst / nominal.size(), cal.condition, cal.before.rmsPosition,
                    cal.after.rmsPosition, radToDeg(cal.before.rmsPhi), radToDeg(cal.after.rmsPhi));
        worstAll = std::max(worstAll, worst);
    }
    return worstAll;
}

TEST(RobotCalibration, RecoversPerturbedGeometryFromThirtyNoisyPoses) {
    // The spec: 30 poses at 0.3 px of corner noise recover every parameter to 0.05 % of the
    // robot's size. The poses are designCalibrationPoses' for the nominal prototype (the real
    // one is sent its cranks) and every sample is weighted by its measured pose covariance.
    const double size = presetRobot("prototype").size();
    for (unsigned seed : {1u, 2u, 3u, 4u, 5u, 6u, 7u, 8u, 9u, 10u, 11u, 12u}) {
        EXPECT_LE(worstRecovery(0.3, seed, true), 5e-4 * size) << "seed " << seed;
        EXPECT_LE(worstRecovery(0.1, seed, true), 2e-4 * size) << "seed " << seed;
    }
}

TEST(RobotCalibration, RandomPosesWeightedByTheirCovariance) {
    // Random poses (not designed) identify too, only less well: the design is what brings
    // the worst parameter under the spec.
    const double size = presetRobot("prototype").size();
    EXPECT_LE(worstRecovery(0.3, 7), 2e-3 * size);
}

TEST(RobotCalibration, ConstantPhiLeavesJointsUnidentified) {
    // With φ fixed, R(φ)·b_i − A_i is one vector per chain: two parameters per chain cannot
    // be identified, are reported so and stay at their nominal values.
    std::mt19937 rng(11);
    const Robot nominal = presetRobot("prototype");
    const testing::RealRobot real = testing::perturbedPrototype(rng);
    const auto samples = testing::cameraSamples(real, 30, 0.0, rng, false);
    const RobotCalibration cal = calibrateRobot(nominal, samples);
    ASSERT_TRUE(cal.ok) << cal.message;
    EXPECT_EQ(cal.rank, kCalibrationParameters - 6);
    int fixed = 0;
    for (const auto& p : cal.parameters) {
        if (p.identified) continue;
        ++fixed;
        EXPECT_TRUE(p.name.rfind("base", 0) == 0 || p.name.rfind("platform", 0) == 0) << p.name;
        EXPECT_EQ(p.calibrated, p.nominal) << p.name;
    }
    EXPECT_EQ(fixed, 6);
    // What can be identified still closes the chains on these samples.
    EXPECT_LT(cal.after.rmsPosition, 0.05);
}

TEST(RobotCalibration, TooFewSamplesAreRefused) {
    std::mt19937 rng(3);
    const testing::RealRobot real = testing::perturbedPrototype(rng);
    const auto samples = testing::cameraSamples(real, 5, 0.3, rng);
    const RobotCalibration cal = calibrateRobot(presetRobot("prototype"), samples);
    EXPECT_FALSE(cal.ok);
    EXPECT_EQ(cal.message, "needs at least 7 samples, has 5");
}

}  // namespace
}  // namespace rrr::vision

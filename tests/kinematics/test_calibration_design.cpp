// Calibration poses by D-optimal design: admissible, distinct, fully identifying, better than
// a random pick of the same candidates, and refusals that say why.
#include "io/robot_file.h"
#include "kinematics/calibration.h"
#include "kinematics/calibration_design.h"
#include "kinematics/inverse.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <random>
#include <set>

namespace rrr {
namespace {

double logDet(const Robot& robot, const std::vector<CalibrationPose>& poses, const CalibrationDesignOptions& o) {
    Eigen::Matrix<double, kCalibrationParameters, kCalibrationParameters> m;
    m.setZero();
    const Eigen::Matrix3d cov = Eigen::Vector3d(o.sigmaPosition * o.sigmaPosition, o.sigmaPosition * o.sigmaPosition, o.sigmaPhi * o.sigmaPhi).asDiagonal();
    for (const CalibrationPose& p : poses) {
        CalibrationSample s;
        s.commanded = p.cranks;
        s.measured = p.pose;
        const auto g = whitenedJacobian(robot, s, cov);
        m += g.transpose() * g;
    }
    return std::log(m.determinant());
}

TEST(CalibrationDesign, PosesAreAdmissibleDistinctAndIdentifyEverything) {
    const Robot robot = presetRobot("prototype");
    CalibrationDesignOptions o;
    o.count = 30;
    o.gridXY = 15;
    o.gridPhi = 12;
    o.crankLimits = {{{-1.0, 4.0}, {-1.0, 4.0}, {-1.0, 4.0}}};
    o.admissible = [](const Pose& p) { return p.y > 0; };
    const CalibrationDesign d = designCalibrationPoses(robot, WorkingMode{{1, 1, 1}}, o);
    ASSERT_TRUE(d.ok) << d.message;
    ASSERT_EQ(d.poses.size(), 30u);
    EXPECT_EQ(d.rank, kCalibrationParameters);
    EXPECT_GT(d.candidates, 30);
    std::set<std::tuple<double, double, double>> seen;
    for (const CalibrationPose& p : d.poses) {
        EXPECT_TRUE(seen.insert({p.pose.x, p.pose.y, p.pose.phi}).second) << "a pose twice";
        EXPECT_GT(p.pose.y, 0);
        const IkModeResult ik = solveInverse(robot, p.pose, WorkingMode{{1, 1, 1}});
        ASSERT_EQ(ik.status, Status::Ok);
        EXPECT_GE(ik.solution.measure.typeI, o.minCloseness);
        EXPECT_GE(ik.solution.measure.typeII, o.minCloseness);
        for (int i = 0; i < 3; ++i) {
            EXPECT_NEAR(wrapPi(p.cranks.theta[i] - ik.solution.angles.crank[i]), 0.0, 1e-12);
            // One turn of the crank lies inside [-1, 4] rad.
            const double t = p.cranks.theta[i] + (p.cranks.theta[i] < -1.0 ? 2 * std::numbers::pi : 0.0);
            EXPECT_TRUE(t >= -1.0 && t <= 4.0) << p.cranks.theta[i];
        }
    }
    // Spread in φ: the poses use most of the orientations offered.
    std::set<double> phis;
    for (const CalibrationPose& p : d.poses) phis.insert(p.pose.phi);
    EXPECT_GE(phis.size(), 6u);

    // Better than any of 20 random picks of 30 admissible poses (the design's candidates).
    std::vector<CalibrationPose> pool;
    CalibrationDesignOptions all = o;
    all.count = d.candidates;
    const CalibrationDesign every = designCalibrationPoses(robot, WorkingMode{{1, 1, 1}}, all);
    ASSERT_TRUE(every.ok) << every.message;
    pool = every.poses;
    const double designed = logDet(robot, d.poses, o);
    EXPECT_NEAR(designed, d.logDetInformation, 1e-6 * std::abs(designed));
    std::mt19937 rng(5);
    for (int trial = 0; trial < 20; ++trial) {
        std::shuffle(pool.begin(), pool.end(), rng);
        const std::vector<CalibrationPose> pick(pool.begin(), pool.begin() + 30);
        EXPECT_GT(designed, logDet(robot, pick, o) + 1.0);
    }
}

TEST(CalibrationDesign, RefusalsSayWhy) {
    const Robot robot = presetRobot("prototype");
    CalibrationDesignOptions o;
    o.count = 5;
    EXPECT_EQ(designCalibrationPoses(robot, WorkingMode{{1, 1, 1}}, o).message, "needs at least 7 poses, 5 asked");
    o.count = 30;
    o.admissible = [](const Pose& p) { return p.x > 1e6; };
    const CalibrationDesign none = designCalibrationPoses(robot, WorkingMode{{1, 1, 1}}, o);
    EXPECT_FALSE(none.ok);
    EXPECT_EQ(none.message, "only 0 admissible poses on the candidate grid in working mode +++, 30 wanted");
    o.admissible = nullptr;
    o.sigmaPhi = 0;
    EXPECT_FALSE(designCalibrationPoses(robot, WorkingMode{{1, 1, 1}}, o).ok);
}

}  // namespace
}  // namespace rrr

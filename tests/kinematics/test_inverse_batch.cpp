#include "kinematics/inverse_batch.h"

#include "kinematics/inverse.h"
#include "kinematics/jacobian.h"
#include "kinematics/velocity.h"
#include "random_robots.h"

#include <Eigen/SVD>
#include <gtest/gtest.h>

#include <limits>

using namespace rrr;

namespace {

struct Batch {
    std::vector<double> x, y, phi;
    std::vector<double> crank[3], link[3], typeI, typeII, signedII, dexterity;
    std::vector<unsigned char> reachable;

    void solve(const Robot& robot, const WorkingMode& mode, detail::BatchKernel kernel, bool fixedPhi) {
        const std::size_t n = x.size();
        for (int i = 0; i < 3; ++i) crank[i].assign(n, 0), link[i].assign(n, 0);
        typeI.assign(n, 0), typeII.assign(n, 0), signedII.assign(n, 0), dexterity.assign(n, 0), reachable.assign(n, 9);
        PoseArrays poses;
        poses.x = x.data(), poses.y = y.data(), poses.count = n;
        if (fixedPhi) poses.fixedPhi = phi[0];
        else poses.phi = phi.data();
        IkBatchOutput out;
        for (int i = 0; i < 3; ++i) out.crank[i] = crank[i].data(), out.link[i] = link[i].data();
        out.typeI = typeI.data(), out.typeII = typeII.data(), out.typeIISigned = signedII.data();
        out.dexterity = dexterity.data(), out.reachable = reachable.data();
        detail::solveInverseBatch(kernel, robot, poses, mode, out);
    }
    void solve(const Robot& robot, const WorkingMode& mode, bool fixedPhi = false) {
        solve(robot, mode, detail::widestKernel(), fixedPhi);
    }
};

// Every build this CPU can run, the widest first.
std::vector<detail::BatchKernel> kernels() {
    std::vector<detail::BatchKernel> out;
    for (auto k : {detail::BatchKernel::Avx512, detail::BatchKernel::Avx2, detail::BatchKernel::Scalar})
        if (detail::kernelAvailable(k)) out.push_back(k);
    return out;
}

// 1/κ₂ of the Jacobian with the moment column in units of the size, by an SVD.
double svdDexterity(const Robot& robot, const Configuration& config) {
    const Jacobians j = jacobians(robot, config);
    Eigen::Matrix3d a = j.A;
    a.col(2) /= robot.size();
    const Eigen::Matrix3d m = j.B.diagonal().asDiagonal().inverse() * a;
    const Eigen::Vector3d s = Eigen::JacobiSVD<Eigen::Matrix3d>(m).singularValues();
    return s[2] / s[0];
}

}  // namespace

TEST(InverseBatch, MatchesThePoseByPoseSolverOnRandomRobots) {
    test::RandomRobots rnd(2024);
    int reachableSeen = 0;
    for (int trial = 0; trial < 20; ++trial) {
        const Robot robot = rnd.robot();
        const Vec2 centre = (robot.base(0) + robot.base(1) + robot.base(2)) / 3.0;
        Batch b;
        // 207 = 25·8 + 4 + 3: the wide kernel's tail goes through the narrower ones.
        for (int k = 0; k < 207; ++k) {
            b.x.push_back(centre.x() + rnd.uniform(-700, 700));
            b.y.push_back(centre.y() + rnd.uniform(-700, 700));
            b.phi.push_back(rnd.uniform(-kPi, kPi));
        }
        const WorkingMode mode = WorkingMode::fromIndex(trial % 8);
        for (detail::BatchKernel kernel : kernels()) {
            const bool widest = kernel == kernels().front();
            b.solve(robot, mode, kernel, false);
            for (std::size_t k = 0; k < b.x.size(); ++k) {
                const Pose pose{b.x[k], b.y[k], b.phi[k]};
                const IkModeResult r = solveInverse(robot, pose, mode);
                const bool reach = r.status == Status::Ok || r.status == Status::Degraded;
                ASSERT_EQ(bool(b.reachable[k]), reach)
                    << detail::kernelName(kernel) << " trial " << trial << " pose " << k;
                if (!reach) {
                    EXPECT_TRUE(std::isnan(b.typeI[k]) && std::isnan(b.crank[0][k]) && std::isnan(b.dexterity[k]));
                    continue;
                }
                reachableSeen += widest;
                for (int i = 0; i < 3; ++i) {
                    EXPECT_NEAR(wrapPi(b.crank[i][k] - r.solution.angles.crank[i]), 0.0, 1e-10);
                    EXPECT_NEAR(wrapPi(b.link[i][k] - r.solution.angles.link[i]), 0.0, 1e-10);
                }
                EXPECT_NEAR(b.typeI[k], r.solution.measure.typeI, 1e-10);
                EXPECT_NEAR(b.typeII[k], r.solution.measure.typeII, 1e-10);
                EXPECT_NEAR(std::abs(b.signedII[k]), b.typeII[k], 0.0);
                const double svd = svdDexterity(robot, {pose, r.solution.angles});
                EXPECT_NEAR(b.dexterity[k], svd, 1e-7 + 1e-6 * svd)
                    << detail::kernelName(kernel) << " trial " << trial << " pose " << k;
            }
        }
    }
    EXPECT_GT(reachableSeen, 500);
}

TEST(InverseBatch, CrankRatesMatchTheVelocityAndAccelerationModels) {
    test::RandomRobots rnd(77);
    int compared = 0;
    for (int trial = 0; trial < 12; ++trial) {
        const Robot robot = rnd.robot();
        const Vec2 centre = (robot.base(0) + robot.base(1) + robot.base(2)) / 3.0;
        constexpr std::size_t n = 207;
        std::vector<double> x(n), y(n), phi(n), d1[3], d2[3], r1[3], r2[3];
        for (int k = 0; k < 3; ++k) d1[k].resize(n), d2[k].resize(n), r1[k].assign(n, 0), r2[k].assign(n, 0);
        for (std::size_t k = 0; k < n; ++k) {
            x[k] = centre.x() + rnd.uniform(-700, 700), y[k] = centre.y() + rnd.uniform(-700, 700);
            phi[k] = rnd.uniform(-kPi, kPi);
            for (int j = 0; j < 2; ++j) d1[j][k] = rnd.uniform(-300, 300), d2[j][k] = rnd.uniform(-3000, 3000);
            d1[2][k] = rnd.uniform(-2, 2), d2[2][k] = rnd.uniform(-20, 20);
        }
        PoseArrays poses;
        poses.x = x.data(), poses.y = y.data(), poses.phi = phi.data(), poses.count = n;
        for (int j = 0; j < 3; ++j) poses.d1[j] = d1[j].data(), poses.d2[j] = d2[j].data();
        const WorkingMode mode = WorkingMode::fromIndex(trial % 8);
        for (detail::BatchKernel kernel : kernels()) {
            IkBatchOutput out;
            for (int j = 0; j < 3; ++j) out.crankD1[j] = r1[j].data(), out.crankD2[j] = r2[j].data();
            detail::solveInverseBatch(kernel, robot, poses, mode, out);
            for (std::size_t k = 0; k < n; ++k) {
                const Pose pose{x[k], y[k], phi[k]};
                const IkModeResult ik = solveInverse(robot, pose, mode);
                const bool reach = ik.status == Status::Ok || ik.status == Status::Degraded;
                if (!reach) {
                    EXPECT_TRUE(std::isnan(r1[0][k]) && std::isnan(r2[2][k])) << detail::kernelName(kernel) << " pose " << k;
                    continue;
                }
                if (ik.solution.measure.typeI < 1e-3) continue;  // rates unbounded: compared only away from it
                const Configuration config{pose, ik.solution.angles};
                const Twist twist{d1[0][k], d1[1][k], d1[2][k]}, accel{d2[0][k], d2[1][k], d2[2][k]};
                const VelocityResult v = inverseVelocity(robot, config, twist);
                const AccelerationResult a = inverseAcceleration(robot, config, twist, accel);
                ASSERT_TRUE(v.status == Status::Ok || v.status == Status::Degraded) << int(v.status);
                ASSERT_TRUE(a.status == Status::Ok || a.status == Status::Degraded) << int(a.status);
                for (int j = 0; j < 3; ++j) {
                    EXPECT_NEAR(r1[j][k], v.rates.crank[j], 1e-9 * (1 + std::abs(v.rates.crank[j])))
                        << detail::kernelName(kernel) << " trial " << trial << " pose " << k;
                    EXPECT_NEAR(r2[j][k], a.accels.crank[j], 1e-8 * (1 + std::abs(a.accels.crank[j])))
                        << detail::kernelName(kernel) << " trial " << trial << " pose " << k;
                }
                ++compared;
            }
        }
    }
    EXPECT_GT(compared, 300);
}

TEST(InverseBatch, FixedAngleEqualsThePerPoseAngle) {
    const Robot robot = Robot::thesis();
    Batch a, b;
    for (int k = 0; k < 64; ++k) {
        a.x.push_back(-300 + 10.0 * k), a.y.push_back(900 + 3.0 * k), a.phi.push_back(degToRad(150));
    }
    b = a;
    a.solve(robot, WorkingMode{}, false);
    b.solve(robot, WorkingMode{}, true);
    for (std::size_t k = 0; k < a.x.size(); ++k) {
        EXPECT_EQ(a.reachable[k], b.reachable[k]);
        EXPECT_NEAR(a.crank[1][k], b.crank[1][k], 1e-12);
        EXPECT_NEAR(a.dexterity[k], b.dexterity[k], 1e-12);
    }
}

TEST(InverseBatch, SignedTypeTwoChangesSignAcrossTheSingularity) {
    // Along a line through the thesis workspace at φ = 150°, the type II curve is crossed
    // where det A changes sign; there the measure goes to 0 and the dexterity with it.
    const Robot robot = Robot::thesis();
    Batch b;
    for (int k = 0; k <= 400; ++k) b.x.push_back(-600 + 3.0 * k), b.y.push_back(1000), b.phi.push_back(degToRad(150));
    b.solve(robot, WorkingMode{}, true);
    int changes = 0;
    for (std::size_t k = 1; k < b.x.size(); ++k) {
        if (!b.reachable[k] || !b.reachable[k - 1]) continue;
        if ((b.signedII[k] > 0) != (b.signedII[k - 1] > 0)) {
            ++changes;
            EXPECT_LT(std::min(b.typeII[k], b.typeII[k - 1]), 0.05);
            EXPECT_LT(std::min(b.dexterity[k], b.dexterity[k - 1]), 0.05);
        }
    }
    EXPECT_GE(changes, 1);
}

TEST(InverseBatch, NonFinitePosesAreUnreachable) {
    const Robot robot = Robot::thesis();
    Batch b;
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    // Five poses four times over: through eight, four and one lanes at a time.
    std::vector<unsigned char> expected;
    for (int r = 0; r < 4; ++r) {
        for (double v : {0.0, nan, 0.0, inf, 0.0}) b.x.push_back(v);
        for (double v : {1000.0, 1000.0, nan, 1000.0, 1000.0}) b.y.push_back(v);
        for (double v : {2.6, 2.6, 2.6, 2.6, nan}) b.phi.push_back(v);
        for (unsigned char v : {1, 0, 0, 0, 0}) expected.push_back(v);
    }
    for (detail::BatchKernel kernel : kernels()) {
        b.solve(robot, WorkingMode{}, kernel, false);
        EXPECT_EQ(b.reachable, expected) << detail::kernelName(kernel);
    }
}

TEST(InverseBatch, ConditionNumberOfKnownMatrices) {
    // G = diag(4, 1, 1/4): 1/κ of M = diag(2, 1, 1/2) is 1/4.
    EXPECT_NEAR(inverseConditionNumber(4, 0, 0, 1, 0, 0.25, 1.0), 0.25, 1e-12);
    // Isotropic: the two smaller eigenvalues are a double root, found to √ε.
    EXPECT_NEAR(inverseConditionNumber(1, 0, 0, 1, 0, 1, 1.0), 1.0, 1e-7);
    EXPECT_EQ(inverseConditionNumber(1, 0, 0, 1, 0, 0, 0.0), 0.0);
    // A tiny smallest singular value keeps its digits: M = diag(1, 1, 1e-9).
    EXPECT_NEAR(inverseConditionNumber(1, 0, 0, 1, 0, 1e-18, 1e-9), 1e-9, 1e-15);
}

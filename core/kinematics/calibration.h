#pragma once
//! Robot calibration: the real geometry identified from samples (commanded cranks, measured
//! platform pose) by Levenberg–Marquardt.
//!
//! Chain i closes when |B_i − C_i| = link_i, with C_i = A_i + crank_i·(cos, sin)(θ_i + δ_i) the
//! crank tip at the commanded angle θ_i plus the crank's zero offset δ_i, and
//! B_i = P + R(φ)·b_i from the measured pose. The residual e = |B_i − C_i| − link_i [robot
//! units] of every chain of every sample is minimised over 21 parameters: δ_i, crank_i,
//! link_i, A_i, b_i. The base frame is the one the poses are measured in.
//!
//! Weighting: a camera measures x, y and φ with very different noise (φ through markers a
//! few centimetres across), and one pose error moves all three residuals of a sample at once.
//! When every sample carries its pose covariance Σ, the residuals of sample s are whitened by
//! W = L⁻¹ with L·Lᵀ = J_p·Σ·J_pᵀ (J_p = ∂e/∂pose, the type II Jacobian's rows), which makes
//! the fit the maximum-likelihood estimate of the geometry to first order: the same as fitting
//! the direct solution's pose to the measured one weighted by Σ⁻¹. The weights are computed at
//! the unweighted solution and held fixed for the weighted fit (then once more at its result).
//!
//! Identifiability: the Jacobian of the residuals, with lengths in units of the robot's size
//! (so that every column is unit-free), is factored by column-pivoted QR; a parameter whose
//! column adds less than kIdentifiableThreshold (relative to the largest) is fixed at its
//! nominal value. Constant φ, for instance, leaves R(φ)·b_i − A_i as one vector: A_i and b_i
//! cannot be told apart, two parameters per chain are fixed.

#include "robot.h"

#include <Eigen/Core>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace rrr {

struct CalibrationSample {
    Cranks commanded;  //!< as sent to the machine [rad]
    Pose measured;     //!< as the camera saw it
    //! Covariance of the measured (x, y, φ) [robot units², robot units·rad, rad²], when the
    //! measurement gives one (vision::PoseError::covariance).
    std::optional<Eigen::Matrix3d> covariance;
};

constexpr int kCalibrationParameters = 21;
//! Relative size of the smallest pivot of an identified parameter (column-pivoted QR).
constexpr double kIdentifiableThreshold = 1e-6;

struct CalibrationParameter {
    std::string name;     //!< "offset1", "crank2", "link3", "base1.x", "platform2.y"
    bool angle = false;   //!< an offset [rad], else a length [robot units]
    double nominal = 0.0;
    double calibrated = 0.0;
    bool identified = false;
};

//! Pose error of a robot over the samples: the direct solution (the assembly mode nearest the
//! measured pose) at the commanded cranks, against the measured pose.
struct PoseErrorStats {
    double rmsPosition = 0.0, maxPosition = 0.0;  //!< [robot units]
    double rmsPhi = 0.0, maxPhi = 0.0;            //!< [rad]
    int unsolved = 0;                             //!< samples with no assembly mode
};

struct RobotCalibration {
    bool ok = false;
    std::string message;  //!< why not, when !ok
    std::optional<Robot> robot;                    //!< the calibrated geometry
    std::array<double, 3> crankOffsets{};          //!< δ_i [rad]: real crank = commanded + δ_i
    std::vector<CalibrationParameter> parameters;  //!< all 21, in the order above
    int rank = 0;                                  //!< identified parameters
    double condition = 0.0;                        //!< of the identified, scaled Jacobian
    double residualBefore = 0.0, residualAfter = 0.0;  //!< RMS closure residual [robot units]
    bool weighted = false;  //!< the samples' pose covariances weighted the fit
    PoseErrorStats before, after;
    int iterations = 0;
};

//! The minimum number of samples: each gives 3 equations for 21 parameters.
constexpr int kMinCalibrationSamples = 7;

//! Identifies the geometry. `nominal` is the starting point and the value of whatever the
//! samples cannot identify; offsets start at zero.
RobotCalibration calibrateRobot(const Robot& nominal, const std::vector<CalibrationSample>& samples);

//! One sample's residual Jacobian over the 21 parameters (lengths in units of the robot's
//! size, offsets in radians), whitened by a pose covariance as the weighted fit does, at the
//! robot's geometry with zero offsets: Gᵀ·G is the sample's Fisher information (experiment design).
Eigen::Matrix<double, 3, kCalibrationParameters> whitenedJacobian(const Robot& robot, const CalibrationSample& sample,
                                                                  const Eigen::Matrix3d& covariance);

//! Pose errors of a robot (with crank offsets) over samples.
PoseErrorStats poseErrors(const Robot& robot, const std::array<double, 3>& offsets, const std::vector<CalibrationSample>& samples);

}  // namespace rrr

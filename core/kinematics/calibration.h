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
//! Identifiability: the Jacobian of the residuals, with lengths in units of the robot's size
//! (so that every column is unit-free), is factored by column-pivoted QR; a parameter whose
//! column adds less than kIdentifiableThreshold (relative to the largest) is fixed at its
//! nominal value. Constant φ, for instance, leaves R(φ)·b_i − A_i as one vector: A_i and b_i
//! cannot be told apart, two parameters per chain are fixed.

#include "robot.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace rrr {

struct CalibrationSample {
    Cranks commanded;  //!< as sent to the machine [rad]
    Pose measured;     //!< as the camera saw it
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
    PoseErrorStats before, after;
    int iterations = 0;
};

//! The minimum number of samples: each gives 3 equations for 21 parameters.
constexpr int kMinCalibrationSamples = 7;

//! Identifies the geometry. `nominal` is the starting point and the value of whatever the
//! samples cannot identify; offsets start at zero.
RobotCalibration calibrateRobot(const Robot& nominal, const std::vector<CalibrationSample>& samples);

//! Pose errors of a robot (with crank offsets) over samples.
PoseErrorStats poseErrors(const Robot& robot, const std::array<double, 3>& offsets, const std::vector<CalibrationSample>& samples);

}  // namespace rrr

#pragma once
//! Where to take calibration samples: N poses of a robot in one working mode, inside its
//! workspace, clear of type I and type II singularities and of the crank limits, chosen from a
//! grid of candidates in x, y and φ by D-optimal design.
//!
//! Each candidate's information about the 21 parameters is GᵀG, G the sample's residual
//! Jacobian whitened by the expected pose noise (calibration.h, whitenedJacobian). Poses are
//! picked greedily, each the candidate that raises log det(Σ GᵀG) most (a tiny ridge keeps the
//! determinant defined while fewer than 7 are chosen), then exchanged one at a time for a better
//! candidate until no exchange helps (Fedorov). The result maximises the volume of information,
//! which spreads the poses over x, y and φ as far as the workspace and the limits let them.

#include "robot.h"
#include "types.h"

#include <array>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

namespace rrr {

struct CalibrationDesignOptions {
    int count = 30;                  //!< poses wanted (at least kMinCalibrationSamples)
    //! Both singularity closenesses at least this: far enough from them that a real robot some
    //! millimetres and a degree or two off the nominal one still assembles nearby.
    double minCloseness = 0.2;
    //! Crank limits [rad] per motor (min, max), multi-turn: a crank angle is allowed when one of
    //! its turns lies inside. The default allows every angle.
    std::array<std::array<double, 2>, 3> crankLimits{{{-1e9, 1e9}, {-1e9, 1e9}, {-1e9, 1e9}}};
    int gridXY = 21;                 //!< candidates along x and along y over the reachable box
    int gridPhi = 24;                //!< candidate orientations over a full turn
    //! Orientations tried [rad]: [phiMin, phiMax]; the default is a full turn.
    double phiMin = -std::numbers::pi, phiMax = std::numbers::pi;
    //! Expected measurement noise of a pose (the design's weights): x, y [robot units], φ [rad].
    double sigmaPosition = 0.1, sigmaPhi = 0.002;
    //! A further test a pose must pass (the camera sees its markers, the work table…); none
    //! when empty.
    std::function<bool(const Pose&)> admissible;
};

struct CalibrationPose {
    Pose pose;
    Cranks cranks;  //!< the nominal robot's, in the working mode [rad]
};

struct CalibrationDesign {
    bool ok = false;
    std::string message;                //!< why not, when !ok
    std::vector<CalibrationPose> poses;  //!< in the order to visit them
    int candidates = 0;                 //!< admissible candidates of the grid
    double logDetInformation = 0.0;     //!< log det of the chosen poses' information
    int rank = 0;                       //!< of the chosen poses' information (21: all identifiable)
};

//! Proposes `options.count` distinct poses for identifying `robot` in working mode `mode`.
CalibrationDesign designCalibrationPoses(const Robot& robot, const WorkingMode& mode, const CalibrationDesignOptions& options = {});

}  // namespace rrr

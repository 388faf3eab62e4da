#pragma once
//! The platform's pose (x, y, φ) in the base frame from its markers, given the camera pose.
//!
//! Each platform marker corner's ray is cut with the plane at the marker's height (so markers
//! above the base plane need no other correction), and the platform frame is fitted to those
//! points by least squares (2-D Procrustes). The residuals give the error estimate:
//! σ² = Σ|r_k|² / (2N − 3) for N corners; σx = σy = σ/√N and σφ = σ/√Σ|q_k − q̄|² with q_k
//! the corners in the platform frame (the covariance of the rigid fit).

#include "camera_setup.h"
#include "kinematics/types.h"
#include "markers.h"
#include "projection.h"

#include <vector>

namespace rrr::vision {

struct PoseError {
    double rms = 0.0;       //!< corner residual of the fit, RMS [robot units]
    double max = 0.0;       //!< largest corner residual [robot units]
    double rmsPx = 0.0;     //!< the fitted corners reprojected against the detected ones [px]
    double sigmaX = 0.0;    //!< standard deviation estimates of the pose [robot units]
    double sigmaY = 0.0;
    double sigmaPhi = 0.0;  //!< [rad]
};

struct PlatformFit {
    bool ok = false;
    Pose pose;
    PoseError error;
    std::vector<int> seen;
    std::vector<int> missing;
};

//! Fits the platform pose from the detected platform markers (at least one);
//! `ok` false when none is seen or a ray misses its plane.
PlatformFit fitPlatform(const CameraSetup& setup, const CameraPose& camera, const std::vector<DetectedMarker>& detected);

}  // namespace rrr::vision

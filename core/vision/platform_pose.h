#pragma once
//! The platform's pose (x, y, φ) in the base frame from its markers, given the camera pose.
//!
//! Each platform marker corner's ray is cut with the plane at the marker's height (so markers
//! above the base plane need no other correction), and the platform frame is fitted to those
//! points by least squares (2-D Procrustes). The residuals give the error estimate:
//! σ² = Σ|r_k|² / (2N − 3) for N corners; the corners' centroid is known to σ/√N in x and y,
//! φ to σφ = σ/√Σ|q_k − q̄|² with q_k the corners in the platform frame, independently; P lies
//! R(φ)·q̄ from the centroid, so P = p̄ − R(φ)·q̄ gets cov(P) = σ²/N·I + σφ²·g·gᵀ and
//! cov(P, φ) = −σφ²·g with g = ∂(R(φ)·q̄)/∂φ (the covariance of the rigid fit).

#include "camera_setup.h"
#include "detected_marker.h"
#include "kinematics/types.h"
#include "projection.h"

#include <Eigen/Core>

#include <vector>

namespace rrr::vision {

struct PoseError {
    double rms = 0.0;       //!< corner residual of the fit, RMS [robot units]
    double max = 0.0;       //!< largest corner residual [robot units]
    double rmsPx = 0.0;     //!< the fitted corners reprojected against the detected ones [px]
    double sigmaX = 0.0;    //!< standard deviation estimates of the pose [robot units]
    double sigmaY = 0.0;
    double sigmaPhi = 0.0;  //!< [rad]
    //! Covariance of (x, y, φ) [robot units², robot units·rad, rad²]; its diagonal is the
    //! square of the three σ above.
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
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

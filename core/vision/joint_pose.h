#pragma once
//! The camera and the platform fitted together, from every marker corner seen at once.
//!
//! Nine unknowns: the camera's rotation and translation over the base plane, and the
//! platform's x, y, φ. Each corner gives two residuals, its reprojection against the detected
//! pixel divided by that corner's σ (DetectedMarker::sigmaPx, the quality of its edge fit):
//! base corners fix the plane, platform corners (at their markers' height) the pose.
//! Levenberg–Marquardt from the sequential estimate (fitBasePlane, then fitPlatform).
//!
//! Outliers: a robust fit (Huber's, then Cauchy's weights, scale kHuberPx) finds where the
//! markers agree,
//! since least squares would spread one marker's error over them all; a marker whose corners
//! lie more than kOutlierPx, and kOutlierRatio times the median marker's, from it is dropped
//! and named, and the fit repeated, as long as kMinBaseMarkers base markers remain. Only base
//! markers are dropped: they are fixed in the base frame, while the platform's pose is free,
//! and among its few markers the robust fit cannot tell which one is off. The pose and its covariance are those of the plain weighted fit of the
//! markers kept.
//!
//! Uncertainty from the residuals: with J the Jacobian of the weighted residuals at the
//! solution and s² = Σ(r/σ)² / (2N − 9) their variance factor, cov = s²·(JᵀJ)⁻¹; the
//! platform's block is cov of (x, y, φ), the camera's uncertainty included.

#include "camera_setup.h"
#include "kinematics/types.h"
#include "detected_marker.h"
#include "platform_pose.h"
#include "projection.h"

#include <string>
#include <vector>

namespace rrr::vision {

constexpr double kHuberPx = 0.5;
constexpr double kOutlierPx = 1.5;
constexpr double kOutlierRatio = 4.0;

struct DroppedMarker {
    int id = 0;
    double rmsPx = 0.0;  //!< its corners against where the other markers' fit puts them [px]
};

struct JointFit {
    bool ok = false;
    CameraPose camera;
    Pose pose;
    PoseError error;
    double baseRmsPx = 0.0;  //!< reprojection of the base corners kept [px]
    std::vector<DroppedMarker> dropped;
};

//! Refines `camera` and `platform` (the sequential estimate) from the setup's markers among
//! `detected`; `ok` false when the start is not finite or too few markers are seen.
JointFit fitJoint(const CameraSetup& setup, const CameraPose& camera, const Pose& platform,
                  const std::vector<DetectedMarker>& detected);

}  // namespace rrr::vision

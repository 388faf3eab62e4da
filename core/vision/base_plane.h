#pragma once
//! The camera's pose over the base plane, from the base markers' corners (planar PnP).

#include "camera_setup.h"
#include "detected_marker.h"
#include "projection.h"

#include <vector>

namespace rrr::vision {

struct BasePlaneFit {
    bool ok = false;
    CameraPose pose;
    double rmsPx = 0.0;        //!< reprojection residual of the base corners [px]
    std::vector<int> seen;     //!< base marker ids found in the image
    std::vector<int> missing;  //!< base marker ids of the setup not found
};

//! Minimum number of base markers a camera pose is fitted from: one marker's four corners fix
//! a pose, but poorly at a distance; two far apart fix it well.
constexpr int kMinBaseMarkers = 2;

//! Fits the camera pose (IPPE, then Levenberg–Marquardt on the reprojection error) from the
//! detected base markers; `ok` is false when fewer than kMinBaseMarkers are seen.
BasePlaneFit fitBasePlane(const CameraSetup& setup, const std::vector<DetectedMarker>& detected);

}  // namespace rrr::vision

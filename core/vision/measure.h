#pragma once
//! One camera frame to the platform's pose: detect, fit the base plane, fit the platform.

#include "base_plane.h"
#include "camera_setup.h"
#include "markers.h"
#include "platform_pose.h"

#include <opencv2/core.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace rrr::vision {

enum class MeasureStatus {
    Ok,
    WrongImageSize,    //!< the image is not the size the camera was calibrated at
    NoBasePlane,       //!< too few base markers seen (or no consistent camera pose)
    NoPlatform,        //!< no platform marker seen
};
std::string_view toString(MeasureStatus status);

struct Measurement {
    MeasureStatus status = MeasureStatus::NoBasePlane;
    std::string message;  //!< what went wrong, naming the markers not found; empty when Ok
    std::vector<DetectedMarker> markers;  //!< every marker detected (of any id)
    BasePlaneFit base;
    PlatformFit platform;  //!< valid when status is Ok
};

//! The pose from markers already detected in a frame of the setup's camera.
Measurement measureMarkers(const CameraSetup& setup, std::vector<DetectedMarker> markers);
//! Detects the markers in an image and measures; checks the image size against the camera.
Measurement measureImage(const CameraSetup& setup, const cv::Mat& image);

//! "3, 7" for a list of ids.
std::string idList(const std::vector<int>& ids);

}  // namespace rrr::vision

#pragma once
//! One camera frame to the platform's pose: detect, check the frame's sharpness and exposure,
//! fit the base plane, fit the platform, then refine both from every corner at once.

#include "base_plane.h"
#include "camera_setup.h"
#include "detected_marker.h"
#include "frame_quality.h"
#include "image.h"
#include "joint_pose.h"
#include "platform_pose.h"

#include <string>
#include <string_view>
#include <vector>

namespace rrr::vision {

enum class MeasureStatus {
    Ok,
    WrongImageSize,    //!< the image is not the size the camera was calibrated at
    NoBasePlane,       //!< too few base markers seen (or no consistent camera pose)
    NoPlatform,        //!< no platform marker seen
    TooBlurred,        //!< the frame's sharpness is below the setup's limit
    TooDark,           //!< its contrast is below the limit
    Overexposed,       //!< too many of its pixels are clipped at white
};
std::string_view toString(MeasureStatus status);

struct Measurement {
    MeasureStatus status = MeasureStatus::NoBasePlane;
    std::string message;  //!< what went wrong, naming the markers not found; empty when Ok
    std::vector<DetectedMarker> markers;  //!< every marker detected (of any id)
    FrameQuality quality;                 //!< of the frame (measureImage only)
    BasePlaneFit base;
    PlatformFit platform;  //!< valid when status is Ok
    //! Markers left out of the pose because their corners disagree with the others'.
    std::vector<DroppedMarker> dropped;
    //! "marker 2 dropped: …" when some were; empty otherwise (also when Ok).
    std::string note;
};

//! The pose from markers already detected in a frame of the setup's camera.
Measurement measureMarkers(const CameraSetup& setup, std::vector<DetectedMarker> markers);
//! Detects the markers in an image with the setup's detector settings, checks the frame
//! (size, sharpness, exposure) and measures.
Measurement measureImage(const CameraSetup& setup, const Image& image);

//! "3, 7" for a list of ids.
std::string idList(const std::vector<int>& ids);

}  // namespace rrr::vision

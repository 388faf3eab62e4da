#pragma once
//! Whether a frame can be trusted: sharpness and exposure over the markers' regions.
//!
//! Sharpness is the variance of the Laplacian of the region (smoothed by σ = 1 px first, so
//! that sensor noise, whose Laplacian is as large as an edge's, does not pass for detail),
//! divided by the region's contrast² and scaled by 10⁴: a unit-free number that falls as
//! 1/σ_blur⁴ with defocus and does not change with exposure. Contrast is the grey-level
//! span between the darkest and the lightest 5 % of the region; clipping the fraction of its
//! pixels at 255, where the sensor saturates and an edge's profile is cut.

#include "camera_setup.h"
#include "detected_marker.h"
#include "image.h"

#include <string>
#include <vector>

namespace rrr::vision {

struct FrameQuality {
    double sharpness = 0.0;        //!< see above (unit-free)
    double contrast = 0.0;         //!< [grey levels]
    double clippedFraction = 0.0;  //!< of the region's pixels at 255
    bool markerRegions = false;    //!< measured over detected markers (else the whole frame)
};

enum class FrameVerdict {
    Ok,
    TooBlurred,   //!< sharpness below DetectorSettings::minSharpness
    TooDark,      //!< contrast below DetectorSettings::minContrast
    Overexposed,  //!< clipped fraction above DetectorSettings::maxClippedFraction
};

//! The quality of an 8-bit grey frame over the detected markers (each with a margin of a
//! third of its size), or over the whole frame when none was detected.
FrameQuality frameQuality(const Image& grey, const std::vector<DetectedMarker>& markers);

//! The first check of `settings` that `quality` fails, and a message naming the measure,
//! its limit and the setup field ("" when Ok). A frame without detected markers passes:
//! the markers not found are the message then.
struct FrameCheck {
    FrameVerdict verdict = FrameVerdict::Ok;
    std::string message;
};
FrameCheck checkFrame(const FrameQuality& quality, const DetectorSettings& settings);

}  // namespace rrr::vision

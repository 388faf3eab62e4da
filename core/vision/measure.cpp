#include "measure.h"

#include "image_cv.h"
#include "markers.h"

#include <cstdio>

namespace rrr::vision {

std::string_view toString(MeasureStatus status) {
    switch (status) {
    case MeasureStatus::Ok: return "ok";
    case MeasureStatus::WrongImageSize: return "wrong_image_size";
    case MeasureStatus::NoBasePlane: return "base_markers_not_found";
    case MeasureStatus::NoPlatform: return "platform_markers_not_found";
    case MeasureStatus::TooBlurred: return "too_blurred";
    case MeasureStatus::TooDark: return "too_dark";
    case MeasureStatus::Overexposed: return "overexposed";
    }
    return "unknown";
}

std::string idList(const std::vector<int>& ids) {
    std::string out;
    for (int id : ids) out += (out.empty() ? "" : ", ") + std::to_string(id);
    return out;
}

Measurement measureMarkers(const CameraSetup& setup, std::vector<DetectedMarker> markers) {
    Measurement m;
    m.markers = std::move(markers);
    m.base = fitBasePlane(setup, m.markers);
    if (!m.base.ok) {
        m.status = MeasureStatus::NoBasePlane;
        if (static_cast<int>(m.base.seen.size()) < kMinBaseMarkers)
            m.message = "base markers not found: " + idList(m.base.missing) + " (seen " +
                        std::to_string(m.base.seen.size()) + " of " + std::to_string(setup.baseMarkers.size()) +
                        ", at least " + std::to_string(kMinBaseMarkers) + " needed)";
        else
            m.message = "base markers " + idList(m.base.seen) + " give no camera pose above the base plane";
        return m;
    }
    m.platform = fitPlatform(setup, m.base.pose, m.markers);
    if (!m.platform.ok) {
        m.status = MeasureStatus::NoPlatform;
        m.message = m.platform.seen.empty() ? "platform markers not found: " + idList(m.platform.missing)
                                            : "platform markers " + idList(m.platform.seen) + " lie outside the camera's view of their plane";
        return m;
    }
    // Every corner at once, weighted by its quality; the sequential fit stays where the joint
    // one does not converge.
    const JointFit joint = fitJoint(setup, m.base.pose, m.platform.pose, m.markers);
    if (joint.ok) {
        m.base.pose = joint.camera;
        m.base.rmsPx = joint.baseRmsPx;
        m.platform.pose = joint.pose;
        m.platform.error = joint.error;
        m.dropped = joint.dropped;
        for (const DroppedMarker& d : joint.dropped) {
            char px[32];
            std::snprintf(px, sizeof px, "%.2f", d.rmsPx);
            m.note += (m.note.empty() ? "" : "; ") + std::string("marker ") + std::to_string(d.id) + " dropped: its corners lie " + px +
                      " px from where the other markers put them";
        }
    }
    m.status = MeasureStatus::Ok;
    return m;
}

Measurement measureImage(const CameraSetup& setup, const Image& frame) {
    const cv::Mat image = matOf(frame);
    if (image.cols != setup.camera.width || image.rows != setup.camera.height) {
        Measurement m;
        m.status = MeasureStatus::WrongImageSize;
        m.message = "the image is " + std::to_string(image.cols) + "x" + std::to_string(image.rows) +
                    ", the camera was calibrated at " + std::to_string(setup.camera.width) + "x" +
                    std::to_string(setup.camera.height);
        return m;
    }
    const cv::Mat grey = greyOf(image);
    std::vector<DetectedMarker> markers = grey.empty() ? std::vector<DetectedMarker>{} : detectMarkers(grey, setup.detector);
    const FrameQuality quality = grey.empty() ? FrameQuality{} : frameQuality(imageOf(grey), markers);
    const FrameCheck check = checkFrame(quality, setup.detector);
    if (check.verdict != FrameVerdict::Ok) {
        // A frame that cannot be trusted gives no pose, even where its markers were found.
        Measurement m;
        m.markers = std::move(markers);
        m.quality = quality;
        m.status = check.verdict == FrameVerdict::TooBlurred ? MeasureStatus::TooBlurred
                   : check.verdict == FrameVerdict::TooDark  ? MeasureStatus::TooDark
                                                             : MeasureStatus::Overexposed;
        m.message = check.message;
        return m;
    }
    Measurement m = measureMarkers(setup, std::move(markers));
    m.quality = quality;
    return m;
}

}  // namespace rrr::vision

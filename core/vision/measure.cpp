#include "measure.h"

namespace rrr::vision {

std::string_view toString(MeasureStatus status) {
    switch (status) {
    case MeasureStatus::Ok: return "ok";
    case MeasureStatus::WrongImageSize: return "wrong_image_size";
    case MeasureStatus::NoBasePlane: return "base_markers_not_found";
    case MeasureStatus::NoPlatform: return "platform_markers_not_found";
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
    m.status = MeasureStatus::Ok;
    return m;
}

Measurement measureImage(const CameraSetup& setup, const cv::Mat& image) {
    if (image.cols != setup.camera.width || image.rows != setup.camera.height) {
        Measurement m;
        m.status = MeasureStatus::WrongImageSize;
        m.message = "the image is " + std::to_string(image.cols) + "x" + std::to_string(image.rows) +
                    ", the camera was calibrated at " + std::to_string(setup.camera.width) + "x" +
                    std::to_string(setup.camera.height);
        return m;
    }
    return measureMarkers(setup, detectMarkers(image));
}

}  // namespace rrr::vision

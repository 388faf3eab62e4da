#include "view_check.h"

#include "marker_geometry.h"

namespace rrr::vision {

bool platformInView(const CameraSetup& setup, const CameraPose& camera, const Pose& pose, double marginPx) {
    for (const PlatformMarker& m : setup.platformMarkers) {
        const auto corners = platformCorners(m, pose);
        for (const Eigen::Vector3d& c : corners)
            if (!((camera.rotation * c + camera.translation).z() > 0)) return false;
        for (const Eigen::Vector2d& px : projectPoints(setup.camera, camera, {corners.begin(), corners.end()}))
            if (!(px.x() >= marginPx && px.y() >= marginPx && px.x() <= setup.camera.width - 1 - marginPx &&
                  px.y() <= setup.camera.height - 1 - marginPx))
                return false;
    }
    return true;
}

}  // namespace rrr::vision

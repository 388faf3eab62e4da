#pragma once
// Short videos of the test scene (scene.h) for the frame sources, the camera worker and the
// Camera dock: one rendered frame per platform pose, Motion JPEG in AVI (OpenCV's own
// writer, always built in).

#include "scene.h"

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <numbers>
#include <string>
#include <vector>

namespace rrr::vision::testing {

//! The camera the scene videos are taken from: 20° off the vertical.
inline CameraPose videoCamera() { return tiltedCamera(20 * std::numbers::pi / 180, 0.7); }

//! Writes the scene with the platform at each pose in turn; false when the file cannot be written.
inline bool writeSceneVideo(const std::string& path, const CameraSetup& setup, const std::vector<Pose>& poses,
                            double fps = 10) {
    const SyntheticCamera synth(setup.camera);
    cv::VideoWriter writer(path, cv::CAP_OPENCV_MJPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps,
                           cv::Size(setup.camera.width, setup.camera.height), true);
    if (!writer.isOpened()) return false;
    writer.set(cv::VIDEOWRITER_PROP_QUALITY, 98);
    RenderOptions options;
    for (std::size_t i = 0; i < poses.size(); ++i) {
        options.seed = static_cast<unsigned>(i + 1);
        cv::Mat bgr;
        cv::cvtColor(synth.render(videoCamera(), sceneTextures(setup, poses[i]), options), bgr, cv::COLOR_GRAY2BGR);
        writer.write(bgr);
    }
    writer.release();
    return true;
}

}  // namespace rrr::vision::testing

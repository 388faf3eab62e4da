#pragma once
// The thesis setup under real light, for the vision tests, the `camera_light_table` tool and
// the benchmark: a 1280×720 webcam with barrel distortion that sees the whole base plate
// (750 mm square on the prototype, 3000 units on the thesis robot) from 4700 units, over the
// thesis robot (program units) or the prototype (¼ scale, mm); three base markers of 160
// units near the plate's corners, one platform marker of 250 units 60 units above the base,
// the camera tilted up to 25°. The markers are small in the picture: 160 units is some 34 px. Each condition is 8 frames of random platform poses, degraded the way real pictures
// are; a frame is good when P is within 0.3 % of the robot's size and φ within 0.3°.

#include "io/robot_file.h"
#include "vision/marker_geometry.h"
#include "vision/image_cv.h"
#include "vision/measure.h"
#include "vision/synthetic.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace rrr::vision::testing {

//! A webcam at 1280×720 with a little barrel distortion.
inline CameraModel lightCamera() {
    CameraModel cam;
    cam.width = 1280;
    cam.height = 720;
    cam.matrix << 1000, 0, 641.5, 0, 998, 358.5, 0, 0, 1;
    cam.distortion = {-0.12, 0.05, 0.0004, -0.0003, -0.006};
    return cam;
}

//! `scale` 1 for the thesis robot (program units), 0.25 for the prototype (mm).
inline CameraSetup lightSetup(double scale) {
    CameraSetup s;
    s.camera = lightCamera();
    // The plate is centred on the ground joints' centroid (0, 924).
    s.baseMarkers = {{0, Eigen::Vector2d(-1300, -350) * scale, 160 * scale},
                     {1, Eigen::Vector2d(1300, -350) * scale, 160 * scale},
                     {2, Eigen::Vector2d(1300, 2200) * scale, 160 * scale}};
    // Over the platform's centroid (P is 400 units from its joint 3, not at the centroid).
    s.platformMarkers = {{10, Eigen::Vector2d(400 * std::numbers::sqrt3 / 3 - 400 / 3.0, 0) * scale, 0.0, 250 * scale, 60 * scale}};
    return s;
}

//! The two robots the frames are taken of.
struct LightRobot {
    std::string name;  //!< the preset
    double scale;      //!< of lightSetup()
};
inline std::vector<LightRobot> lightRobots() { return {{"thesis", 1.0}, {"prototype", 0.25}}; }

//! One way of taking the pictures.
struct LightCondition {
    std::string name;
    RenderOptions options;
};

//! The conditions of the table: a clean frame, each degradation on its own, the four of a
//! desk's webcam at once (noise, defocus, JPEG, light), and motion blur.
inline std::vector<LightCondition> lightConditions() {
    std::vector<LightCondition> out;
    RenderOptions clean;  // the renderer's defaults: σ 0.6 px optics, σ 2 grey levels of noise
    out.push_back({"clean", clean});
    RenderOptions o = clean;
    o.noiseSigma = 8;
    out.push_back({"sensor noise sigma 8", o});
    o = clean;
    o.blurSigmaPx = 2;
    out.push_back({"defocus blur sigma 2 px", o});
    o = clean;
    o.jpegQuality = 50;
    out.push_back({"JPEG quality 50", o});
    o = clean;
    o.lightStart = 1.10;
    o.lightEnd = 0.45;
    out.push_back({"light 110 % to 45 %", o});
    o = clean;
    o.motionBlurPx = 4;
    o.motionAngle = 30 * std::numbers::pi / 180;
    out.push_back({"motion blur 4 px at 30 deg", o});
    o = clean;
    o.noiseSigma = 8;
    o.blurSigmaPx = 2;
    o.jpegQuality = 50;
    o.lightStart = 1.10;
    o.lightEnd = 0.45;
    out.push_back({"all four at once", o});
    return out;
}

constexpr int kLightFrames = 8;
constexpr double kGoodPositionFraction = 0.003;  //!< of the robot's size
constexpr double kGoodAngleDeg = 0.3;

//! A view of one frame: where the camera stands and where the platform is.
struct LightView {
    CameraPose camera;
    Pose truth;
};

//! Every marker corner projects at least `marginPx` inside the image.
inline bool lightInView(const CameraSetup& setup, const LightView& view, double marginPx = 30) {
    std::vector<Eigen::Vector3d> pts;
    for (const auto& m : setup.baseMarkers)
        for (const auto& c : baseCorners(m)) pts.push_back(c);
    for (const auto& m : setup.platformMarkers)
        for (const auto& c : platformCorners(m, view.truth)) pts.push_back(c);
    for (const auto& p : projectPoints(setup.camera, view.camera, pts))
        if (p.x() < marginPx || p.y() < marginPx || p.x() > setup.camera.width - marginPx || p.y() > setup.camera.height - marginPx)
            return false;
    return true;
}

//! The 8 views of a condition (the same for every condition and both robots, scaled): frame
//! k tilted by 25°·k/7 towards a random azimuth, 4700 units from the plate's centre, the
//! platform at a random pose around the thesis home (0, 1000, 150°).
inline std::vector<LightView> lightViews(const CameraSetup& setup, double scale, unsigned seed = 2026) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> azimuth(-std::numbers::pi, std::numbers::pi), x(-250, 250), y(650, 1050),
        phi(110, 190);
    std::vector<LightView> out;
    const Eigen::Vector3d target = Eigen::Vector3d(0, 924, 0) * scale;
    for (int k = 0; k < kLightFrames; ++k) {
        const double tilt = 25.0 * std::numbers::pi / 180 * k / (kLightFrames - 1);
        for (int attempt = 0;; ++attempt) {
            const double a = azimuth(rng);
            const Eigen::Vector3d dir(std::sin(tilt) * std::cos(a), std::sin(tilt) * std::sin(a), std::cos(tilt));
            LightView v{lookAt(target + 4700 * scale * dir, target), Pose{x(rng) * scale, y(rng) * scale, phi(rng) * std::numbers::pi / 180}};
            if (lightInView(setup, v, 15) || attempt == 200) {
                out.push_back(v);
                break;
            }
        }
    }
    return out;
}

//! The frames of one condition, rendered.
inline std::vector<cv::Mat> lightFrames(const SyntheticCamera& synth, const CameraSetup& setup, const std::vector<LightView>& views,
                                        const RenderOptions& options) {
    std::vector<cv::Mat> out;
    for (std::size_t k = 0; k < views.size(); ++k) {
        RenderOptions o = options;
        o.seed = static_cast<unsigned>(k + 1);
        out.push_back(synth.render(views[k].camera, sceneTextures(setup, views[k].truth), o));
    }
    return out;
}

//! One row of the table.
struct LightRow {
    int frames = 0;
    int measured = 0;  //!< status Ok
    int good = 0;      //!< measured, and within the tolerances
    double worstPosition = 0;  //!< over the measured frames [robot units]
    double worstAngleDeg = 0;
    std::vector<std::string> refusals;  //!< the message of each frame not measured
};

inline double positionError(const Pose& a, const Pose& b) { return std::hypot(a.x - b.x, a.y - b.y); }
inline double angleErrorDeg(const Pose& a, const Pose& b) { return std::abs(wrapPi(a.phi - b.phi)) * 180 / std::numbers::pi; }

//! Measures the frames (with `measure`, the studio's measureImage by default) against the views.
inline LightRow lightRow(const CameraSetup& setup, const std::vector<LightView>& views, const std::vector<cv::Mat>& frames,
                         double robotSize,
                         const std::function<Measurement(const CameraSetup&, const cv::Mat&)>& measure =
                             [](const CameraSetup& s, const cv::Mat& frame) { return measureImage(s, imageOf(frame)); }) {
    LightRow row;
    for (std::size_t k = 0; k < frames.size(); ++k) {
        ++row.frames;
        const Measurement m = measure(setup, frames[k]);
        if (m.status != MeasureStatus::Ok) {
            row.refusals.push_back(m.message);
            continue;
        }
        ++row.measured;
        const double ePos = positionError(m.platform.pose, views[k].truth), ePhi = angleErrorDeg(m.platform.pose, views[k].truth);
        row.worstPosition = std::max(row.worstPosition, ePos);
        row.worstAngleDeg = std::max(row.worstAngleDeg, ePhi);
        if (ePos <= kGoodPositionFraction * robotSize && ePhi <= kGoodAngleDeg) ++row.good;
    }
    return row;
}

}  // namespace rrr::vision::testing

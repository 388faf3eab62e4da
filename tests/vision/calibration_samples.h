#pragma once
// Calibration samples as a camera would give them: a perturbed ("real") prototype visits
// poses, its platform markers' and the base markers' corners are projected through the scene's
// camera with Gaussian pixel noise, and the pose is fitted from those corners.

#include "scene.h"

#include "io/robot_file.h"
#include "kinematics/calibration.h"
#include "kinematics/inverse.h"
#include "vision/base_plane.h"
#include "vision/marker_geometry.h"
#include "vision/platform_pose.h"

#include <algorithm>
#include <random>

namespace rrr::vision::testing {

struct RealRobot {
    Robot robot;
    std::array<double, 3> offsets;  // [rad]
};

//! The prototype with every length and joint moved by up to `mm` and crank zeros off by up
//! to `deg`.
inline RealRobot perturbedPrototype(std::mt19937& rng, double mm = 2.0, double deg = 1.5) {
    const Robot p = presetRobot("prototype");
    std::uniform_real_distribution<double> d(-mm, mm), a(-degToRad(deg), degToRad(deg));
    std::array<Vec2, 3> base, plat;
    std::array<double, 3> crank{}, link{};
    for (int i = 0; i < 3; ++i) {
        base[i] = p.base(i) + Vec2(d(rng), d(rng));
        plat[i] = p.platform(i) + Vec2(d(rng), d(rng));
        crank[i] = p.crank(i) + d(rng);
        link[i] = p.link(i) + d(rng);
    }
    return {Robot("real", "mm", base, crank, link, plat), {a(rng), a(rng), a(rng)}};
}

//! `count` samples at random reachable poses (working mode +-+ ... any that solves), with
//! `noisePx` of corner noise. `varyPhi` false keeps φ at 0.4 rad.
inline std::vector<CalibrationSample> cameraSamples(const RealRobot& real, int count, double noisePx, std::mt19937& rng,
                                                    bool varyPhi = true) {
    const CameraSetup setup = sceneSetup();
    const CameraPose cam = tiltedCamera(degToRad(15), 0.5);
    std::normal_distribution<double> noise(0.0, noisePx);
    std::uniform_real_distribution<double> x(-130, 130), y(60, 330), phi(-1.0, 1.0);
    std::vector<CalibrationSample> out;
    std::vector<DetectedMarker> baseSum;
    std::vector<std::vector<DetectedMarker>> platformSeen;
    int frames = 0;
    for (int attempt = 0; static_cast<int>(out.size()) < count && attempt < 100 * count; ++attempt) {
        const Pose truth{x(rng), y(rng), varyPhi ? phi(rng) : 0.4};
        const IkModeResult ik = solveInverse(real.robot, truth, WorkingMode{{1, 1, 1}});
        if (ik.status != Status::Ok) continue;
        bool inView = true;
        for (const auto& m : setup.platformMarkers) {
            const auto corners = platformCorners(m, truth);
            for (const auto& px : projectPoints(setup.camera, cam, {corners.begin(), corners.end()}))
                inView = inView && px.x() > 10 && px.y() > 10 && px.x() < setup.camera.width - 10 && px.y() < setup.camera.height - 10;
        }
        if (!inView) continue;
        auto observe = [&](int id, const std::array<Eigen::Vector3d, 4>& corners) {
            const auto px = projectPoints(setup.camera, cam, {corners.begin(), corners.end()});
            DetectedMarker d;
            d.id = id;
            for (int k = 0; k < 4; ++k) d.corners[k] = px[k] + Eigen::Vector2d(noise(rng), noise(rng));
            return d;
        };
        // The camera stays put while the robot moves: its pose is fitted once, from the base
        // markers' corners averaged over every frame.
        for (const auto& m : setup.baseMarkers) {
            const DetectedMarker d = observe(m.id, baseCorners(m));
            auto it = std::find_if(baseSum.begin(), baseSum.end(), [&d](const DetectedMarker& b) { return b.id == d.id; });
            if (it == baseSum.end()) baseSum.push_back(d);
            else for (int k = 0; k < 4; ++k) it->corners[k] += d.corners[k];
        }
        ++frames;
        std::vector<DetectedMarker> seen;
        for (const auto& m : setup.platformMarkers) seen.push_back(observe(m.id, platformCorners(m, truth)));
        platformSeen.push_back(seen);
        CalibrationSample s;
        for (int i = 0; i < 3; ++i) s.commanded.theta[i] = ik.solution.angles.crank[i] - real.offsets[i];
        out.push_back(s);
    }
    for (auto& b : baseSum)
        for (auto& c : b.corners) c /= frames;
    const BasePlaneFit base = fitBasePlane(setup, baseSum);
    if (!base.ok) return {};
    for (std::size_t i = 0; i < out.size(); ++i) {
        const PlatformFit fit = fitPlatform(setup, base.pose, platformSeen[i]);
        if (!fit.ok) return {};
        out[i].measured = fit.pose;
    }
    return out;
}

}  // namespace rrr::vision::testing

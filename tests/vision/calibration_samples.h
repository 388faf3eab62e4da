#pragma once
// Calibration samples as a camera would give them: a perturbed ("real") prototype visits
// poses, its platform markers' and the base markers' corners are projected through the scene's
// camera with Gaussian pixel noise, and the pose is fitted from those corners.

#include "scene.h"

#include "io/robot_file.h"
#include "kinematics/calibration.h"
#include "kinematics/calibration_design.h"
#include "kinematics/forward.h"
#include "kinematics/inverse.h"
#include "vision/base_plane.h"
#include "vision/marker_geometry.h"
#include "vision/platform_pose.h"
#include "vision/view_check.h"

#include <algorithm>
#include <optional>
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

//! What the machine was sent and where the real platform then stood.
struct Visit {
    Cranks commanded;
    Pose truth;
};

//! Whether every platform marker of the setup is `margin` pixels inside the camera's image at `pose`.
inline bool markersInView(const CameraSetup& setup, const CameraPose& cam, const Pose& pose, double margin = 10) {
    return platformInView(setup, cam, pose, margin);
}

//! The samples a camera gives of `visits`: every marker corner projected with `noisePx` of
//! Gaussian noise, the pose fitted from them with its covariance. Empty when a fit fails.
inline std::vector<CalibrationSample> observedSamples(const CameraSetup& setup, const CameraPose& cam, const std::vector<Visit>& visits,
                                                      double noisePx, std::mt19937& rng) {
    std::normal_distribution<double> noise(0.0, noisePx);
    auto observe = [&](int id, const std::array<Eigen::Vector3d, 4>& corners) {
        const auto px = projectPoints(setup.camera, cam, {corners.begin(), corners.end()});
        DetectedMarker d;
        d.id = id;
        for (int k = 0; k < 4; ++k) d.corners[k] = px[k] + Eigen::Vector2d(noisePx > 0 ? noise(rng) : 0.0, noisePx > 0 ? noise(rng) : 0.0);
        return d;
    };
    // The camera stays put while the robot moves: its pose is fitted once, from the base
    // markers' corners averaged over every frame.
    std::vector<DetectedMarker> baseSum;
    std::vector<std::vector<DetectedMarker>> platformSeen;
    for (const Visit& v : visits) {
        for (const auto& m : setup.baseMarkers) {
            const DetectedMarker d = observe(m.id, baseCorners(m));
            auto it = std::find_if(baseSum.begin(), baseSum.end(), [&d](const DetectedMarker& b) { return b.id == d.id; });
            if (it == baseSum.end()) baseSum.push_back(d);
            else for (int k = 0; k < 4; ++k) it->corners[k] += d.corners[k];
        }
        std::vector<DetectedMarker> seen;
        for (const auto& m : setup.platformMarkers) seen.push_back(observe(m.id, platformCorners(m, v.truth)));
        platformSeen.push_back(seen);
    }
    for (auto& b : baseSum)
        for (auto& c : b.corners) c /= static_cast<double>(visits.size());
    const BasePlaneFit base = fitBasePlane(setup, baseSum);
    if (!base.ok) return {};
    std::vector<CalibrationSample> out;
    for (std::size_t i = 0; i < visits.size(); ++i) {
        const PlatformFit fit = fitPlatform(setup, base.pose, platformSeen[i]);
        if (!fit.ok) return {};
        CalibrationSample s;
        s.commanded = visits[i].commanded;
        s.measured = fit.pose;
        s.covariance = fit.error.covariance;
        out.push_back(s);
    }
    return out;
}

//! `count` samples at random reachable poses (working mode +++), with `noisePx` of corner
//! noise, seen by the scene's camera. `varyPhi` false keeps φ at 0.4 rad.
inline std::vector<CalibrationSample> cameraSamples(const RealRobot& real, int count, double noisePx, std::mt19937& rng,
                                                    bool varyPhi = true) {
    const CameraSetup setup = sceneSetup();
    const CameraPose cam = tiltedCamera(degToRad(15), 0.5);
    std::uniform_real_distribution<double> x(-130, 130), y(60, 330), phi(-1.0, 1.0);
    std::vector<Visit> visits;
    for (int attempt = 0; static_cast<int>(visits.size()) < count && attempt < 100 * count; ++attempt) {
        const Pose truth{x(rng), y(rng), varyPhi ? phi(rng) : 0.4};
        const IkModeResult ik = solveInverse(real.robot, truth, WorkingMode{{1, 1, 1}});
        if (ik.status != Status::Ok || !markersInView(setup, cam, truth)) continue;
        Visit v;
        for (int i = 0; i < 3; ++i) v.commanded.theta[i] = ik.solution.angles.crank[i] - real.offsets[i];
        v.truth = truth;
        visits.push_back(v);
    }
    return observedSamples(setup, cam, visits, noisePx, rng);
}

//! Where the real robot stands when sent the nominal cranks `commanded`: the assembly nearest
//! the nominal pose, when one lies within 50 mm and 25° of it (away from type II
//! singularities, the one a machine that got there continuously stands in).
inline std::optional<Pose> realPose(const RealRobot& real, const Cranks& commanded, const Pose& nominal) {
    Cranks c = commanded;
    for (int i = 0; i < 3; ++i) c.theta[i] += real.offsets[i];
    std::optional<Pose> best;
    double bestD = 1e300;
    for (const FkSolution& s : solveForward(real.robot, c).solutions) {
        const double dp = std::hypot(s.pose.x - nominal.x, s.pose.y - nominal.y), dphi = std::abs(wrapPi(s.pose.phi - nominal.phi));
        if (dp < 50 && dphi < degToRad(25) && dp + 100 * dphi < bestD) {
            bestD = dp + 100 * dphi;
            best = s.pose;
        }
    }
    return best;
}

//! The poses designCalibrationPoses proposes for the nominal prototype in working mode +++
//! with every platform marker in view (with room for the real robot's error).
inline CalibrationDesign prototypeDesign(const CameraSetup& setup, const CameraPose& cam, int count) {
    CalibrationDesignOptions o;
    o.count = count;
    o.gridXY = 31;
    o.gridPhi = 36;
    // The real robot stands some millimetres and a degree or two away from the nominal pose.
    o.admissible = [&](const Pose& p) { return markersInView(setup, cam, p, 60); };
    return designCalibrationPoses(presetRobot("prototype"), WorkingMode{{1, 1, 1}}, o);
}

//! Samples of the real robot sent the cranks of `design`'s poses; a pose where it does not
//! assemble near the nominal one (a machine would refuse the move) is left out.
inline std::vector<CalibrationSample> designedSamples(const RealRobot& real, const CalibrationDesign& design, double noisePx,
                                                      std::mt19937& rng, const CameraSetup& setup, const CameraPose& cam) {
    if (!design.ok) return {};
    std::vector<Visit> visits;
    for (const CalibrationPose& at : design.poses) {
        const auto truth = realPose(real, at.cranks, at.pose);
        if (!truth) continue;
        if (!markersInView(setup, cam, *truth)) return {};
        visits.push_back({at.cranks, *truth});
    }
    return observedSamples(setup, cam, visits, noisePx, rng);
}

}  // namespace rrr::vision::testing

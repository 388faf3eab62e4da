// Writes the pictures and files the `rrr camera` and `rrr calibrate` checks run on:
//   setup.json             the scene's setup (tests/vision/scene.h)
//   frame.png              the platform at (12.5, 205, 17°), camera tilted 20°
//   no_platform.png        the same view without platform markers
//   one_base.png           only base marker 2 in view
//   charuco/view*.png      a 7x5 board (30 mm squares, 22 mm markers), 16 views
//   samples.csv            30 calibration samples of a perturbed prototype, 0.1 px noise
// Usage: make_fixtures DIR
//    or: make_fixtures --collect-frames PLAN.csv DIR
//   writes DIR/pose_NNN.png, the frame of each planned pose (`rrr calibrate collect --plan`) as
//   a perturbed prototype (DIR/truth.json, crank offsets in DIR/offsets.txt [deg]) stands
//   when sent its cranks, seen as frame.png is.
#include "calibration_samples.h"
#include "charuco_images.h"
#include "scene.h"

#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <fstream>
#include <iostream>

namespace {

int collectFrames(const std::string& plan, const std::filesystem::path& dir) {
    using namespace rrr::vision;
    std::ifstream in(plan);
    std::string line;
    std::vector<rrr::CalibrationPose> poses;
    std::getline(in, line);
    while (std::getline(in, line)) {
        std::vector<double> v;
        std::stringstream ss(line);
        for (std::string cell; std::getline(ss, cell, ',');) v.push_back(std::stod(cell));
        if (v.size() != 7) return 1;
        poses.push_back({{v[1], v[2], rrr::degToRad(v[3])}, {{rrr::degToRad(v[4]), rrr::degToRad(v[5]), rrr::degToRad(v[6])}}});
    }
    if (poses.empty()) return 1;
    std::filesystem::create_directories(dir);
    std::mt19937 rng(42);
    const auto real = testing::perturbedPrototype(rng);
    const CameraSetup setup = testing::sceneSetup();
    const SyntheticCamera synth(setup.camera);
    const CameraPose cam = testing::tiltedCamera(rrr::degToRad(20), 0.7);
    for (std::size_t k = 0; k < poses.size(); ++k) {
        const auto truth = testing::realPose(real, poses[k].cranks, poses[k].pose);
        if (!truth) {
            std::cerr << "make_fixtures: the perturbed robot does not assemble near planned pose " << k + 1 << "\n";
            return 1;
        }
        char name[32];
        std::snprintf(name, sizeof name, "pose_%03zu.png", k + 1);
        RenderOptions options;
        options.seed = static_cast<unsigned>(k + 1);
        if (!cv::imwrite((dir / name).string(), synth.render(cam, sceneTextures(setup, *truth), options))) return 1;
    }
    std::ofstream(dir / "truth.json") << rrr::robotToJson(real.robot);
    std::ofstream(dir / "offsets.txt") << rrr::radToDeg(real.offsets[0]) << " " << rrr::radToDeg(real.offsets[1]) << " "
                                       << rrr::radToDeg(real.offsets[2]) << "\n";
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    using namespace rrr::vision;
    if (argc == 4 && std::string(argv[1]) == "--collect-frames") return collectFrames(argv[2], argv[3]);
    if (argc != 2) {
        std::cerr << "usage: make_fixtures DIR\n";
        return 2;
    }
    const std::filesystem::path dir = argv[1];
    std::filesystem::create_directories(dir / "charuco");
    const CameraSetup setup = testing::sceneSetup();
    std::ofstream(dir / "setup.json") << setupToJson(setup);
    const SyntheticCamera synth(setup.camera);
    const CameraPose cam = testing::tiltedCamera(rrr::degToRad(20), 0.7);
    const rrr::Pose pose{12.5, 205, rrr::degToRad(17)};
    bool ok = cv::imwrite((dir / "frame.png").string(), synth.render(cam, sceneTextures(setup, pose)));
    CameraSetup bare = setup;
    bare.platformMarkers.clear();
    ok = ok && cv::imwrite((dir / "no_platform.png").string(), synth.render(cam, sceneTextures(bare, pose)));
    CameraSetup oneBase = setup;
    oneBase.baseMarkers = {setup.baseMarkers[2]};
    ok = ok && cv::imwrite((dir / "one_base.png").string(), synth.render(cam, sceneTextures(oneBase, pose)));
    for (const auto& [name, image] : testing::charucoViews(setup.camera, 7, 5, 30, 22, 16))
        ok = ok && cv::imwrite((dir / "charuco" / name).string(), matOf(image));
    std::mt19937 rng(42);
    const auto real = testing::perturbedPrototype(rng);
    const auto samples = testing::cameraSamples(real, 30, 0.1, rng);
    std::ofstream csv(dir / "samples.csv");
    csv << "t1,t3,t5,x,y,phi\n";
    csv.precision(12);
    for (const auto& smp : samples)
        csv << rrr::radToDeg(smp.commanded.theta[0]) << "," << rrr::radToDeg(smp.commanded.theta[1]) << ","
            << rrr::radToDeg(smp.commanded.theta[2]) << "," << smp.measured.x << "," << smp.measured.y << ","
            << rrr::radToDeg(smp.measured.phi) << "\n";
    ok = ok && samples.size() == 30 && csv.good();
    if (!ok) {
        std::cerr << "make_fixtures: cannot write into " << dir << "\n";
        return 1;
    }
    return 0;
}

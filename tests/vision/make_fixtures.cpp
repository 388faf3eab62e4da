// Writes the pictures and files the `rrr camera` and `rrr calibrate` checks run on:
//   setup.json             the scene's setup (tests/vision/scene.h)
//   frame.png              the platform at (12.5, 205, 17°), camera tilted 20°
//   no_platform.png        the same view without platform markers
//   one_base.png           only base marker 2 in view
//   charuco/view*.png      a 7x5 board (30 mm squares, 22 mm markers), 16 views
//   samples.csv            30 calibration samples of a perturbed prototype, 0.1 px noise
// Usage: make_fixtures DIR
#include "calibration_samples.h"
#include "charuco_images.h"
#include "scene.h"

#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>

int main(int argc, char** argv) {
    using namespace rrr::vision;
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
        ok = ok && cv::imwrite((dir / "charuco" / name).string(), image);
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

// Camera measurement speed: marker detection and the platform pose on one 1280×720 frame
// (target ≤ 15 ms) with the setup's detector settings (the defaults, chosen by measurement),
// and the parts on their own: on the prototype scene, and on the thesis setup in real light
// (tests/vision/light_scene.h) clean and with the four degradations at once.
#include "light_scene.h"
#include "scene.h"

#include "vision/frame_quality.h"
#include "vision/image_cv.h"
#include "vision/markers.h"
#include "vision/measure.h"

#include <benchmark/benchmark.h>

namespace {

using namespace rrr::vision;

const cv::Mat& frame() {
    static const cv::Mat f = [] {
        const CameraSetup setup = testing::sceneSetup();
        const SyntheticCamera synth(setup.camera);
        return synth.render(testing::tiltedCamera(rrr::degToRad(20), 0.7), sceneTextures(setup, rrr::Pose{12.5, 205, 0.3}));
    }();
    return f;
}

// Frame 5 of the thesis setup's views (tilted 18°): clean (0) or all four degradations (1).
const cv::Mat& lightFrame(int which) {
    static const std::array<cv::Mat, 2> frames = [] {
        const CameraSetup setup = testing::lightSetup(1.0);
        const SyntheticCamera synth(setup.camera);
        const auto view = testing::lightViews(setup, 1.0)[5];
        const auto conditions = testing::lightConditions();
        return std::array<cv::Mat, 2>{synth.render(view.camera, sceneTextures(setup, view.truth), conditions.front().options),
                                      synth.render(view.camera, sceneTextures(setup, view.truth), conditions.back().options)};
    }();
    return frames[static_cast<std::size_t>(which)];
}

void BM_DetectAndPose(benchmark::State& state) {
    const CameraSetup setup = testing::sceneSetup();
    const Image f = imageOf(frame());
    for (auto _ : state) {
        const Measurement m = measureImage(setup, f);
        if (m.status != MeasureStatus::Ok) state.SkipWithError(m.message.c_str());
        benchmark::DoNotOptimize(m.platform.pose);
    }
    state.SetLabel("1280x720, 7 markers");
}
// OpenCV spreads detection over its worker threads: their CPU time counts too.
BENCHMARK(BM_DetectAndPose)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

void BM_DetectAndPoseThesisLight(benchmark::State& state) {
    const CameraSetup setup = testing::lightSetup(1.0);
    const Image f = imageOf(lightFrame(static_cast<int>(state.range(0))));
    for (auto _ : state) {
        const Measurement m = measureImage(setup, f);
        if (m.status != MeasureStatus::Ok) state.SkipWithError(m.message.c_str());
        benchmark::DoNotOptimize(m.platform.pose);
    }
    state.SetLabel(state.range(0) ? "1280x720, 4 markers, noise+defocus+JPEG+light" : "1280x720, 4 markers, clean");
}
BENCHMARK(BM_DetectAndPoseThesisLight)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

void BM_DetectOnly(benchmark::State& state) {
    const cv::Mat& f = frame();
    for (auto _ : state) benchmark::DoNotOptimize(detectMarkers(f));
}
BENCHMARK(BM_DetectOnly)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

void BM_FrameQuality(benchmark::State& state) {
    const cv::Mat& f = frame();
    const auto markers = detectMarkers(f);
    const Image grey = imageOf(f);
    for (auto _ : state) benchmark::DoNotOptimize(frameQuality(grey, markers));
}
BENCHMARK(BM_FrameQuality)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

void BM_PoseFromMarkers(benchmark::State& state) {
    const CameraSetup setup = testing::sceneSetup();
    const auto markers = detectMarkers(frame());
    for (auto _ : state) benchmark::DoNotOptimize(measureMarkers(setup, markers).platform.pose);
}
BENCHMARK(BM_PoseFromMarkers)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();

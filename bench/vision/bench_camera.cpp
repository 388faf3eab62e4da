// Camera measurement speed: marker detection and the platform pose on one 1280×720 frame
// (target ≤ 15 ms), and the parts on their own.
#include "scene.h"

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

void BM_DetectAndPose(benchmark::State& state) {
    const CameraSetup setup = testing::sceneSetup();
    const cv::Mat& f = frame();
    for (auto _ : state) {
        const Measurement m = measureImage(setup, f);
        if (m.status != MeasureStatus::Ok) state.SkipWithError(m.message.c_str());
        benchmark::DoNotOptimize(m.platform.pose);
    }
    state.SetLabel("1280x720, 7 markers");
}
// OpenCV spreads detection over its worker threads: their CPU time counts too.
BENCHMARK(BM_DetectAndPose)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

void BM_DetectOnly(benchmark::State& state) {
    const cv::Mat& f = frame();
    for (auto _ : state) benchmark::DoNotOptimize(detectMarkers(f));
}
BENCHMARK(BM_DetectOnly)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

void BM_PoseFromMarkers(benchmark::State& state) {
    const CameraSetup setup = testing::sceneSetup();
    const auto markers = detectMarkers(frame());
    for (auto _ : state) benchmark::DoNotOptimize(measureMarkers(setup, markers).platform.pose);
}
BENCHMARK(BM_PoseFromMarkers)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();

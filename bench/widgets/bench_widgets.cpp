// Frame cost of the live view: one inverse solve (what a mouse move in a drag does) plus
// one full paint of the robot view at 1920×1080, rendered offscreen into an image.

#include "robot_model.h"
#include "robot_scene.h"

#include <QApplication>
#include <QImage>
#include <QPainter>

#include <benchmark/benchmark.h>

#include <cmath>

namespace {

using namespace rrr;

// `turn`: the drag also turns the platform, so that the workspace overlay changes each frame.
void frame(benchmark::State& state, const SceneOptions& options, bool turn) {
    RobotModel model;
    RobotScene scene(&model);
    scene.options() = options;
    QImage image(1920, 1080, QImage::Format_ARGB32_Premultiplied);
    const ViewTransform t = ViewTransform::fit(scene.robotBounds(), QRectF(0, 0, 1920, 1080), 24.0);
    const Pose home = RobotModel::homePose(model.robot());
    double s = 0.0;
    for (auto _ : state) {
        // A small circle around home, as a drag would do.
        s += 0.05;
        const Pose pose{home.x + 60.0 * std::cos(s), home.y + 60.0 * std::sin(s), turn ? home.phi + 0.1 * std::sin(s) : home.phi};
        if (!model.setPose(pose)) state.SkipWithError("pose unreachable");
        QPainter painter(&image);
        scene.paint(painter, t);
        painter.end();
        benchmark::DoNotOptimize(image.constBits());
    }
    state.SetLabel("solve + paint 1920x1080");
}

SceneOptions allOverlays() {
    SceneOptions o;
    o.trace = true;
    o.workspace = true;
    return o;
}

//! The target: dragging P with the default layers (grid, legend, ghosts).
void BM_Frame_Default(benchmark::State& state) { frame(state, SceneOptions{}, true); }
//! Dragging P at constant φ with the trace and the workspace shown.
void BM_Frame_AllOverlays(benchmark::State& state) { frame(state, allOverlays(), false); }
//! Turning the platform with the workspace shown: the workspace is recomputed every frame.
void BM_Frame_AllOverlaysTurning(benchmark::State& state) { frame(state, allOverlays(), true); }

}  // namespace

BENCHMARK(BM_Frame_Default)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_Frame_AllOverlays)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_Frame_AllOverlaysTurning)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

int main(int argc, char** argv) {
    // Painting text needs a QGuiApplication; no display is needed.
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}

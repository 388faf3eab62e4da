// Frame cost of the live view: one inverse solve (what a mouse move in a drag does) plus
// one full paint of the robot view at 1920×1080, rendered offscreen into an image; and the
// frame rate of the video export of a path at 1280×720.

#include "path_model.h"
#include "robot_model.h"
#include "robot_scene.h"
#include "video_export.h"

#include <QApplication>
#include <QImage>
#include <QPainter>
#include <QTemporaryDir>

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>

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

// The video of the default circle around home (about 120 frames at 30 fps), written frame by
// frame; a finished file is read back and a new one opened outside the timing.
void video(benchmark::State& state, bool encode) {
    RobotModel model;
    PathModel path(&model);
    path.setShape(PathShape{});
    if (path.state() != PathState::Ok) return state.SkipWithError("the circle fails its check");
    VideoOptions options;
    options.size = QSize(1280, 720);
    options.fps = 30;
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("bench.mp4"));
    auto exporter = std::make_unique<VideoExport>(path, options);
    if (encode && exporter->open(file)) return state.SkipWithError("cannot open the video writer");
    int k = 0;
    for (auto _ : state) {
        if (!encode) {
            const QImage frame = exporter->renderFrame(k);
            benchmark::DoNotOptimize(frame.constBits());
            k = (k + 1) % exporter->frameCount();
            continue;
        }
        if (exporter->writeNextFrame()) return state.SkipWithError("cannot encode a frame");
        if (exporter->allWritten()) {
            state.PauseTiming();
            if (exporter->finish()) return state.SkipWithError("the video did not read back");
            exporter = std::make_unique<VideoExport>(path, options);
            if (exporter->open(file)) return state.SkipWithError("cannot open the video writer");
            state.ResumeTiming();
        }
    }
    state.SetItemsProcessed(state.iterations());
    state.SetLabel(encode ? QStringLiteral("frames/s, %1 1280x720").arg(exporter->format().suffix).toStdString()
                          : std::string("frames/s, painted only, 1280x720"));
}

//! The target: rendered, converted and encoded frames per second (≥ 30), by the wall clock
//! (the encoder may use threads of its own).
void BM_Video_Export720p(benchmark::State& state) { video(state, true); }
//! The painting alone, to tell the encoder's share.
void BM_Video_Render720p(benchmark::State& state) { video(state, false); }

}  // namespace

BENCHMARK(BM_Video_Export720p)->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_Video_Render720p)->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(5)->ReportAggregatesOnly(true);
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

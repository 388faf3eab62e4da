// Cost of one waypoint move in a drag: the path model rebuilds, times (time-optimal within
// the motors' default limits), samples at 1 kHz and checks the whole path. A drag recomputes
// at most every PathModel::kEditInterval_ms, so this is the share of each interval it takes.

#include "path_model.h"
#include "robot_model.h"

#include <QCoreApplication>

#include <benchmark/benchmark.h>

#include <cmath>

namespace {

using namespace rrr;

//! `n` waypoints on a circle of radius 150 around the home pose; the middle one moves.
void waypointMove(benchmark::State& state) {
    RobotModel model;
    PathModel path(&model);
    const Pose home = RobotModel::homePose(model.robot());
    const int n = static_cast<int>(state.range(0));
    std::vector<Pose> points;
    for (int k = 0; k < n; ++k) {
        const double a = 2.0 * kPi * k / n;
        points.push_back(Pose{home.x + 150.0 * std::cos(a), home.y + 150.0 * std::sin(a), home.phi});
    }
    path.setWaypoints(points);
    if (path.state() != PathState::Ok) state.SkipWithError("the waypoint path does not pass its check");
    const int moved = n / 2;
    double s = 0.0;
    for (auto _ : state) {
        s += 0.1;
        const Pose& p = points[static_cast<std::size_t>(moved)];
        path.moveWaypoint(moved, p.x + 20.0 * std::cos(s), p.y + 20.0 * std::sin(s));
        path.finishEdit();
        benchmark::DoNotOptimize(path.samples().data());
    }
    state.counters["samples"] = static_cast<double>(path.samples().size());
    state.counters["duration_s"] = path.duration();
}

}  // namespace

BENCHMARK(waypointMove)->Name("BM_PathModel_WaypointMove")->Arg(4)->Arg(12)->Arg(40)->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}

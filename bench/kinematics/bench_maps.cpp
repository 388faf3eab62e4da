// Maps over the task plane (core/analysis) and the batched inverse solver under them, on the
// thesis robot. The maps use every core, so they are timed in wall-clock time.
#include "analysis/maps.h"
#include "kinematics/inverse_batch.h"

#include <benchmark/benchmark.h>

#include <random>
#include <thread>
#include <vector>

namespace {

using namespace rrr;

// A square around the thesis workspace at 150°, so that the grid is N × N.
constexpr analysis::Bounds kSquare{-820, -90, 1170, 1900};

void batchInverse(benchmark::State& state, detail::BatchKernel kernel) {
    if (!detail::kernelAvailable(kernel)) {
        state.SkipWithError("this CPU lacks the kernel's instructions");
        return;
    }
    const Robot robot = Robot::thesis();
    constexpr std::size_t n = 4096;
    std::mt19937_64 gen(7);
    std::uniform_real_distribution<double> ux(-400, 400), uy(700, 1300), uphi(degToRad(120), degToRad(180));
    std::vector<double> x(n), y(n), phi(n), out[8], t1(n), t2(n);
    std::vector<unsigned char> reach(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = ux(gen), y[i] = uy(gen), phi[i] = uphi(gen);
    for (auto& o : out) o.resize(n);
    PoseArrays poses;
    poses.x = x.data(), poses.y = y.data(), poses.phi = phi.data(), poses.count = n;
    IkBatchOutput o;
    for (int i = 0; i < 3; ++i) o.crank[i] = out[i].data(), o.link[i] = out[3 + i].data();
    o.typeI = t1.data(), o.typeII = t2.data(), o.reachable = reach.data();
    const WorkingMode mode;
    for (auto _ : state) {
        detail::solveInverseBatch(kernel, robot, poses, mode, o);
        benchmark::DoNotOptimize(out[0].data());
        benchmark::ClobberMemory();
    }
    std::size_t reachable = 0;
    for (unsigned char r : reach) reachable += r;
    state.counters["reachable"] = double(reachable) / n;
    state.SetLabel(detail::kernelName(kernel));
    // Per pose (and mode: one mode per call): angles, both closenesses, the reach flag.
    state.counters["ns_per_pose"] =
        benchmark::Counter(double(n) * double(state.iterations()), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// What solveInverseBatch runs on this CPU (the widest build), then each narrower build.
void BM_IK_Batch(benchmark::State& state) { batchInverse(state, detail::widestKernel()); }
BENCHMARK(BM_IK_Batch);
void BM_IK_Batch_Avx2(benchmark::State& state) { batchInverse(state, detail::BatchKernel::Avx2); }
BENCHMARK(BM_IK_Batch_Avx2);
void BM_IK_Batch_Scalar(benchmark::State& state) { batchInverse(state, detail::BatchKernel::Scalar); }
BENCHMARK(BM_IK_Batch_Scalar);

void map(benchmark::State& state, analysis::MapKind kind, int resolution) {
    const Robot robot = Robot::thesis();
    analysis::MapRequest rq;
    rq.kind = kind;
    rq.phi = degToRad(150);
    rq.resolution = resolution;
    rq.bounds = kSquare;
    std::size_t reachable = 0;
    for (auto _ : state) {
        const analysis::MapResult m = analysis::computeMap(robot, rq);
        reachable = m.reachableCells();
        benchmark::DoNotOptimize(m.values.data());
    }
    state.counters["cells"] = double(resolution) * resolution;
    state.counters["reachable"] = double(reachable);
    state.counters["threads"] = double(std::thread::hardware_concurrency());
}

void BM_Map_Dexterity512(benchmark::State& state) { map(state, analysis::MapKind::Dexterity, 512); }
BENCHMARK(BM_Map_Dexterity512)->Unit(benchmark::kMillisecond)->UseRealTime();
void BM_Map_Singularity512(benchmark::State& state) { map(state, analysis::MapKind::Singularity, 512); }
BENCHMARK(BM_Map_Singularity512)->Unit(benchmark::kMillisecond)->UseRealTime();
// Every φ at 1° steps.
void BM_Map_Orientation256(benchmark::State& state) { map(state, analysis::MapKind::Orientation, 256); }
BENCHMARK(BM_Map_Orientation256)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

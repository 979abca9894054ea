// The simulator's hot path: one 640x480 frame of the lab world with shadows (floor, walls,
// boxes and cylinders: baked light maps) on ONE thread (a tbb::global_control of 1 thread, so
// the renderer's parallel code path runs serially), and the bake itself. The floor benchmark of
// bench/floor.hpp runs in the same program, and the ratio to it is printed at the end:
//
//   bench_sim --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include "floor.hpp"
#include "ratio_reporter.hpp"

#include <cmath>

#include <tbb/global_control.h>
#include <opencv2/core.hpp>

#include "io/world_yaml.hpp"
#include "sim/renderer.hpp"

namespace {

/// The lab world's render settings with shadows on.
monoscan::sim::RenderConfig lab_config(const monoscan::sim::World& world) {
    monoscan::sim::RenderConfig config = world.render;
    config.shadows = true;
    return config;
}

void BM_Sim_RenderLab_640x480(benchmark::State& state) {
    const tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
    cv::setNumThreads(1);
    const monoscan::sim::World world = monoscan::io::load_world("lab");
    const monoscan::sim::Renderer renderer(world, world.camera, lab_config(world));
    const auto poses = world.waypoints;
    std::uint64_t i = 0;
    for (auto _ : state) {
        // Each waypoint, facing the next one: views across the room, of walls and furniture.
        const auto& p = poses[i % poses.size()];
        const auto& q = poses[(i + 1) % poses.size()];
        const monoscan::Pose2 pose(p.x(), p.y(), std::atan2(q.y() - p.y(), q.x() - p.x()));
        auto frame = renderer.render(pose, 0.1 * static_cast<double>(i), i);
        benchmark::DoNotOptimize(frame.image.data);
        ++i;
    }
}
BENCHMARK(BM_Sim_RenderLab_640x480)->Unit(benchmark::kMillisecond)->MinTime(1.0);

void BM_Sim_BakeLab_LightMaps(benchmark::State& state) {
    const tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
    const monoscan::sim::World world = monoscan::io::load_world("lab");
    for (auto _ : state) {
        const monoscan::sim::Renderer renderer(world, world.camera, lab_config(world));
        benchmark::DoNotOptimize(&renderer);
    }
}
BENCHMARK(BM_Sim_BakeLab_LightMaps)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

int main(int argc, char** argv) { return monoscan::bench::run_with_ratios(argc, argv); }

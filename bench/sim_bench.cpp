// The simulator's hot path: one 640x480 frame of the lab world with shadows, on one core.
// Compare with BM_Floor_Filter3x3_640x480 (bench_floor) run in the same session.

#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>

#include "io/world_yaml.hpp"
#include "sim/renderer.hpp"

namespace {

void BM_Sim_RenderLab_640x480(benchmark::State& state) {
    cv::setNumThreads(1);
    const monoscan::sim::World world = monoscan::io::load_world("lab");
    monoscan::sim::RenderConfig config = world.render;
    config.parallel = false;  // the target is one core
    config.shadows = true;
    const monoscan::sim::Renderer renderer(world, world.camera, config);
    const auto poses = world.waypoints;
    std::uint64_t i = 0;
    for (auto _ : state) {
        const auto& p = poses[i % poses.size()];
        const auto& q = poses[(i + 1) % poses.size()];
        const monoscan::Pose2 pose(p.x(), p.y(), std::atan2(q.y() - p.y(), q.x() - p.x()));
        auto frame = renderer.render(pose, 0.1 * static_cast<double>(i), i);
        benchmark::DoNotOptimize(frame.image.data);
        ++i;
    }
}
BENCHMARK(BM_Sim_RenderLab_640x480)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_Sim_BuildLab_LightMap(benchmark::State& state) {
    const monoscan::sim::World world = monoscan::io::load_world("lab");
    monoscan::sim::RenderConfig config = world.render;
    config.parallel = false;
    for (auto _ : state) {
        const monoscan::sim::Renderer renderer(world, world.camera, config);
        benchmark::DoNotOptimize(&renderer);
    }
}
BENCHMARK(BM_Sim_BuildLab_LightMap)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

BENCHMARK_MAIN();

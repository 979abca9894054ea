// Hot paths of the spatial modules (docs/spatial.md): inserting one 640-beam camera-like scan
// into an occupancy grid, one MCL update with 1000 particles and 60 beams, A* across a
// 400 x 400 grid. The floor benchmark (bench/floor.hpp, one 3x3 filter2D pass over a 640x480
// frame) is registered here too, so the ratios come from one run (DESIGN.md, Benchmarks).

#include <benchmark/benchmark.h>

#include "floor.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include "localization/mcl.hpp"
#include "mapping/log_odds_update.hpp"
#include "mapping/ray_casting.hpp"
#include "planning/astar.hpp"
#include "planning/costmap.hpp"

namespace {

using namespace monoscan;

// A 10 m x 8 m room of 5 cm cells with a few boxes; walls 1 cell thick.
mapping::OccupancyGrid room() {
    const mapping::GridGeometry g(0.05, Eigen::Vector2d(-0.5, -0.5), 220, 180);
    mapping::OccupancyGrid grid(g, -3.0f);
    for (int y = 0; y < g.height(); ++y)
        for (int x = 0; x < g.width(); ++x) {
            const Eigen::Vector2d p = g.center_of({x, y});
            const bool wall = p.x() < 0.0 || p.y() < 0.0 || p.x() > 10.0 || p.y() > 8.0;
            const bool box = (p.x() > 3 && p.x() < 3.5 && p.y() > 2 && p.y() < 4) ||
                             (p.x() > 6 && p.x() < 8 && p.y() > 5 && p.y() < 5.4);
            if (wall || box) grid.at({x, y}) = 3.0f;
        }
    return grid;
}

RangeScan cast(const mapping::OccupancyGrid& grid, const Pose2& pose, int beams, double fov,
               double range_max) {
    RangeScan s;
    s.angle_min = -fov / 2;
    s.angle_increment = fov / (beams - 1);
    s.range_min = 0.05;
    s.range_max = range_max;
    for (int i = 0; i < beams; ++i) {
        const double a = pose.theta + s.angle(i);
        const Eigen::Vector2d from(pose.x, pose.y);
        float r = std::numeric_limits<float>::infinity();
        mapping::traverse_segment(grid.geometry(), from,
                                  from + range_max * Eigen::Vector2d(std::cos(a), std::sin(a)),
                                  [&](mapping::CellIndex c, double enter, double) {
                                      if (std::isinf(r) && grid.value_or_fill(c) > 1.0f)
                                          r = static_cast<float>(enter);
                                  });
        s.ranges.push_back(r);
        s.sigmas.push_back(0.02f + 0.01f * (std::isfinite(r) ? r * r : 0.0f));
    }
    return s;
}

void BM_Spatial_InsertScan640(benchmark::State& state) {
    const mapping::OccupancyGrid world = room();
    const RangeScan scan = cast(world, Pose2(2.0, 4.0, 0.3), 640, std::numbers::pi / 3, 5.0);
    const mapping::MappingConfig config;
    mapping::LogOddsInserter inserter(config);
    mapping::OccupancyGrid grid = mapping::make_occupancy_grid(config);
    inserter.insert(scan, Pose2(2.0, 4.0, 0.3), grid);  // grow once, outside the timing
    for (auto _ : state) {
        inserter.insert(scan, Pose2(2.0, 4.0, 0.3), grid);
        benchmark::DoNotOptimize(grid.cells().data());
    }
}
BENCHMARK(BM_Spatial_InsertScan640)->Unit(benchmark::kMillisecond);

// state.range(0) = 1: beams without a return (about half of this scan) are free rays
// (sphere-traced, the default); 0: only the hits count (the first session's model); 2: free
// rays capped at 20 per scan (LocalizationConfig::max_free_rays).
void BM_Spatial_MclUpdate1000x60(benchmark::State& state) {
    const mapping::OccupancyGrid world = room();
    const localization::LikelihoodField field(world, mapping::MappingConfig{}, 2.0);
    localization::LocalizationConfig config;
    config.particles = 1000;
    config.beams = 60;
    if (state.range(0) == 0) config.free_ray_max_m = 0.0;
    if (state.range(0) == 2) config.max_free_rays = 20;  // the optional cap (docs/spatial.md)
    localization::MonteCarloLocalizer mcl(config, field);
    const Pose2 truth(2.0, 4.0, 0.3);
    mcl.initialize_pose(truth);
    const RangeScan scan = cast(world, truth, 640, std::numbers::pi / 3, 5.0);
    double t = 0.0;
    for (auto _ : state) {
        // A small odometry step each update, so the motion model runs too; back and forth, so
        // the cloud stays on the scan's pose (one way, it drifted off by about 1 cm per update
        // and the time per update depended on the number of iterations).
        t = t == 0.0 ? 0.01 : 0.0;
        const auto r = mcl.update(Pose2(t, 0.0, 0.0), scan);
        benchmark::DoNotOptimize(r.estimate.x);
    }
}
BENCHMARK(BM_Spatial_MclUpdate1000x60)
    ->ArgName("free_rays")
    ->Arg(1)
    ->Arg(0)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond);

void BM_Spatial_AStar400x400(benchmark::State& state) {
    const mapping::GridGeometry g(0.05, Eigen::Vector2d::Zero(), 400, 400);
    mapping::OccupancyGrid grid(g, -3.0f);
    std::mt19937 rng(1);
    std::uniform_int_distribution<int> u(0, 399);
    for (int k = 0; k < 300; ++k) {  // random wall segments
        const int x = u(rng), y = u(rng), len = u(rng) % 60;
        for (int i = 0; i < len; ++i) {
            const int cx = k % 2 ? x + i : x, cy = k % 2 ? y : y + i;
            if (cx < 400 && cy < 400) grid.at({cx, cy}) = 3.0f;
        }
    }
    planning::PlanningConfig pc;
    pc.robot_radius_m = 0.1;
    const planning::Costmap costmap = planning::make_costmap(grid, mapping::MappingConfig{}, pc);
    planning::GridPlanner planner(costmap, pc.inflation_cost);
    mapping::CellIndex start{5, 5}, goal{394, 394};
    for (auto _ : state) {
        const auto r = planner.plan(start, goal);
        if (!r.found()) state.SkipWithError("no path");
        benchmark::DoNotOptimize(r.cost);
        state.counters["expanded"] = r.expanded;
        state.counters["cells"] = static_cast<double>(r.cells.size());
    }
}
BENCHMARK(BM_Spatial_AStar400x400)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

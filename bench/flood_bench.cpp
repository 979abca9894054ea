// Taylor et al.'s per-frame work on a 640x480 frame, one thread: the flood-fill floor
// segmentation, the wall segments from its contour, and the Manhattan heading correction, each
// alone and together (FloodScanner: segmentation + boundary + scan + walls, then the heading),
// against the floor of bench/floor.hpp measured in the same run. Frames: the corridors world
// rendered at eight waypoint views (walls, doors, the dark stretch).
//
//   bench_flood --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include "floor.hpp"
#include "ratio_reporter.hpp"

#include <cmath>
#include <vector>

#include <tbb/global_control.h>
#include <opencv2/core.hpp>

#include "io/world_yaml.hpp"
#include "pipeline/flood_scanner.hpp"
#include "sim/renderer.hpp"
#include "slam/manhattan_heading.hpp"

namespace {
using namespace monoscan;

struct Frames {
    CameraModel camera;
    std::vector<cv::Mat> images;
};

const Frames& corridor_frames() {
    static const Frames frames = [] {
        const tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 2);
        const sim::World world = io::load_world("corridors");
        const sim::Renderer renderer(world, world.camera, world.render);
        Frames f;
        f.camera = world.camera;
        const auto& w = world.waypoints;
        for (std::size_t i = 0; i < 8; ++i) {
            const auto& p = w[i % w.size()];
            const auto& q = w[(i + 1) % w.size()];
            const double t = 0.25 * static_cast<double>(i / w.size() + 1);
            const Eigen::Vector2d at = p + t * (q - p);
            const Pose2 pose(at.x(), at.y(), std::atan2(q.y() - p.y(), q.x() - p.x()));
            f.images.push_back(renderer.render(pose, 0.5 * static_cast<double>(i), i).image);
        }
        return f;
    }();
    return frames;
}

void BM_Flood_Segment_640x480(benchmark::State& state) {
    cv::setNumThreads(1);
    const Frames& f = corridor_frames();
    segment::FloodFillFloor flood({}, f.camera);
    std::size_t i = 0;
    for (auto _ : state) {
        const auto& r = flood.segment(f.images[i++ % f.images.size()]);
        benchmark::DoNotOptimize(r.fill_area);
    }
}
BENCHMARK(BM_Flood_Segment_640x480)->Unit(benchmark::kMillisecond);

void BM_Flood_Walls_640x480(benchmark::State& state) {
    cv::setNumThreads(1);
    const Frames& f = corridor_frames();
    segment::FloodFillFloor flood({}, f.camera);
    std::vector<segment::FloodFillResult> results;
    for (const auto& image : f.images) results.push_back(flood.segment(image));
    std::size_t i = 0;
    for (auto _ : state) {
        const auto& r = results[i++ % results.size()];
        const auto walls = segment::walls_from_contour(r.contour, f.camera, r.column_unknown, {});
        benchmark::DoNotOptimize(walls.segments.data());
    }
}
BENCHMARK(BM_Flood_Walls_640x480)->Unit(benchmark::kMillisecond);

// The whole frame: segmentation, boundary, scan, walls, and the heading correction.
void BM_Flood_FrameTotal_640x480(benchmark::State& state) {
    cv::setNumThreads(1);
    const Frames& f = corridor_frames();
    pipeline::FloodScanner scanner({}, f.camera);
    slam::ManhattanHeading heading;
    heading.set_axis(0.0);
    Pose2 pose;
    std::size_t i = 0;
    for (auto _ : state) {
        const auto& r = scanner.scan(f.images[i++ % f.images.size()], 0.0);
        const auto c = heading.update(pose, r.walls.segments);
        benchmark::DoNotOptimize(c.correction_rad);
    }
}
BENCHMARK(BM_Flood_FrameTotal_640x480)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) { return monoscan::bench::run_with_ratios(argc, argv); }

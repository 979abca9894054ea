// PixelLaser hot paths on a 640x480 frame, single thread: feature preparation (whole frame, and
// the strips of a 32-column scan), one kNN ratio classification, and whole scans (features +
// search + snapping + ranges) at 32 columns and at every column. The floor benchmark of
// bench/floor_bench.cpp (one 3x3 filter2D pass over the same frame size) is registered here as
// well, so ratios come from one run (DESIGN.md).
//
// The frames are synthetic two-texture scenes (noisy carpet below a wavy boundary around the
// middle of the image, a smooth wall above), the same generator the tests use. Also the load
// of a 20-frame model file (read + both k-d trees built), with the file's size as a counter,
// and the edge snap of a whole boundary with grey and with colour edges.
// The program ends with every median as a ratio to the floor (bench/ratio_reporter.hpp).

#include <benchmark/benchmark.h>

#include "floor.hpp"
#include "ratio_reporter.hpp"

#include <filesystem>
#include <random>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "../tests/segment/synthetic_scene.hpp"
#include "io/model_file.hpp"
#include "io/pixellaser_model.hpp"
#include "pipeline/pixellaser.hpp"

namespace {

using namespace monoscan;

constexpr int kWidth = 640, kHeight = 480;

CameraModel bench_camera() {
    CameraModel cam;  // 640x480, f = 525
    cam.mounting.height_m = 0.30;
    cam.mounting.pitch_rad = 0.25;
    return cam;
}

struct Fixture {
    pipeline::PixelLaserModel model;
    cv::Mat test;
    explicit Fixture(int columns) {
        cv::setNumThreads(1);
        std::vector<pipeline::LabelledFrame> frames;
        for (unsigned i = 0; i < 20; ++i) {
            const auto s = testing::make_scene(kWidth, kHeight, 230.0 + 3 * i, 30.0, 100 + i);
            frames.push_back({s.bgr, s.boundary});
        }
        pipeline::PixelLaserConfig config;
        config.search.columns = columns;
        model = pipeline::train_pixellaser(frames, config, 1);
        test = testing::make_scene(kWidth, kHeight, 250.0, 40.0, 7).bgr;
    }
};

void BM_PixelLaser_PrepareFull_640x480(benchmark::State& state) {
    cv::setNumThreads(1);
    const cv::Mat frame = testing::make_scene(kWidth, kHeight, 240.0, 30.0, 3).bgr;
    features::PatchFeatureExtractor ex(features::FeatureSet::paper_default());
    for (auto _ : state) {
        ex.prepare(frame);
        benchmark::ClobberMemory();
    }
}
BENCHMARK(BM_PixelLaser_PrepareFull_640x480)->Unit(benchmark::kMillisecond);

void BM_PixelLaser_PrepareAllFeatures_640x480(benchmark::State& state) {
    cv::setNumThreads(1);
    const cv::Mat frame = testing::make_scene(kWidth, kHeight, 240.0, 30.0, 3).bgr;
    features::PatchFeatureExtractor ex(features::FeatureSet::all());
    for (auto _ : state) {
        ex.prepare(frame);
        benchmark::ClobberMemory();
    }
}
BENCHMARK(BM_PixelLaser_PrepareAllFeatures_640x480)->Unit(benchmark::kMillisecond);

// The sparse strip mode of a 32-column scan alone: the 20-pixel strips of the 32 beam columns
// prepared from the bottom to row 176 in chunks of 40 rows, as the scan's search extends them on
// the scan benchmarks' frame.
void BM_PixelLaser_PrepareStrips32_640x480(benchmark::State& state) {
    cv::setNumThreads(1);
    const cv::Mat frame = testing::make_scene(kWidth, kHeight, 250.0, 40.0, 7).bgr;
    features::PatchFeatureExtractor ex(features::FeatureSet::paper_default());
    std::vector<int> lefts;
    for (int i = 0; i < 32; ++i) lefts.push_back(20 * i);
    for (auto _ : state) {
        ex.prepare_strips(frame, kHeight - 20, 20, lefts);
        for (int top = kHeight - 64; top >= 176; top -= 40) ex.extend_up(top);
        benchmark::ClobberMemory();
    }
}
BENCHMARK(BM_PixelLaser_PrepareStrips32_640x480)->Unit(benchmark::kMillisecond);

void BM_PixelLaser_Classify(benchmark::State& state) {
    const Fixture f(32);
    const classify::KnnRatioClassifier clf(f.model.traversable, f.model.untraversable, f.model.dims,
                                           f.model.config.knn, *f.model.standardization);
    features::PatchFeatureExtractor ex(f.model.config.features);
    ex.prepare(f.test);
    std::vector<float> feats;
    for (int y = 0; y + 20 <= kHeight; y += 10) {
        for (int x = 0; x + 20 <= kWidth; x += 40) {
            float v[6];
            ex.compute(x, y, 20, v);
            feats.insert(feats.end(), v, v + 6);
        }
    }
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(clf.traversable(feats.data() + i));
        i = (i + 6) % feats.size();
    }
}
BENCHMARK(BM_PixelLaser_Classify)->Unit(benchmark::kMicrosecond);

void scan_benchmark(benchmark::State& state, int columns, double interpolate_within_px = 0.0,
                    double thin_min_contrast = 0.0, double side_min_contrast = 0.0) {
    Fixture f(columns);
    f.model.config.search.interpolate_within_px = interpolate_within_px;
    f.model.config.search.thin_min_contrast = thin_min_contrast;
    f.model.config.search.side_min_contrast = side_min_contrast;
    pipeline::PixelLaserScanner scanner(f.model, bench_camera());
    for (auto _ : state) {
        const auto& r = scanner.scan(f.test, 0.0);
        benchmark::DoNotOptimize(r.scan.ranges.data());
    }
    state.counters["patches"] = static_cast<double>(scanner.classified_patches());
}

void BM_PixelLaser_Scan32Columns_640x480(benchmark::State& state) { scan_benchmark(state, 32); }
BENCHMARK(BM_PixelLaser_Scan32Columns_640x480)->Unit(benchmark::kMillisecond);

void BM_PixelLaser_ScanAllColumns_640x480(benchmark::State& state) { scan_benchmark(state, 0); }
BENCHMARK(BM_PixelLaser_ScanAllColumns_640x480)->Unit(benchmark::kMillisecond);

// The approximation of ColumnSearchConfig::interpolate_within_px (off by default; see
// docs/pixellaser.md): in-between columns whose coarse neighbours agree within 8 px are not
// searched.
void BM_PixelLaser_ScanAllColumnsInterpolated_640x480(benchmark::State& state) {
    scan_benchmark(state, 0, 8.0);
}
BENCHMARK(BM_PixelLaser_ScanAllColumnsInterpolated_640x480)->Unit(benchmark::kMillisecond);

// The per-frame part of thin bars: the grey image's running sums down each column, made lazily
// from the bottom up to the rows asked for (here row 200, as a search whose boundaries all lie
// below row 200 needs them).
void BM_PixelLaser_ColumnGreySums_640x480(benchmark::State& state) {
    cv::setNumThreads(1);
    const cv::Mat frame = testing::make_scene(kWidth, kHeight, 250.0, 40.0, 7).bgr;
    segment::ColumnGreySums sums;
    for (auto _ : state) {
        sums.prepare(frame);
        benchmark::DoNotOptimize(sums.thin_bar_contrast(320, 200, 20, 8));
    }
}
BENCHMARK(BM_PixelLaser_ColumnGreySums_640x480)->Unit(benchmark::kMillisecond);

// Thin bars on (ColumnSearchConfig::thin_min_contrast, off by default; the study's value 6):
// the frame's running grey sums plus one scan of column means per patch.
void BM_PixelLaser_Scan32ColumnsThinBars_640x480(benchmark::State& state) {
    scan_benchmark(state, 32, 0.0, 6.0);
}
BENCHMARK(BM_PixelLaser_Scan32ColumnsThinBars_640x480)->Unit(benchmark::kMillisecond);

void BM_PixelLaser_ScanAllColumnsThinBars_640x480(benchmark::State& state) {
    scan_benchmark(state, 0, 0.0, 6.0);
}
BENCHMARK(BM_PixelLaser_ScanAllColumnsThinBars_640x480)->Unit(benchmark::kMillisecond);

// Side edges on (ColumnSearchConfig::side_min_contrast, off by default; 6 as the study's grid):
// for each patch called obstacle, the column sums of its pixels and, where a side edge is
// found, the moved patch's features summed directly (compute_direct).
void BM_PixelLaser_Scan32ColumnsSideEdges_640x480(benchmark::State& state) {
    scan_benchmark(state, 32, 0.0, 0.0, 6.0);
}
BENCHMARK(BM_PixelLaser_Scan32ColumnsSideEdges_640x480)->Unit(benchmark::kMillisecond);

void BM_PixelLaser_ScanAllColumnsSideEdges_640x480(benchmark::State& state) {
    scan_benchmark(state, 0, 0.0, 0.0, 6.0);
}
BENCHMARK(BM_PixelLaser_ScanAllColumnsSideEdges_640x480)->Unit(benchmark::kMillisecond);

// The edge snap of a whole 640-column boundary (PixelLaser 3.2; radius 10), grey-level edges
// (the paper's) against colour edges (the default).
void snap_benchmark(benchmark::State& state, segment::SnapEdge edge) {
    const auto scene = testing::make_scene(kWidth, kHeight, 240.0, 30.0, 3);
    segment::Boundary b;
    b.columns = segment::evenly_spaced_columns(kWidth, 0);
    for (const int x : b.columns) b.raw_rows.push_back(scene.boundary[x] + 4.0f);
    for (auto _ : state) {
        segment::snap_boundary(scene.bgr, 10, 12.0, edge, b);
        benchmark::DoNotOptimize(b.rows.data());
    }
}
void BM_PixelLaser_SnapGrey640Columns(benchmark::State& state) {
    snap_benchmark(state, segment::SnapEdge::grey);
}
BENCHMARK(BM_PixelLaser_SnapGrey640Columns)->Unit(benchmark::kMillisecond);
void BM_PixelLaser_SnapColour640Columns(benchmark::State& state) {
    snap_benchmark(state, segment::SnapEdge::colour);
}
BENCHMARK(BM_PixelLaser_SnapColour640Columns)->Unit(benchmark::kMillisecond);

// A model trained on 20 frames: read the file and build the classifier's two k-d trees.
void BM_PixelLaser_LoadModel20Frames(benchmark::State& state) {
    const Fixture f(32);
    const std::filesystem::path path =
        std::filesystem::temp_directory_path() /
        ("monoscan_bench_model_" + std::to_string(std::random_device{}()) + ".yaml");
    io::write_model_file(path, io::to_model_file(f.model, "synthetic", "0:20", 20));
    for (auto _ : state) {
        const pipeline::PixelLaserModel m = io::load_pixellaser_model(path);
        const classify::KnnRatioClassifier clf(m.traversable, m.untraversable, m.dims, m.config.knn,
                                               *m.standardization);
        benchmark::DoNotOptimize(clf.dims());
    }
    state.counters["file_kB"] = static_cast<double>(std::filesystem::file_size(path)) / 1024.0;
    state.counters["samples"] =
        static_cast<double>((f.model.traversable.size() + f.model.untraversable.size()) /
                            static_cast<std::size_t>(f.model.dims));
    std::filesystem::remove(path);
}
BENCHMARK(BM_PixelLaser_LoadModel20Frames)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) { return monoscan::bench::run_with_ratios(argc, argv); }

// Range scans from image columns with Gaussian processes (Plagemann et al.): a 360-beam scan
// from a 640x480 omnidirectional frame, features included (panorama unwarp, lightmap damping,
// the four edge features or the PCA strips, the sparse GP's mean and variance, optionally the
// angular smoothing), as a ratio to the floor benchmark (bench/floor.hpp) in the same run.
// The model's parts are random (timing does not depend on their values), sized as trained:
// 4 edge features or 6 PCA components, `inducing` inducing inputs.

#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "camera/omni.hpp"
#include "scan/gp_range.hpp"

#include "floor.hpp"
#include "ratio_reporter.hpp"

namespace {

using namespace monoscan;

cv::Mat omni_frame() {
    cv::Mat frame(480, 640, CV_8UC3);
    cv::RNG rng(1);
    rng.fill(frame, cv::RNG::UNIFORM, 0, 255);
    cv::GaussianBlur(frame, frame, cv::Size(0, 0), 3.0);  // texture with edges, not pure noise
    return frame;
}

camera::OmniConfig ring() {
    camera::OmniConfig c;
    c.columns = 720;  // 360 beams at every second column
    return c;
}

scan::GpRangeModel random_model(scan::ColumnFeatureKind kind, int inducing, bool gbp) {
    scan::GpRangeModel m;
    m.image_kind = scan::ColumnImageKind::Panorama;
    m.image_width = 640, m.image_height = 480;
    m.features = kind;
    m.gbp = gbp;
    int d = scan::kEdgeFeatures;
    if (kind == scan::ColumnFeatureKind::Pca) {
        d = 6;
        const int dim = 3 * 180;
        m.pca = features::ColumnPca(Eigen::VectorXd::Random(dim), Eigen::MatrixXd::Random(dim, d),
                                    Eigen::VectorXd::Ones(d));
    }
    classify::SparseGp::Parts p;
    p.scaler.mean = Eigen::VectorXd::Zero(d);
    p.scaler.inv_std = Eigen::VectorXd::Ones(d);
    p.hyper = {0.0, 0.0, -1.0};
    p.Zs = Eigen::MatrixXd::Random(inducing, d);
    p.w = Eigen::VectorXd::Random(inducing);
    const Eigen::MatrixXd a = Eigen::MatrixXd::Random(inducing, inducing);
    p.V = -0.01 * a * a.transpose();
    m.gp = classify::SparseGp(p);
    return m;
}

void run_scan(benchmark::State& state, scan::ColumnFeatureKind kind, bool gbp) {
    cv::setNumThreads(1);
    const camera::OmniUnwarper unwarp(ring());
    const std::optional<camera::OmniUnwarper> u(unwarp);
    const scan::GpRangeModel model = random_model(kind, static_cast<int>(state.range(0)), gbp);
    const scan::BeamColumns beams = scan::panorama_beams(unwarp, 2);
    const cv::Mat frame = omni_frame();
    for (auto _ : state) {
        const scan::ColumnImage im = scan::make_column_image(frame, u, model.edges.lmd);
        const RangeScan s = scan::predict_scan(model, im, beams, 640, 480);
        benchmark::DoNotOptimize(s.ranges.data());
    }
}

void BM_Gp_FeatureGpScan360(benchmark::State& state) {
    run_scan(state, scan::ColumnFeatureKind::Edges, false);
}
void BM_Gp_FeatureGpGbpScan360(benchmark::State& state) {
    run_scan(state, scan::ColumnFeatureKind::Edges, true);
}
void BM_Gp_PcaGpScan360(benchmark::State& state) {
    run_scan(state, scan::ColumnFeatureKind::Pca, false);
}
BENCHMARK(BM_Gp_FeatureGpScan360)->Arg(64)->Arg(128)->Arg(256)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Gp_FeatureGpGbpScan360)->Arg(256)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Gp_PcaGpScan360)->Arg(256)->Unit(benchmark::kMillisecond);

// The column image alone (unwarp, grey, lightmap damping).
void BM_Gp_ColumnImage(benchmark::State& state) {
    cv::setNumThreads(1);
    const std::optional<camera::OmniUnwarper> u{camera::OmniUnwarper(ring())};
    const cv::Mat frame = omni_frame();
    const camera::BrightnessConfig lmd = scan::EdgeParams{}.lmd;  // as the models use it
    for (auto _ : state) {
        const scan::ColumnImage im = scan::make_column_image(frame, u, lmd);
        benchmark::DoNotOptimize(im.grey.data);
    }
}
BENCHMARK(BM_Gp_ColumnImage)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) { return monoscan::bench::run_with_ratios(argc, argv); }

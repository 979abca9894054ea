// Maier et al.'s per-frame path on a 640x480 frame, single thread: the colour classifier, the
// texture classifier (DCT features of 4661 patches + the SVM), relaxation labelling, and the
// whole frame (colour + texture + relaxation -> I_p), plus the DCT features alone. The frames
// are rendered from the simulator's lab (start pose for training on its own truth mask, a pose
// 0.6 m on for classifying). The floor benchmark (bench/floor.hpp, one 3x3 filter2D pass) runs
// in the same program, and the program ends with every median as a ratio to it.

#include <benchmark/benchmark.h>

#include "floor.hpp"
#include "ratio_reporter.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "classify/fusion.hpp"
#include "features/dct_texture.hpp"
#include "io/world_yaml.hpp"
#include "sim/renderer.hpp"

namespace {

using namespace monoscan;

struct Frames {
    cv::Mat train, test;
    Mask labels;
    classify::FusedClassifier model;
    Frames() {
        sim::World world = io::load_world("lab");
        const sim::Renderer r(world, world.camera, world.render);
        const sim::RenderedFrame a = r.render(world.start, 0.0, 1);
        const Pose2 on = world.start * Pose2(0.6, 0.0, 0.1);
        test = r.render(on, 1.0, 2).image;
        train = a.image;
        labels = a.mask;
        model.train(train, labels);
    }
};

Frames& frames() {
    static Frames f;
    return f;
}

void BM_SelfSup_FullFrame_640x480(benchmark::State& state) {
    cv::setNumThreads(1);
    Frames& f = frames();
    cv::Mat ip;
    for (auto _ : state) {
        f.model.classify(f.test, ip);
        benchmark::DoNotOptimize(ip.data);
    }
}
BENCHMARK(BM_SelfSup_FullFrame_640x480)->Unit(benchmark::kMillisecond);

void BM_SelfSup_Stages_640x480(benchmark::State& state) {
    cv::setNumThreads(1);
    Frames& f = frames();
    classify::FusedOutput out;
    for (auto _ : state) {
        f.model.classify_all(f.test, out);
        benchmark::DoNotOptimize(out.relaxed.data);
    }
    state.counters["relax_iterations"] = out.relaxation_iterations;
}
BENCHMARK(BM_SelfSup_Stages_640x480)->Unit(benchmark::kMillisecond);

void BM_SelfSup_Colour_640x480(benchmark::State& state) {
    cv::setNumThreads(1);
    Frames& f = frames();
    classify::ColourClassifier c;
    c.train(f.train, f.labels);
    cv::Mat p;
    for (auto _ : state) {
        c.classify(f.test, p);
        benchmark::DoNotOptimize(p.data);
    }
}
BENCHMARK(BM_SelfSup_Colour_640x480)->Unit(benchmark::kMillisecond);

void BM_SelfSup_DctFeatures_640x480(benchmark::State& state) {
    cv::setNumThreads(1);
    cv::Mat hsv, hue;
    cv::cvtColor(frames().test, hsv, cv::COLOR_BGR2HSV);
    cv::extractChannel(hsv, hue, 0);
    for (auto _ : state) {
        const cv::Mat g = features::dct_feature_grid(hue, 8);
        benchmark::DoNotOptimize(g.data);
    }
}
BENCHMARK(BM_SelfSup_DctFeatures_640x480)->Unit(benchmark::kMillisecond);

void BM_SelfSup_Texture_640x480(benchmark::State& state) {
    cv::setNumThreads(1);
    Frames& f = frames();
    classify::TextureClassifier t;
    const auto report = t.train(f.train, f.labels);
    cv::Mat p;
    for (auto _ : state) {
        t.classify(f.test, p);
        benchmark::DoNotOptimize(p.data);
    }
    state.counters["support_vectors"] = report.support_vectors;
}
BENCHMARK(BM_SelfSup_Texture_640x480)->Unit(benchmark::kMillisecond);

void BM_SelfSup_Relaxation_640x480(benchmark::State& state) {
    cv::setNumThreads(1);
    Frames& f = frames();
    classify::FusedOutput out;
    f.model.classify_all(f.test, out);
    const classify::PatchGrid g = classify::PatchGrid::over(640, 480);
    const cv::Mat initial = classify::pixel_mean_per_patch(out.mean, g);
    int iterations = 0;
    for (auto _ : state) {
        const classify::RelaxationResult r = classify::relax(initial, f.model.compatibility());
        iterations = r.iterations;
        benchmark::DoNotOptimize(r.probability.data);
    }
    state.counters["iterations"] = iterations;
}
BENCHMARK(BM_SelfSup_Relaxation_640x480)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) { return monoscan::bench::run_with_ratios(argc, argv); }

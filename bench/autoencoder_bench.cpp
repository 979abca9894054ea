// The autoencoder's encoder (Zeltner 3.2.2, 4.1.3) on one 640x480 frame on one core: the
// default network and the thesis's (64, 64, 256, 512 filters), and the default's full
// encoder-decoder pass. The frame is the simulator's lab with its depth, prepared as the
// network's 4-channel input. Built only with MONOSCAN_WITH_TORCH. The floor benchmark (one 3x3
// filter2D pass, bench/floor.hpp) runs in the same program, which ends with every median as a
// ratio to it.

#include <benchmark/benchmark.h>

#include "floor.hpp"
#include "ratio_reporter.hpp"

#include <cstdlib>
#include <vector>

#include <sys/resource.h>

#include <opencv2/core.hpp>

#include "autoencoder/autoencoder.hpp"
#include "cluster/network_input.hpp"
#include "io/world_yaml.hpp"
#include "sim/renderer.hpp"

namespace {

using namespace monoscan;

const cv::Mat& lab_frame() {
    static const cv::Mat prepared = [] {
        sim::World world = io::load_world("lab");
        const sim::Renderer r(world, world.camera, world.render);
        const sim::RenderedFrame f = r.render(world.start, 0.0, 1);
        cluster::RgbdIrImages images;
        images.colour = f.image;
        images.depth_mm = f.depth_mm;
        return cluster::prepare_network_input(images);
    }();
    return prepared;
}

/// Minor page faults of the process so far: each one is a page of fresh memory the kernel had
/// to map (and zero); the encoder's time on this machine follows them (docs/autoencoder.md).
long minor_faults() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_minflt;
}

void encode(benchmark::State& state, const autoencoder::Architecture& arch) {
    autoencoder::set_threads(1);
    const cv::Mat& frame = lab_frame();
    const autoencoder::ConvAutoencoder net(arch, 1);
    const long faults = minor_faults();
    for (auto _ : state) {
        const cluster::FeatureMap map = net.encode(frame);
        benchmark::DoNotOptimize(map.values.data());
    }
    state.counters["faults"] = benchmark::Counter(static_cast<double>(minor_faults() - faults),
                                                  benchmark::Counter::kAvgIterations);
    state.counters["cells"] = static_cast<double>(net.encode(frame).cells());
}

void BM_Autoencoder_Encode_Default_640x480(benchmark::State& state) {
    encode(state, autoencoder::Architecture{});
}
BENCHMARK(BM_Autoencoder_Encode_Default_640x480)->Unit(benchmark::kMillisecond);

void BM_Autoencoder_Encode_Thesis_640x480(benchmark::State& state) {
    encode(state, autoencoder::Architecture::thesis(4));
}
BENCHMARK(BM_Autoencoder_Encode_Thesis_640x480)->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_Autoencoder_Reconstruct_Default_640x480(benchmark::State& state) {
    autoencoder::set_threads(1);
    const cv::Mat& frame = lab_frame();
    const autoencoder::ConvAutoencoder net(autoencoder::Architecture{}, 1);
    const long faults = minor_faults();
    for (auto _ : state) {
        const cv::Mat out = net.reconstruct(frame);
        benchmark::DoNotOptimize(out.data);
    }
    state.counters["faults"] = benchmark::Counter(static_cast<double>(minor_faults() - faults),
                                                  benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_Autoencoder_Reconstruct_Default_640x480)->Unit(benchmark::kMillisecond);

// One epoch of training on two 96x96 crops of the frame, one held out: 4 crops of the
// training crop in one AdaDelta step of batch 4, and the held-out crop's loss.
void BM_Autoencoder_TrainEpoch_4Crops96(benchmark::State& state) {
    const cv::Mat& frame = lab_frame();
    const std::vector<cv::Mat> crops{frame(cv::Rect(0, 288, 96, 96)).clone(),
                                     frame(cv::Rect(320, 288, 96, 96)).clone()};
    autoencoder::TrainingConfig config;
    config.max_epochs = 1;
    config.test_fraction = 0.5;
    for (auto _ : state) {
        const autoencoder::TrainResult r =
            autoencoder::train(crops, autoencoder::Architecture{}, config);
        benchmark::DoNotOptimize(r.best_epoch);
    }
}
BENCHMARK(BM_Autoencoder_TrainEpoch_4Crops96)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
    // As the CLI's autoencoder module does; MONOSCAN_BENCH_MALLOC_DEFAULT=1 leaves glibc's
    // defaults, to see what the fresh memory costs.
    if (std::getenv("MONOSCAN_BENCH_MALLOC_DEFAULT") == nullptr)
        (void)monoscan::autoencoder::keep_freed_memory();
    return monoscan::bench::run_with_ratios(argc, argv);
}

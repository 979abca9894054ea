// `monoscan train --method autoencoder` (Zeltner 3.2.2): prepared colour + depth frames of a
// dataset -> a trained autoencoder in a model folder.

#include "train_autoencoder.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "autoencoder_module.hpp"
#include "commands.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/frame_data.hpp"
#include "io/network_frames.hpp"
#include "io/progress.hpp"

#ifdef MONOSCAN_AUTOENCODER_MODULE
#include "autoencoder/autoencoder.hpp"
#include "autoencoder/model_folder.hpp"
#include "cluster/network_input.hpp"
#endif

namespace monoscan::cli {
namespace fs = std::filesystem;

#ifndef MONOSCAN_AUTOENCODER_MODULE  // the options are the binary's, the training the module's

void add_autoencoder_train_options(CLI::App* train, AutoencoderTrainOptions& o) {
    auto* g = train->add_option_group("autoencoder", "with --method autoencoder (Zeltner 3.2.2)");
    g->add_option("--architecture", o.architecture,
                  "default (stacks of 2, 3, 3, 3 convolutions with 8, 16, 32, 64 filters) or "
                  "thesis (64, 64, 256, 512 filters: about 50x slower)")
        ->capture_default_str()
        ->check(CLI::IsMember({"default", "thesis"}));
    g->add_option("--filters", o.filters, "filters of each stack, e.g. 16,16,32,64")
        ->delimiter(',');
    g->add_option("--convs", o.convs,
                  "convolutions in each stack, e.g. 1,1,1,1 (default: 2,3,3,3, the thesis's)")
        ->delimiter(',');
    g->add_flag("--no-pool-last", o.no_pool_last,
                "no pooling after the last stack: the decoder starts from the features");
    g->add_option("--epochs", o.epochs, "most epochs")
        ->capture_default_str()
        ->check(in_range(1, 100000));
    g->add_option("--patience", o.patience,
                  "stop after this many epochs without a lower held-out loss")
        ->capture_default_str()
        ->check(at_least(1));
    g->add_option("--test-fraction", o.test_fraction, "share of the frames held out (thesis: 0.22)")
        ->capture_default_str()
        ->check(in_range(0.01, 0.9));
    g->add_option("--crop", o.crop_px,
                  "train on random square crops of this edge, a multiple of 16 (0 = whole frames)")
        ->capture_default_str()
        ->check(at_least(0));
    g->add_option("--crops-per-frame", o.crops_per_frame, "crops of each training frame per epoch")
        ->capture_default_str()
        ->check(at_least(1));
    g->add_option("--batch", o.batch_size, "crops per AdaDelta step")
        ->capture_default_str()
        ->check(in_range(1, 256));
    g->add_option("--dropout", o.dropout, "input dropout probability (thesis: 0.5)")
        ->capture_default_str()
        ->check(in_range(0.0, 0.95));
    g->add_option("--depth-weight", o.depth_weight, "weight of the depth error (thesis: 10)")
        ->capture_default_str()
        ->check(greater_than(0));
    g->add_option("--learning-rate", o.learning_rate, "AdaDelta's step scale")
        ->capture_default_str()
        ->check(greater_than(0));
    g->add_option("--adadelta-eps", o.adadelta_eps, "AdaDelta's epsilon (caffe's example: 1e-6)")
        ->capture_default_str()
        ->check(in_range(1e-12, 0.1));
    g->add_flag("--per-value-loss", o.per_value_loss,
                "scale the loss per value instead of per image as caffe does (gradients ~1e4x "
                "smaller: AdaDelta's epsilon then dominates)");
    g->add_flag("--no-mean-init", o.no_mean_init,
                "start the output bias at 0, not at each channel's training mean");
}

std::string run_train_autoencoder(const TrainOptions& common, const AutoencoderTrainOptions& o,
                                  bool quiet) {
    if (const AutoencoderModuleApi* module = autoencoder_module())
        return module->train(common, o, quiet);
    throw UsageError(
        "--method autoencoder needs libtorch; this monoscan was built without it "
        "(MONOSCAN_WITH_TORCH)");
}

#else  // the module: the training with libtorch

namespace {

struct AeSetup {
    autoencoder::Architecture architecture;
    autoencoder::TrainingConfig training;
};

AeSetup ae_setup_from(const TrainOptions& common, const AutoencoderTrainOptions& o, int channels) {
    AeSetup s;
    s.architecture = o.architecture == "thesis" ? autoencoder::Architecture::thesis(channels)
                                                : autoencoder::Architecture{};
    s.architecture.channels = channels;
    if (!o.filters.empty()) s.architecture.filters = o.filters;
    if (!o.convs.empty()) s.architecture.convs_per_stack = o.convs;
    if (o.no_pool_last) s.architecture.pool_last_stack = false;
    autoencoder::TrainingConfig& t = s.training;
    t.max_epochs = o.epochs;
    t.patience = o.patience;
    t.test_fraction = o.test_fraction;
    t.crop_px = o.crop_px;
    t.crops_per_frame = o.crops_per_frame;
    t.batch_size = o.batch_size;
    t.input_dropout = o.dropout;
    t.depth_weight = o.depth_weight;
    t.learning_rate = o.learning_rate;
    t.adadelta_eps = o.adadelta_eps;
    t.per_image_loss = !o.per_value_loss;
    t.output_bias_at_mean = !o.no_mean_init;
    t.seed = common.seed;
    try {
        s.architecture.validate();
        t.validate();
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    }
    if (t.crop_px % s.architecture.train_multiple_px() != 0) {
        throw UsageError("--crop must be a multiple of " +
                         std::to_string(s.architecture.train_multiple_px()) + ", got " +
                         std::to_string(t.crop_px));
    }
    return s;
}

std::string ae_fixed(double v, int digits) {
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", digits, v);
    return text;
}

}  // namespace

std::string run_train_autoencoder(const TrainOptions& common, const AutoencoderTrainOptions& o,
                                  bool quiet) {
    const io::Dataset ds = io::read_dataset(common.dataset);
    const auto [first, last] =
        io::parse_frame_range(common.frames, static_cast<int>(ds.frames.size()));
    // Zeltner 3.2.2: colour, depth and infrared; four channels where the dataset has no infrared.
    const AeSetup s = ae_setup_from(common, o, io::network_channels(ds, first, last));
    const cluster::NetworkInputConfig input = io::network_input_config(ds);
    if (last - first < 2) {
        throw Error((ds.root / "frames.csv").string(), 0,
                    "the autoencoder needs at least 2 frames (one is held out), got " +
                        std::to_string(last - first));
    }
    const int cam_min = std::min(ds.info.camera.width, ds.info.camera.height);
    if (cam_min < s.architecture.train_multiple_px()) {
        throw Error((ds.root / "dataset.yaml").string(), 0,
                    "images of " + std::to_string(cam_min) + " px are smaller than the network's " +
                        std::to_string(s.architecture.train_multiple_px()) + " px");
    }

    std::vector<cv::Mat> frames;
    {
        io::Progress progress("load frames", static_cast<std::size_t>(last - first), quiet);
        for (int i = first; i < last; ++i) {
            frames.push_back(cluster::prepare_network_input(
                io::load_network_images(ds, ds.frames[static_cast<std::size_t>(i)]), input));
            progress.tick();
        }
    }
    io::Progress progress("train autoencoder (epochs)", static_cast<std::size_t>(o.epochs), quiet);
    autoencoder::TrainResult r =
        autoencoder::train(frames, s.architecture, s.training,
                           [&progress](const autoencoder::EpochReport&) { progress.tick(); });
    progress.finish();

    std::ostringstream curve, errors;
    curve << "epoch,train_loss,test_loss,best\n";
    for (const auto& e : r.epochs)
        curve << e.epoch << ',' << e.train_loss << ',' << e.test_loss << ',' << (e.best ? 1 : 0)
              << '\n';
    // Zeltner Fig. 4.4: the reconstruction error of every held-out frame, per channel.
    // std_*: the input's standard deviation, the RMSE of the best constant output.
    const std::vector<std::string> names{"blue", "green", "red", "depth", "infrared"};
    const auto channels = static_cast<std::size_t>(s.architecture.channels);
    errors << "frame";
    for (const char* what : {"rmse_", "std_"})
        for (std::size_t c = 0; c < channels; ++c) errors << ',' << what << names[c];
    errors << ",half_sse_colour,half_sse_depth" << (channels == 5 ? ",half_sse_infrared" : "")
           << '\n';
    std::vector<double> depth_rmse, colour_rmse, depth_sd, colour_sd, ir_rmse, ir_sd;
    for (const int i : r.test_frames) {
        const autoencoder::ChannelErrors e =
            autoencoder::reconstruction_errors(r.network, frames[static_cast<std::size_t>(i)]);
        errors << first + i;
        for (const auto* v : {&e.rmse, &e.stddev})
            for (std::size_t c = 0; c < channels; ++c) errors << ',' << (*v)[c];
        errors << ',' << e.half_sse[0] + e.half_sse[1] + e.half_sse[2] << ',' << e.half_sse[3];
        if (channels == 5) errors << ',' << e.half_sse[4];
        errors << '\n';
        colour_rmse.push_back((e.rmse[0] + e.rmse[1] + e.rmse[2]) / 3.0);
        depth_rmse.push_back(e.rmse[3]);
        colour_sd.push_back((e.stddev[0] + e.stddev[1] + e.stddev[2]) / 3.0);
        depth_sd.push_back(e.stddev[3]);
        if (channels == 5) {
            ir_rmse.push_back(e.rmse[4]);
            ir_sd.push_back(e.stddev[4]);
        }
    }
    // The first AdaDelta steps per layer: where the gradient and the update are (diagnosis).
    std::ostringstream steps;
    steps << "step,stack,conv,weight_rms,grad_rms,update_rms\n";
    for (const autoencoder::StepStats& st : r.first_steps)
        steps << st.step << ',' << st.stack + 1 << ',' << st.conv + 1 << ',' << st.weight_rms << ','
              << st.grad_rms << ',' << st.update_rms << '\n';

    autoencoder::ModelInfo info;
    info.architecture = s.architecture;
    info.training = s.training;
    fs::path folder = fs::absolute(common.dataset).lexically_normal();
    if (folder.filename().empty()) folder = folder.parent_path();
    info.dataset = folder.filename().string();  // no path of this machine in the model
    info.frames = std::to_string(first) + ":" + std::to_string(last);
    info.train_frames = static_cast<int>(r.train_frames.size());
    info.test_frames = static_cast<int>(r.test_frames.size());
    info.epochs_run = static_cast<int>(r.epochs.size());
    info.best_epoch = r.best_epoch;
    info.best_test_loss = r.epochs[static_cast<std::size_t>(r.best_epoch - 1)].test_loss;
    info.seconds = r.seconds;
    io::AtomicFileSet files;
    files.add(common.out / autoencoder::kWeightsFileName,
              [&r](const fs::path& tmp) { autoencoder::save_weights(r.network, tmp); });
    files.add_text(common.out / "training.csv", curve.str());
    files.add_text(common.out / "held_out_errors.csv", errors.str());
    files.add_text(common.out / "first_steps.csv", steps.str());
    files.add_text(common.out / autoencoder::kModelFileName, autoencoder::model_yaml(info));
    files.commit();

    // The encoder's forward pass on one whole frame (the median of three), the figure the
    // issue's 100 ms target is about; training ran on one thread, and so does this.
    std::vector<double> encode_ms;
    for (int k = 0; k < 3; ++k) {
        const auto t0 = std::chrono::steady_clock::now();
        const cluster::FeatureMap map = r.network.encode(frames[0]);
        encode_ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count());
        if (map.empty()) throw Error(common.out.string(), 0, "the encoder gave no features");
    }
    std::sort(encode_ms.begin(), encode_ms.end());
    auto mean = [](const std::vector<double>& v) {
        double s = 0.0;
        for (const double x : v) s += x;
        return v.empty() ? 0.0 : s / static_cast<double>(v.size());
    };
    return "trained the autoencoder on " + std::to_string(r.train_frames.size()) + " frames (" +
           std::to_string(r.test_frames.size()) + " held out) in " + ae_fixed(r.seconds, 1) +
           " s: best epoch " + std::to_string(r.best_epoch) + " of " +
           std::to_string(r.epochs.size()) + ", held-out loss " + ae_fixed(info.best_test_loss, 5) +
           " (untrained " + ae_fixed(r.initial_test_loss, 5) + "), held-out RMSE colour " +
           ae_fixed(mean(colour_rmse), 4) + " depth " + ae_fixed(mean(depth_rmse), 4) +
           (ir_rmse.empty() ? "" : " infrared " + ae_fixed(mean(ir_rmse), 4)) +
           " (a constant output: colour " + ae_fixed(mean(colour_sd), 4) + " depth " +
           ae_fixed(mean(depth_sd), 4) +
           (ir_sd.empty() ? "" : " infrared " + ae_fixed(mean(ir_sd), 4)) + "); encoder " +
           ae_fixed(encode_ms[1], 1) + " ms per " + std::to_string(frames[0].cols) + "x" +
           std::to_string(frames[0].rows) + " frame on one thread -> " + common.out.string();
}

#endif

}  // namespace monoscan::cli

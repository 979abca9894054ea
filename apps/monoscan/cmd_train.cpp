// `monoscan train`: train a traversability classifier from labelled frames (PixelLaser 2.1-2.3)

#include <iostream>
#include <memory>

#include "commands.hpp"
#include "core/error.hpp"
#include "io/frame_labels.hpp"
#include "jobs.hpp"
#include "scan_dispatch.hpp"
#include "selfsup_jobs.hpp"
#include "train_autoencoder.hpp"
#include "train_knn_options.hpp"

namespace monoscan::cli {
namespace fs = std::filesystem;
using pipeline::PixelLaserModel;

TrainReport run_train(const TrainOptions& o, bool quiet) {
    if (o.method != "knn")
        throw UsageError("--method '" + o.method +
                         "' is not available (available: knn, gp, autoencoder, selfsup)");
    const io::Dataset dataset = io::read_dataset(o.dataset);
    const auto [first, last] =
        io::parse_frame_range(o.frames, static_cast<int>(dataset.frames.size()));
    // The settings by name (the study's), then --config's and the flags', through the table.
    pipeline::PixelLaserConfig config = effective_settings(o).config;
    config.features.features = parse_features_option(o.features).features;
    config.scan.range_min_m = dataset.info.range_min_m;
    config.scan.range_max_m = dataset.info.range_max_m;
    try {
        config.validate();
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    }
    const auto frames = io::load_labelled_frames(dataset, first, last, quiet);
    PixelLaserModel model;
    try {
        model = pipeline::train_pixellaser(frames, config, o.seed);
    } catch (const std::invalid_argument& e) {
        throw Error((dataset.root / "frames.csv").string(), 0,
                    "cannot train on frames " + std::to_string(first) + ":" + std::to_string(last) +
                        ": " + e.what());
    }
    // The dataset by its folder's name: a model file names no path of the machine it was made on.
    fs::path folder = fs::absolute(o.dataset).lexically_normal();
    if (folder.filename().empty()) folder = folder.parent_path();  // "dir/" -> "dir"
    const std::string dataset_name = folder.filename().string();
    io::write_model_file(
        o.out, io::to_model_file(model, dataset_name,
                                 std::to_string(first) + ":" + std::to_string(last), last - first));
    TrainReport r;
    r.frames = last - first;
    r.traversable = model.traversable.size() / static_cast<std::size_t>(model.dims);
    r.untraversable = model.untraversable.size() / static_cast<std::size_t>(model.dims);
    r.file_bytes = fs::file_size(o.out);
    return r;
}

void register_train(CLI::App& app, const GlobalOptions& global) {
    auto* cmd = app.add_subcommand(
        "train", "train a traversability classifier from labelled frames (PixelLaser 2.1-2.3)");
    auto o = std::make_shared<TrainOptions>();
    cmd->add_option("--dataset", o->dataset, "dataset folder (frames with masks or truth)")
        ->required();
    cmd->add_option("--frames", o->frames, "frames A:B to train on (default: all)");
    cmd->add_option(
           "--method", o->method,
           "knn (PixelLaser's kNN ratio), gp (a Gaussian-process range function "
           "from image columns, Plagemann et al.; docs/gp.md) or autoencoder (Zeltner's "
           "unsupervised terrain features; --out is then a folder) or selfsup (Maier et al.'s "
           "colour + texture classifiers from range-sensor labels; docs/selfsup.md)")
        ->capture_default_str();
    auto gp = std::make_shared<TrainGpFlags>();
    add_train_gp_options(cmd, *gp);
    cmd->add_option("--out", o->out, "model file to write (YAML)")->required();
    cmd->add_option("--features", o->features,
                    "feature set: 'auto' (the feature study's choice on the training frames, with "
                    "its search settings), 'paper' (PixelLaser's six and its rules) or "
                    "comma-separated names (see 'monoscan features'; 'hs_hist' = the seven "
                    "hue-saturation histogram bins); 'auto,hs_hist': the study may choose those "
                    "bins, 'auto+hs_hist': its choice and the bins")
        ->default_str("auto");
    o->features = "auto";
    auto values = std::make_shared<PixelLaserModel>();  // the PixelLaser flags' values
    add_train_setting_options(cmd, *o, *values);        // train_knn_options.cpp
    cmd->add_option("--seed", o->seed, "patch sampling seed")->capture_default_str();
    auto ae = std::make_shared<AutoencoderTrainOptions>();
    add_autoencoder_train_options(cmd, *ae);
    auto ss = std::make_shared<SelfSupTrainFlags>();
    add_train_selfsup_options(cmd, *ss);
    cmd->callback([o, gp, ae, ss, values, &global, cmd] {
        if (!o->config.empty() && o->method != "knn")
            throw UsageError("--config needs --method knn");
        if (o->method == "autoencoder") {
            std::cout << run_train_autoencoder(*o, *ae, global.quiet) << "\n";
            return;
        }
        if (train_selfsup(*cmd, *o, *ss, global.quiet)) return;          // selfsup_jobs.cpp
        if (train_by_other_method(*cmd, *o, *gp, global.quiet)) return;  // scan_dispatch.cpp
        TrainOptions t = with_given_settings(*cmd, *o, *values);         // checked before any work
        set_named_fields(t, effective_settings(t));                      // what the study sees
        if (is_auto_features(t.features))
            std::cout << choose_by_study(t, *cmd, global.quiet) << "\n";
        const TrainReport r = run_train(t, global.quiet);
        std::cout << "trained on " << r.frames << " frames: " << r.traversable << " traversable + "
                  << r.untraversable << " obstacle patches -> " << o->out.string() << " ("
                  << r.file_bytes / 1024 << " kB)\n";
    });
}

}  // namespace monoscan::cli

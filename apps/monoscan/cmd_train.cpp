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
    pipeline::PixelLaserConfig config;
    config.features = parse_features_option(o.features);
    config.features.hsv_smoothing = o.hsv_smoothing;
    config.knn.neighbors = o.neighbors;
    config.knn.threshold = o.threshold;
    config.search.confirm_patches = o.confirm_patches;
    config.search.snap_radius_px = o.snap_radius_px;
    config.search.snap_edge = segment::parse_snap_edge(o.snap_edge);  // CLI11 checked it
    config.search.thin_min_contrast = o.thin_contrast;
    config.search.side_min_contrast = o.side_contrast;
    config.search.floor_reference_rows = o.floor_rows;
    config.search.beam_edges = o.beam_edges;
    config.search.grow_floor_references = o.grow_references;
    config.augment_gain = o.augment_gain;
    config.augment_keep_noise = o.augment_keep_noise;
    config.lightmap_strength = o.lightmap_strength;
    config.superpixels.region_size_px = o.superpixel_px;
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
    add_hsv_smoothing_option(cmd, o->hsv_smoothing);
    cmd->add_option("--augment-gain", o->augment_gain,
                    "also train on copies of each frame with its pixel values scaled by G^-1, "
                    "G^-1/2, G^1/2 and G, so the classifier has seen floor and obstacles brighter "
                    "and darker, as auto-exposure and shadows make them (1 = off, as the paper)")
        ->capture_default_str()
        ->check(in_range(1.0, 4.0));
    cmd->add_option("--augment-keep-noise", o->augment_keep_noise,
                    "the darker copies keep the frame's pixel noise, as a frame taken darker does "
                    "(false: it is scaled down with the pixel values)")
        ->default_str(o->augment_keep_noise ? "true" : "false");
    cmd->add_option("--lightmap", o->lightmap_strength,
                    "illumination normalisation before the features, training and scanning: "
                    "each pixel divided by its neighbourhood's light (the grey frame blurred, "
                    "sigma 25 px) to this power, so a shadowed floor keeps its colour and "
                    "texture (0 = off, as the paper; 1 = full)")
        ->capture_default_str()
        ->check(in_range(0.0, 1.0));
    cmd->add_option("--superpixels", o->superpixel_px,
                    "after the search, SLICO superpixels of about this size (px) each take the "
                    "decision of most searched columns through them, and a column's boundary "
                    "follows their borders (0 = off, as the paper; docs/real-rooms.md)")
        ->capture_default_str()
        ->check(in_range(0, 200));
    cmd->add_option("--neighbors", o->neighbors, "nearest neighbours per class")
        ->capture_default_str()
        ->check(in_range(1, 128));
    cmd->add_option("--threshold", o->threshold, "score below this = obstacle")
        ->capture_default_str()
        ->check(greater_than(0));
    cmd->add_option("--confirm", o->confirm_patches,
                    "untraversable patches in a row that end a column's search (1 = the paper's "
                    "first one; 2 ignores a lone misclassified floor patch)")
        ->capture_default_str()
        ->check(at_least(1));
    cmd->add_option("--snap-radius", o->snap_radius_px,
                    "pixels up or down a boundary may move to the strongest edge (PixelLaser "
                    "3.2; 0 = stay at the classifier's row)")
        ->capture_default_str()
        ->check(at_least(0));
    cmd->add_option("--snap-edge", o->snap_edge,
                    "what the snap looks for: colour (the root mean square of the B, G and R "
                    "changes, so it also finds a beige wall's foot on a grey carpet of the same "
                    "brightness) or grey (the paper's intensity edge)")
        ->capture_default_str()
        ->check(CLI::IsMember({"colour", "grey"}));
    add_train_search_options(cmd, *o);  // train_knn_options.cpp
    cmd->add_option("--seed", o->seed, "patch sampling seed")->capture_default_str();
    auto ae = std::make_shared<AutoencoderTrainOptions>();
    add_autoencoder_train_options(cmd, *ae);
    auto ss = std::make_shared<SelfSupTrainFlags>();
    add_train_selfsup_options(cmd, *ss);
    cmd->callback([o, gp, ae, ss, &global, cmd] {
        if (o->method == "autoencoder") {
            std::cout << run_train_autoencoder(*o, *ae, global.quiet) << "\n";
            return;
        }
        if (train_selfsup(*cmd, *o, *ss, global.quiet)) return;          // selfsup_jobs.cpp
        if (train_by_other_method(*cmd, *o, *gp, global.quiet)) return;  // scan_dispatch.cpp
        TrainOptions t = *o;
        if (is_auto_features(t.features))
            std::cout << choose_by_study(t, *cmd, global.quiet) << "\n";
        const TrainReport r = run_train(t, global.quiet);
        std::cout << "trained on " << r.frames << " frames: " << r.traversable << " traversable + "
                  << r.untraversable << " obstacle patches -> " << o->out.string() << " ("
                  << r.file_bytes / 1024 << " kB)\n";
    });
}

}  // namespace monoscan::cli

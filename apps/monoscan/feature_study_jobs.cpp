// PixelLaser 2.2's feature study as the commands run it: `monoscan features` (cmd_features.cpp)
// and `train --features auto`, which takes the set and search settings it suggests.

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "core/error.hpp"
#include "features/feature_set.hpp"
#include "io/dataset.hpp"
#include "io/frame_labels.hpp"
#include "io/progress.hpp"
#include "io/text.hpp"
#include "jobs.hpp"
#include "pipeline/illumination.hpp"
#include "pipeline/pixellaser.hpp"

namespace monoscan::cli {

namespace {
// A dataset of fewer frames gives the study too little to split in two (it trains on one half
// and searches the other): below this `--features auto` trains the paper's method.
constexpr int kMinStudyFrames = 2;
// The time budget: the study runs on at most this many of the training frames (the first ones),
// about 45 s of CPU for 640x480 frames; the model is then trained on all of them.
constexpr int kMaxStudyFrames = 20;

// `--features auto`: PixelLaser 2.2's feature study run on the training frames (first half
// against second half), and its suggested set, stopping rule, snap radius, augmentation and
// floor references taken for the model, except where a flag was given. Returns what it chose.
}  // namespace

bool is_auto_features(const std::string& features) {
    return features == "auto" || features == "auto,hs_hist" || features == "auto+hs_hist";
}

std::string choose_by_study(TrainOptions& t, const CLI::App& cmd, bool quiet) {
    const io::Dataset d = io::read_dataset(t.dataset);
    const auto [a, b] = t.frames.empty()
                            ? std::pair<int, int>{0, static_cast<int>(d.frames.size())}
                            : io::parse_frame_range(t.frames, static_cast<int>(d.frames.size()));
    FeatureStudyOptions so;
    if (t.features != "auto") {  // the hue-saturation histogram's bins, chosen or always
        const auto& bins = features::hs_histogram_features();
        so.pool.extra.assign(bins.begin(), bins.end());
        so.pool.always = t.features == "auto+hs_hist";
    }
    if (b - a < kMinStudyFrames) {
        t.features = so.pool.always ? "paper,hs_hist" : "paper";
        return "features: paper (the feature study needs " + std::to_string(kMinStudyFrames) +
               " training frames, the dataset gives " + std::to_string(b - a) + ")";
    }
    so.dataset = t.dataset;
    const int end = std::min(b, a + kMaxStudyFrames), mid = a + (end - a) / 2;
    so.frames = std::to_string(a) + ":" + std::to_string(mid);
    so.test_frames = std::to_string(mid) + ":" + std::to_string(end);
    so.hsv_smoothing = t.hsv_smoothing;
    if (cmd.count("--lightmap") > 0) {  // the study runs on the frames as they will be trained
        so.lightmap_strength = 0.0;
        so.given_lightmap = t.lightmap_strength;
    }
    so.seed = t.seed;
    const pipeline::FeatureStudy study = run_feature_study(so, quiet);
    t.features = suggested_features(study);
    if (t.features.empty() || study.search.empty()) {
        t.features = "paper";
        return "features: paper (the feature study found no pair to rank)";
    }
    const pipeline::SearchSettingScore& best = study.search.front();
    const auto unless_given = [&cmd](const char* flag, auto& field, auto value) {
        if (cmd.count(flag) == 0) field = value;
    };
    unless_given("--confirm", t.confirm_patches, best.confirm_patches);
    unless_given("--threshold", t.threshold, best.threshold);
    unless_given("--thin-contrast", t.thin_contrast, best.thin_min_contrast);
    unless_given("--side-contrast", t.side_contrast, best.side_min_contrast);
    unless_given("--snap-radius", t.snap_radius_px, best.snap_radius_px);
    unless_given("--augment-gain", t.augment_gain, study.augment_gain);
    unless_given("--lightmap", t.lightmap_strength, study.lightmap_strength);
    unless_given("--floor-rows", t.floor_rows, study.floor_reference_rows);
    unless_given("--beam-edges", t.beam_edges, study.beam_edges);
    unless_given("--grow-references", t.grow_references, study.grow_floor_references);
    return "features: the study chose " + t.features + ", confirm " +
           std::to_string(t.confirm_patches) + ", threshold " + io::format_number(t.threshold) +
           ", snap radius " + std::to_string(t.snap_radius_px) +
           (t.lightmap_strength > 0.0 ? ", lightmap " + io::format_number(t.lightmap_strength)
                                      : std::string()) +
           " (frames " + so.frames + " against " + so.test_frames + ")";
}

pipeline::FeatureStudy run_feature_study(const FeatureStudyOptions& o, bool quiet) {
    const std::vector<features::Feature> given = o.features.empty()
                                                     ? std::vector<features::Feature>{}
                                                     : parse_features_option(o.features).features;
    const io::Dataset dataset = io::read_dataset(o.dataset);
    const int n = static_cast<int>(dataset.frames.size());
    if (n < 2 && (o.frames.empty() || o.test_frames.empty()))
        throw Error((dataset.root / "frames.csv").string(), 0,
                    "the feature study needs at least 2 frames");
    const auto train =
        o.frames.empty() ? std::pair<int, int>{0, n / 2} : io::parse_frame_range(o.frames, n);
    std::pair<int, int> test;
    if (!o.test_frames.empty())
        test = io::parse_frame_range(o.test_frames, n);
    else if (train.second < n)
        test = {train.second, n};
    else if (train.first > 0)
        test = {0, train.first};
    else
        throw UsageError("--frames covers every frame: give --test-frames");
    const auto train_frames = io::load_labelled_frames(dataset, train.first, train.second, quiet);
    const auto test_frames = io::load_labelled_frames(dataset, test.first, test.second, quiet);
    pipeline::PixelLaserConfig config;
    config.features.hsv_smoothing = o.hsv_smoothing;
    config.lightmap_strength = o.given_lightmap;
    // One tick per candidate set's search study, for each study run: without augmentation,
    // with it, with illumination normalisation.
    const int runs = 1 + (o.augment_gain == 1.0 ? 0 : 1) + (o.lightmap_strength == 0.0 ? 0 : 1);
    io::Progress progress("feature study", runs * pipeline::FeatureStudy::kForwardStarts, quiet);
    try {
        pipeline::FeatureStudy study = pipeline::feature_study_choosing_light(
            train_frames, test_frames, config, o.augment_gain, o.lightmap_strength, o.seed, given,
            [&progress] { progress.tick(); }, o.pool);
        study.floor_reference_rows = o.floor_rows;
        study.beam_edges = o.beam_edges;
        study.grow_floor_references = o.grow_references;
        return study;
    } catch (const std::invalid_argument& e) {
        throw Error((dataset.root / "frames.csv").string(), 0,
                    std::string("feature study: ") + e.what());
    }
}

std::string suggested_features(const pipeline::FeatureStudy& study) {
    const auto set = study.suggested_features();
    std::string text;
    for (std::size_t i = 0; i < set.size(); ++i)
        text += (i ? "," : "") + std::string(features::feature_name(set[i]));
    return text;
}

}  // namespace monoscan::cli

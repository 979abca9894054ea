#pragma once
// The self-supervised classifiers of Maier et al. (docs/selfsup.md) in the common commands:
// `train --method selfsup` writes a model file (io/selfsup_model), `scan` with such a model
// classifies each frame into I_p and scans it, `eval --model` adds the per-pixel Table I
// metrics; and what `monoscan selfsup` (cmd_selfsup.cpp) shares with them: the range sensor's
// labels and the metrics' JSON. The bird's-eye grid of `selfsup --grid` is selfsup_grid.cpp.

#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "classify/pixel_confusion.hpp"
#include "core/mask.hpp"
#include "io/dataset.hpp"
#include "jobs.hpp"
#include "pipeline/selfsup_online.hpp"
#include "pipeline/selfsup_scanner.hpp"

namespace monoscan::cli {

/// `train`'s options that only `--method selfsup` takes.
struct SelfSupTrainFlags {
    std::string labels = "auto";       ///< sweep, depth, mask, truth or auto
    std::string classifier = "fused";  ///< colour, texture or fused: which picture is I_p
};
void add_train_selfsup_options(CLI::App* cmd, SelfSupTrainFlags& flags);
/// With --method selfsup: trains from the first frame of o.frames whose labels train a model,
/// writes o.out and returns true. Otherwise returns false, after refusing the selfsup-only
/// flags (UsageError).
bool train_selfsup(const CLI::App& cmd, const TrainOptions& o, const SelfSupTrainFlags& flags,
                   bool quiet);

/// "auto" -> sweep when the dataset has sweeps/, else depth; anything else unchanged.
std::string resolve_label_kind(const io::Dataset& dataset, const std::string& labels);
/// The range sensor's labels of a frame (sweep, depth) or the dataset's own (mask: the mask
/// file; truth: the mask file, else a band above the truth CSV's boundary), nullopt when the
/// frame has none.
pipeline::LabelSource make_label_source(const io::Dataset& dataset, const std::string& kind);

/// {pixel_confusion (2x2, rows = true class, traversable first), pixel_confusion_rates,
/// pixel_accuracy, unscored_pixels}.
nlohmann::json confusion_json(const classify::PixelConfusion& c);
/// {colour, texture, mean, combined: confusion_json} (Table I's columns).
nlohmann::json classifiers_json(const pipeline::SelfSupPixelScores& s);

/// What `monoscan selfsup` counts over its frames for its metrics.json.
struct SelfSupRunTally {
    pipeline::SelfSupPixelScores scores;  ///< frames not trained on, against their masks
    int scored = 0;                       ///< frames whose classifier stages were scored
    int retrainings = 0, camera_frames = 0;
    double ms_total = 0;  ///< milliseconds of the camera frames' steps
    /// A frame the model was not trained on against its mask: the output I_p, and each
    /// classifier stage when the frame has them.
    void add_scored(const pipeline::SelfSupFrame& f, const Mask& truth);
};
/// `selfsup`'s metrics.json (without the grid): confusion_json of the output I_p, with the
/// labels, the frame counts, the trainings, ms per camera frame and the classifiers' columns.
nlohmann::json selfsup_run_metrics(const SelfSupRunTally& t, const std::string& labels, int frames);

/// A line of `selfsup`'s retraining.jsonl: why frame i trained, fell back or skipped.
nlohmann::json training_event_json(int frame, const pipeline::SelfSupFrame& f);

/// `scan` with a self-supervised model: scans.jsonl in `out_dir` (beams as scan::beam_columns;
/// 0 = every column).
void run_selfsup_scan(const std::filesystem::path& model, const std::filesystem::path& dataset,
                      const std::string& frames, int beams, const std::filesystem::path& out_dir,
                      bool quiet);
/// `eval --model` with a self-supervised model: the model's I_p of each listed frame that has a
/// mask against it; {pixel_confusion, pixel_confusion_rates, pixel_accuracy, unscored_pixels,
/// pixel_frames, classifier, classifiers}. Throws monoscan::Error naming the model file.
nlohmann::json selfsup_pixel_metrics(const std::filesystem::path& model, const io::Dataset& dataset,
                                     const std::vector<int>& frames, bool quiet);

}  // namespace monoscan::cli

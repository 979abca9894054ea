#pragma once
// The bodies of the PixelLaser commands (train, scan, eval, features) as functions, so that
// `monoscan demo` runs exactly what the commands run, without spawning processes. Each reads
// and writes files (this is the CLI layer); the algorithms live in pipeline/.
//
// Errors: bad input throws monoscan::Error naming the file; wrong argument combinations throw
// cli::UsageError.

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/mask.hpp"
#include "io/dataset.hpp"
#include "io/model_file.hpp"
#include "model_convert.hpp"
#include "pipeline/evaluation.hpp"
#include "pipeline/pixellaser.hpp"

namespace monoscan::cli {

// ---- ground truth of a frame ----------------------------------------------------------------

/// What a frame's labels say: per-column boundary and range (truth CSV, else derived from the
/// mask) and the mask when there is one.
struct FrameTruth {
    bool known = false;  ///< false: the frame has neither truth CSV nor mask
    pipeline::ColumnReference columns;
    std::optional<Mask> mask;
};
FrameTruth load_frame_truth(const io::Dataset& dataset, const io::FrameRecord& frame);

/// Frames [first, last) as training frames (image + true boundary). Throws monoscan::Error
/// naming frames.csv when a frame has no labels.
std::vector<pipeline::LabelledFrame> load_labelled_frames(const io::Dataset& dataset, int first,
                                                          int last, bool quiet);

// ---- commands -------------------------------------------------------------------------------

struct TrainOptions {
    std::filesystem::path dataset;
    std::string frames;  ///< "A:B", "" = all
    std::string method = "knn";
    std::filesystem::path out;
    std::string features = "paper";                            ///< FeatureSet::parse text
    int hsv_smoothing = features::FeatureSet{}.hsv_smoothing;  ///< see FeatureSet
    int neighbors = 10;
    double threshold = 0.8;
    int confirm_patches = 1;  ///< see segment::ColumnSearchConfig::confirm_patches
    int snap_radius_px = segment::ColumnSearchConfig{}.snap_radius_px;  ///< its default
    std::string snap_edge = segment::snap_edge_name(segment::ColumnSearchConfig{}.snap_edge);
    double thin_contrast = segment::ColumnSearchConfig{}.thin_min_contrast;      ///< 0 = off
    double side_contrast = segment::ColumnSearchConfig{}.side_min_contrast;      ///< 0 = off
    int floor_rows = segment::ColumnSearchConfig{}.floor_reference_rows;         ///< 0 = off
    bool beam_edges = segment::ColumnSearchConfig{}.beam_edges;                  ///< false = off
    bool grow_references = segment::ColumnSearchConfig{}.grow_floor_references;  ///< false = off
    double augment_gain = pipeline::PixelLaserConfig{}.augment_gain;             ///< 1 = off
    bool augment_keep_noise = pipeline::PixelLaserConfig{}.augment_keep_noise;
    std::uint64_t seed = 1;
};
struct TrainReport {
    int frames = 0;
    std::size_t traversable = 0, untraversable = 0;  ///< samples
    std::uintmax_t file_bytes = 0;
};
TrainReport run_train(const TrainOptions& options, bool quiet);

struct ScanOptions {
    std::filesystem::path model;
    std::filesystem::path dataset;
    std::string frames;
    std::string columns = "32";  ///< N or "all"
    std::filesystem::path out;
    bool pictures = false;  ///< also <out>/pictures/<frame>.png: boundary over image + scan plot
};
struct ScanReport {
    int frames = 0;
    std::size_t beams = 0;           ///< per scan
    double median_ms_per_frame = 0;  ///< scan() only (prepare + search + ranges)
};
ScanReport run_scan(const ScanOptions& options, bool quiet);

struct EvalOptions {
    std::filesystem::path dataset;
    std::filesystem::path scans;  ///< folder with scans.jsonl (and patches.jsonl)
    std::string frames;
    std::filesystem::path json;  ///< "" = <scans>/metrics.json
    bool pictures = true;        ///< histograms and overlays
};
struct EvalReport {
    pipeline::EvaluationResult result;
    nlohmann::json metrics;
    std::filesystem::path json_path;
    std::filesystem::path picture_dir;
};
EvalReport run_eval(const EvalOptions& options, bool quiet);
/// The metrics as a table for the terminal.
void print_metrics(std::ostream& out, const nlohmann::json& metrics);

struct FeatureStudyOptions {
    std::filesystem::path dataset;
    std::string frames;       ///< training frames, "" = first half
    std::string test_frames;  ///< test frames, "" = the frames not used for training
    std::string features;     ///< FeatureSet::parse text: search settings for this set; "" = chosen
    int hsv_smoothing = features::FeatureSet{}.hsv_smoothing;  ///< see FeatureSet
    /// The brightness augmentation tried besides none (1 = only none).
    double augment_gain = pipeline::FeatureStudy::kAugmentGainTried;
    /// The floor references the suggestion passes to train (0 = none; the study's searches run
    /// without them, see FeatureStudy::kFloorReferenceRows).
    int floor_rows = pipeline::FeatureStudy::kFloorReferenceRows;
    /// Whether the suggestion turns beam edges on (see FeatureStudy::kBeamEdges).
    bool beam_edges = pipeline::FeatureStudy::kBeamEdges;
    /// Whether the suggestion grows floor references (see FeatureStudy::kGrowFloorReferences).
    bool grow_references = pipeline::FeatureStudy::kGrowFloorReferences;
    std::uint64_t seed = 1;
};
pipeline::FeatureStudy run_feature_study(const FeatureStudyOptions& options, bool quiet);
void print_feature_study(std::ostream& out, const pipeline::FeatureStudy& study);
/// The set the study suggests (FeatureStudy::suggested_features) as `train --features` text;
/// "" when the study is empty. The suggested search settings are study.search.front().
std::string suggested_features(const pipeline::FeatureStudy& study);

/// "N" or "all" (-> 0 = every column). Throws UsageError otherwise.
int parse_columns(const std::string& text);

}  // namespace monoscan::cli

#pragma once
// The bodies of the PixelLaser commands (train, scan, eval, features) as functions, so that
// `monoscan demo` runs exactly what the commands run, without spawning processes. Each is
// defined in its command's file (run_scan in cmd_scan.cpp, ...; the feature study's in
// feature_study_jobs.cpp) and orchestrates: io reads and writes, pipeline computes. The
// terminal tables are in reporting.cpp.
//
// Errors: bad input throws monoscan::Error naming the file; wrong argument combinations throw
// cli::UsageError.

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "io/dataset.hpp"
#include "io/model_file.hpp"
#include "io/pixellaser_model.hpp"
#include "pipeline/evaluation.hpp"
#include "pipeline/pixellaser.hpp"

namespace monoscan::cli {

// ---- commands -------------------------------------------------------------------------------

struct TrainOptions {
    std::filesystem::path dataset;
    std::string frames;  ///< "A:B", "" = all
    std::string method = "knn";
    std::filesystem::path out;
    std::string features = "paper";  ///< FeatureSet::parse text
    // The settings by name, as the feature study (choose_by_study) and `demo` set them; the
    // command line and --config go through `settings` below instead.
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
    double lightmap_strength = pipeline::PixelLaserConfig{}.lightmap_strength;  ///< 0 = off
    int superpixel_px = segment::SuperpixelVoteConfig{}.region_size_px;         ///< 0 = off
    std::uint64_t seed = 1;
    std::filesystem::path config;  ///< --config: a training config file ("" = none)
    /// Settings by the table's keys (io/pixellaser_settings.hpp), applied in order over the
    /// named fields above: the --config file's (line > 0), then the flags given (line 0).
    std::vector<io::ModelSetting> settings;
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
    std::filesystem::path rosbag_out;  ///< also the scans as LaserScans in this bag ("" = none)
};
struct ScanReport {
    int frames = 0;
    std::size_t beams = 0;           ///< per scan
    double median_ms_per_frame = 0;  ///< scan() only (prepare + search + ranges)
    int unconfident = 0;  ///< scans under the confidence threshold (pipeline/scan_confidence.hpp)
};
ScanReport run_scan(const ScanOptions& options, bool quiet);

struct EvalOptions {
    std::filesystem::path dataset;
    std::filesystem::path scans;  ///< folder with scans.jsonl
    /// The model the scans were made with: eval then scans each frame again and classifies
    /// PixelLaser 2.1's patch sample (patch accuracy, confusion); "" = boundary and range only.
    std::filesystem::path model;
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
    /// The illumination normalisation tried besides none (0 = only none, the default: tried
    /// by default it was never chosen on the real or simulated frames and cost a third more
    /// study time; docs/real-rooms.md).
    double lightmap_strength = 0.0;
    /// The normalisation of every study run's frames when none is tried (train --lightmap).
    double given_lightmap = 0.0;
    /// The floor references the suggestion passes to train (0 = none; the study's searches run
    /// without them, see FeatureStudy::kFloorReferenceRows).
    int floor_rows = pipeline::FeatureStudy::kFloorReferenceRows;
    /// Whether the suggestion turns beam edges on (see FeatureStudy::kBeamEdges).
    bool beam_edges = pipeline::FeatureStudy::kBeamEdges;
    /// Whether the suggestion grows floor references (see FeatureStudy::kGrowFloorReferences).
    bool grow_references = pipeline::FeatureStudy::kGrowFloorReferences;
    std::uint64_t seed = 1;
    /// Features besides PixelLaser's for the study (`--hs-hist`, train `--features auto,hs_hist`
    /// or `auto+hs_hist`); empty: none.
    pipeline::StudyPool pool;
};
pipeline::FeatureStudy run_feature_study(const FeatureStudyOptions& options, bool quiet);
void print_feature_study(std::ostream& out, const pipeline::FeatureStudy& study);
/// `train --features auto`: PixelLaser 2.2's feature study run on the training frames (first
/// half against second half, at most kMaxStudyFrames of them) and its suggested set, stopping
/// rule, snap radius, augmentation and floor references written into `t`, except where `cmd`
/// was given the flag. Below two training frames, the paper's method. Returns what it chose.
std::string choose_by_study(TrainOptions& t, const CLI::App& cmd, bool quiet);
/// Whether `features` asks for the study: "auto", "auto,hs_hist" (the study may choose the
/// hue-saturation histogram's bins) or "auto+hs_hist" (its choice and every bin).
bool is_auto_features(const std::string& features);
/// The set the study suggests (FeatureStudy::suggested_features) as `train --features` text;
/// "" when the study is empty. The suggested search settings are study.search.front().
std::string suggested_features(const pipeline::FeatureStudy& study);

/// "N" or "all" (-> 0 = every column). Throws UsageError otherwise.
int parse_columns(const std::string& text);
/// --features text (FeatureSet::parse) or a UsageError naming the option.
features::FeatureSet parse_features_option(const std::string& text);
/// The dataset's camera, checked once before any work: a scanner needs floor rows below the
/// horizon. Throws monoscan::Error naming dataset.yaml.
void check_camera_sees_floor(const io::Dataset& dataset);
/// A scanner for `model` on the dataset's camera with `columns` beams (0 = every column) and
/// the dataset's range limits; checks the model's image size against the camera's. Throws
/// monoscan::Error naming the model or dataset.yaml.
std::unique_ptr<pipeline::PixelLaserScanner> make_scanner(pipeline::PixelLaserModel model,
                                                          const std::filesystem::path& model_path,
                                                          const io::Dataset& dataset, int columns);

}  // namespace monoscan::cli

#pragma once
// The checks and outputs of `monoscan eval` that its command (cmd_eval.cpp, run_eval) calls:
// that the scans fit the dataset, each frame's truth and patch outcomes, the range metrics of
// Plagemann V-A, the overlay pictures.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "io/dataset.hpp"
#include "io/scans_jsonl.hpp"
#include "pipeline/evaluation.hpp"
#include "pipeline/frame_truth.hpp"
#include "pipeline/pixellaser.hpp"
#include "scan/gp_range.hpp"

namespace monoscan::cli {

/// Every check before any work: each scan's frame is in the dataset and is the frame the
/// dataset names; its beams sit on the dataset's image columns (the panorama's columns for an
/// omnidirectional dataset, panorama_width > 0). Throws monoscan::Error naming `scans_file`
/// and the scan's line.
void check_scans_fit_dataset(const std::vector<io::ScanRecord>& scans, const io::Dataset& dataset,
                             const std::filesystem::path& dataset_dir, int panorama_width,
                             const std::string& scans_file);

/// The range metrics over every beam with a true range (+inf on either side as range_max, as
/// `gp eval`): RMSE, the sigmas' calibration and the beam counts, into `metrics`; null without
/// any such beam, the shares null without any beam with a sigma.
void add_range_metrics(nlohmann::json& metrics, const scan::RangeErrorStats& stats);

/// <dir>/overlays/<frame>.png, on every core, for each scans[k] with wanted(k): overlay(k,
/// image) drawn over the frame's image.
void write_eval_overlays(const std::filesystem::path& dir, const io::Dataset& dataset,
                         const std::vector<io::ScanRecord>& scans,
                         const std::function<bool(std::size_t)>& wanted,
                         const std::function<cv::Mat(std::size_t, const cv::Mat&)>& overlay);

/// What one scanned frame adds to the metrics.
struct FrameEval {
    bool scored = false;  // the frame has labels
    pipeline::FrameTruth truth;
    std::vector<pipeline::PatchOutcome> patches;
    std::vector<cv::Rect> wrong;  // the misclassified patches, for the overlay
};

/// Each scan's frame truth (per panorama column for an omnidirectional dataset, panorama_width
/// > 0, else its labels) and, with a model, the outcomes of PixelLaser 2.1's patch sample: each
/// frame is scanned again with the scans' beam count, so that its patches are classified in the
/// frame's own state (floor references), as the scan was. On every core; a model that does not
/// fit the dataset is refused (monoscan::Error naming model_path) before any frame is read.
std::vector<FrameEval> evaluate_frames(const io::Dataset& dataset,
                                       const std::vector<io::ScanRecord>& scans, int panorama_width,
                                       const std::optional<pipeline::PixelLaserModel>& model,
                                       const std::filesystem::path& model_path, bool quiet);

}  // namespace monoscan::cli

#pragma once
// The checks and outputs of `monoscan eval` that its command (cmd_eval.cpp, run_eval) calls:
// that the scans fit the dataset, the range metrics of Plagemann V-A, the overlay pictures.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "io/dataset.hpp"
#include "io/scans_jsonl.hpp"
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

}  // namespace monoscan::cli

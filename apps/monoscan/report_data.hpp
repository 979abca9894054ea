#pragma once
// The body of `monoscan report`: reads a dataset and the scans made of it, scores them as
// `monoscan eval` does (pipeline::ScanEvaluator with the same configuration, so that the
// report's metrics table equals `eval --json`), and writes the static HTML report folder
// (io/html_report, io/svg_plot) with the frames' images beside it.

#include <filesystem>
#include <string>

#include "pipeline/evaluation.hpp"

namespace monoscan::cli {

struct ReportOptions {
    std::filesystem::path dataset;  ///< dataset folder with masks or truth
    std::filesystem::path scans;    ///< folder with scans.jsonl
    std::filesystem::path slam;     ///< trajectory CSV (index,stamp,x,y,theta), or ""
    std::filesystem::path map;      ///< map_server YAML drawn under the trajectories, or ""
    std::filesystem::path model;    ///< the scans' model: patch accuracy as eval --model; or ""
    std::filesystem::path out = "report";
    int max_frames = 200;  ///< frames in the viewer (evenly spread over the scanned ones)
};

struct ReportSummary {
    pipeline::EvaluationResult result;
    int frames_shown = 0;
    std::filesystem::path index;  ///< the written index.html
};

/// Throws monoscan::Error on bad input: a missing file, scans of another dataset (more scans
/// than frames, a frame index outside the table, a stamp that is not its frame's, a frame
/// scanned twice), no scanned frame with ground truth.
ReportSummary write_report(const ReportOptions& options, bool quiet);

}  // namespace monoscan::cli

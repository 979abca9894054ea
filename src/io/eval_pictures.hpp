#pragma once
// The pictures `monoscan eval` writes: PixelLaser Fig. 5's two error histograms, and per frame
// the found and true boundaries over the image with the misclassified patches tinted.

#include <filesystem>
#include <span>
#include <vector>

#include <opencv2/core.hpp>

#include "io/plots.hpp"
#include "pipeline/evaluation.hpp"

namespace monoscan::io {

/// The two histograms of PixelLaser Fig. 5 (boundary error per ray, range error per beam): bins
/// spanning the 98th percentile of |error| (at least 10 px and 0.25 m), axis labels, and the
/// count, mean and median as notes; `eval`'s PNGs and the HTML report's SVGs draw the same.
struct ErrorHistogramStyles {
    HistogramStyle boundary_px, range_m;
};
ErrorHistogramStyles error_histogram_styles(const pipeline::EvaluationResult& result);

/// histogram_boundary_px.png and histogram_range_m.png in `dir`, written atomically.
void write_error_histograms(const pipeline::EvaluationResult& result,
                            const std::filesystem::path& dir);

/// The frame with its true boundary (one row per image column), the found boundary (one row per
/// beam at `columns`) and the patches in `wrong` tinted, with a legend when any is.
cv::Mat eval_overlay(const cv::Mat& image, std::span<const float> true_rows,
                     std::span<const int> columns, std::span<const float> found_rows,
                     const std::vector<cv::Rect>& wrong);

}  // namespace monoscan::io

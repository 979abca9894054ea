#pragma once
// A labelled frame's raw rows (the search before snapping and offset), for calibrating
// ColumnSearchConfig::raw_offset_px.

#include <vector>

#include <opencv2/core.hpp>

#include "classify/knn_classifier.hpp"
#include "features/patch_features.hpp"
#include "segment/column_search.hpp"

namespace monoscan::segment {

/// A labelled frame's raw rows: the searched columns where both the raw row and the true row
/// are finite, with those rows.
struct RawRays {
    std::vector<int> columns;
    std::vector<float> raw, truth;
};
/// For calibrating ColumnSearchConfig::raw_offset_px on a labelled frame: searches `columns`
/// evenly spaced columns without snapping and offset, and returns the rays where both rows are
/// finite. `truth` has one row per image column; the extractor must be prepared on `bgr` (so
/// that one preparation serves several configs).
RawRays collect_raw_rays(const cv::Mat& bgr, const std::vector<float>& truth,
                         features::PatchFeatureExtractor& extractor,
                         const classify::KnnRatioClassifier& classifier, ColumnSearchConfig config,
                         int columns);
/// collect_raw_rays's true - raw of each ray, appended to `offsets`.
void collect_raw_offsets(const cv::Mat& bgr, const std::vector<float>& truth,
                         features::PatchFeatureExtractor& extractor,
                         const classify::KnnRatioClassifier& classifier, ColumnSearchConfig config,
                         int columns, std::vector<double>& offsets);
/// Median of the collected offsets (0 when there are none).
double median_offset(std::vector<double> offsets);

}  // namespace monoscan::segment

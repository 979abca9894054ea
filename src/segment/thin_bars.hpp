#pragma once
// Beyond the paper (its thin-leg failure, 3.4): the contrast of a thin vertical bar through a
// patch's middle column (ColumnSearchConfig::thin_min_contrast), the slow obvious function and
// the running sums the search uses.

#include <cstdint>

#include <opencv2/core.hpp>

#include "features/patch_features.hpp"
#include "segment/column_sums.hpp"

namespace monoscan::segment {

/// Contrast of a thin vertical bar through column x in rows [top, top + height) (rows clipped
/// to the image): with m(c) the mean grey level of column c over those rows, the largest
/// margin by which every column of a bar [a, a + w) containing x, w = 1..max_width, lies above
/// (or below) every one of the 3 columns on each side of it. A step edge, a bar wider than
/// max_width and a column beside a bar score 0; bars whose sides leave the image are skipped.
/// `image` is CV_8UC1 (grey) or CV_8UC3 (BGR, grey by cv::COLOR_BGR2GRAY). Slow, obvious: a pass
/// over the rows per call (the reference for ColumnGreySums).
double thin_bar_contrast(const cv::Mat& image, int x, int top, int height, int max_width);

/// The grey image's running sums down each column, from the bottom row up, so that
/// thin_bar_contrast takes one difference per column instead of a pass over the rows (what the
/// search uses; same grey values, so the same contrasts as the free function). The rows are
/// summed lazily, a chunk at a time, as queries reach higher rows: a search that stays low in
/// the frame pays only for the rows it reaches.
class ColumnGreySums {
  public:
    /// `image` is CV_8UC1 or CV_8UC3 (BGR; std::invalid_argument otherwise). It must stay alive
    /// and unchanged while the sums are used.
    void prepare(const cv::Mat& image);
    /// The frame `extractor` was last prepared on, through its grey rows (converted once for
    /// the Laws features and these sums alike).
    void prepare(features::PatchFeatureExtractor& extractor);
    double thin_bar_contrast(int x, int top, int height, int max_width);
    /// thin_bar_contrast(...) >= min_contrast, usually decided without searching every bar.
    bool thin_bar_reaches(int x, int top, int height, int max_width, double min_contrast);

  private:
    double bar_search(int x, int top, int height, int max_width, double threshold);
    // Sums of rows [row, height) of each column; converts and sums the rows up to `row` first
    // when needed.
    const std::int32_t* sums_from(int row);

    cv::Mat image_;  // the frame (a header: the caller keeps the pixels)
    int width_ = 0, height_ = 0;
    cv::Mat grey_;  // the grey rows of a BGR frame (reused between frames)
    features::PatchFeatureExtractor* extractor_ = nullptr;  // the grey rows' source, if set
    RunningColumnSums sums_;
};

}  // namespace monoscan::segment

#pragma once
// Pictures for reports: histograms (PixelLaser Fig. 5) and image overlays (a boundary drawn
// over its frame, tinted patches, a legend). Every function returns a new 8-bit BGR image and
// leaves its inputs alone; write it with io::write_image_atomic.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/range_scan.hpp"

namespace monoscan::io {

struct HistogramStyle {
    int bins = 40;
    double lo = 0.0;  ///< left edge of the first bin; values below go to the first bin
    double hi = 1.0;  ///< right edge of the last bin; values above go to the last bin
    std::string title;
    std::string xlabel;
    std::string ylabel = "count";
    std::vector<std::string> notes;  ///< extra lines printed in the top right corner
    int width_px = 720;
    int height_px = 440;
};

/// A bar chart of `values` (non-finite values are skipped) with labelled axes and ticks. Values
/// outside [lo, hi] are counted in the edge bins and the number of such values is noted.
/// Throws std::invalid_argument when bins < 1 or hi <= lo.
cv::Mat draw_histogram(std::span<const float> values, const HistogramStyle& style);

/// Bin counts as draw_histogram counts them (clamped into the edge bins).
std::vector<int> histogram_counts(std::span<const float> values, int bins, double lo, double hi);

/// A copy of `image` (grey or BGR, 8-bit) as BGR.
cv::Mat to_bgr(const cv::Mat& image);

/// Draws a polyline through (columns[i], rows[i]); NaN rows break the line, and a point between
/// two breaks is drawn as a dot. In place.
void draw_polyline(cv::Mat& bgr, std::span<const int> columns, std::span<const float> rows,
                   const cv::Scalar& color, int thickness = 2);

/// Blends `color` into the rectangle (clipped to the image) with weight alpha. In place.
void tint_rect(cv::Mat& bgr, const cv::Rect& rect, const cv::Scalar& color, double alpha = 0.4);

/// A legend box in the top left: one coloured swatch and label per entry. In place.
void draw_legend(cv::Mat& bgr, const std::vector<std::pair<cv::Scalar, std::string>>& entries);

/// Draws the true boundary (green) and the found boundary (red) over `image`, with a legend:
/// the picture `monoscan eval` writes per frame. Found beams more than 3 px apart (a 32-column
/// scan) are dots on a thin line, since the line between two beams is only a guess; denser
/// ones (every column) a plain line.
cv::Mat overlay_boundary(const cv::Mat& image, std::span<const int> true_columns,
                         std::span<const float> true_rows, std::span<const int> found_columns,
                         std::span<const float> found_rows);

/// Where draw_scan puts the robot and how many pixels a metre is (for tests and annotations).
struct ScanPlotFrame {
    cv::Point2d robot;  ///< pixel of the robot's origin (bottom centre)
    double pixels_per_m = 0.0;
    /// Pixel of a point (x forward, y left, metres): forward is up, left is left.
    cv::Point2d to_pixel(double x_m, double y_m) const {
        return {robot.x - y_m * pixels_per_m, robot.y - x_m * pixels_per_m};
    }
};
/// The frame of a size x size scan plot that shows ranges up to range_max.
ScanPlotFrame scan_plot_frame(int size_px, double range_max_m);

/// The scan's hits in runs of neighbouring beams that see one surface (beam indices, in order):
/// a non-hit beam or a jump in range of more than 0.1 m + 5 % of the nearer range starts a new
/// run, so a leg and the wall behind it stay apart, as a laser scan plot shows them.
std::vector<std::vector<std::size_t>> surface_runs(const RangeScan& scan);

/// A top-down plot of a scan (the robot at the bottom centre, forward up, ROS bearings counter-
/// clockwise from forward): range rings every metre, the field of view, free beams (+inf) as
/// light green rays to range_max, hits as red points joined where neighbours hit, NaN beams
/// left out. size_px x size_px, BGR. Throws std::invalid_argument when size_px < 64 or the
/// scan's range_max is not positive and finite.
cv::Mat draw_scan(const RangeScan& scan, int size_px);

/// What `monoscan scan --pictures` writes per frame: the image with the found boundary (red,
/// drawn as overlay_boundary draws it), and beside it the scan from above (draw_scan, as high
/// as the image) with "frame <frame>, stamp <scan.stamp> s" in its top left corner (the stamp
/// alone when frame < 0).
cv::Mat scan_picture(const cv::Mat& image, std::span<const int> columns,
                     std::span<const float> rows, const RangeScan& scan, int frame = -1);

}  // namespace monoscan::io

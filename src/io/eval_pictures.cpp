#include "io/eval_pictures.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

#include "io/atomic_file.hpp"
#include "io/plots.hpp"

namespace monoscan::io {
namespace fs = std::filesystem;

namespace {

std::string fixed(double v, int digits) {
    if (!std::isfinite(v)) return "n/a";
    std::ostringstream s;
    s << std::fixed << std::setprecision(digits) << v;
    return s.str();
}

double symmetric_limit(const std::vector<float>& errors, double floor_limit) {
    std::vector<float> a;
    for (const float e : errors)
        if (std::isfinite(e)) a.push_back(std::abs(e));
    if (a.empty()) return floor_limit;
    std::sort(a.begin(), a.end());
    const double p98 =
        a[std::min(a.size() - 1, static_cast<std::size_t>(0.98 * static_cast<double>(a.size())))];
    return std::max(floor_limit, p98);
}

}  // namespace

ErrorHistogramStyles error_histogram_styles(const pipeline::EvaluationResult& r) {
    HistogramStyle px;
    px.bins = 41;
    px.lo = -symmetric_limit(r.boundary_errors_px, 10.0);
    px.hi = -px.lo;
    px.title = "Boundary error per ray (PixelLaser Fig. 5, left)";
    px.xlabel = "found - true boundary row (pixels)";
    px.ylabel = "rays";
    px.notes = {"rays: " + std::to_string(r.boundary_px.count),
                "mean |e|: " + fixed(r.boundary_px.mean, 2) + " px",
                "median |e|: " + fixed(r.boundary_px.median, 2) + " px"};
    HistogramStyle m = px;
    m.lo = -symmetric_limit(r.range_errors_m, 0.25);
    m.hi = -m.lo;
    m.title = "Range error per beam (PixelLaser Fig. 5, right)";
    m.xlabel = "found - true range (metres)";
    m.ylabel = "beams";
    m.notes = {"beams: " + std::to_string(r.range_m.count),
               "mean |e|: " + fixed(100 * r.range_m.mean, 1) + " cm",
               "median |e|: " + fixed(100 * r.range_m.median, 1) + " cm"};
    return {px, m};
}

void write_error_histograms(const pipeline::EvaluationResult& r, const fs::path& dir) {
    const ErrorHistogramStyles styles = error_histogram_styles(r);
    write_image_atomic(dir / "histogram_boundary_px.png",
                       draw_histogram(r.boundary_errors_px, styles.boundary_px));
    write_image_atomic(dir / "histogram_range_m.png",
                       draw_histogram(r.range_errors_m, styles.range_m));
}

cv::Mat eval_overlay(const cv::Mat& image, std::span<const float> true_rows,
                     std::span<const int> columns, std::span<const float> found_rows,
                     const std::vector<cv::Rect>& wrong) {
    std::vector<int> all_columns(true_rows.size());
    for (std::size_t c = 0; c < all_columns.size(); ++c) all_columns[c] = static_cast<int>(c);
    cv::Mat tinted = image.clone();
    for (const auto& rect : wrong) tint_rect(tinted, rect, cv::Scalar(255, 0, 255), 0.45);
    cv::Mat overlay = overlay_boundary(tinted, all_columns, true_rows, columns, found_rows);
    if (!wrong.empty())
        draw_legend(overlay, {{cv::Scalar(0, 200, 0), "true boundary"},
                              {cv::Scalar(0, 0, 255), "found boundary"},
                              {cv::Scalar(255, 0, 255), "misclassified patch"}});
    return overlay;
}

}  // namespace monoscan::io

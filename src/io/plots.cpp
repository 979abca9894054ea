#include "io/plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace monoscan::io {
namespace {
const cv::Scalar kBlack(0, 0, 0);
const cv::Scalar kGrey(120, 120, 120);
const cv::Scalar kLight(225, 225, 225);
const cv::Scalar kBar(180, 110, 40);
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

std::string format_tick(double v) {
    char buf[32];
    const double a = std::abs(v);
    if (a != 0.0 && (a >= 1e4 || a < 1e-2))
        std::snprintf(buf, sizeof buf, "%.1e", v);
    else if (a >= 100 || v == std::round(v))
        std::snprintf(buf, sizeof buf, "%.0f", v);
    else if (a >= 1)
        std::snprintf(buf, sizeof buf, "%.1f", v);
    else
        std::snprintf(buf, sizeof buf, "%.2f", v);
    return buf;
}

// A "nice" tick step (1, 2 or 5 x 10^k) giving about `target` ticks over `span`.
double nice_step(double span, int target) {
    const double raw = span / std::max(1, target);
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    for (const double f : {1.0, 2.0, 5.0, 10.0})
        if (raw <= f * mag) return f * mag;
    return 10.0 * mag;
}

void text(cv::Mat& img, const std::string& s, cv::Point at, double scale, const cv::Scalar& color,
          int thickness = 1) {
    cv::putText(img, s, at, kFont, scale, color, thickness, cv::LINE_AA);
}

int text_width(const std::string& s, double scale, int thickness = 1) {
    int baseline = 0;
    return cv::getTextSize(s, kFont, scale, thickness, &baseline).width;
}
}  // namespace

std::vector<int> histogram_counts(std::span<const float> values, int bins, double lo, double hi) {
    if (bins < 1) throw std::invalid_argument("histogram: bins < 1");
    if (!(hi > lo)) throw std::invalid_argument("histogram: hi <= lo");
    std::vector<int> counts(static_cast<std::size_t>(bins), 0);
    for (const float v : values) {
        if (!std::isfinite(v)) continue;
        const double t = (static_cast<double>(v) - lo) / (hi - lo) * bins;
        const int b = std::clamp(static_cast<int>(std::floor(t)), 0, bins - 1);
        ++counts[static_cast<std::size_t>(b)];
    }
    return counts;
}

cv::Mat draw_histogram(std::span<const float> values, const HistogramStyle& style) {
    const auto counts = histogram_counts(values, style.bins, style.lo, style.hi);
    int outside = 0;
    for (const float v : values)
        if (std::isfinite(v) && (v < style.lo || v > style.hi)) ++outside;
    const int max_count = std::max(1, *std::max_element(counts.begin(), counts.end()));

    cv::Mat img(style.height_px, style.width_px, CV_8UC3, cv::Scalar(255, 255, 255));
    const int left = 92, right = 20, bottom = 60;  // room for 5-digit counts
    // The notes flow in rows between the title and the plot, so that none covers a bar (the
    // tallest bars of an error histogram stand in the middle, and a long tail on either side).
    std::vector<std::string> notes = style.notes;
    if (outside > 0)
        notes.push_back(std::to_string(outside) + " outside the range, counted in the end bins");
    const int note_gap = 24, plot_w = style.width_px - left - right;
    std::vector<cv::Point> note_at;
    int nx = 0, ny = 0;
    for (const auto& n : notes) {
        const int w = text_width(n, 0.45);
        if (nx > 0 && nx + w > plot_w) nx = 0, ++ny;
        note_at.emplace_back(left + nx, 58 + 20 * ny);
        nx += w + note_gap;
    }
    const int top = notes.empty() ? 50 : 58 + 20 * ny + 14;
    const cv::Rect plot(left, top, plot_w, style.height_px - top - bottom);

    // y axis: nice ticks on the counts, with grid lines.
    const double ystep = nice_step(max_count, 5);
    const double ymax = std::ceil(max_count / ystep) * ystep;
    for (double y = 0; y <= ymax + 1e-9; y += ystep) {
        const int py = plot.y + plot.height - static_cast<int>(std::lround(y / ymax * plot.height));
        cv::line(img, {plot.x, py}, {plot.x + plot.width, py}, kLight, 1);
        const std::string label = format_tick(y);
        text(img, label, {plot.x - 8 - text_width(label, 0.45), py + 5}, 0.45, kBlack);
    }
    // Bars.
    const double bin_px = static_cast<double>(plot.width) / style.bins;
    for (int b = 0; b < style.bins; ++b) {
        const int h = static_cast<int>(std::lround(counts[b] / ymax * plot.height));
        if (h == 0) continue;
        const int x0 = plot.x + static_cast<int>(std::lround(b * bin_px));
        const int x1 = plot.x + static_cast<int>(std::lround((b + 1) * bin_px)) - 1;
        cv::rectangle(img, {x0, plot.y + plot.height - h}, {std::max(x0, x1), plot.y + plot.height},
                      kBar, cv::FILLED);
    }
    // x axis: nice ticks on the value range.
    const double xstep = nice_step(style.hi - style.lo, 8);
    for (double x = std::ceil(style.lo / xstep) * xstep; x <= style.hi + 1e-9 * xstep; x += xstep) {
        const int px =
            plot.x +
            static_cast<int>(std::lround((x - style.lo) / (style.hi - style.lo) * plot.width));
        cv::line(img, {px, plot.y + plot.height}, {px, plot.y + plot.height + 5}, kBlack, 1);
        const std::string label = format_tick(std::abs(x) < 1e-12 ? 0.0 : x);
        text(img, label, {px - text_width(label, 0.45) / 2, plot.y + plot.height + 22}, 0.45,
             kBlack);
    }
    cv::rectangle(img, plot, kGrey, 1);

    // Title, axis labels, notes.
    text(img, style.title, {(style.width_px - text_width(style.title, 0.65, 2)) / 2, 30}, 0.65,
         kBlack, 2);
    text(img, style.xlabel,
         {plot.x + (plot.width - text_width(style.xlabel, 0.55)) / 2, style.height_px - 14}, 0.55,
         kBlack);
    cv::Mat ylabel(30, text_width(style.ylabel, 0.55) + 10, CV_8UC3, cv::Scalar(255, 255, 255));
    text(ylabel, style.ylabel, {5, 20}, 0.55, kBlack);
    cv::rotate(ylabel, ylabel, cv::ROTATE_90_COUNTERCLOCKWISE);
    if (ylabel.rows <= plot.height) {
        const int y0 = plot.y + (plot.height - ylabel.rows) / 2;
        ylabel.copyTo(img(cv::Rect(4, y0, ylabel.cols, ylabel.rows)));
    }
    for (std::size_t i = 0; i < notes.size(); ++i) text(img, notes[i], note_at[i], 0.45, kBlack);
    return img;
}

cv::Mat to_bgr(const cv::Mat& image) {
    cv::Mat out;
    if (image.channels() == 1)
        cv::cvtColor(image, out, cv::COLOR_GRAY2BGR);
    else if (image.channels() == 4)
        cv::cvtColor(image, out, cv::COLOR_BGRA2BGR);
    else
        out = image.clone();
    if (out.depth() != CV_8U) out.convertTo(out, CV_8U);
    return out;
}

void draw_polyline(cv::Mat& bgr, std::span<const int> columns, std::span<const float> rows,
                   const cv::Scalar& color, int thickness) {
    const std::size_t n = std::min(columns.size(), rows.size());
    std::vector<cv::Point> run;
    const auto flush = [&] {
        if (run.size() == 1) cv::circle(bgr, run[0], thickness, color, cv::FILLED, cv::LINE_AA);
        if (run.size() > 1) cv::polylines(bgr, run, false, color, thickness, cv::LINE_AA);
        run.clear();
    };
    for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(rows[i])) {
            flush();
            continue;
        }
        run.emplace_back(columns[i], static_cast<int>(std::lround(rows[i])));
    }
    flush();
}

void tint_rect(cv::Mat& bgr, const cv::Rect& rect, const cv::Scalar& color, double alpha) {
    const cv::Rect r = rect & cv::Rect(0, 0, bgr.cols, bgr.rows);
    if (r.empty()) return;
    cv::Mat roi = bgr(r);
    cv::Mat fill(roi.size(), roi.type(), color);
    cv::addWeighted(fill, alpha, roi, 1.0 - alpha, 0.0, roi);
}

void draw_legend(cv::Mat& bgr, const std::vector<std::pair<cv::Scalar, std::string>>& entries) {
    int w = 0;
    for (const auto& e : entries) w = std::max(w, text_width(e.second, 0.5));
    const cv::Rect box(6, 6, w + 42, 22 * static_cast<int>(entries.size()) + 8);
    tint_rect(bgr, box, cv::Scalar(255, 255, 255), 0.75);
    int y = box.y + 18;
    for (const auto& [color, label] : entries) {
        cv::line(bgr, {box.x + 6, y - 5}, {box.x + 28, y - 5}, color, 3, cv::LINE_AA);
        text(bgr, label, {box.x + 34, y}, 0.5, kBlack);
        y += 22;
    }
}

namespace {

constexpr double kSparseBeamSpacingPx = 3.0;  // found beams farther apart are drawn as dots

// A found boundary: sparse beams (32 columns: one every 20 px) as dots on a thin line, since
// between two beams the line is only a guess and a leg narrower than their spacing stands
// there unseen; every column (or nearly) as a plain line.
void draw_found_boundary(cv::Mat& bgr, std::span<const int> columns, std::span<const float> rows,
                         const cv::Scalar& color) {
    const bool sparse =
        columns.size() > 1 && std::abs(static_cast<double>(columns.back() - columns.front())) /
                                      static_cast<double>(columns.size() - 1) >
                                  kSparseBeamSpacingPx;
    draw_polyline(bgr, columns, rows, color, sparse ? 1 : 2);
    if (!sparse) return;
    for (std::size_t i = 0; i < std::min(columns.size(), rows.size()); ++i)
        if (std::isfinite(rows[i]))
            cv::circle(bgr, {columns[i], static_cast<int>(std::lround(rows[i]))}, 3, color,
                       cv::FILLED, cv::LINE_AA);
}

}  // namespace

cv::Mat overlay_boundary(const cv::Mat& image, std::span<const int> true_columns,
                         std::span<const float> true_rows, std::span<const int> found_columns,
                         std::span<const float> found_rows) {
    cv::Mat out = to_bgr(image);
    const cv::Scalar green(0, 200, 0), red(0, 0, 255);
    draw_polyline(out, true_columns, true_rows, green, 2);
    draw_found_boundary(out, found_columns, found_rows, red);
    draw_legend(out, {{green, "true boundary"}, {red, "found boundary"}});
    return out;
}

ScanPlotFrame scan_plot_frame(int size_px, double range_max_m) {
    const double margin = 0.06 * size_px;
    ScanPlotFrame f;
    f.robot = {0.5 * size_px, size_px - margin};
    f.pixels_per_m = (size_px - 2 * margin) / range_max_m;
    return f;
}

std::vector<std::vector<std::size_t>> surface_runs(const RangeScan& scan) {
    std::vector<std::vector<std::size_t>> runs;
    bool open = false;
    for (std::size_t i = 0; i < scan.size(); ++i) {
        if (!scan.is_hit(i)) {
            open = false;
            continue;
        }
        if (!open || std::abs(scan.ranges[i] - scan.ranges[i - 1]) >
                         0.1 + 0.05 * std::min(scan.ranges[i], scan.ranges[i - 1]))
            runs.emplace_back();
        runs.back().push_back(i);
        open = true;
    }
    return runs;
}

cv::Mat draw_scan(const RangeScan& scan, int size_px) {
    if (size_px < 64) throw std::invalid_argument("draw_scan: size below 64 pixels");
    if (!(scan.range_max > 0) || !std::isfinite(scan.range_max))
        throw std::invalid_argument("draw_scan: range_max must be positive and finite");
    cv::Mat img(size_px, size_px, CV_8UC3, cv::Scalar(255, 255, 255));
    const ScanPlotFrame f = scan_plot_frame(size_px, scan.range_max);
    const auto px = [&](double r, double a) {
        const cv::Point2d p = f.to_pixel(r * std::cos(a), r * std::sin(a));
        return cv::Point(static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)));
    };
    const cv::Point robot(static_cast<int>(std::lround(f.robot.x)),
                          static_cast<int>(std::lround(f.robot.y)));
    // Range rings every metre (every 5 m past 10 m), labelled along the forward axis.
    const double step = scan.range_max > 10 ? 5.0 : 1.0;
    for (double r = step; r <= scan.range_max + 1e-9; r += step) {
        const int radius = static_cast<int>(std::lround(r * f.pixels_per_m));
        cv::circle(img, robot, radius, cv::Scalar(225, 225, 225), 1, cv::LINE_AA);
        char label[16];
        std::snprintf(label, sizeof label, "%g m", r);
        text(img, label, {robot.x + 4, robot.y - radius - 3}, 0.4, kGrey);
    }
    if (scan.size() > 0) {
        // The field of view's edges, then free beams, then hits on top.
        for (const double a : {scan.angle(0), scan.angle_max()})
            cv::line(img, robot, px(scan.range_max, a), cv::Scalar(200, 200, 200), 1, cv::LINE_AA);
        for (std::size_t i = 0; i < scan.size(); ++i)
            if (scan.is_free(i))
                cv::line(img, robot, px(scan.range_max, scan.angle(i)), cv::Scalar(170, 230, 170),
                         1, cv::LINE_AA);
        const cv::Scalar red(0, 0, 255);
        for (const auto& beams : surface_runs(scan)) {
            std::vector<cv::Point> run;
            for (const std::size_t i : beams) run.push_back(px(scan.ranges[i], scan.angle(i)));
            if (run.size() > 1) cv::polylines(img, run, false, red, 1, cv::LINE_AA);
            for (const auto& p : run) cv::circle(img, p, 2, red, cv::FILLED, cv::LINE_AA);
        }
    }
    cv::circle(img, robot, 4, kBlack, cv::FILLED, cv::LINE_AA);
    draw_legend(img, {{cv::Scalar(0, 0, 255), "obstacle"}, {cv::Scalar(170, 230, 170), "free"}});
    return img;
}

cv::Mat scan_picture(const cv::Mat& image, std::span<const int> columns,
                     std::span<const float> rows, const RangeScan& scan, int frame) {
    cv::Mat left = to_bgr(image);
    draw_found_boundary(left, columns, rows, cv::Scalar(0, 0, 255));
    draw_legend(left, {{cv::Scalar(0, 0, 255), "found boundary"}});
    if (left.rows < 64)  // a thumbnail: white below it, as high as the smallest plot
        cv::copyMakeBorder(left, left, 0, 64 - left.rows, 0, 0, cv::BORDER_CONSTANT,
                           cv::Scalar(255, 255, 255));
    cv::Mat right = draw_scan(scan, left.rows);
    // The frame and stamp in the plot's top left corner, which lies beyond range_max from the
    // robot at the bottom centre and so holds nothing of the scan.
    char caption[64];
    if (frame >= 0)
        std::snprintf(caption, sizeof caption, "frame %d, stamp %.3f s", frame, scan.stamp);
    else
        std::snprintf(caption, sizeof caption, "stamp %.3f s", scan.stamp);
    text(right, caption, {6, 16}, 0.42, kBlack);
    cv::Mat out;
    cv::hconcat(left, right, out);
    return out;
}

}  // namespace monoscan::io

#include "camera_info_jobs.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "camera/ipm.hpp"
#include "commands.hpp"
#include "core/camera_model.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/camera_yaml.hpp"

namespace monoscan::cli {
namespace {

std::string fmt(const char* format, double value) {
    char buf[64];
    std::snprintf(buf, sizeof buf, format, value);
    return buf;
}

// Range (left axis) and range sigma (same axis) against image row, with the cutoff marked.
cv::Mat draw_plot(const std::vector<camera::RowRange>& table, const CameraModel& cam,
                  std::optional<double> horizon, std::optional<double> cutoff,
                  const CameraInfoOptions& o) {
    const int W = 900, H = 560, left = 80, right = 30, top = 60, bottom = 70;
    cv::Mat img(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
    const double row_lo = std::max(0.0, horizon ? std::floor(*horizon) : 0.0);
    const double row_hi = cam.height - 1;
    double y_max = 0;
    for (const auto& r : table)
        if (r.range_m <= o.max_range_m) y_max = std::max(y_max, r.range_m);
    y_max = std::max(0.5, std::ceil(y_max));
    auto X = [&](double row) {
        return left + (row - row_lo) / std::max(1.0, row_hi - row_lo) * (W - left - right);
    };
    auto Y = [&](double range) { return H - bottom - range / y_max * (H - top - bottom); };
    const cv::Scalar black(0, 0, 0), grey(200, 200, 200), blue(200, 80, 0), red(30, 30, 220),
        green(40, 160, 40);
    const auto font = cv::FONT_HERSHEY_SIMPLEX;
    // Grid and ticks.
    for (int k = 0; k <= 10; ++k) {
        const double range = y_max * k / 10.0;
        const int y = static_cast<int>(Y(range));
        cv::line(img, {left, y}, {W - right, y}, grey, 1);
        cv::putText(img, fmt("%.1f", range), {left - 50, y + 5}, font, 0.45, black, 1, cv::LINE_AA);
        const double row = row_lo + (row_hi - row_lo) * k / 10.0;
        const int x = static_cast<int>(X(row));
        cv::line(img, {x, top}, {x, H - bottom}, grey, 1);
        cv::putText(img, fmt("%.0f", row), {x - 15, H - bottom + 20}, font, 0.45, black, 1,
                    cv::LINE_AA);
    }
    cv::rectangle(img, {left, top}, {W - right, H - bottom}, black, 1);
    // Curves (clipped to the axes).
    auto curve = [&](auto value, const cv::Scalar& colour) {
        std::vector<cv::Point> pts;
        for (const auto& r : table) {
            const double v = value(r);
            if (!std::isfinite(v) || v > y_max) continue;
            pts.emplace_back(static_cast<int>(X(r.row)), static_cast<int>(Y(v)));
        }
        if (pts.size() >= 2) cv::polylines(img, pts, false, colour, 2, cv::LINE_AA);
    };
    curve([](const camera::RowRange& r) { return r.range_m; }, blue);
    curve([](const camera::RowRange& r) { return r.sigma_m; }, red);
    if (cutoff && *cutoff <= y_max) {
        const int y = static_cast<int>(Y(*cutoff));
        cv::line(img, {left, y}, {W - right, y}, green, 1, cv::LINE_AA);
        cv::putText(
            img,
            "cutoff " + fmt("%.2f m", *cutoff) + " (1 px > " + fmt("%.3f m", o.cell_m) + " cell)",
            {left + 10, y - 6}, font, 0.5, green, 1, cv::LINE_AA);
    }
    // Labels, title, legend.
    cv::putText(img, "image row (pixels)", {W / 2 - 80, H - 25}, font, 0.55, black, 1, cv::LINE_AA);
    cv::Mat ylabel(30, 260, CV_8UC3, cv::Scalar(255, 255, 255));
    cv::putText(ylabel, "range / sigma (metres)", {5, 20}, font, 0.55, black, 1, cv::LINE_AA);
    cv::rotate(ylabel, ylabel, cv::ROTATE_90_COUNTERCLOCKWISE);
    ylabel.copyTo(img(cv::Rect(2, top + (H - top - bottom - 260) / 2, 30, 260)));
    const std::string title = "range vs image row: height " + fmt("%.3f m", cam.mounting.height_m) +
                              ", pitch " +
                              fmt("%.2f deg", cam.mounting.pitch_rad * 180 / std::numbers::pi) +
                              ", column " + fmt("%.1f", std::isnan(o.column) ? cam.cx : o.column);
    cv::putText(img, title, {left, 25}, font, 0.55, black, 1, cv::LINE_AA);
    cv::line(img, {W - 260, 42}, {W - 230, 42}, blue, 2);
    cv::putText(img, "range", {W - 225, 47}, font, 0.45, black, 1, cv::LINE_AA);
    cv::line(img, {W - 165, 42}, {W - 135, 42}, red, 2);
    cv::putText(img, "sigma for " + fmt("%.1f px", o.sigma_px), {W - 130, 47}, font, 0.45, black, 1,
                cv::LINE_AA);
    return img;
}

}  // namespace

void run_camera_info(const CameraInfoOptions& o) {
    if (!(o.cell_m > 0)) throw UsageError("--cell must be > 0");
    if (!(o.sigma_px >= 0)) throw UsageError("--sigma-px must be >= 0");
    if (o.step < 1) throw UsageError("--step must be >= 1");
    const CameraModel cam = io::read_camera_yaml(o.camera);
    const double column = std::isnan(o.column) ? cam.cx : o.column;
    const auto horizon = camera::horizon_row(cam, column);
    const auto table = camera::range_table(cam, column, o.sigma_px, 1);
    std::printf("camera %dx%d  fx %.2f fy %.2f cx %.2f cy %.2f\n", cam.width, cam.height, cam.fx,
                cam.fy, cam.cx, cam.cy);
    std::printf("mounting: height %.4f m, pitch %.3f deg, roll %.3f deg\n", cam.mounting.height_m,
                cam.mounting.pitch_rad * 180 / std::numbers::pi,
                cam.mounting.roll_rad * 180 / std::numbers::pi);
    if (horizon) std::printf("horizon in column %.1f: row %.2f\n", column, *horizon);
    if (table.empty())
        throw Error(o.camera.string(), 0,
                    "the camera sees no floor in column " + fmt("%.1f", column) +
                        " (it looks at or above the horizon): check mount_pitch_deg");
    std::printf("%6s %10s %12s %12s\n", "row", "range_m", "sigma_m", "footprint_m");
    for (std::size_t i = 0; i < table.size(); ++i) {
        const auto& r = table[i];
        if (i % static_cast<std::size_t>(o.step) != 0 && i + 1 != table.size()) continue;
        std::printf("%6d %10.3f %12.4f %12.4f\n", r.row, r.range_m, r.sigma_m, r.footprint_m);
    }
    const auto cutoff = camera::cutoff_range(cam, column, o.cell_m);
    if (cutoff)
        std::printf("one pixel spans more than a %.3f m cell beyond %.3f m\n", o.cell_m, *cutoff);
    else
        std::printf("even the bottom row's pixel spans more than a %.3f m cell\n", o.cell_m);
    if (o.plot.empty()) return;
    io::write_image_atomic(o.plot, draw_plot(table, cam, horizon, cutoff, o));
    std::printf("wrote %s\n", o.plot.string().c_str());
}

}  // namespace monoscan::cli

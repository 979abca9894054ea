#include "io/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace monoscan::io {
namespace {

// A "nice" tick step (1, 2 or 5 x 10^k) giving about `target` ticks over `span`.
double svg_nice_step(double span, int target) {
    const double raw = span / std::max(1, target);
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    for (const double f : {1.0, 2.0, 5.0, 10.0})
        if (raw <= f * mag) return f * mag;
    return 10.0 * mag;
}

std::string svg_tick_label(double v) {
    char buf[32];
    const double a = std::abs(v);
    if (a < 1e-12)
        return "0";
    else if (a >= 100 || std::abs(v - std::round(v)) < 1e-9)
        std::snprintf(buf, sizeof buf, "%.0f", v);
    else if (a >= 1)
        std::snprintf(buf, sizeof buf, "%.1f", v);
    else
        std::snprintf(buf, sizeof buf, "%.2f", v);
    return buf;
}

std::string svg_open(double width, double height, std::string_view css_class) {
    return "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"" + std::string(css_class) +
           "\" viewBox=\"0 0 " + svg_number(width) + " " + svg_number(height) + "\" width=\"" +
           svg_number(width) + "\" height=\"" + svg_number(height) + "\">";
}

std::string svg_text(double x, double y, std::string_view s, std::string_view extra = "") {
    return "<text x=\"" + svg_number(x) + "\" y=\"" + svg_number(y) + "\"" +
           (extra.empty() ? "" : " " + std::string(extra)) + ">" + xml_escape(s) + "</text>";
}

std::string svg_line(double x1, double y1, double x2, double y2, std::string_view stroke,
                     double width = 1.0) {
    return "<line x1=\"" + svg_number(x1) + "\" y1=\"" + svg_number(y1) + "\" x2=\"" +
           svg_number(x2) + "\" y2=\"" + svg_number(y2) + "\" stroke=\"" + std::string(stroke) +
           "\" stroke-width=\"" + svg_number(width) + "\"/>";
}

// Polylines through (columns[i], rows[i]); a NaN row breaks the line, and a lone point between
// two breaks becomes a dot (as io::draw_polyline draws it).
std::string svg_boundary_path(std::span<const int> columns, std::span<const float> rows,
                              std::string_view color, double width, bool beam_dots) {
    std::ostringstream s;
    std::string run;
    int run_points = 0;
    double last_x = 0, last_y = 0;
    const auto flush = [&] {
        if (run_points > 1)
            s << "<polyline fill=\"none\" stroke=\"" << color << "\" stroke-width=\""
              << svg_number(width) << "\" points=\"" << run << "\"/>";
        else if (run_points == 1)
            s << "<circle cx=\"" << svg_number(last_x) << "\" cy=\"" << svg_number(last_y)
              << "\" r=\"" << svg_number(width) << "\" fill=\"" << color << "\"/>";
        run.clear();
        run_points = 0;
    };
    const std::size_t n = std::min(columns.size(), rows.size());
    for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(rows[i])) {
            flush();
            continue;
        }
        last_x = columns[i] + 0.5;
        last_y = rows[i] + 0.5;
        run += (run.empty() ? "" : " ") + svg_number(last_x, 1) + "," + svg_number(last_y, 1);
        ++run_points;
        if (beam_dots)
            s << "<circle cx=\"" << svg_number(last_x) << "\" cy=\"" << svg_number(last_y)
              << "\" r=\"3\" fill=\"" << color << "\"/>";
    }
    flush();
    return s.str();
}

}  // namespace

std::string xml_escape(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        switch (c) {
            case '&':
                out += "&amp;";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '"':
                out += "&quot;";
                break;
            case '\'':
                out += "&#39;";
                break;
            default:
                out += c;
        }
    }
    return out;
}

std::string svg_number(double value, int digits) {
    if (!std::isfinite(value)) return "0";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", std::clamp(digits, 0, 9), value);
    std::string s = buf;
    if (s.find('.') != std::string::npos) {
        while (s.back() == '0') s.pop_back();
        if (s.back() == '.') s.pop_back();
    }
    if (s == "-0") s = "0";
    return s;
}

std::string svg_histogram(std::span<const float> values, const HistogramStyle& style) {
    const auto counts = histogram_counts(values, style.bins, style.lo, style.hi);
    int outside = 0;
    for (const float v : values)
        if (std::isfinite(v) && (v < style.lo || v > style.hi)) ++outside;
    const int max_count = std::max(1, *std::max_element(counts.begin(), counts.end()));

    // The notes get a column of their own right of the plot area: a caption inside the plot
    // would cover the tallest bars, which sit in the middle of an error histogram.
    const double width = style.width_px, height = style.height_px;
    const double left = 64, notes_w = 170, top = 40, bottom = 48;
    const double pw = width - left - notes_w - 12, ph = height - top - bottom;
    std::ostringstream s;
    s << svg_open(width, height, "histogram");
    s << "<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/>";
    s << svg_text(left, 22, style.title, "font-size=\"15\" font-weight=\"bold\"");
    const double ystep = svg_nice_step(max_count, 5);
    const double ymax = std::ceil(max_count / ystep) * ystep;
    for (double y = 0; y <= ymax + 1e-9; y += ystep) {
        const double py = top + ph - y / ymax * ph;
        s << svg_line(left, py, left + pw, py, "#e4e4e4");
        s << svg_text(left - 6, py + 4, svg_tick_label(y), "font-size=\"11\" text-anchor=\"end\"");
    }
    const double bw = pw / style.bins;
    for (std::size_t b = 0; b < counts.size(); ++b) {
        const double h = counts[b] / ymax * ph;
        s << "<rect class=\"bar\" x=\"" << svg_number(left + static_cast<double>(b) * bw + 0.5)
          << "\" y=\"" << svg_number(top + ph - h) << "\" width=\""
          << svg_number(std::max(0.5, bw - 1.0)) << "\" height=\"" << svg_number(h)
          << "\" fill=\"#2f6eb4\"><title>" << counts[b] << "</title></rect>";
    }
    const double xstep = svg_nice_step(style.hi - style.lo, 8);
    for (double x = std::ceil(style.lo / xstep) * xstep; x <= style.hi + 1e-9; x += xstep) {
        const double px = left + (x - style.lo) / (style.hi - style.lo) * pw;
        s << svg_line(px, top + ph, px, top + ph + 5, "#333");
        s << svg_text(px, top + ph + 18, svg_tick_label(x),
                      "font-size=\"11\" text-anchor=\"middle\"");
    }
    s << svg_line(left, top + ph, left + pw, top + ph, "#333")
      << svg_line(left, top, left, top + ph, "#333");
    s << svg_text(left + pw / 2, height - 8, style.xlabel,
                  "font-size=\"12\" text-anchor=\"middle\"");
    s << svg_text(14, top + ph / 2, style.ylabel,
                  "font-size=\"12\" text-anchor=\"middle\" transform=\"rotate(-90 14 " +
                      svg_number(top + ph / 2) + ")\"");
    std::vector<std::string> notes = style.notes;
    if (outside > 0) notes.push_back(std::to_string(outside) + " outside, in the edge bins");
    double ny = top + 12;
    for (const auto& n : notes) {
        s << svg_text(left + pw + 14, ny, n, "font-size=\"12\"");
        ny += 18;
    }
    s << "</svg>";
    return s.str();
}

std::string svg_share_bars(const std::vector<std::pair<std::string, double>>& rows, int width_px) {
    const double label_w = 190, value_w = 60, row_h = 22;
    const double width = width_px, height = row_h * static_cast<double>(rows.size()) + 8;
    const double bar_w = width - label_w - value_w;
    std::ostringstream s;
    s << svg_open(width, height, "bars");
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const double y = 4 + row_h * static_cast<double>(i);
        const double v = rows[i].second;
        s << svg_text(label_w - 8, y + 15, rows[i].first, "font-size=\"12\" text-anchor=\"end\"");
        if (std::isfinite(v)) {
            const double w = std::clamp(v, 0.0, 1.0) * bar_w;
            s << "<rect x=\"" << svg_number(label_w) << "\" y=\"" << svg_number(y + 3)
              << "\" width=\"" << svg_number(w) << "\" height=\"" << svg_number(row_h - 6)
              << "\" fill=\"#c0504d\"/>";
            s << svg_text(label_w + w + 6, y + 15, svg_number(100 * v, 1) + " %",
                          "font-size=\"12\"");
        } else {
            s << svg_text(label_w + 6, y + 15, "-", "font-size=\"12\"");
        }
    }
    s << "</svg>";
    return s.str();
}

std::string svg_boundary_overlay(std::string_view image_href, int width, int height,
                                 std::span<const int> true_columns,
                                 std::span<const float> true_rows,
                                 std::span<const int> found_columns,
                                 std::span<const float> found_rows) {
    std::ostringstream s;
    s << svg_open(width, height, "overlay");
    s << "<image href=\"" << xml_escape(image_href) << "\" x=\"0\" y=\"0\" width=\"" << width
      << "\" height=\"" << height << "\"/>";
    s << svg_boundary_path(true_columns, true_rows, "#00c800", 2.0, false);
    // Beams more than 3 px apart (a 32-column scan): dots on a thin svg_line, since the svg_line
    // between two beams is only a guess (overlay_boundary's rule).
    bool sparse = false;
    for (std::size_t i = 1; i < found_columns.size(); ++i)
        sparse = sparse || std::abs(found_columns[i] - found_columns[i - 1]) > 3;
    s << svg_boundary_path(found_columns, found_rows, "#ff2020", sparse ? 1.0 : 2.0, sparse);
    s << "<g font-size=\"13\"><rect x=\"6\" y=\"6\" width=\"132\" height=\"46\" fill=\"#fff\" "
         "fill-opacity=\"0.8\"/>"
      << svg_line(12, 21, 32, 21, "#00c800", 3) << svg_text(38, 25, "true boundary")
      << svg_line(12, 41, 32, 41, "#ff2020", 3) << svg_text(38, 45, "found boundary") << "</g>";
    s << "</svg>";
    return s.str();
}

std::string svg_scan(const RangeScan& scan, int size_px) {
    if (size_px < 64) throw std::invalid_argument("svg_scan: size below 64 pixels");
    if (!(scan.range_max > 0) || !std::isfinite(scan.range_max))
        throw std::invalid_argument("svg_scan: range_max must be positive and finite");
    const ScanPlotFrame f = scan_plot_frame(size_px, scan.range_max);
    const auto at = [&](double r, double a) {
        return f.to_pixel(r * std::cos(a), r * std::sin(a));
    };
    std::ostringstream s;
    s << svg_open(size_px, size_px, "scan");
    s << "<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/>";
    const double step = scan.range_max > 10 ? 5.0 : 1.0;
    for (double r = step; r <= scan.range_max + 1e-9; r += step) {
        s << "<circle cx=\"" << svg_number(f.robot.x) << "\" cy=\"" << svg_number(f.robot.y)
          << "\" r=\"" << svg_number(r * f.pixels_per_m) << "\" fill=\"none\" stroke=\"#e1e1e1\"/>";
        s << svg_text(f.robot.x + 4, f.robot.y - r * f.pixels_per_m - 3, svg_number(r) + " m",
                      "font-size=\"11\" fill=\"#777\"");
    }
    if (scan.size() > 0) {
        for (const double a : {scan.angle(0), scan.angle_max()}) {
            const auto p = at(scan.range_max, a);
            s << svg_line(f.robot.x, f.robot.y, p.x, p.y, "#c8c8c8");
        }
        for (std::size_t i = 0; i < scan.size(); ++i)
            if (scan.is_free(i)) {
                const auto p = at(scan.range_max, scan.angle(i));
                s << svg_line(f.robot.x, f.robot.y, p.x, p.y, "#aae6aa");
            }
        for (const auto& beams : surface_runs(scan)) {
            std::string run;
            for (const std::size_t i : beams) {
                const auto p = at(scan.ranges[i], scan.angle(i));
                run += (run.empty() ? "" : " ") + svg_number(p.x, 1) + "," + svg_number(p.y, 1);
                s << "<circle class=\"hit\" cx=\"" << svg_number(p.x, 1) << "\" cy=\""
                  << svg_number(p.y, 1) << "\" r=\"2\" fill=\"#ff0000\"/>";
            }
            if (beams.size() > 1)
                s << "<polyline fill=\"none\" stroke=\"#ff0000\" points=\"" << run << "\"/>";
        }
    }
    s << "<polygon points=\"" << svg_number(f.robot.x) << "," << svg_number(f.robot.y - 9) << " "
      << svg_number(f.robot.x - 6) << "," << svg_number(f.robot.y + 5) << " "
      << svg_number(f.robot.x + 6) << "," << svg_number(f.robot.y + 5) << "\" fill=\"#333\"/>";
    s << "</svg>";
    return s.str();
}

std::string svg_trajectories(const std::vector<SvgTrack>& tracks,
                             const std::optional<SvgMapImage>& map, int width_px, double margin_m) {
    double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
    for (const auto& t : tracks)
        for (const auto& p : t.poses) {
            x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
            y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
        }
    if (!(x1 >= x0)) throw std::invalid_argument("svg_trajectories: no pose to draw");
    // Cropped to the tracks plus a margin, not to the map: a map of a whole log is mostly
    // unknown around the part the robot saw.
    x0 -= margin_m, y0 -= margin_m, x1 += margin_m, y1 += margin_m;
    const double span = std::max(x1 - x0, y1 - y0);
    const double scale = (width_px - 20) / span;  // pixels per metre
    const double legend_h = 22.0 * static_cast<double>(tracks.size()) + 40;
    const double plot_w = (x1 - x0) * scale, plot_h = (y1 - y0) * scale;
    const double width = std::max<double>(plot_w + 20, 300), height = plot_h + 20 + legend_h;
    const auto px = [&](double x) { return 10 + (x - x0) * scale; };
    const auto py = [&](double y) { return 10 + (y1 - y) * scale; };
    std::ostringstream s;
    s << svg_open(width, height, "trajectory");
    s << "<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/>";
    if (map)
        s << "<image href=\"" << xml_escape(map->href) << "\" x=\"" << svg_number(px(map->x0_m))
          << "\" y=\"" << svg_number(py(map->y0_m + map->height_m)) << "\" width=\""
          << svg_number(map->width_m * scale) << "\" height=\"" << svg_number(map->height_m * scale)
          << "\" preserveAspectRatio=\"none\" style=\"image-rendering:pixelated\"/>";
    s << "<rect x=\"10\" y=\"10\" width=\"" << svg_number(plot_w) << "\" height=\""
      << svg_number(plot_h) << "\" fill=\"none\" stroke=\"#999\"/>";
    for (const auto& t : tracks) {
        if (t.poses.empty()) continue;
        s << "<polyline class=\"track\" fill=\"none\" stroke=\"" << xml_escape(t.color)
          << "\" stroke-width=\"2\" points=\"";
        for (std::size_t i = 0; i < t.poses.size(); ++i)
            s << (i ? " " : "") << svg_number(px(t.poses[i].x), 1) << ","
              << svg_number(py(t.poses[i].y), 1);
        s << "\"/>";
        const Pose2& a = t.poses.front();
        const Pose2& b = t.poses.back();
        s << "<circle cx=\"" << svg_number(px(a.x)) << "\" cy=\"" << svg_number(py(a.y))
          << "\" r=\"6\" fill=\"none\" stroke=\"" << xml_escape(t.color)
          << "\" stroke-width=\"2\"/>";
        s << "<rect x=\"" << svg_number(px(b.x) - 5) << "\" y=\"" << svg_number(py(b.y) - 5)
          << "\" width=\"10\" height=\"10\" fill=\"" << xml_escape(t.color) << "\"/>";
    }
    // Scale bar: a nice length near a fifth of the width.
    const double bar_m = svg_nice_step(span / 5.0, 1);
    const double by = plot_h + 34;
    s << svg_line(10, by, 10 + bar_m * scale, by, "#000", 3)
      << svg_text(14 + bar_m * scale, by + 4, svg_number(bar_m) + " m", "font-size=\"12\"");
    double ly = by + 22;
    for (const auto& t : tracks) {
        s << svg_line(10, ly, 34, ly, t.color, 3)
          << svg_text(40, ly + 4, t.name + " (circle: start, square: end)", "font-size=\"12\"");
        ly += 22;
    }
    s << "</svg>";
    return s.str();
}

}  // namespace monoscan::io

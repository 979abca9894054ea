#pragma once
// SVG pictures for the HTML report (`monoscan report`), written as text by the project: a
// histogram (PixelLaser Fig. 5), a horizontal bar chart, a boundary drawn over its frame, a scan
// seen from above and a trajectory over a map. Each function returns one self-contained <svg>
// element (no script, no external resource except the <image> href the caller names), sized in
// CSS pixels by its viewBox so that the page scales it.
//
// Why hand-written SVG and not a charting library: the report must open from a folder with no
// network, the pictures are few and simple, and text output is easy to test byte for byte; a
// vendored library would add a build-time npm step and a few hundred kilobytes per report.

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/pose2.hpp"
#include "core/range_scan.hpp"
#include "io/plots.hpp"

namespace monoscan::io {

/// `text` with &, <, >, " and ' replaced by entities (for SVG and HTML text and attributes).
std::string xml_escape(std::string_view text);

/// A number for an SVG attribute: at most `digits` decimals, trailing zeros dropped, "0" for
/// non-finite values (which the callers never draw).
std::string svg_number(double value, int digits = 2);

/// A histogram of `values` (non-finite skipped, out-of-range counted in the edge bins, as
/// histogram_counts does) with axes, ticks, the title above the plot area and the notes in a
/// column to the right of it, so that no caption covers a bar. Throws std::invalid_argument as
/// histogram_counts does.
std::string svg_histogram(std::span<const float> values, const HistogramStyle& style);

/// A horizontal bar chart: one row per (label, value) with the value printed after its bar;
/// values are fractions 0..1 shown as percent. NaN values are drawn as "-" without a bar.
std::string svg_share_bars(const std::vector<std::pair<std::string, double>>& rows,
                           int width_px = 560);

/// The frame `image_href` (width x height pixels) with the true boundary (green line, per
/// image column; NaN rows break it) and the found one (red; a sparse scan's beams as dots on a
/// thin line, as overlay_boundary draws them). A legend sits in the top left corner.
std::string svg_boundary_overlay(std::string_view image_href, int width, int height,
                                 std::span<const int> true_columns,
                                 std::span<const float> true_rows,
                                 std::span<const int> found_columns,
                                 std::span<const float> found_rows);

/// A scan from above as draw_scan draws it (robot at the bottom centre, forward up, range rings
/// every metre, free beams light green to range_max, hits red), size_px square. Throws
/// std::invalid_argument when size_px < 64 or range_max is not positive and finite.
std::string svg_scan(const RangeScan& scan, int size_px);

/// A map image placed in world coordinates: `href` shows the area [x0, x0 + width_m] x
/// [y0, y0 + height_m], north up.
struct SvgMapImage {
    std::string href;
    double x0_m = 0.0, y0_m = 0.0, width_m = 0.0, height_m = 0.0;
};
/// A named trajectory (world x, y in metres) and its colour (CSS).
struct SvgTrack {
    std::string name;
    std::string color;
    std::vector<Pose2> poses;
};
/// Trajectories over an optional map, cropped to the tracks (and not the whole map) plus a
/// margin of `margin_m`, with a scale bar, a legend, and each track's start (circle) and end
/// (square) marked. Throws std::invalid_argument when no track has a pose.
std::string svg_trajectories(const std::vector<SvgTrack>& tracks,
                             const std::optional<SvgMapImage>& map, int width_px = 640,
                             double margin_m = 1.0);

}  // namespace monoscan::io

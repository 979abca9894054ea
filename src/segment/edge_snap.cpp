#include "segment/edge_snap.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "segment/column_sums.hpp"

namespace monoscan::segment {

const char* snap_edge_name(SnapEdge edge) { return edge == SnapEdge::grey ? "grey" : "colour"; }

SnapEdge parse_snap_edge(const std::string& name) {
    if (name == "grey") return SnapEdge::grey;
    if (name == "colour") return SnapEdge::colour;
    throw std::invalid_argument("expected grey or colour, got '" + name + "'");
}

namespace {

using ChannelSums = std::array<int, 3>;  // B, G, R (a grey image: the first only)

// snap_to_edge with a buffer for the window's row sums that a whole boundary reuses. Each row's
// channels are summed over the window's columns once; an edge strength is then a difference of
// four row sums (the sums are integers, so the order they are added in does not matter).
float snap_column(const cv::Mat& image, int x, float row, int radius_px, double min_gradient,
                  SnapEdge edge, std::vector<ChannelSums>& sums, float& edge_row) {
    edge_row = row;
    if (!std::isfinite(row) || image.empty()) return row;
    const int h = image.rows;
    const int c0 = std::max(0, x - 2), c1 = std::min(image.cols - 1, x + 2);
    const int center = static_cast<int>(std::lround(row));
    // Edge between rows r and r + 1 uses rows r - 1 .. r + 2.
    const int r_lo = std::max(1, center - radius_px);
    const int r_hi = std::min(h - 3, center + radius_px);
    if (r_lo > r_hi) return row;
    // Rows of the edges r_lo - 1 .. r_hi + 1 (the sub-pixel step reads the peak's neighbours).
    const int first = std::max(0, r_lo - 2), last = std::min(h - 1, r_hi + 3);
    const bool grey_image = image.type() == CV_8UC1;
    const int channels = grey_image ? 1 : 3;
    const auto step = static_cast<std::ptrdiff_t>(image.elemSize());
    sums.resize(static_cast<std::size_t>(last - first + 1));
    for (int r = first; r <= last; ++r) {
        ChannelSums sum{};
        const std::uint8_t* p = image.ptr<std::uint8_t>(r) + c0 * step;
        for (int c = c0; c <= c1; ++c, p += step)
            for (int k = 0; k < channels; ++k) sum[static_cast<std::size_t>(k)] += p[k];
        sums[static_cast<std::size_t>(r - first)] = sum;
    }
    const double pixels = 2.0 * (c1 - c0 + 1);
    const bool colour = edge == SnapEdge::colour && !grey_image;
    // Edge strength between rows r and r + 1: per channel, (rows r - 1, r) minus (rows r + 1,
    // r + 2) over columns c0 .. c1, per pixel; the grey level's, or the channels' root mean
    // square.
    const auto gradient = [&](int r) {
        const auto at = [&](int rr) -> const ChannelSums& {
            return sums[static_cast<std::size_t>(rr - first)];
        };
        const ChannelSums &a = at(r - 1), &b = at(r), &d = at(r + 1), &e = at(r + 2);
        std::array<double, 3> diff{};
        for (std::size_t k = 0; k < 3; ++k) diff[k] = a[k] + b[k] - d[k] - e[k];
        if (grey_image) return std::abs(diff[0]) / pixels;
        if (!colour)  // BT.601 weights, as cv::COLOR_BGR2GRAY
            return std::abs(0.114 * diff[0] + 0.587 * diff[1] + 0.299 * diff[2]) / pixels;
        return detail::channel_rms(diff) / pixels;
    };
    // Beyond the paper's "strongest": each edge (a peak of the strength inside the window) is
    // weighted by a Gaussian of its distance from the classifier's row, sigma = the radius, so
    // an edge at the window's end must be 1.65x as strong as one at the row to win. The
    // strongest alone snapped a row lying at a weak true edge to a stronger one further down
    // the floor (flecks, contact shadows) as readily as to the boundary. The weight picks the
    // edge, not the row within it: a blurred edge's peak stays where it is (docs/pixellaser.md,
    // 3.2).
    const double sigma = std::max(1, radius_px);
    const double inv_two_sigma2 = 1.0 / (2.0 * sigma * sigma);
    double best = -1.0, best_weighted = -1.0;
    int best_r = center;
    double g = gradient(r_lo);
    double g_above = -1.0;  // the strength at r - 1 (none before the window)
    for (int r = r_lo; r <= r_hi; ++r) {
        const double g_below = r < r_hi ? gradient(r + 1) : -1.0;
        if (g >= min_gradient && g >= g_above && g >= g_below) {
            const double d = r - double(row);
            const double weighted = g * std::exp(-d * d * inv_two_sigma2);
            // Ties go to the row nearer the classifier's estimate.
            if (weighted > best_weighted ||
                (weighted == best_weighted && std::abs(d) < std::abs(best_r - double(row)))) {
                best_weighted = weighted;
                best = g;
                best_r = r;
            }
        }
        g_above = g;
        g = g_below;
    }
    if (best < 0.0) return row;
    edge_row = static_cast<float>(best_r);
    // Sub-pixel: the vertex of the parabola through the peak and its neighbours (the edge of
    // an anti-aliased or blurred boundary lies inside a pixel; at 5 m one row is ~6 cm).
    if (best_r - 1 >= 1 && best_r + 1 <= h - 3) {
        const double gm = gradient(best_r - 1), gp = gradient(best_r + 1);
        const double curvature = gm - 2.0 * best + gp;
        const double offset =
            curvature < 0.0 ? std::clamp(0.5 * (gm - gp) / curvature, -0.5, 0.5) : 0.0;
        edge_row = static_cast<float>(best_r + offset);
    }
    // The boundary row is the edge's pixel row, as the truth counts rows.
    return static_cast<float>(best_r);
}

}  // namespace

float snap_to_edge(const cv::Mat& image, int x, float row, int radius_px, double min_gradient,
                   SnapEdge edge, float* edge_row) {
    std::vector<ChannelSums> sums;
    float edge_at = row;
    const float snapped = snap_column(image, x, row, radius_px, min_gradient, edge, sums, edge_at);
    if (edge_row) *edge_row = edge_at;
    return snapped;
}

void snap_boundary(const cv::Mat& image, int radius_px, double min_gradient, SnapEdge edge,
                   Boundary& b) {
    b.rows.resize(b.raw_rows.size());
    b.edge_rows.resize(b.raw_rows.size());
    std::vector<ChannelSums> sums;
    for (std::size_t i = 0; i < b.raw_rows.size(); ++i)
        b.rows[i] = snap_column(image, b.columns[i], b.raw_rows[i], radius_px, min_gradient, edge,
                                sums, b.edge_rows[i]);
}

}  // namespace monoscan::segment

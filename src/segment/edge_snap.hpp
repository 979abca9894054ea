#pragma once
// PixelLaser 3.2 edge snapping: a boundary row moved to the strongest nearby edge between rows
// (Fig. 4's red contour), of the grey level (the paper) or of the colour.

#include <string>

#include <opencv2/core.hpp>

#include "segment/boundary.hpp"

namespace monoscan::segment {

/// What the edge snap measures. PixelLaser 3.2 snaps to the strongest *intensity* edge (grey);
/// colour also sees the edges between surfaces of about the same brightness and different
/// hue (a beige wall over a grey carpet), which a grey image does not show (docs/pixellaser.md).
enum class SnapEdge { grey, colour };
const char* snap_edge_name(SnapEdge edge);  ///< "grey", "colour"
/// "grey" or "colour" -> SnapEdge; throws std::invalid_argument naming what is allowed.
SnapEdge parse_snap_edge(const std::string& name);

/// PixelLaser 3.2 edge snapping: the strongest edge between rows r and r + 1 of column x
/// (averaged over columns x-2..x+2, difference of 2-row sums: of the grey level, or for
/// SnapEdge::colour the root mean square of the B, G and R differences) for r within +-radius
/// of `row`, where an edge is a peak of that strength inside the window and its strength is
/// weighted by exp(-(r - row)^2 / (2 radius^2)) (beyond the paper: a nearer edge is the likelier
/// boundary), among the edges that reach min_gradient (levels per pixel); returns r (the first
/// non-floor row at that edge), or `row` unchanged when no edge reaches min_gradient. `image` is
/// CV_8UC1 (grey; both kinds are then the same) or CV_8UC3 (BGR). `edge_row`, when given, receives
/// where the edge lies to a fraction of a row: r moved to the vertex of the parabola through the
/// strengths of the edges r - 1, r and r + 1 (at most half a row; an anti-aliased or blurred edge
/// lies inside a pixel, and at 5 m one row is ~6 cm), or `row` when nothing was snapped. The truth
/// counts whole rows, so the boundary row is r; ranges come from the fraction
/// (docs/pixellaser.md, 3.2).
float snap_to_edge(const cv::Mat& image, int x, float row, int radius_px, double min_gradient,
                   SnapEdge edge, float* edge_row = nullptr);
/// snap_to_edge for a whole boundary: b.rows[i] and b.edge_rows[i] from b.raw_rows[i] at column
/// b.columns[i].
void snap_boundary(const cv::Mat& image, int radius_px, double min_gradient, SnapEdge edge,
                   Boundary& b);

}  // namespace monoscan::segment

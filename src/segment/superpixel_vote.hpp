#pragma once
// Beyond the paper (issue 32's superpixel idea): a column's decision follows region borders.
// PixelLaser 2.4 decides each column alone, from 20x20 patches centred on it; a patch that
// happens to hold a shadow fleck, a grout line or the side of a leg stops one column or lets it
// run past while its neighbours, on the same surface, decide the other way. Superpixels (SLICO,
// Achanta et al., OpenCV ximgproc) group the frame's pixels into small regions of one colour
// that follow image edges; the vote lets each region decide as most of the searched columns
// through it decided, and each column's boundary is the first pixel from the bottom whose
// region is obstacle:
//
//   cv::Mat labels = superpixel_labels(bgr, top_row, config);   // SLICO below top_row
//   superpixel_vote(labels, top_row, config, boundary);          // rows follow the regions
//   superpixel_vote_frame(bgr, search_config, config, boundary); // both, then the edge snap
//
// No I/O. Off by default (region_size_px = 0).

#include <cstddef>
#include <vector>

#include <opencv2/core.hpp>

#include "segment/column_search.hpp"

namespace monoscan::segment {

struct SuperpixelVoteConfig {
    /// SLICO's region size (pixels, the side of a seed cell); 0 = off (the paper). About a
    /// patch (20 px) keeps a region inside one surface at 640x480 while a region still spans
    /// several searched columns at every column.
    int region_size_px = 0;
    int iterations = 5;  ///< SLICO iterations (OpenCV's default 10; 5 is converged to a pixel)
    /// A region votes only when at least this many of the searched columns pass through it;
    /// below, its pixels keep their own column's decision (at 32 columns most regions hold
    /// one column, and the vote would be that column's own decision snapped to the region's
    /// border, which the edge snap does better).
    int min_columns = 3;
    /// A region is floor when at least this share of its searched pixels lies below their
    /// column's boundary, obstacle when at most 1 - this share does; in between it does not
    /// vote (its pixels keep their columns' decisions). SLICO's regions do not always follow a
    /// weak or blurred edge: a region that straddles the true boundary holds columns of both
    /// decisions in about equal shares, and a majority would move all of them to its border.
    double agreement = 0.75;
    /// A column's row moves only when the vote moves it by at least this many rows (or from
    /// or to no boundary). The vote is for a column's decision, not for where the edge lies:
    /// a region's border is coarser than the edge the snap (PixelLaser 3.2) found within its
    /// radius, and on the road frames moving every column to its region's border raised the
    /// median error from 1 to 3.5 px (docs/real-rooms.md). About the snap radius (10).
    int min_move_px = 10;
    void validate() const;  ///< throws std::invalid_argument naming the field
};

/// SLICO superpixels of rows [top_row, rows) of a CV_8UC3 BGR frame, computed in CIE Lab, with
/// connectivity enforced; CV_32SC1 labels of the frame's size, -1 above top_row. Throws
/// std::invalid_argument when the frame is not CV_8UC3, top_row is outside the frame, or the
/// config is invalid or off.
cv::Mat superpixel_labels(const cv::Mat& bgr, int top_row, const SuperpixelVoteConfig& config);

/// The vote: for each region (label >= 0), the share of its pixels in the boundary's columns
/// that lie below their column's row (b.rows; NaN = floor up to top_row) is counted; a region
/// with at least config.min_columns distinct columns is floor when that share reaches
/// config.agreement and obstacle when it is at most 1 - agreement; a pixel of any other region
/// keeps its column's decision. Each column's voted row is the first row from the bottom, at or
/// below top_row, whose pixel is obstacle (NaN when none); where it differs from b.rows[i] by at
/// least config.min_move_px (or one of them is NaN), b.rows[i] and b.edge_rows[i] become it
/// (raw_rows stay the classifier's) and i is appended to `moved` when given. Returns how many
/// columns moved. Throws std::invalid_argument when labels is not CV_32SC1, a column is
/// outside it, or the sizes of b's vectors differ.
std::size_t superpixel_vote(const cv::Mat& labels, int top_row, const SuperpixelVoteConfig& config,
                            Boundary& b, std::vector<std::size_t>* moved = nullptr);

/// What the scanner runs after its search: superpixel_labels of the frame below search.top_row,
/// superpixel_vote, and the moved rows snapped to the strongest edge as the search snaps
/// (search.snap_to_edge, snap_radius_px, snap_min_gradient, snap_edge; snap_to_edge).
std::size_t superpixel_vote_frame(const cv::Mat& bgr, const ColumnSearchConfig& search,
                                  const SuperpixelVoteConfig& config, Boundary& b);

}  // namespace monoscan::segment

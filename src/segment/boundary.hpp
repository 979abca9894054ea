#pragma once
// The floor boundary a column search (or any other segmentation) finds: one row per chosen
// image column.

#include <cstddef>
#include <vector>

namespace monoscan::segment {

/// The floor boundary per chosen column. rows[i] belongs to columns[i]: the image row of the
/// first non-floor pixel (as in the truth CSV), NaN = no boundary found (floor reaches the
/// top of the search region). raw_rows are the rows before edge snapping. edge_rows are where
/// the snapped edges lie to a fraction of a row (see snap_to_edge), what ranges are taken from;
/// rows[i] is then that edge's pixel row. Where no edge was snapped to, edge_rows[i] = rows[i];
/// empty = rows (a boundary made elsewhere).
struct Boundary {
    std::vector<int> columns;
    std::vector<float> rows;
    std::vector<float> raw_rows;
    std::vector<float> edge_rows;
    std::size_t size() const { return columns.size(); }
};

}  // namespace monoscan::segment

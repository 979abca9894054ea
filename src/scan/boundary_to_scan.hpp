#pragma once
// Floor boundary -> RangeScan (PixelLaser 2.5). Each boundary pixel's floor point comes from
// inverse perspective mapping (camera::pixel_to_floor) or, for a camera without a known
// mounting, from the fitted row-to-range model D = m / (row - horizon) + b (camera/
// range_model.hpp).
//
// Columns and beams: a LaserScan needs uniformly spaced bearings, but image columns are not
// uniform in bearing (atan of the column offset, and pitch and roll make a column's bearing vary
// along it). So the scanner chooses its search columns with beam_columns(): beam i gets the
// column whose bearing at the reference row is closest to angle_min + i * angle_increment,
// where the uniform grid spans the reference bearings of the outermost usable columns. Beam i
// then takes its range from exactly that column (Boundary::columns[i], rows[i]), so scans.jsonl
// keeps one column and one boundary row per beam; the beam's true bearing differs from its
// nominal one by at most half a column's bearing step plus the variation of the bearing along
// the column between the reference row and the boundary (small for small roll). For 640 beams
// over 640 columns some columns appear twice and some not at all.
//
// Range: distance on the floor from the robot frame's origin to the floor point at the
// boundary (the obstacle's foot). A boundary row r is the first non-floor pixel, so the foot is
// taken at the pixel edge r + 0.5. +inf when the column found no boundary (floor to the top of
// the search region), when the boundary is at or above the horizon, or when the range exceeds
// range_max; NaN when the range is below range_min.
// Sigma: first-order propagation of boundary_sigma_px through the IPM,
// camera::range_sigma_for_pixel_error (or dD/drow of the fitted model); NaN for +inf beams.

#include <vector>

#include "camera/range_model.hpp"
#include "core/camera_model.hpp"
#include "core/range_scan.hpp"
#include "segment/column_search.hpp"

namespace monoscan::scan {

struct ScanConfig {
    double range_min_m = 0.0;        ///< finite ranges below are invalid (NaN)
    double range_max_m = 5.0;        ///< beyond this a beam is +inf
    double boundary_sigma_px = 2.0;  ///< assumed boundary error per ray (PixelLaser 3.2 median)
    void validate() const;           ///< throws std::invalid_argument naming the field
};

/// Uniform bearing grid and the image column of each beam. A beam count of 0 means one beam per
/// image column. Throws std::invalid_argument when the camera sees no floor at the reference
/// row (horizon at or below the bottom of the image) or the horizon is outside the image in a
/// way that leaves no usable row.
struct BeamLayout {
    double angle_min = 0.0;        ///< radians, bearing of beam 0 (rightmost column: smallest)
    double angle_increment = 0.0;  ///< radians, > 0: beams run from right to left (ROS/CARMEN)
    std::vector<int> columns;      ///< image column per beam
    double reference_row = 0.0;    ///< image row where bearings were measured
    int horizon_row = 0;  ///< first row seeing the floor (smallest over left, centre, right)
};
BeamLayout beam_columns(const CameraModel& camera, int beam_count, int patch_size_px);

/// Boundary per beam (boundary.columns[i] is beam i's column, as made by beam_columns) ->
/// RangeScan with layout's bearings, ranges through the camera model. stamp is copied.
RangeScan boundary_to_scan(const segment::Boundary& boundary, const BeamLayout& layout,
                           const CameraModel& camera, const ScanConfig& config, double stamp = 0.0);
/// Same with ranges from the fitted row-to-range model (bearings still from the camera's
/// intrinsics via the layout). Throws std::invalid_argument when the fit is not ok.
RangeScan boundary_to_scan(const segment::Boundary& boundary, const BeamLayout& layout,
                           const camera::RowRangeFit& fit, const ScanConfig& config,
                           double stamp = 0.0);
/// Convenience: layout from the boundary's own columns, assuming they are in beam order (right
/// to left for a positive angle_increment). Uses the camera model for the ranges.
RangeScan boundary_to_scan(const segment::Boundary& boundary, const CameraModel& camera,
                           const ScanConfig& config);

/// The floor range (metres from the robot origin) of the foot of boundary row `row` in column
/// `column`; +inf at or above the horizon. Shared with evaluation code.
double boundary_range(const CameraModel& camera, double column, double row);

}  // namespace monoscan::scan

#pragma once
// Wall segments (Taylor et al., "Visual SLAM with cheap cameras", 5.2, steps 1-3): the
// Douglas-Peucker polygon (cv::approxPolyDP) of the floor contour gives straight edges; each is
// taken onto the floor through the camera model and kept when it is longer than a threshold in
// metres, so that small clutter (furniture, bins) is ignored. The same line extraction runs on
// a laser scan's points, so that the heading correction (slam/manhattan_heading.hpp) can be
// compared on laser logs.
//
// What the paper leaves open, and what is chosen here:
// - Each kept edge is refitted to the floor points between its two polygon vertices (total
//   least squares), since its orientation is what the heading correction uses; the vertices
//   alone carry the pixel quantisation of the contour.
// - Edges on the image border (the bottom row, the sides) and in columns the segmentation
//   flagged unknown are not walls; nor are floor points beyond max_range_m, where one pixel
//   spans more than a grid cell (3.2), nor edges that run along the viewing ray: those are the
//   sides of occluders, not walls (the floor boundary follows the ray behind an occluder).

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/camera_model.hpp"
#include "core/range_scan.hpp"

namespace monoscan::segment {

/// A straight wall edge on the floor, robot frame (x forward, y left), metres.
struct WallSegment {
    Eigen::Vector2d a{0, 0}, b{0, 0};
    int points = 0;  ///< floor points it was fitted to
    double length() const { return (b - a).norm(); }
    /// Direction of a -> b, radians in (-pi, pi]. Walls have no direction: use it modulo pi.
    double angle() const;
};

struct WallConfig {
    double epsilon_px = 3.0;           ///< Douglas-Peucker tolerance on the image contour
    double min_length_m = 0.6;         ///< 5.2 step 3: shorter edges are clutter
    double max_range_m = 4.0;          ///< floor points farther from the robot are not used
    double min_view_angle_deg = 15.0;  ///< edges closer than this to the viewing ray are occluders
    int border_px = 2;                 ///< contour points this close to the image border: no wall
    double scan_epsilon_m = 0.05;      ///< Douglas-Peucker tolerance on a scan's points
    double scan_gap_m = 0.3;           ///< consecutive scan points farther apart start a new run
    int min_points = 5;                ///< fewer floor / scan points: no segment
    void validate() const;             ///< throws std::invalid_argument naming the field
};

enum class WallStatus {
    kOk,
    kContourTooShort,  ///< fewer than 3 contour points (or scan points): no polygon, no walls
};

struct WallResult {
    WallStatus status = WallStatus::kOk;
    std::vector<WallSegment> segments;
    int polygon_edges = 0;  ///< edges of the Douglas-Peucker polygon(s) before the selection
};

/// Walls from the floor's outer contour (image pixels of floor, as FloodFillResult::contour).
/// `column_unknown` (may be empty) flags image columns whose boundary is not known.
WallResult walls_from_contour(const std::vector<cv::Point>& contour, const CameraModel& camera,
                              const std::vector<std::uint8_t>& column_unknown,
                              const WallConfig& config);

/// Walls from a scan's hit points (robot frame), split into runs at misses and gaps.
WallResult walls_from_scan(const RangeScan& scan, const WallConfig& config);

/// Total least squares line through points [begin, end): the segment spanning their
/// projections onto it. Needs at least 2 distinct points (else a zero-length segment).
WallSegment fit_wall(const std::vector<Eigen::Vector2d>& points);

}  // namespace monoscan::segment

#pragma once
// Manhattan heading correction (Taylor et al., "Visual SLAM with cheap cameras", 5 and 5.2,
// "incremental localization"): walls are assumed parallel or orthogonal. The first frame's
// longest wall sets the map's cardinal axes; afterwards every wall segment is taken into the
// world frame with the current pose estimate and compared with the nearest axis; those within
// a threshold add their deviation, weighted by their length, and the robot's heading is
// adjusted by the weighted mean (steps 4-7). Walls far from both axes (the paper's 45 degree
// walls) are left out, so they do not bend the map.
//
// For grid SLAM the correction is applied per particle (manhattan_correction with the shared
// axes and the particle's pose); ManhattanHeading is the single-estimate form the paper's
// "wall constraints alone" run (Fig. 8) uses, and correct_headings runs it along odometry.

#include <optional>
#include <vector>

#include "core/pose2.hpp"
#include "segment/wall_segments.hpp"

namespace monoscan::slam {

struct ManhattanConfig {
    double max_deviation_deg = 10.0;  ///< step 6: walls within this of an axis count
    double min_length_m = 0.6;        ///< step 3: shorter segments are ignored
    /// Step 7: the share of the weighted mean deviation applied per frame (1 = all of it, as
    /// the paper; less smooths the segments' own angle noise over frames).
    double gain = 0.3;
    double min_support_m = 0.0;  ///< total length of counted walls needed for a correction
    /// After the first frame's longest wall sets the axes, the walls of the next frames refine
    /// them (a length-weighted mean) until this much wall has been counted; the heading is not
    /// corrected meanwhile. 0 = the paper's rule alone (one wall sets the axes for good).
    double axis_settle_m = 5.0;
    void validate() const;  ///< throws std::invalid_argument naming the field
};

/// The heading correction inside grid SLAM (`slam --walls`, RbpfConfig::walls): Taylor et
/// al.'s wall constraints applied per particle inside the RBPF (issue: "fused into grid SLAM"),
/// with walls extracted from each scan's points (segment::walls_from_scan), laser or camera.
struct RbpfWallConfig {
    bool enabled = false;
    ManhattanConfig heading;
    segment::WallConfig lines;
    /// No particle's heading moves by more than this per scan (the paper applies the whole
    /// deviation; one mismatched wall then turns every particle at once, while the scan matcher
    /// can only pull a particle back by its proposal's reach).
    double max_correction_deg = 1.0;
    void validate() const;  ///< throws std::invalid_argument naming the field
};

/// `correction_rad` limited to +-limit_rad (limit_rad >= 0).
double clamp_correction(double correction_rad, double limit_rad);

struct HeadingCorrection {
    double correction_rad = 0.0;  ///< add to the heading
    double support_m = 0.0;       ///< total length of the walls counted
    int used = 0;                 ///< walls counted
    int rejected = 0;             ///< walls too short or too far from an axis (non-Manhattan)
    bool applied = false;         ///< a correction was computed (support > 0 and >= minimum)
};

/// The deviation of a wall direction (world frame, radians) from the nearest of the axes
/// axis_rad + k * pi/2: in [-pi/4, pi/4).
double axis_deviation(double wall_angle_rad, double axis_rad);

/// Steps 4-7 for one pose: segments are in the robot frame of T_world_robot.
HeadingCorrection manhattan_correction(double axis_rad, const Pose2& T_world_robot,
                                       const std::vector<segment::WallSegment>& segments,
                                       const ManhattanConfig& config);

/// The world direction of the longest segment at least min_length_m long, as the axis
/// (radians, in [-pi/4, pi/4)); nullopt when there is none.
std::optional<double> axis_from_longest_wall(const Pose2& T_world_robot,
                                             const std::vector<segment::WallSegment>& segments,
                                             const ManhattanConfig& config);

class ManhattanHeading {
  public:
    explicit ManhattanHeading(const ManhattanConfig& config = {});
    /// Sets the axes from the first frame with a wall (and refines them while settling), else
    /// corrects T_world_robot's heading in place. Returns what was done (applied = the heading
    /// was corrected).
    HeadingCorrection update(Pose2& T_world_robot,
                             const std::vector<segment::WallSegment>& segments);
    std::optional<double> axis() const { return axis_; }
    /// Sets the axes directly (e.g. known from a map).
    void set_axis(double axis_rad) { axis_ = axis_rad; }

    /// True once the axes are final (axis_settle_m of walls counted).
    bool settled() const { return axis_ && settle_support_m_ >= config_.axis_settle_m; }

  private:
    ManhattanConfig config_;
    std::optional<double> axis_;
    double settle_support_m_ = 0.0;
};

/// Chains the odometry increments from odometry[0] and corrects each heading with the walls
/// of that frame ("wall constraints alone"). segments[k] belongs to odometry[k]; sizes must
/// agree (std::invalid_argument). `log` (optional) receives one entry per pose.
std::vector<Pose2> correct_headings(const std::vector<Pose2>& odometry,
                                    const std::vector<std::vector<segment::WallSegment>>& segments,
                                    const ManhattanConfig& config,
                                    std::vector<HeadingCorrection>* log = nullptr);

}  // namespace monoscan::slam

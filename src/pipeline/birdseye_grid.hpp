#pragma once
// Maier et al. IV-E: the traversability image I_p mapped through the floor homography into a
// bird's-eye local grid (bilinear interpolation), inserted into the 2-D occupancy grid, and
// motion planning on that grid with the Euclidean distance transform and A*
// (planning::make_costmap, planning::GridPlanner).
//
// The paper maps I_p with the homography H between the image and a virtual camera looking down
// on the floor. We compute the same map cell by cell through camera::floor_to_pixel (for a
// camera without lens distortion that is H; with distortion it stays exact), once per camera,
// and cv::remap samples I_p bilinearly. Pixels of an obstacle above the floor land behind its
// foot (the homography assumes every pixel lies on the floor), as in the paper's Fig. 5: the
// cells behind an obstacle are hidden from the camera and marked as obstacle.

#include <functional>
#include <optional>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/camera_model.hpp"
#include "core/pose2.hpp"
#include "mapping/config.hpp"
#include "mapping/grid_storage.hpp"
#include "mapping/log_odds_update.hpp"
#include "planning/astar.hpp"
#include "planning/config.hpp"

namespace monoscan::pipeline {

struct BirdsEyeGridConfig {
    double resolution_m = 0.05;  ///< local cell edge; the occupancy grid's resolution
    double x_min_m = 0.3;        ///< robot-frame floor in front of the robot the grid covers
    double x_max_m = 4.0;
    double half_width_m = 2.0;  ///< y in [-half_width, half_width]
    /// I_p is clamped to [p_min, 1 - p_min] before its log-odds enter the map, so one frame
    /// moves a cell by at most logit(1 - p_min) (the paper leaves the update rule open; this
    /// lets later frames overrule a wrong one).
    double p_min = 0.2;
    void validate() const;  ///< throws std::invalid_argument naming the field
};

/// The local grid in the robot frame: P(traversable) per cell (Grid<float>, NaN = not seen),
/// geometry origin (x_min_m, -half_width_m).
using LocalTraversability = mapping::Grid<float>;

class BirdsEyeGrid {
  public:
    /// Throws std::invalid_argument on a bad config or a camera that sees none of the grid.
    BirdsEyeGrid(const CameraModel& camera, const BirdsEyeGridConfig& cfg = {});
    /// I_p (CV_32FC1 of the camera's size, NaN = unknown) -> the local grid (bilinear).
    LocalTraversability local(const cv::Mat& probability) const;
    /// Adds the local grid's evidence to `grid` (log-odds, growing it; its resolution must be
    /// cfg.resolution_m): each world cell in the view is read bilinearly from the local grid
    /// at its centre seen from T_world_robot, and gets logit(1 - P) added, clamped to the
    /// mapping config's log-odds limits.
    void insert(const LocalTraversability& local, const Pose2& T_world_robot,
                const mapping::MappingConfig& mapping, mapping::OccupancyGrid& grid) const;
    const BirdsEyeGridConfig& config() const { return cfg_; }

  private:
    BirdsEyeGridConfig cfg_;
    mapping::GridGeometry geometry_;
    cv::Mat map_u_, map_v_;  ///< image pixel of each local cell's centre (CV_32F; -1: none)
};

/// What the world holds at a floor point, as seen from the camera (the caller knows the world).
enum class FloorTruth { kFreeVisible, kOccupied, kHidden };

/// Agreement of a local grid with the world where seen: of the cells whose floor the camera
/// truly sees, the share the grid calls free (P >= 0.5); of the cells the grid calls
/// obstacle, the share that are occupied or hidden behind an obstacle in the world.
struct GridAgreement {
    long free_seen = 0, free_called_free = 0;
    long called_obstacle = 0, obstacle_consistent = 0;
    double free_rate() const;      ///< NaN without cells
    double obstacle_rate() const;  ///< NaN without cells
    void add(const GridAgreement& other);
};
GridAgreement local_grid_agreement(const LocalTraversability& local, const Pose2& T_world_robot,
                                   const std::function<FloorTruth(const Eigen::Vector2d&)>& truth);

/// Plans on the occupancy grid as IV-E: the costmap from the Euclidean distance transform
/// (cells nearer an obstacle than the robot radius blocked), then A* from the robot to the
/// farthest traversable cell straight ahead within `lookahead_m`. Unknown cells follow
/// planning.unknown_is_obstacle (a local planner that explores sets it false).
struct LocalPlan {
    planning::PlanResult result;
    Eigen::Vector2d start_m{0, 0}, goal_m{0, 0};
    bool has_goal = false;  ///< false: no traversable cell ahead
};
LocalPlan plan_ahead(const mapping::OccupancyGrid& grid, const mapping::MappingConfig& mapping,
                     const planning::PlanningConfig& planning, const Pose2& T_world_robot,
                     double lookahead_m);

}  // namespace monoscan::pipeline

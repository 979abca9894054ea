#pragma once
// Traversability labels from 3-D range points (Maier et al. IV-A): the end points go into a 2-D
// grid (xy plane of the robot frame) with the mean elevation per cell; a region grows from the
// robot's cell over cells of similar elevation; the ground plane is the PCA plane of the grown
// cells' points (the normal is the eigenvector of the smallest eigenvalue); then every cell with
// points, reached by the growing or not, is labelled by its deviation from that plane:
// traversable within the robot's step height, obstacle beyond it. Cells without points are
// unknown.
//
// The robot's own cell is never seen by a sensor mounted on the robot (the sweep's nearest
// floor line is tens of centimetres away), so the growing starts from the observed cell nearest
// to the robot whose mean elevation is within seed_elevation_m of the robot's floor (z = 0).

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace monoscan::selfsup {

struct GroundLabelConfig {
    double cell_size_m = 0.05;  ///< grid cell edge
    double max_range_m = 8.0;   ///< points farther than this (xy distance) are ignored
    /// Region growing adds a neighbour whose mean elevation differs from the current cell's by
    /// less than this.
    double similar_elevation_m = 0.03;
    /// Neighbours up to this many cells away (Chebyshev distance) are grown into, so the growing
    /// crosses the empty cells between the sparse sweep lines.
    int grow_radius_cells = 6;
    /// The robot's step height: a cell whose highest point lies more than this above the plane
    /// (or whose lowest lies more than this below) is an obstacle.
    double step_height_m = 0.04;
    double seed_radius_m = 3.0;  ///< the growing's seed must lie within this of the robot
    /// ... and its mean elevation within this of the robot's floor (z = 0): the floor is known
    /// only as well as the sensor's mounting (a hand-held depth camera's is a few cm off).
    double seed_elevation_m = 0.10;
    int min_ground_points = 30;  ///< fewer points in the grown region: no ground plane
    /// The plane's normal must be within this angle of the robot's up axis.
    double max_plane_tilt_deg = 20.0;
    void validate() const;  ///< throws std::invalid_argument naming the field
};

enum class GroundStatus {
    kOk,
    kTooFewPoints,  ///< no or too few points to grow a ground region
    kNoGround,      ///< no floor-like cell near the robot (a pit, a wall in front), or the
                    ///< grown region is not a plane within max_plane_tilt_deg of level
};

/// Cell label values (the Mask convention).
inline constexpr std::uint8_t kCellTraversable = 255;
inline constexpr std::uint8_t kCellObstacle = 0;
inline constexpr std::uint8_t kCellUnknown = 128;

struct GroundGrid {
    double cell_size_m = 0.05;
    double origin_x_m = 0.0, origin_y_m = 0.0;  ///< robot-frame corner of cell (0, 0)
    int cols = 0, rows = 0;                     ///< cells along x (cols) and y (rows)
    std::vector<std::uint8_t> label;            ///< rows * cols, kCell*
    std::vector<float> top_m;  ///< highest point per cell, height above the plane; NaN when empty
    std::vector<std::uint8_t> grown;               ///< 1 where the region growing reached the cell
    int cell_index(double x_m, double y_m) const;  ///< -1 outside the grid
};

struct GroundLabelling {
    GroundStatus status = GroundStatus::kNoGround;
    std::string reason;  ///< why there is no ground plane (empty when ok)
    /// Ground plane in the robot frame: normal . p + offset_m = 0; unit normal pointing up.
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
    double offset_m = 0.0;
    int ground_points = 0;  ///< points in the grown region (the PCA's input)
    GroundGrid grid;
    bool ok() const { return status == GroundStatus::kOk; }
    /// Signed height of a robot-frame point above the plane.
    double height_above(const Eigen::Vector3d& p) const { return normal.dot(p) + offset_m; }
};

/// Labels the cells around the robot from robot-frame points (metres). Throws
/// std::invalid_argument on a bad config or a non-finite point.
GroundLabelling label_ground(const std::vector<Eigen::Vector3f>& points_robot,
                             const GroundLabelConfig& cfg = {});

}  // namespace monoscan::selfsup

#pragma once
// Configuration of the drive module: the closed loop that drives the simulated robot on its
// camera scans (PixelLaser 3.4's twenty-minute wander), the ground-truth collision model and
// the rasterised true map. Validate once with validate().

#include <cstdint>
#include <optional>

#include <Eigen/Core>

#include "planning/config.hpp"

namespace monoscan::drive {

struct DriveConfig {
    double rate_hz = 4.0;         ///< camera scans (control steps) per simulated second
    double duration_s = 60.0;     ///< simulated time to drive, seconds
    double robot_radius_m = 0.2;  ///< the robot's footprint (a disc) for collisions
    /// Obstacles whose bottom is above this height pass over the robot (table tops).
    double robot_height_m = 0.5;
    /// A contact ends once the clearance (edge to obstacle) exceeds this, so grazing along a
    /// wall counts once, not at every step.
    double contact_release_m = 0.02;
    // Recovery after a contact: back off, then turn in place, then drive on.
    double backoff_speed_mps = 0.15;     ///< reverse speed
    double backoff_s = 1.5;              ///< reverse for this long
    double recovery_turn_min_rad = 1.2;  ///< then turn by a random angle in [min, max]
    double recovery_turn_max_rad = 2.6;
    // Goals (optional): head for each in turn; without goals the robot wanders.
    double goal_tolerance_m = 0.3;  ///< a goal closer than this is reached
    /// Without goals, the heading the robot tries to keep drifts by a random walk of this
    /// many rad per sqrt(second), so the wander does not retrace one loop forever.
    double wander_drift_rad = 0.3;
    /// Obstacle memory: the controller also sees the obstacle points of the camera scans of
    /// the last memory_s seconds, moved with the robot (a 60 degree camera cannot see what it
    /// turns towards or passes). 0 = only the current scan.
    double memory_s = 8.0;
    int memory_beams = 120;  ///< bearing bins of the 360 degree scan given to the controller
    /// Speckle filter: a hit nearer than speckle_range_m that neither neighbouring beam
    /// confirms (a hit within speckle_tolerance_m of it) is dropped (made NaN) before the
    /// controller sees it. A real obstacle that near spans several columns; a lone near hit
    /// is usually a misclassified patch (e.g. a vignetted image corner). 0 = off.
    double speckle_range_m = 1.0;
    double speckle_tolerance_m = 0.2;
    std::uint64_t seed = 1;  ///< recovery turns and wander drift
    /// > 0: stop once this many goals are reached (a trip from start to goal); 0 = drive for
    /// duration_s.
    int stop_after_goals = 0;
    /// The reactive controller (planning/avoidance.hpp) that turns each scan into a command.
    planning::PlanningConfig avoidance;

    /// Throws std::invalid_argument naming the first bad field.
    void validate() const;
};

/// The true map: a grid over the world's obstacles (drive/true_map.hpp).
struct TrueMapConfig {
    double resolution_m = 0.05;  ///< cell size
    double margin_m = 0.5;       ///< free border around the obstacles' bounds
    /// Only obstacles reaching below this height are drawn (what the robot can hit and the
    /// camera sees standing on the floor).
    double below_height_m = 0.5;
    /// When set, only free cells connected (4-neighbours, through free cells) to the cell of
    /// this point are free; other non-occupied cells are unknown. With the robot's start, the
    /// map holds the space the robot can be in (a closed pen's outside is not part of it).
    std::optional<Eigen::Vector2d> reachable_from;
    void validate() const;  ///< throws std::invalid_argument naming the field
};

}  // namespace monoscan::drive

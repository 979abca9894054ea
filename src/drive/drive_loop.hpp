#pragma once
// Closed-loop driving in the simulator (PixelLaser 3.4: "guided by no sensors other than the
// camera running the PixelLaser pipeline, the Create wandered for twenty minutes"). Each
// control step:
//   1. scan = source.scan(true pose)                 (camera frame -> PixelLaser scan)
//   2. command = planning::avoid_obstacles(scan)     (towards the current goal, if any)
//   3. true pose += command * dt, against the ground truth: the robot's disc cannot enter an
//      obstacle, so a move that would is cut at the contact point and counted as a collision.
// After a contact the robot backs off and turns in place by a random angle, then drives on.
// The loop only reads the scans to decide; the Scene (ground truth) only moves the robot and
// judges collisions.

#include <deque>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "core/pose2.hpp"
#include "drive/camera_scans.hpp"
#include "drive/config.hpp"
#include "sim/scene.hpp"

namespace monoscan::drive {

/// Contacts between the robot's disc and the world, counted once each: a contact starts when
/// the disc touches an obstacle and ends when the clearance exceeds contact_release_m again.
class ContactCounter {
  public:
    ContactCounter(const sim::Scene& scene, const DriveConfig& config);
    /// Distance from the robot's centre to the nearest obstacle that can hit it.
    double obstacle_distance(const Eigen::Vector2d& centre) const;
    /// Feeds the next pose (and whether a move was stopped by an obstacle there); returns true
    /// when a new contact starts.
    bool update(double obstacle_distance_m, bool blocked_by_obstacle = false);
    bool touching() const { return touching_; }
    int contacts() const { return contacts_; }

  private:
    const sim::Scene& scene_;
    double radius_m_, height_m_, release_m_;
    bool touching_ = false;
    int contacts_ = 0;
};

/// Obstacle points of recent scans, kept in the world frame, and the 360 degree scan they make
/// with the current one: what the controller sees. A 60 degree camera cannot see the obstacle
/// it turns towards or drives past; the points it saw a few seconds earlier can.
class ObstacleMemory {
  public:
    /// Throws std::invalid_argument for memory_s < 0 or fewer than 8 beams.
    ObstacleMemory(double memory_s, int beams);
    /// Remembers the hits of `scan` seen from T_world_robot at `time_s`; forgets points older
    /// than memory_s.
    void add(const RangeScan& scan, const Pose2& T_world_robot, double time_s);
    /// Bearing bins over 360 degrees around T_world_robot: each holds the nearest of the
    /// current scan's hits and the remembered points in it; +inf where only free beams of the
    /// current scan fall; NaN (no information) elsewhere. Valid until the next call.
    const RangeScan& combined(const RangeScan& current, const Pose2& T_world_robot);
    std::size_t size() const { return points_.size(); }

  private:
    struct Point {
        Eigen::Vector2d world;
        double time_s;
    };
    double memory_s_;
    std::deque<Point> points_;
    RangeScan combined_;
};

/// Drops lone near hits: beam i with a hit nearer than `near_m` becomes NaN when neither
/// neighbour holds a hit within `tolerance_m` of it. Returns the number dropped.
int drop_lone_near_hits(RangeScan& scan, double near_m, double tolerance_m);

/// Contacts along a scripted path (one pose per step; the path may pass through obstacles).
struct PathContacts {
    std::vector<bool> touching;      ///< per pose
    std::vector<double> distance_m;  ///< per pose, centre to nearest obstacle
    int contacts = 0;
};
PathContacts count_contacts(const sim::Scene& scene, const std::vector<Pose2>& path,
                            const DriveConfig& config);

struct DriveStep {
    double time_s = 0.0;
    Pose2 pose;                ///< true pose after the step
    bool touching = false;     ///< the robot touches an obstacle
    bool new_contact = false;  ///< a collision starts at this step
    double obstacle_distance_m = 0.0;
    double linear_mps = 0.0, angular_rps = 0.0;  ///< the command applied
    int goal = -1;                               ///< index of the goal headed for, -1 = wandering
};

struct DriveResult {
    std::vector<DriveStep> steps;  ///< steps[0] is the start pose
    int collisions = 0;
    double distance_m = 0.0;               ///< path length driven (forward and back)
    double min_obstacle_distance_m = 0.0;  ///< over the run, centre to nearest obstacle
    double min_clearance_m = 0.0;          ///< = min_obstacle_distance_m - robot radius
    int frames = 0;                        ///< scans taken
    double mean_scan_ms = 0.0;             ///< PixelLaser (or truth) time per scan
    int goals_reached = 0;
};

/// Called after every step with (steps done, steps total), e.g. for a progress bar.
using DriveProgress = std::function<void(int, int)>;

/// Drives from `start` for config.duration_s. `goals` (may be empty) are visited in turn,
/// cycling. Throws std::invalid_argument for a bad config or a start pose in collision.
DriveResult drive(const sim::Scene& scene, const Pose2& start, ScanSource& source,
                  const DriveConfig& config, const std::vector<Eigen::Vector2d>& goals = {},
                  const DriveProgress& progress = {});

}  // namespace monoscan::drive

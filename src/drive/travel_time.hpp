#pragma once
// The travel-time experiment of Maier et al. V-C (Table II): a robot whose only obstacle sensor
// is a 3-D laser sweep that needs it to stand still must stop for one every 1.3 m (robot A);
// a robot that also learns from the sweeps (IV-A..IV-D) sweeps once, then navigates on its
// camera's traversability image I_p and sweeps again only when the retraining trigger fires
// (robot B). Both drive the same closed loop (drive/drive_loop.hpp) from a start to a goal;
// the travel time is the time spent moving plus the time spent sweeping.
//
// What the paper leaves open, and what we chose:
// - Robot A's navigation between its sweeps: it drives on the renderer's true boundary of the
//   camera's field of view (TruthScanSource), i.e. as if its sweeps saw every obstacle
//   perfectly. That flatters A's collisions; its time is what the experiment is about.
// - Robot B's sweeps: every call of the self-supervised runner for range labels is one sweep
//   (the first training, each retraining, and every frame while the floor cannot be learned,
//   when B falls back to the range sensor as A does).
// - The robot does not move while it sweeps; the world is static, so a sweep only adds
//   sweep_time_s to the travel time.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/pose2.hpp"
#include "drive/config.hpp"
#include "drive/drive_loop.hpp"
#include "pipeline/selfsup_online.hpp"
#include "sim/renderer.hpp"
#include "sim/sensors.hpp"
#include "sim/world.hpp"

namespace monoscan::drive {

enum class SweepPolicy {
    kEveryDistance,  ///< robot A: a sweep at the start and every sweep_every_m driven
    kOnTrigger,      ///< robot B: a sweep when the self-supervised runner asks for labels
};

const char* sweep_policy_name(SweepPolicy policy);

struct TravelConfig {
    DriveConfig drive;                ///< the closed loop; duration_s is the time limit of a trip
    double sweep_time_s = 10.0;       ///< standing still for one 3-D sweep, seconds (paper: ~10 s)
    double sweep_every_m = 1.3;       ///< robot A: distance driven between sweeps, metres (paper)
    sim::SweepConfig sweep;           ///< robot B's sweeps (labels for the classifiers)
    pipeline::SelfSupConfig selfsup;  ///< robot B's classifiers and retraining trigger
    int truth_beams = 64;             ///< robot A: beams of its scans (0 = every image column)
    std::uint64_t seed = 1;           ///< sensor noise of frames and sweeps
    void validate() const;            ///< throws std::invalid_argument naming the field
};

struct TravelResult {
    SweepPolicy policy = SweepPolicy::kEveryDistance;
    bool reached = false;            ///< the goal was reached within drive.duration_s
    double drive_time_s = 0.0;       ///< moving and turning until the goal (or the limit)
    int sweeps = 0;                  ///< 3-D sweeps taken
    double travel_time_s = 0.0;      ///< drive_time_s + sweeps * sweep_time_s
    int collisions = 0;              ///< contacts with obstacles (drive/drive_loop.hpp)
    double distance_m = 0.0;         ///< path length driven
    int camera_frames = 0;           ///< B: frames navigated on I_p
    int range_only_frames = 0;       ///< B: frames navigated on the sweep's labels
    std::vector<double> sweep_at_s;  ///< drive time at each sweep
    std::vector<DriveStep> steps;    ///< the driven path (drive/drive_loop.hpp)
};

/// One trip from `start` to `goal` through the renderer's world. Throws std::invalid_argument
/// for a bad config or a start pose in collision.
TravelResult travel(const sim::Renderer& renderer, const Pose2& start, const Eigen::Vector2d& goal,
                    SweepPolicy policy, const TravelConfig& config,
                    const DriveProgress& progress = {});

/// Where random obstacles may stand: box centres uniform in [lo, hi], sides uniform in
/// [size_min_m, size_max_m], at least min_gap_m between two new centres and keep_clear_m from
/// every point of keep_clear (the start and the goal).
struct RandomObstacles {
    int count = 2;
    Eigen::Vector2d lo{0, 0}, hi{1, 1};
    double size_min_m = 0.35, size_max_m = 0.6;
    double height_m = 0.5;
    double min_gap_m = 1.5;
    double keep_clear_m = 1.0;
    std::vector<Eigen::Vector2d> keep_clear;
    std::uint64_t seed = 1;
};

/// A copy of `world` with config.count boxes added, of the materials of the world's existing
/// boxes standing on the floor (look-alikes of what the robot has seen), none overlapping
/// the world's geometry. Throws std::invalid_argument when the world has no such box or the
/// boxes do not fit after many draws.
sim::World with_random_obstacles(sim::World world, const RandomObstacles& config);

}  // namespace monoscan::drive

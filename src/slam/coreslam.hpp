#pragma once
// A CoreSLAM-style single-hypothesis mapper (Steux & El Hamzaoui, "tinySLAM: a SLAM algorithm
// in less than 200 lines of C-language program", ICARCV 2010; the SLAM PixelLaser runs on its
// camera scans, through BreezySLAM). One map, one pose:
//   - the map holds 16-bit values, 0 at an obstacle; each scan draws along every return's ray
//     "free" (65535) up to hole_width / 2 before the end point, then a V-shaped hole down to 0
//     at the end point and back up to 65535 at hole_width / 2 behind it (tinySLAM II: the
//     hole's slope makes the score a smooth function of the pose), blended into the map with
//     weight quality / 256;
//   - a pose's score is the mean map value at the scan's end points (lower is better; tinySLAM
//     II ts_distance_scan_to_map);
//   - the pose is found by random-mutation hill climbing around the odometry's prediction
//     (tinySLAM III ts_monte_carlo_search): Gaussian steps, kept when they lower the score;
//     the widths halve after a run of failures.
// Not thread-safe. Deterministic for a given seed.

#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "core/pose2.hpp"
#include "core/range_scan.hpp"
#include "mapping/grid_storage.hpp"
#include "slam/config.hpp"

namespace monoscan::slam {

struct CoreSlamUpdate {
    Pose2 pose;
    bool matched = false;        ///< the search ran (a map and enough returns)
    bool odometry_jump = false;  ///< the odometry step was too large: the motion was skipped
    double score = 0.0;          ///< mean map value at the end points (0 = all on obstacles)
    int returns = 0;
};

class CoreSlam {
  public:
    explicit CoreSlam(const CoreSlamConfig& config);

    /// `odom`: odometry pose at the scan (its change since the last update is used). Throws
    /// std::invalid_argument for a non-finite or absurd pose or an inconsistent scan.
    CoreSlamUpdate update(const Pose2& odom, const RangeScan& scan,
                          const Pose2& T_robot_sensor = Pose2());

    const mapping::Grid<std::uint16_t>& map() const { return map_; }
    const std::vector<Pose2>& trajectory() const { return trajectory_; }

  private:
    double score(const Pose2& pose) const;
    void integrate(const Pose2& pose);

    CoreSlamConfig config_;
    mapping::Grid<std::uint16_t> map_;
    std::mt19937_64 rng_;
    std::vector<Eigen::Vector2d> points_;  ///< this scan's returns, robot frame
    std::vector<Eigen::Vector2d> scored_;  ///< the subset scored
    Eigen::Vector2d sensor_ = Eigen::Vector2d::Zero();
    std::optional<Pose2> last_odom_;
    std::vector<Pose2> trajectory_;
};

}  // namespace monoscan::slam

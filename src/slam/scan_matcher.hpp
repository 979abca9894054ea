#pragma once
// The scan likelihood p(z | m, x) of a pose against a particle's distance map, and the hill
// climb that maximises it (Grisetti et al. 2007, IV-A: "we use a scan-matcher to determine the
// meaningful area of the observation likelihood"; GMapping's ScanMatcher::optimize moves the
// pose by +-step along x, y and theta and halves the steps when no move helps).
//
// Each selected beam with range r and sigma s ends at a point whose distance d to the nearest
// mapped point is read from the distance map; it contributes
//   log(z_hit exp(-d^2 / 2 (sigma_hit^2 + s^2)) + z_rand)
// (Probabilistic Robotics 6.4), so camera beams with a wide sigma count less than sharp laser
// beams. Returns (finite ranges within [range_min, min(range_max, max_range_m)]) are used; +inf
// and NaN beams are not. Not thread-safe for set_scan(); the const members may be called
// from several threads at once.

#include <functional>
#include <vector>

#include <Eigen/Core>

#include "core/pose2.hpp"
#include "core/range_scan.hpp"
#include "slam/config.hpp"
#include "slam/distance_map.hpp"

namespace monoscan::slam {

class ScanLikelihood {
  public:
    /// Validates the config.
    explicit ScanLikelihood(const ScanMatchConfig& config);

    /// Selects the beams of `scan` (seen from T_robot_sensor): up to config.beams returns for
    /// matching, spread evenly, and every return for mapping. Throws std::invalid_argument for
    /// an inconsistent scan (RangeScan::validate).
    void set_scan(const RangeScan& scan, const Pose2& T_robot_sensor = Pose2());

    /// Returns chosen for matching.
    std::size_t beam_count() const { return beams_.size(); }
    /// End points of all usable returns and the points filling the gaps between neighbours
    /// (config.fill_gap_m), robot frame: what is inserted into the maps.
    const std::vector<Eigen::Vector2d>& map_points() const { return map_points_; }

    /// Sum over the matching beams of the log-likelihood above at pose T_world_robot.
    double log_likelihood(const DistanceMap& map, const Pose2& T_world_robot) const;

    /// Hill climb from `start` maximising scale * log_likelihood + log_prior(pose) (log_prior
    /// may be empty). Returns the pose reached and its objective.
    struct Match {
        Pose2 pose;
        double objective = 0.0;
        int evaluations = 0;
    };
    Match hill_climb(const DistanceMap& map, const Pose2& start, double scale,
                     const std::function<double(const Pose2&)>& log_prior) const;

    /// Inserts map_points() seen from T_world_robot into `map`; returns how many were inside
    /// its extent.
    int insert(DistanceMap& map, const Pose2& T_world_robot) const;

    const ScanMatchConfig& config() const { return config_; }

  private:
    struct Beam {
        float x, y;          ///< end point in the robot frame, metres
        float half_inv_var;  ///< 1 / (2 (sigma_hit^2 + sigma^2))
    };
    ScanMatchConfig config_;
    std::vector<Beam> beams_;
    std::vector<Eigen::Vector2d> map_points_;
    std::vector<float> log_table_;  ///< log(z_hit exp(-u) + z_rand) on a grid of u
    double table_step_inv_ = 1.0;
};

}  // namespace monoscan::slam

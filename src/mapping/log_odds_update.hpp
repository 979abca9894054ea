#pragma once
// The log-odds occupancy grid and its update rule: an inverse sensor model (Probabilistic
// Robotics 9.2, with Cartographer's "a cell changes at most once per scan, hits first") that
// uses each beam's range sigma. A beam of range r and sigma s adds
//   - to the cell holding its end point:   w_hit * logit(p_hit),  w_hit = P(|z - r| < res/2),
//     so a far, uncertain end point marks less than a near, sharp one;
//   - to each cell it passes (leaving at distance e):  w_free * logit(p_miss),
//     w_free = P(z > e), so cells just in front of an uncertain end are cleared less.
// +inf beams clear every cell up to range_max (w_free = 1); NaN beams and finite ranges outside
// [range_min, range_max] are skipped. A cell whose log-odds is exactly 0 has never been
// observed (unknown).

#include <cstdint>
#include <vector>

#include "core/pose2.hpp"
#include "core/range_scan.hpp"
#include "mapping/config.hpp"
#include "mapping/grid_storage.hpp"

namespace monoscan::mapping {

/// Log-odds log(p / (1 - p)) per cell; 0 = unknown (never observed).
using OccupancyGrid = Grid<float>;

enum class CellState : std::uint8_t { kUnknown, kFree, kOccupied };

float log_odds_from_probability(double p);
double probability_from_log_odds(float log_odds);
/// Unknown when log_odds == 0, else by the config's occupied / free thresholds (a cell in
/// between counts as unknown).
CellState cell_state(float log_odds, const MappingConfig& config);

/// An empty grid (no cells) with the config's resolution, origin at (0, 0); it grows on insert.
OccupancyGrid make_occupancy_grid(const MappingConfig& config);

/// Inserts scans into an occupancy grid, growing it as needed. Keeps per-cell scratch marks,
/// so one inserter must not be shared between threads.
class LogOddsInserter {
  public:
    /// Validates the config (std::invalid_argument naming the field).
    explicit LogOddsInserter(const MappingConfig& config);

    /// Inserts `scan` seen from the sensor pose T_world_sensor. The grid's resolution must
    /// equal the config's. Throws std::invalid_argument for an inconsistent scan.
    void insert(const RangeScan& scan, const Pose2& T_world_sensor, OccupancyGrid& grid);

    const MappingConfig& config() const { return config_; }

  private:
    MappingConfig config_;
    float hit_ = 0.0f, miss_ = 0.0f;
    std::vector<float> survival_;  ///< 1 - Phi(z) on [-sigma_cutoff, 0], for w_free
    double survival_step_inv_ = 1.0;
    Grid<std::uint32_t> marks_;  ///< scan number that last changed each cell
    std::uint32_t scan_number_ = 0;
    /// Per usable beam of the current scan (kept between scans, so inserting allocates
    /// nothing once the grid has stopped growing).
    struct Beam {
        Eigen::Vector2d end;  ///< world metres
        double range_m;       ///< the range, or range_max for a +inf beam
        double sigma_m;       ///< 0 for a +inf beam
        bool hit;
    };
    std::vector<Beam> beams_;
};

/// The standard normal CDF.
double normal_cdf(double x);

/// End point of beam i seen from T_world_sensor at `range_m`.
Eigen::Vector2d beam_end(const RangeScan& scan, std::size_t i, const Pose2& T_world_sensor,
                         double range_m);

/// The beam's sigma: scan.sigmas[i] when present and finite, else `default_sigma_m`.
double beam_sigma(const RangeScan& scan, std::size_t i, double default_sigma_m);

}  // namespace monoscan::mapping

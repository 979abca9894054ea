#pragma once
// Configuration of the mapping module: grid layout, the inverse sensor model of the log-odds
// occupancy grid and the reflection-probability map. Validate once with validate().

#include <string>

namespace monoscan::mapping {

struct MappingConfig {
    double resolution_m = 0.05;    ///< cell edge length, metres
    int growth_margin_cells = 64;  ///< extra cells added on each side when the grid grows
    /// Memory limit: the grid never grows past this many cells. Log-odds and the inserter's
    /// scratch marks take 8 bytes a cell, so 5e7 cells are 400 MB and a 50 MB PGM; at 5 cm that
    /// is a 350 m square, more than any building log (Intel lab 40 m, FR079 60 m, MIT CSAIL
    /// 250 m). A pose or a range far past it is a broken log, not a map.
    double max_cells = 5e7;

    // Inverse sensor model (Thrun et al., Probabilistic Robotics 9.2), probabilities in (0, 1).
    double p_hit = 0.7;          ///< occupancy evidence of the cell holding a sharp beam end
    double p_miss = 0.4;         ///< occupancy evidence of a cell a beam passed through
    double log_odds_min = -4.0;  ///< clamp, so a cell can change its mind (about p = 0.018)
    double log_odds_max = 4.0;   ///< clamp (about p = 0.982)
    /// Range standard deviation assumed for beams without a sigma, metres (0 = sharp end point).
    double default_sigma_m = 0.0;
    /// Beam ends further than this many sigmas behind a cell do not reduce its free evidence.
    double sigma_cutoff = 3.0;

    // Reading a grid as occupied / free / unknown (map_server's thresholds).
    double occupied_thresh = 0.65;  ///< probability at or above which a cell is occupied
    double free_thresh = 0.196;     ///< probability at or below which a cell is free

    /// Throws std::invalid_argument naming the first bad field.
    void validate() const;
};

/// "" when a grid at config.resolution_m covering the box [lo_x, hi_x] x [lo_y, hi_y] metres
/// (plus the growth margin on each side) stays within config.max_cells; else the one-line reason
/// ("the map would span 2e+06 x 40 m = ... cells at 0.05 m, more than the limit of 5e+07
/// cells"). Computed in floating point, so absurd or non-finite boxes are refused, not overflowed.
std::string map_extent_problem(double lo_x, double lo_y, double hi_x, double hi_y,
                               const MappingConfig& config);

}  // namespace monoscan::mapping

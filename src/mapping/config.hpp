#pragma once
// Configuration of the mapping module: grid layout, the inverse sensor model of the log-odds
// occupancy grid and the reflection-probability map. Validate once with validate().

namespace monoscan::mapping {

struct MappingConfig {
    double resolution_m = 0.05;    ///< cell edge length, metres
    int growth_margin_cells = 64;  ///< extra cells added on each side when the grid grows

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

}  // namespace monoscan::mapping

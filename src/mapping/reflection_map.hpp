#pragma once
// Reflection-probability map with the counting model (Plagemann et al., "Learning predictive
// range functions from monocular images with Gaussian processes", V-B). Each cell counts
// alpha (hits: beams that ended in it) and beta (misses: beams that passed through it); its
// reflection probability is alpha / (alpha + beta). Since a camera scan predicts a Gaussian
// p(z) = N(r, sigma^2) rather than one end point, every cell c along the beam gets
//   alpha_c += integral over z in c of p(z) dz      (eq. 5)
//   beta_c  += integral over z beyond c of p(z) dz  (eq. 6)
// computed exactly from the distances at which the beam enters and leaves the cell. For
// sigma = 0 this is the plain counting rule. +inf beams add a miss to every cell up to
// range_max; NaN beams and finite ranges outside the limits are skipped.

#include <optional>

#include "core/pose2.hpp"
#include "core/range_scan.hpp"
#include "mapping/config.hpp"
#include "mapping/grid_storage.hpp"

namespace monoscan::mapping {

struct ReflectionCounts {
    float hits = 0.0f;    ///< alpha
    float misses = 0.0f;  ///< beta
};

using ReflectionMap = Grid<ReflectionCounts>;

/// An empty map with the config's resolution; it grows on insert.
ReflectionMap make_reflection_map(const MappingConfig& config);

/// alpha / (alpha + beta), or nullopt when the cell saw less than `min_observations` beams'
/// worth of evidence.
std::optional<double> reflection_probability(const ReflectionCounts& counts,
                                             double min_observations = 1e-3);

/// Adds one scan (sensor pose T_world_sensor) to the map, growing it as needed. Each beam's
/// Gaussian is integrated out to sigma_cutoff sigmas past its range (but not past range_max).
void insert_reflection_scan(const RangeScan& scan, const Pose2& T_world_sensor,
                            const MappingConfig& config, ReflectionMap& map);

}  // namespace monoscan::mapping

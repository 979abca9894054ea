#include "mapping/reflection_map.hpp"

#include <algorithm>
#include <cmath>

#include "mapping/log_odds_update.hpp"
#include "mapping/ray_casting.hpp"

namespace monoscan::mapping {

ReflectionMap make_reflection_map(const MappingConfig& config) {
    config.validate();
    return ReflectionMap(GridGeometry(config.resolution_m, Eigen::Vector2d::Zero(), 0, 0));
}

std::optional<double> reflection_probability(const ReflectionCounts& c, double min_observations) {
    const double n = static_cast<double>(c.hits) + c.misses;
    if (n < min_observations || n <= 0.0) return std::nullopt;
    return c.hits / n;
}

void insert_reflection_scan(const RangeScan& scan, const Pose2& T_world_sensor,
                            const MappingConfig& config, ReflectionMap& map) {
    config.validate();
    scan.validate();
    if (map.geometry().resolution() != config.resolution_m)
        throw std::invalid_argument("insert_reflection_scan: map resolution differs from config");
    const Eigen::Vector2d origin(T_world_sensor.x, T_world_sensor.y);

    // How far each beam is traced: its range plus the tail of its Gaussian, within range_max.
    auto trace_length = [&](double r, double sigma) {
        return std::min(r + config.sigma_cutoff * sigma, scan.range_max);
    };
    Eigen::Vector2d lo = origin, hi = origin;
    for (std::size_t i = 0; i < scan.size(); ++i) {
        if (!scan.is_hit(i) && !scan.is_free(i)) continue;
        const bool hit = scan.is_hit(i);
        const double r = hit ? scan.ranges[i] : scan.range_max;
        const double sigma = hit ? beam_sigma(scan, i, config.default_sigma_m) : 0.0;
        const Eigen::Vector2d end = beam_end(scan, i, T_world_sensor, trace_length(r, sigma));
        lo = lo.cwiseMin(end);
        hi = hi.cwiseMax(end);
    }
    map.grow_to_include(lo, hi, config.growth_margin_cells);
    const GridGeometry& geometry = map.geometry();

    for (std::size_t i = 0; i < scan.size(); ++i) {
        const bool hit = scan.is_hit(i);
        if (!hit && !scan.is_free(i)) continue;
        if (!hit) {  // free up to range_max: a miss everywhere
            traverse_segment(geometry, origin, beam_end(scan, i, T_world_sensor, scan.range_max),
                             [&](CellIndex c, double, double) { map.at(c).misses += 1.0f; });
            continue;
        }
        const double r = scan.ranges[i];
        const double sigma = beam_sigma(scan, i, config.default_sigma_m);
        const double length = trace_length(r, sigma);
        // P(z <= d): a step at r for a sharp beam (the cell holding r takes the hit).
        auto cdf = [&](double d) {
            if (sigma > 0.0) return normal_cdf((d - r) / sigma);
            return d >= r ? 1.0 : 0.0;
        };
        const bool ends_at_r = length <= r;  // sharp beam (or r at range_max)
        const Eigen::Vector2d end = beam_end(scan, i, T_world_sensor, length);
        const CellIndex end_cell = geometry.cell_of(end);
        traverse_segment(geometry, origin, end, [&](CellIndex c, double enter_m, double exit_m) {
            // A sharp beam's trace stops at r, inside the cell holding r:
            // that cell takes the whole hit.
            const bool last = c == end_cell;
            const double f_in = cdf(enter_m);
            const double f_out = last && ends_at_r ? 1.0 : cdf(exit_m);
            ReflectionCounts& counts = map.at(c);
            counts.hits += static_cast<float>(f_out - f_in);   // eq. 5
            counts.misses += static_cast<float>(1.0 - f_out);  // eq. 6
        });
    }
}

}  // namespace monoscan::mapping

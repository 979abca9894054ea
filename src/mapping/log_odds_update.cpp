#include "mapping/log_odds_update.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "mapping/ray_casting.hpp"

namespace monoscan::mapping {

float log_odds_from_probability(double p) { return static_cast<float>(std::log(p / (1.0 - p))); }

double probability_from_log_odds(float log_odds) {
    return 1.0 - 1.0 / (1.0 + std::exp(static_cast<double>(log_odds)));
}

CellState cell_state(float log_odds, const MappingConfig& config) {
    if (log_odds == 0.0f) return CellState::kUnknown;
    const double p = probability_from_log_odds(log_odds);
    if (p >= config.occupied_thresh) return CellState::kOccupied;
    if (p <= config.free_thresh) return CellState::kFree;
    return CellState::kUnknown;
}

OccupancyGrid make_occupancy_grid(const MappingConfig& config) {
    config.validate();
    return OccupancyGrid(GridGeometry(config.resolution_m, Eigen::Vector2d::Zero(), 0, 0), 0.0f);
}

double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::numbers::sqrt2); }

Eigen::Vector2d beam_end(const RangeScan& scan, std::size_t i, const Pose2& T_world_sensor,
                         double range_m) {
    const double a = scan.angle(i);
    return T_world_sensor * Eigen::Vector2d(range_m * std::cos(a), range_m * std::sin(a));
}

double beam_sigma(const RangeScan& scan, std::size_t i, double default_sigma_m) {
    if (i < scan.sigmas.size() && std::isfinite(scan.sigmas[i]) && scan.sigmas[i] >= 0.0f)
        return scan.sigmas[i];
    return default_sigma_m;
}

LogOddsInserter::LogOddsInserter(const MappingConfig& config) : config_(config) {
    config_.validate();
    hit_ = log_odds_from_probability(config_.p_hit);
    miss_ = log_odds_from_probability(config_.p_miss);
    // w_free is needed for every cell within sigma_cutoff sigmas in front of an uncertain
    // end; a table keeps erfc out of the inner loop.
    constexpr int kSteps = 512;
    survival_.resize(kSteps + 2);
    survival_step_inv_ = kSteps / config_.sigma_cutoff;
    for (int i = 0; i <= kSteps + 1; ++i)
        survival_[i] = static_cast<float>(1.0 - normal_cdf(-i / survival_step_inv_));
}

void LogOddsInserter::insert(const RangeScan& scan, const Pose2& T_world_sensor,
                             OccupancyGrid& grid) {
    scan.validate();
    if (grid.geometry().resolution() != config_.resolution_m)
        throw std::invalid_argument("LogOddsInserter: grid resolution differs from config");
    const Eigen::Vector2d origin(T_world_sensor.x, T_world_sensor.y);

    // End points once per scan (the same arithmetic as beam_end), and the box that holds them,
    // so the grid grows at most once per scan.
    const double cos_t = std::cos(T_world_sensor.theta), sin_t = std::sin(T_world_sensor.theta);
    beams_.clear();
    Eigen::Vector2d lo = origin, hi = origin;
    for (std::size_t i = 0; i < scan.size(); ++i) {
        const bool hit = scan.is_hit(i);
        if (!hit && !scan.is_free(i)) continue;  // NaN or out of limits: no information
        const double r = hit ? scan.ranges[i] : scan.range_max;
        const double a = scan.angle(i);
        const double bx = r * std::cos(a), by = r * std::sin(a);
        const Eigen::Vector2d end(T_world_sensor.x + cos_t * bx - sin_t * by,
                                  T_world_sensor.y + sin_t * bx + cos_t * by);
        beams_.push_back({end, r, hit ? beam_sigma(scan, i, config_.default_sigma_m) : 0.0, hit});
        lo = lo.cwiseMin(end);
        hi = hi.cwiseMax(end);
    }
    // The memory limit, checked before any cell index is computed (a pose of 1e10 m would
    // overflow int cell coordinates) and before the grid grows.
    Eigen::Vector2d all_lo = lo, all_hi = hi;
    if (grid.geometry().cell_count() > 0) {
        const GridGeometry& g = grid.geometry();
        all_lo = all_lo.cwiseMin(g.origin());
        all_hi =
            all_hi.cwiseMax(g.origin() + g.resolution() * Eigen::Vector2d(g.width(), g.height()));
    }
    if (const std::string problem =
            map_extent_problem(all_lo.x(), all_lo.y(), all_hi.x(), all_hi.y(), config_);
        !problem.empty())
        throw std::invalid_argument(problem);
    grid.grow_to_include(lo, hi, config_.growth_margin_cells);
    if (!(marks_.geometry() == grid.geometry())) {
        marks_ = Grid<std::uint32_t>(grid.geometry(), 0u);
        scan_number_ = 0;
    }
    if (++scan_number_ == 0) {  // wrapped: forget old marks
        std::fill(marks_.cells().begin(), marks_.cells().end(), 0u);
        scan_number_ = 1;
    }
    const std::uint32_t mark = scan_number_;
    float* cells = grid.cells().data();
    std::uint32_t* marks = marks_.cells().data();
    const GridGeometry& geometry = grid.geometry();
    const int width = geometry.width();
    const float lo_clamp = static_cast<float>(config_.log_odds_min);
    const float hi_clamp = static_cast<float>(config_.log_odds_max);
    auto add = [&](std::size_t k, float delta) {
        marks[k] = mark;
        cells[k] = std::clamp(cells[k] + delta, lo_clamp, hi_clamp);
        if (cells[k] == 0.0f) cells[k] = delta > 0 ? 1e-6f : -1e-6f;  // 0 means unknown
    };
    const double half_cell = 0.5 * geometry.resolution();

    // Hits first, so a beam grazing a wall does not erase the wall another beam just marked.
    for (const Beam& b : beams_) {
        if (!b.hit) continue;
        const std::size_t k = geometry.offset(geometry.cell_of(b.end));
        if (marks[k] == mark) continue;
        // P(|z - r| < res/2) for z ~ N(r, sigma): the end point's mass inside its cell.
        const double w_hit =
            b.sigma_m > 0.0 ? std::erf(half_cell / (std::numbers::sqrt2 * b.sigma_m)) : 1.0;
        add(k, static_cast<float>(w_hit) * hit_);
    }
    // Then every beam's passed cells. A hit's end cell needs no test: the hit pass marked it.
    // Most visits (over 90 % for a dense camera scan) find the cell already marked by an
    // earlier beam, so that test comes first and is all the work they cost.
    for (const Beam& b : beams_) {
        const double r = b.range_m, sigma = b.sigma_m;
        const double sure_free_m = r - config_.sigma_cutoff * sigma;
        // The first visit of a cell in this scan: out of the traversal loop, so that loop stays
        // small enough to be inlined.
        auto first_visit = [&](std::size_t k, double exit_m) __attribute__((noinline)) {
            double w_free = 1.0;
            // P(z > exit) for z ~ N(r, sigma): evidence that the beam really passed the cell.
            if (exit_m > sure_free_m && sigma > 0.0) {
                // 1 - Phi((exit - r) / sigma), interpolated from the table (exit <= r here).
                const double t = std::clamp((r - exit_m) / sigma, 0.0, config_.sigma_cutoff) *
                                 survival_step_inv_;
                const auto i0 = static_cast<std::size_t>(t);
                const double f = t - static_cast<double>(i0);
                w_free = (1.0 - f) * survival_[i0] + f * survival_[i0 + 1];
            }
            add(k, static_cast<float>(w_free) * miss_);
        };
        traverse_segment(geometry, origin, b.end, [&](CellIndex c, double, double exit_m) {
            const std::size_t k = static_cast<std::size_t>(c.y) * static_cast<std::size_t>(width) +
                                  static_cast<std::size_t>(c.x);
            if (marks[k] != mark) first_visit(k, exit_m);
        });
    }
}

}  // namespace monoscan::mapping

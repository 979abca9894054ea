#include "mapping/config.hpp"

#include <cmath>
#include <sstream>

#include "core/config_check.hpp"

namespace monoscan::mapping {

namespace {
void require(bool ok, const char* field, const char* rule) {
    config_check::require(ok, "MappingConfig.", field, rule);
}
}  // namespace

void MappingConfig::validate() const {
    require(resolution_m > 0.0 && std::isfinite(resolution_m), "resolution_m", "must be > 0");
    require(growth_margin_cells >= 0, "growth_margin_cells", "must be >= 0");
    require(max_cells >= 1.0 && std::isfinite(max_cells), "max_cells", "must be >= 1");
    require(p_hit > 0.5 && p_hit < 1.0, "p_hit", "must be in (0.5, 1)");
    require(p_miss > 0.0 && p_miss < 0.5, "p_miss", "must be in (0, 0.5)");
    require(log_odds_min < 0.0, "log_odds_min", "must be < 0");
    require(log_odds_max > 0.0, "log_odds_max", "must be > 0");
    require(default_sigma_m >= 0.0 && std::isfinite(default_sigma_m), "default_sigma_m",
            "must be >= 0");
    require(sigma_cutoff > 0.0, "sigma_cutoff", "must be > 0");
    require(free_thresh > 0.0 && free_thresh < occupied_thresh && occupied_thresh < 1.0,
            "free_thresh/occupied_thresh", "need 0 < free_thresh < occupied_thresh < 1");
}

std::string map_extent_problem(double lo_x, double lo_y, double hi_x, double hi_y,
                               const MappingConfig& config) {
    const double w_m = hi_x - lo_x, h_m = hi_y - lo_y;
    const double margin = 2.0 * config.growth_margin_cells + 1.0;
    const double cells =
        (w_m / config.resolution_m + margin) * (h_m / config.resolution_m + margin);
    if (std::isfinite(cells) && cells <= config.max_cells) return "";
    std::ostringstream out;
    out.precision(3);
    out << "the map would span " << w_m << " x " << h_m << " m = " << cells << " cells at "
        << config.resolution_m << " m, more than the limit of " << config.max_cells << " cells";
    return out.str();
}

}  // namespace monoscan::mapping

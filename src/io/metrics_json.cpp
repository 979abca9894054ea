#include "io/metrics_json.hpp"

#include <cmath>
#include <cstddef>

namespace monoscan::io {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {
// JSON has no NaN/inf: write them as null.
json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json summary_json(const pipeline::ErrorSummary& s) {
    return {{"count", s.count},
            {"mean", number_or_null(s.mean)},
            {"median", number_or_null(s.median)},
            {"p90", number_or_null(s.p90)},
            {"max", number_or_null(s.max)}};
}

}  // namespace

json metrics_json(const pipeline::EvaluationResult& r, const pipeline::EvaluationConfig& config,
                  const fs::path& dataset, const fs::path& scans) {
    json j;
    j["dataset"] = dataset.string();
    j["scans"] = scans.string();
    j["frames"] = r.frames;
    j["columns"] = r.boundary_px.count;  // rays scored for the boundary error
    j["rays"] = r.rays;
    j["boundary_px_mean"] = number_or_null(r.boundary_px.mean);
    j["boundary_px_median"] = number_or_null(r.boundary_px.median);
    j["boundary_px_raw_mean"] = number_or_null(r.boundary_px_raw.mean);
    j["boundary_px_raw_median"] = number_or_null(r.boundary_px_raw.median);
    j["boundary_px_with_missed_mean"] = number_or_null(r.boundary_px_with_missed.mean);
    j["boundary_px_with_missed_median"] = number_or_null(r.boundary_px_with_missed.median);
    j["missed_row_px"] = config.missed_row_px;
    j["range_m_mean"] = number_or_null(r.range_m.mean);
    j["range_m_median"] = number_or_null(r.range_m.median);
    j["range_beams"] = r.range_m.count;
    j["range_max_m"] = config.range_max_m;
    j["patch_accuracy"] = number_or_null(r.patch_accuracy);
    j["patches"] = r.patches;
    j["confusion"] = {{r.confusion[0][0], r.confusion[0][1]},
                      {r.confusion[1][0], r.confusion[1][1]}};
    j["confusion_labels"] = {"traversable", "obstacle"};
    j["boundary_missed"] = r.boundary_missed;
    j["boundary_spurious"] = r.boundary_spurious;
    j["range_invalid"] = r.range_invalid;
    j["boundary_px"] = summary_json(r.boundary_px);
    j["boundary_px_raw"] = summary_json(r.boundary_px_raw);
    j["range_m"] = summary_json(r.range_m);
    if (r.thin_rays > 0) {
        j["thin_rays"] = r.thin_rays;
        j["thin_within_10cm"] =
            static_cast<double>(r.thin_rays_within_tol) / static_cast<double>(r.thin_rays);
    }
    // Where the error comes from: each group's share of the summed absolute errors.
    double px_total = 0.0, m_total = 0.0;
    for (const auto& g : r.groups) {
        px_total += g.boundary_px_sum;
        m_total += g.range_m_sum;
    }
    const auto share = [](double part, double total) {
        return total > 0.0 ? json(part / total) : json(nullptr);
    };
    json groups = json::array();
    for (std::size_t k = 0; k < pipeline::kRayGroups; ++k) {
        const auto& g = r.groups[k];
        const auto group = static_cast<pipeline::RayGroup>(k);
        // Missed rays have no boundary error in pixels.
        const json px_share = group == pipeline::RayGroup::kMissed
                                  ? json(nullptr)
                                  : share(g.boundary_px_sum, px_total);
        groups.push_back({{"group", pipeline::ray_group_name(group)},
                          {"rays", g.rays},
                          {"boundary_px_sum", g.boundary_px_sum},
                          {"boundary_px_share", px_share},
                          {"range_beams", g.range_beams},
                          {"range_m_sum", g.range_m_sum},
                          {"range_share", share(g.range_m_sum, m_total)}});
    }
    j["error_groups"] = groups;
    j["error_groups_px"] = {{"near", config.near_px}, {"far", config.far_px}};
    return j;
}

}  // namespace monoscan::io

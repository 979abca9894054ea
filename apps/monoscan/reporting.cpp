// The terminal tables of the PixelLaser jobs: eval's metrics and the feature study.

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <string>

#include "io/text.hpp"
#include "jobs.hpp"

namespace monoscan::cli {
using nlohmann::json;

namespace {
// The feature study prints its best search settings only (the grid has 45).
constexpr std::size_t kSearchRowsShown = 15;

std::string fixed(double v, int digits) {
    if (!std::isfinite(v)) return "n/a";
    std::ostringstream s;
    s << std::fixed << std::setprecision(digits) << v;
    return s.str();
}

// "error by ray group": each group's rays and share of the summed boundary and range errors.
void print_error_groups(std::ostream& out, const json& m) {
    if (!m.contains("error_groups")) return;
    const std::string near = fixed(m.at("error_groups_px").at("near").get<double>(), 0);
    const std::string far = fixed(m.at("error_groups_px").at("far").get<double>(), 0);
    const auto label = [&](const std::string& group) -> std::string {
        if (group == "within") return "within " + near + " px";
        if (group == "near") return near + "-" + far + " px";
        if (group == "short_stop") return "stopped > " + far + " px short";
        if (group == "run_past") return "ran > " + far + " px past";
        if (group == "thin") return "thin legs";
        return "no boundary found";
    };
    const auto percent = [](const json& v) {
        return v.is_null() ? std::string("  -") : fixed(100 * v.get<double>(), 0) + " %";
    };
    out << "error by ray group     rays    share of boundary / range error\n";
    for (const json& g : m.at("error_groups")) {
        out << "  " << std::left << std::setw(21) << label(g.at("group").get<std::string>())
            << std::right << std::setw(6) << g.at("rays").get<std::size_t>() << "    "
            << std::setw(5) << percent(g.at("boundary_px_share")) << " / " << std::setw(5)
            << percent(g.at("range_share")) << "\n";
    }
}
}  // namespace

void print_metrics(std::ostream& out, const json& m) {
    const auto num = [&](const char* key, double scale, int digits) {
        const json& v = m.at(key);
        return v.is_null() ? std::string("n/a") : fixed(v.get<double>() * scale, digits);
    };
    out << "frames                 " << m.at("frames") << "\n"
        << "rays scored            " << m.at("columns") << " (missed " << m.at("boundary_missed")
        << ", spurious " << m.at("boundary_spurious") << ")\n"
        << "boundary error px      mean " << num("boundary_px_mean", 1, 2) << "  median "
        << num("boundary_px_median", 1, 2) << "  (before snapping: mean "
        << num("boundary_px_raw_mean", 1, 2) << ", median " << num("boundary_px_raw_median", 1, 2)
        << ")\n";
    if (m.contains("boundary_px_with_missed_mean"))
        out << "  with missed rays     mean " << num("boundary_px_with_missed_mean", 1, 2)
            << "  median " << num("boundary_px_with_missed_median", 1, 2)
            << "  (a missed boundary scored at the horizon, row "
            << fixed(m.at("missed_row_px").get<double>(), 0) << ")\n";
    out << "range error cm         mean " << num("range_m_mean", 100, 1) << "  median "
        << num("range_m_median", 100, 1) << "  over " << m.at("range_beams")
        << " beams within range_max " << m.at("range_max_m") << " m\n";
    if (m.contains("range_m_rmse"))
        out << "range rmse m           " << num("range_m_rmse", 1, 3) << "  over "
            << m.at("range_rmse_beams") << " beams (+inf as range_max); within 1 / 2 sigma "
            << num("range_within_1sigma", 100, 1) << " / " << num("range_within_2sigma", 100, 1)
            << " % of " << m.at("range_sigma_beams") << "\n";
    out << "patch accuracy         " << num("patch_accuracy", 100, 1) << " % of " << m.at("patches")
        << " patches\n";
    const auto& c = m.at("confusion");
    out << "confusion (rows true)  trav->trav " << c[0][0] << "  trav->obst " << c[0][1]
        << "  obst->trav " << c[1][0] << "  obst->obst " << c[1][1] << "\n";
    if (m.contains("thin_within_10cm"))
        out << "thin rays within 10 cm " << num("thin_within_10cm", 100, 1) << " % of "
            << m.at("thin_rays") << "\n";
    print_error_groups(out, m);
}

void print_feature_study(std::ostream& out, const pipeline::FeatureStudy& study) {
    out << "PixelLaser 2.2 feature study: " << study.train_patches << " training patches, "
        << study.test_patches << " test patches; hue, saturation and value "
        << (study.hsv_smoothing > 1 ? "after a " + std::to_string(study.hsv_smoothing) + "x" +
                                          std::to_string(study.hsv_smoothing) + " smoothing"
                                    : std::string("per pixel"))
        << "\n\n";
    const auto table = [&](const char* title, const std::vector<pipeline::FeatureScore>& rows) {
        out << title << "\n    AUC   accuracy  feature(s)\n";
        for (const auto& r : rows) {
            out << "  " << fixed(r.auc, 4) << "  " << std::setw(6) << fixed(100 * r.accuracy, 1)
                << " %  ";
            for (std::size_t i = 0; i < r.features.size(); ++i)
                out << (i ? " + " : "") << features::feature_name(r.features[i]);
            out << "\n";
        }
        out << "\n";
    };
    out << "AUC: the chance that a floor patch scores above an obstacle patch (ranks the sets);\n"
           "accuracy: patches classified right at the paper's threshold, 0.8 (its measure)\n\n";
    table("Single features, best first", study.singles);
    table("Pairs, best first", study.pairs);
    table(
        "Forward selection from the best pair (each row adds the feature that raises the AUC "
        "most)",
        study.forward);
    if (!study.candidates.empty()) {
        out << "The sets chosen between: where the forward selection from each of the "
            << pipeline::FeatureStudy::kForwardStarts
            << " best pairs ends,\nscored by their best search setting's error on the test "
               "frames and back (two-fold, px;\nthe table below); * = suggested\n";
        for (std::size_t c = 0; c < study.candidates.size(); ++c) {
            const auto& r = study.candidates[c];
            out << (c == study.chosen_candidate ? "  * " : "    ") << std::setw(6)
                << fixed(r.search_error_px, 2) << "  ";
            for (std::size_t i = 0; i < r.features.size(); ++i)
                out << (i ? " + " : "") << features::feature_name(r.features[i]);
            out << "\n";
        }
        out << "\n";
    }
    const std::string suggestion = suggested_features(study);
    if (!study.search.empty()) {
        out << "Where a column's search stops and how far it snaps (train --confirm, --threshold,\n"
               "--thin-contrast, --side-contrast, --snap-radius), with "
            << suggestion
            << ":\n  searches of the test frames and back (two-fold), best first; mean boundary "
               "error\n  per ray, a missed boundary counted at the top row; thin, side 0 = off\n"
               "  error px  missed  spurious  confirm  threshold  thin  side  snap px\n";
        const std::size_t shown = std::min<std::size_t>(study.search.size(), kSearchRowsShown);
        for (std::size_t i = 0; i < shown; ++i) {
            const auto& r = study.search[i];
            out << "  " << std::setw(8) << fixed(r.mean_error_px, 2) << "  " << std::setw(6)
                << r.missed << "  " << std::setw(8) << r.spurious << "  " << std::setw(7)
                << r.confirm_patches << "  " << std::setw(9) << fixed(r.threshold, 2) << "  "
                << std::setw(4) << fixed(r.thin_min_contrast, 0) << "  " << std::setw(4)
                << fixed(r.side_min_contrast, 0) << "  " << std::setw(7) << r.snap_radius_px
                << "\n";
        }
        if (shown < study.search.size())
            out << "  (" << study.search.size() - shown << " more settings not shown)\n";
        out << "  (" << study.search.front().rays << " rays with a true boundary)\n\n";
    }
    if (!study.augment_scores.empty()) {
        out << "Brightness augmentation (train --augment-gain; the best setting's error, the study "
               "run each way):\n ";
        for (const auto& a : study.augment_scores) {
            out << (&a == &study.augment_scores.front() ? " " : ", ")
                << (a.gain == 1.0 ? std::string("off") : io::format_number(a.gain)) << " "
                << fixed(a.search_error_px, 2) << " px";
        }
        out << "; the tables above are "
            << (study.augment_gain == 1.0 ? std::string("without it")
                                          : "with " + io::format_number(study.augment_gain))
            << "\n\n";
    }
    if (!study.lightmap_scores.empty()) {
        out << "Illumination normalisation (train --lightmap; the best setting's error, the study "
               "run each way):\n ";
        for (const auto& a : study.lightmap_scores) {
            out << (&a == &study.lightmap_scores.front() ? " " : ", ")
                << (a.strength == 0.0 ? std::string("off") : io::format_number(a.strength)) << " "
                << fixed(a.search_error_px, 2) << " px";
        }
        out << "; the tables above are "
            << (study.lightmap_strength == 0.0
                    ? std::string("without it")
                    : "with " + io::format_number(study.lightmap_strength))
            << "\n\n";
    }
    if (!suggestion.empty()) {
        out << (study.given.empty() ? "To train on the suggested set" : "To train on the given set")
            << ": monoscan train --features " << suggestion;
        if (!study.search.empty()) {
            const auto& best = study.search.front();
            out << " --confirm " << best.confirm_patches << " --threshold "
                << fixed(best.threshold, 2) << " --snap-radius " << best.snap_radius_px;
            if (best.thin_min_contrast > 0.0)
                out << " --thin-contrast " << io::format_number(best.thin_min_contrast);
            if (best.side_min_contrast > 0.0)
                out << " --side-contrast " << io::format_number(best.side_min_contrast);
            if (study.floor_reference_rows > 0)
                out << " --floor-rows " << study.floor_reference_rows;
            if (study.beam_edges) out << " --beam-edges";
            if (study.grow_floor_references) out << " --grow-references";
        }
        if (study.hsv_smoothing != features::FeatureSet{}.hsv_smoothing)
            out << " --hsv-smoothing " << study.hsv_smoothing;
        if (study.augment_gain != pipeline::PixelLaserConfig{}.augment_gain)
            out << " --augment-gain " << io::format_number(study.augment_gain);
        if (study.lightmap_strength != pipeline::PixelLaserConfig{}.lightmap_strength)
            out << " --lightmap " << io::format_number(study.lightmap_strength);
        out << " ...\n";
    }
}

}  // namespace monoscan::cli

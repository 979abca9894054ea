#include "pipeline/evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "scan/boundary_to_scan.hpp"
#include "segment/mask_boundary.hpp"

namespace monoscan::pipeline {
namespace {
constexpr float kInf = std::numeric_limits<float>::infinity();

void require(bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("ScanEvaluator::add_frame: " + what);
}

// The group of a ray with a true boundary (found_row NaN: none found).
RayGroup ray_group(float found_row, float true_row, bool thin, const EvaluationConfig& config) {
    if (thin) return RayGroup::kThin;
    if (!std::isfinite(found_row)) return RayGroup::kMissed;
    const float error = found_row - true_row;
    if (std::abs(error) <= config.near_px) return RayGroup::kWithin;
    if (error > config.far_px) return RayGroup::kShortStop;
    if (error < -config.far_px) return RayGroup::kRunPast;
    return RayGroup::kNear;
}
}  // namespace

void EvaluationConfig::validate() const {
    if (!(range_max_m > 0.0)) throw std::invalid_argument("EvaluationConfig.range_max_m <= 0");
    if (!(thin_tolerance_m >= 0.0))
        throw std::invalid_argument("EvaluationConfig.thin_tolerance_m < 0");
    if (!(near_px >= 0.0 && far_px >= near_px))
        throw std::invalid_argument("EvaluationConfig: needs 0 <= near_px <= far_px");
    if (!(missed_row_px >= 0.0)) throw std::invalid_argument("EvaluationConfig.missed_row_px < 0");
}

ColumnReference reference_from_mask(const Mask& mask, const CameraModel& camera,
                                    double range_max_m) {
    if (mask.width != camera.width || mask.height != camera.height)
        throw std::invalid_argument("reference_from_mask: mask is " + std::to_string(mask.width) +
                                    "x" + std::to_string(mask.height) + ", camera is " +
                                    std::to_string(camera.width) + "x" +
                                    std::to_string(camera.height));
    ColumnReference ref;
    ref.boundary_row = segment::boundary_from_mask(mask);
    ref.floor_range_m.resize(ref.boundary_row.size());
    for (int col = 0; col < mask.width; ++col) {
        const float row = ref.boundary_row[static_cast<std::size_t>(col)];
        float range = std::numeric_limits<float>::quiet_NaN();
        if (std::isfinite(row)) {
            const double r = scan::boundary_range(camera, col, row);
            range = r > range_max_m ? kInf : static_cast<float>(r);
        } else if (mask.at(mask.height - 1, col) == Mask::kTraversable) {
            // No boundary although the column starts on floor: the floor runs to the top, or
            // the first non-floor pixel is unknown. Only the former is "nothing in range".
            bool unknown = false;
            for (int r = mask.height - 1; r >= 0 && !unknown; --r)
                unknown = mask.at(r, col) == Mask::kUnknown;
            if (!unknown) range = kInf;
        }
        ref.floor_range_m[static_cast<std::size_t>(col)] = range;
    }
    return ref;
}

ErrorSummary summarize_abs(std::span<const float> errors) {
    ErrorSummary s;
    std::vector<double> abs_errors;
    abs_errors.reserve(errors.size());
    for (const float e : errors)
        if (std::isfinite(e)) abs_errors.push_back(std::abs(static_cast<double>(e)));
    s.count = abs_errors.size();
    if (abs_errors.empty()) return s;
    std::sort(abs_errors.begin(), abs_errors.end());
    double sum = 0.0;
    for (const double e : abs_errors) sum += e;
    const std::size_t n = abs_errors.size();
    s.mean = sum / static_cast<double>(n);
    s.median = n % 2 == 1 ? abs_errors[n / 2] : 0.5 * (abs_errors[n / 2 - 1] + abs_errors[n / 2]);
    s.p90 = abs_errors[std::min(n - 1, static_cast<std::size_t>(0.9 * static_cast<double>(n)))];
    s.max = abs_errors.back();
    return s;
}

const char* ray_group_name(RayGroup group) {
    switch (group) {
        case RayGroup::kWithin:
            return "within";
        case RayGroup::kNear:
            return "near";
        case RayGroup::kShortStop:
            return "short_stop";
        case RayGroup::kRunPast:
            return "run_past";
        case RayGroup::kThin:
            return "thin";
        case RayGroup::kMissed:
            return "missed";
    }
    return "?";
}

ScanEvaluator::ScanEvaluator(EvaluationConfig config) : config_(config) { config_.validate(); }

void ScanEvaluator::add_frame(const FrameScanEval& f) {
    const std::size_t beams = f.columns.size();
    require(f.found_row.size() == beams, "found_row size differs from columns");
    require(f.found_range_m.size() == beams, "found_range_m size differs from columns");
    require(f.found_row_raw.empty() || f.found_row_raw.size() == beams,
            "found_row_raw size differs from columns");
    require(f.true_range_m.size() == f.true_row.size(), "true_range_m size differs from true_row");
    require(f.thin.empty() || f.thin.size() == f.true_row.size(),
            "thin size differs from true_row");
    ++acc_.frames;
    acc_.rays += beams;
    for (std::size_t i = 0; i < beams; ++i) {
        const int col = f.columns[i];
        require(col >= 0 && static_cast<std::size_t>(col) < f.true_row.size(),
                "column " + std::to_string(col) + " outside the truth");
        const auto c = static_cast<std::size_t>(col);
        // PixelLaser 3.2: pixels per ray, before conversion to distance.
        const float true_row = f.true_row[c];
        const float found_row = f.found_row[i];
        const bool thin = !f.thin.empty() && f.thin[c] != 0;
        RayGroupTotals* group = nullptr;  // rays with a true boundary only
        if (std::isfinite(true_row)) {
            group = &acc_.groups[static_cast<std::size_t>(
                ray_group(found_row, true_row, thin, config_))];
            ++group->rays;
            if (std::isfinite(found_row)) {
                const float error = found_row - true_row;
                acc_.boundary_errors_px.push_back(error);
                with_missed_errors_px_.push_back(error);
                group->boundary_px_sum += std::abs(static_cast<double>(error));
            } else {
                ++acc_.boundary_missed;
                with_missed_errors_px_.push_back(static_cast<float>(config_.missed_row_px) -
                                                 true_row);
            }
            if (!f.found_row_raw.empty() && std::isfinite(f.found_row_raw[i]))
                raw_errors_px_.push_back(f.found_row_raw[i] - true_row);
        } else if (std::isfinite(found_row)) {
            ++acc_.boundary_spurious;
        }
        // PixelLaser 3.3: range error over beams whose true range is within range_max.
        const float true_range = f.true_range_m[c];
        if (!std::isfinite(true_range) || true_range > config_.range_max_m) continue;
        float found_range = f.found_range_m[i];
        if (std::isnan(found_range)) {
            ++acc_.range_invalid;
            continue;
        }
        // +inf claims "nothing before range_max": score it as range_max.
        found_range = std::min(found_range, static_cast<float>(config_.range_max_m));
        const float error = found_range - true_range;
        acc_.range_errors_m.push_back(error);
        if (group != nullptr) {
            ++group->range_beams;
            group->range_m_sum += std::abs(static_cast<double>(error));
        }
        if (thin) {
            ++acc_.thin_rays;
            if (std::abs(error) <= config_.thin_tolerance_m) ++acc_.thin_rays_within_tol;
        }
    }
}

void ScanEvaluator::add_patches(std::span<const PatchOutcome> patches) {
    for (const auto& p : patches)
        ++acc_.confusion[p.truly_traversable ? 0 : 1][p.predicted_traversable ? 0 : 1];
    acc_.patches += patches.size();
}

EvaluationResult ScanEvaluator::result() const {
    EvaluationResult r = acc_;
    r.boundary_px = summarize_abs(r.boundary_errors_px);
    r.boundary_px_raw = summarize_abs(raw_errors_px_);
    r.boundary_px_with_missed = summarize_abs(with_missed_errors_px_);
    r.range_m = summarize_abs(r.range_errors_m);
    if (r.patches > 0)
        r.patch_accuracy = static_cast<double>(r.confusion[0][0] + r.confusion[1][1]) /
                           static_cast<double>(r.patches);
    return r;
}

}  // namespace monoscan::pipeline

#include "pipeline/scan_confidence.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "classify/knn_classifier.hpp"
#include "segment/column_search.hpp"

namespace monoscan::pipeline {

void ScanConfidenceConfig::validate() const {
    const auto fail = [](const std::string& field, const std::string& why) {
        throw std::invalid_argument("ScanConfidenceConfig." + field + ": " + why);
    };
    if (sample_columns < 1) fail("sample_columns", "must be >= 1");
    if (!(margin_full_ln > 0.0) || !std::isfinite(margin_full_ln))
        fail("margin_full_ln", "must be finite and > 0");
    if (!(novelty_quantile > 0.0 && novelty_quantile <= 1.0))
        fail("novelty_quantile", "must be in (0, 1]");
    if (!(novelty_factor > 0.0) || !std::isfinite(novelty_factor))
        fail("novelty_factor", "must be finite and > 0");
    if (!(min_confidence >= 0.0 && min_confidence <= 1.0))
        fail("min_confidence", "must be in [0, 1]");
    if (max_training_samples < 1) fail("max_training_samples", "must be >= 1");
}

namespace {

// Leave-one-out mean distance of each (strided) sample of one class to its N nearest samples of
// the same class. The classifier holds every sample and takes N + 1 neighbours: the sample
// itself is the nearest (distance 0), so the mean over the N + 1 times (N + 1) / N is the mean
// over the N others, exactly.
void leave_one_out(const classify::KnnRatioClassifier& clf, const std::vector<float>& samples,
                   int dims, bool traversable, std::size_t max_samples, std::vector<double>& out) {
    const std::size_t n = samples.size() / static_cast<std::size_t>(dims);
    if (n < 2) return;  // no other sample to be near
    const auto k = static_cast<double>(
        std::min<std::size_t>(static_cast<std::size_t>(clf.config().neighbors), n));
    const std::size_t stride = std::max<std::size_t>(1, (n + max_samples - 1) / max_samples);
    for (std::size_t i = 0; i < n; i += stride) {
        const classify::KnnScore s =
            clf.score_details(&samples[i * static_cast<std::size_t>(dims)]);
        out.push_back((traversable ? s.d_trav : s.d_untrav) * k / (k - 1.0));
    }
}

double quantile(std::vector<double> values, double q) {
    if (values.empty()) return 0.0;
    const auto at =
        static_cast<std::size_t>(std::clamp(std::ceil(q * static_cast<double>(values.size())) - 1.0,
                                            0.0, static_cast<double>(values.size() - 1)));
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(at),
                     values.end());
    return values[at];
}

}  // namespace

ScanConfidenceMeter::ScanConfidenceMeter(const PixelLaserModel& model, const CameraModel& camera,
                                         const ScanConfidenceConfig& config)
    : config_(config), width_(camera.width), height_(camera.height) {
    config.validate();
    model.validate();
    camera.validate();
    classify::KnnConfig knn = model.config.knn;
    knn.neighbors += 1;  // the sample itself and its N others
    const classify::KnnRatioClassifier clf =
        model.standardization
            ? classify::KnnRatioClassifier(model.traversable, model.untraversable, model.dims, knn,
                                           *model.standardization)
            : classify::KnnRatioClassifier(model.traversable, model.untraversable, model.dims, knn);
    std::vector<double> distances;
    leave_one_out(clf, model.traversable, model.dims, true, config.max_training_samples, distances);
    leave_one_out(clf, model.untraversable, model.dims, false, config.max_training_samples,
                  distances);
    training_distance_ = quantile(std::move(distances), config.novelty_quantile);
}

ScanConfidence ScanConfidenceMeter::assess(const PixelLaserScanner& scanner,
                                           const PixelLaserScanner::Result& result) const {
    ScanConfidence c;
    const segment::Boundary& b = result.boundary;
    const std::size_t beams = b.size();
    if (beams == 0) return c;

    const int s = scanner.config().search.patch_size;
    const double t = scanner.config().knn.threshold;
    const int top = std::max(scanner.config().search.top_row, scanner.layout().horizon_row);
    // A patch's distance to the training set beyond this is novel (0: a training set of exact
    // duplicates; then any distance above 0 is).
    const double novel_beyond = config_.novelty_factor * training_distance_;
    const auto take = static_cast<std::size_t>(config_.sample_columns);
    const std::size_t columns = std::min(take, beams);
    double margin_sum = 0.0;
    std::size_t novel = 0, decided = 0;
    for (std::size_t j = 0; j < columns; ++j) {
        // Evenly over the beams, centred in their slices.
        const std::size_t i = beams <= take ? j : (2 * j + 1) * beams / (2 * take);
        const int x = segment::patch_left(b.columns[i], width_, s);
        const float row = b.rows[i];
        // Decided: a boundary was found, or the search reached the horizon and the patch just
        // above it, where the camera sees no floor, is not called floor. Floor above the horizon
        // says the frame is not what the model and mounting expect (a black frame scores floor
        // everywhere; a camera pitched up from its file sees floor beyond its believed horizon).
        // Without a patch row above the horizon there is nothing to check it against.
        if (std::isfinite(row) || top < s || scanner.patch_details(x, top - s).score < t) ++decided;
        // The search's own patch rows, from the bottom up: every patch below the boundary (they
        // were called floor) and the first one above it (called obstacle); a column without a
        // boundary was floor up to the top of its search region.
        for (int y = height_ - s; y >= top; y -= s) {
            const bool below = !std::isfinite(row) || static_cast<float>(y) >= row;
            if (!below && static_cast<float>(y + s) > row) continue;  // straddles the boundary
            const classify::KnnScore k = scanner.patch_details(x, y);
            const double ratio = k.score > 0.0 ? k.score / t : 0.0;
            // ln(score / t): > 0 says floor; an infinite score (d_trav = 0) says floor fully.
            const double ln_ratio =
                std::isfinite(ratio) ? std::log(std::max(ratio, 1e-12)) : config_.margin_full_ln;
            const double m = below ? ln_ratio : -ln_ratio;
            margin_sum += std::clamp(m / config_.margin_full_ln, 0.0, 1.0);
            if (std::min(k.d_trav, k.d_untrav) > novel_beyond) ++novel;
            ++c.patches;
            if (!below) break;  // the patch above the boundary: the search stopped there
        }
    }
    c.decided = static_cast<double>(decided) / static_cast<double>(columns);
    if (c.patches == 0) return c;
    const auto n = static_cast<double>(c.patches);
    c.margin = margin_sum / n;
    c.familiar = 1.0 - static_cast<double>(novel) / n;
    c.confidence = std::clamp(c.decided * c.margin * c.familiar, 0.0, 1.0);
    return c;
}

std::size_t withhold_unseen_free_space(RangeScan& scan, double confidence, double min_confidence) {
    if (confidence >= min_confidence) return 0;
    std::size_t changed = 0;
    for (float& r : scan.ranges) {
        if (r == INFINITY) {
            r = NAN;
            ++changed;
        }
    }
    return changed;
}

}  // namespace monoscan::pipeline

// Beyond the paper: the column search's raw row offset (segment::ColumnSearchConfig::
// raw_offset_px), measured on the training frames: the median of true - raw, or the offset whose
// snapped rows fit the frames better when a sign test over the frames says so.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

#include "features/patch_features.hpp"
#include "pipeline/pixellaser.hpp"
#include "pipeline/pixellaser_steps.hpp"
#include "segment/raw_rays.hpp"

namespace monoscan::pipeline::detail {

namespace {

constexpr int kRawOffsetColumns = 64;  // columns per training frame that measure the offset
// The offset fitted to the snapped rows (fit_offset_to_snapped_rows): searched within +- reach
// of the median in steps, tried only with at least this many training frames that have rays,
// and taken only when the sign test over the frames gives at most this probability.
constexpr double kOffsetFitReachPx = 8.0;
constexpr double kOffsetFitStepPx = 0.5;
constexpr int kOffsetFitMinFrames = 5;
constexpr double kOffsetFitSignificance = 0.05;

// One training frame's rays (segment::collect_raw_rays), searched only below the frame's
// search_top_row (its horizon), as its scans will search. Searched up to the top row instead, a
// ray that runs past the horizon finds a row above it that is no floor boundary, and its true -
// raw pulls the median up (by 3-4 px on the hall's one-frame models; docs/results.md, "Raw
// offset below the horizon").
struct FrameRays {
    const LabelledFrame* frame = nullptr;
    int top_row = 0;  // the search region's top, which a moved row cannot pass (as in a scan)
    segment::RawRays rays;
};

// Sum of |snapped row - true row| over a frame's rays, each raw row moved by `offset` (inside
// the search region) and snapped as the model's scans snap it. `moved` is scratch.
double snapped_error(const FrameRays& f, double offset, const segment::ColumnSearchConfig& search,
                     segment::Boundary& moved) {
    const segment::RawRays& r = f.rays;
    moved.columns = r.columns;
    moved.raw_rows.resize(r.raw.size());
    for (std::size_t i = 0; i < r.raw.size(); ++i)
        moved.raw_rows[i] = static_cast<float>(
            std::clamp(r.raw[i] + offset, static_cast<double>(f.top_row), f.frame->bgr.rows - 1.0));
    if (search.snap_to_edge)
        segment::snap_boundary(f.frame->bgr, search.snap_radius_px, search.snap_min_gradient,
                               search.snap_edge, moved);
    else
        moved.rows = moved.raw_rows;
    double sum = 0.0;
    for (std::size_t i = 0; i < r.raw.size(); ++i)
        sum += std::abs(static_cast<double>(moved.rows[i]) - r.truth[i]);
    return sum;
}

// P(X >= wins) for X ~ Binomial(n, 1/2): the one-sided sign test.
double sign_test_p(int wins, int n) {
    double p = 0.0;
    for (int k = wins; k <= n; ++k)
        p += std::exp(std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0) -
                      n * std::log(2.0));
    return p;
}

// The training frames' rays (frames without any are left out), with every ray's true - raw
// appended to `offsets`.
std::vector<FrameRays> collect_raw_rays(const PixelLaserModel& model,
                                        const std::vector<LabelledFrame>& frames,
                                        std::vector<double>& offsets) {
    const classify::KnnRatioClassifier classifier = make_classifier(model);
    features::PatchFeatureExtractor extractor(model.config.features);
    std::vector<FrameRays> out;
    for (const LabelledFrame& f : frames) {
        segment::ColumnSearchConfig below = model.config.search;
        // The searcher clamps the region's top to leave at least one patch.
        below.top_row = std::max(below.top_row, f.search_top_row);
        extractor.prepare(f.bgr);
        FrameRays r;
        r.frame = &f;
        r.top_row = std::min(below.top_row, f.bgr.rows - below.patch_size);
        r.rays = segment::collect_raw_rays(f.bgr, f.boundary_row, extractor, classifier, below,
                                           kRawOffsetColumns);
        for (std::size_t i = 0; i < r.rays.raw.size(); ++i)
            offsets.push_back(static_cast<double>(r.rays.truth[i]) - r.rays.raw[i]);
        if (!r.rays.raw.empty()) out.push_back(std::move(r));
    }
    return out;
}

// The raw row is snapped afterwards, so the median is not always the offset whose snapped rows
// fit best. Among the median +- kOffsetFitReachPx, the one with the least snapped error over
// the rays replaces it only when it fits better on clearly more frames than it fits worse (a
// one-sided sign test over the frames): with one frame, or a few, the best fit follows that
// frame's edges and the median stays (docs/results.md, "Raw offset fitted to the snapped rows").
double fit_offset_to_snapped_rows(const std::vector<FrameRays>& rays, double median,
                                  const segment::ColumnSearchConfig& snap) {
    if (static_cast<int>(rays.size()) < kOffsetFitMinFrames) return median;
    segment::Boundary moved;
    double best = median, best_error = std::numeric_limits<double>::infinity();
    const int steps = static_cast<int>(std::lround(kOffsetFitReachPx / kOffsetFitStepPx));
    for (int k = -steps; k <= steps; ++k) {
        const double o = median + k * kOffsetFitStepPx;
        double error = 0.0;
        for (const FrameRays& r : rays) error += snapped_error(r, o, snap, moved);
        // Ties go to the offset nearer the median.
        if (error < best_error ||
            (error == best_error && std::abs(o - median) < std::abs(best - median))) {
            best_error = error;
            best = o;
        }
    }
    if (best == median) return median;
    int better = 0, worse = 0;
    for (const FrameRays& r : rays) {
        const double with_best = snapped_error(r, best, snap, moved);
        const double with_median = snapped_error(r, median, snap, moved);
        if (with_best < with_median) ++better;
        if (with_best > with_median) ++worse;
    }
    return sign_test_p(better, better + worse) <= kOffsetFitSignificance ? best : median;
}

}  // namespace

std::vector<double> measure_raw_offsets(const features::FeatureSet& set,
                                        const std::vector<LabelledFrame>& frames,
                                        const std::vector<OffsetSetting>& settings) {
    features::PatchFeatureExtractor extractor(set);
    std::vector<std::vector<double>> offsets(settings.size());
    for (const LabelledFrame& f : frames) {
        extractor.prepare(f.bgr);
        for (std::size_t k = 0; k < settings.size(); ++k)
            segment::collect_raw_offsets(f.bgr, f.boundary_row, extractor, *settings[k].classifier,
                                         settings[k].search, kRawOffsetColumns, offsets[k]);
    }
    std::vector<double> medians;
    for (auto& o : offsets) medians.push_back(segment::median_offset(std::move(o)));
    return medians;
}

// Training's raw offset: the median of true - raw over the training frames' rays, or the
// offset fitted to their snapped rows when the frames agree on it.
double measure_raw_offset(const PixelLaserModel& model, const std::vector<LabelledFrame>& frames) {
    std::vector<double> offsets;
    const std::vector<FrameRays> rays = collect_raw_rays(model, frames, offsets);
    const double median = segment::median_offset(std::move(offsets));
    if (!model.config.fit_raw_offset) return median;
    return fit_offset_to_snapped_rows(rays, median, model.config.search);
}

}  // namespace monoscan::pipeline::detail

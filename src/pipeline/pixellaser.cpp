#include "pipeline/pixellaser.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>

#include <tbb/parallel_for.h>

#include "camera/noise.hpp"
#include "classify/roc_auc.hpp"
#include "pipeline/illumination.hpp"

namespace monoscan::pipeline {

namespace {

void check_frame(const LabelledFrame& f, std::size_t index) {
    const std::string where = "training frame " + std::to_string(index) + ": ";
    if (f.bgr.empty() || f.bgr.type() != CV_8UC3) {
        throw std::invalid_argument(where + "the image must be a non-empty 8-bit BGR image");
    }
    if (f.boundary_row.size() != static_cast<std::size_t>(f.bgr.cols)) {
        throw std::invalid_argument(where + "the boundary has " +
                                    std::to_string(f.boundary_row.size()) +
                                    " columns but the image is " + std::to_string(f.bgr.cols) +
                                    " pixels wide (mask of the wrong size?)");
    }
}

// Per-frame seed: frames are sampled independently of how many patches earlier frames had.
std::uint64_t frame_seed(std::uint64_t seed, std::size_t index) {
    std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (index + 1);  // splitmix64
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

constexpr std::uint64_t kNoiseStream = 0x6e6f697365ull;  // "noise": the added noise's seeds

// The two-fold error of a search study's best setting (its first; HUGE_VAL when it has none):
// what the study's choices of feature set and augmentation compare.
double best_error(const std::vector<SearchSettingScore>& search) {
    return search.empty() ? HUGE_VAL : search.front().mean_error_px;
}

struct Samples {
    std::vector<float> trav, untrav;
};

// The gains of PixelLaserConfig::augment_gain's copies of a frame, the frame itself first.
std::vector<double> augment_gains(double augment_gain) {
    std::vector<double> gains = {1.0};
    if (augment_gain == 1.0) return gains;
    for (const double step : PixelLaserConfig::kAugmentSteps)
        gains.push_back(std::pow(augment_gain, step));
    return gains;
}

// PixelLaser 2.1 + 2.2: features of the sampled patches of each frame. With augment_gain, each
// frame is sampled again for each gain, scaled, as a further frame would be: copy k of frame i
// samples its own patches as frame k * n + i of a longer list (n frames), so the copies add
// patches at other places too. The unscaled frames come first and sample exactly as without.
// With keep_noise, the darker copies get back the noise that scaling took out of them
// (camera::darken_keeping_noise, at the frame's own estimated noise).
Samples sample_features(const std::vector<LabelledFrame>& frames, const features::FeatureSet& set,
                        int patch_size, int per_group, double augment_gain, bool keep_noise,
                        std::uint64_t seed) {
    if (frames.empty()) throw std::invalid_argument("training data: no frames");
    for (std::size_t i = 0; i < frames.size(); ++i) check_frame(frames[i], i);
    features::PatchFeatureExtractor extractor(set);
    std::vector<float> f(static_cast<std::size_t>(set.dims()));
    const std::vector<double> gains = augment_gains(augment_gain);
    std::vector<std::optional<cv::Scalar>> noise(frames.size());  // estimated when first needed
    cv::Mat scaled;
    Samples out;
    for (std::size_t k = 0; k < gains.size(); ++k) {
        for (std::size_t i = 0; i < frames.size(); ++i) {
            const LabelledFrame& frame = frames[i];
            const auto patches = sample_training_patches(frame.bgr.cols, frame.bgr.rows,
                                                         frame.boundary_row, patch_size, per_group,
                                                         frame_seed(seed, k * frames.size() + i));
            if (patches.empty()) continue;
            if (gains[k] == 1.0) {
                extractor.prepare(frame.bgr);
            } else if (keep_noise && gains[k] < 1.0) {
                if (!noise[i]) noise[i] = camera::estimate_noise_sigma(frame.bgr);
                camera::darken_keeping_noise(frame.bgr, gains[k], *noise[i],
                                             frame_seed(seed ^ kNoiseStream, k * frames.size() + i),
                                             scaled);
                extractor.prepare(scaled);
            } else {
                frame.bgr.convertTo(scaled, -1, gains[k]);  // rounds and saturates at 0 and 255
                extractor.prepare(scaled);
            }
            for (const PatchSample& p : patches) {
                extractor.compute(p.x, p.y, patch_size, f.data());
                auto& dst = p.traversable ? out.trav : out.untrav;
                dst.insert(dst.end(), f.begin(), f.end());
            }
        }
    }
    return out;
}

void check_classes(const Samples& s) {
    if (s.trav.empty()) {
        throw std::invalid_argument(
            "training data: no traversable patches (no frame has floor below a known boundary)");
    }
    if (s.untrav.empty()) {
        throw std::invalid_argument(
            "training data: no untraversable patches (no frame has a known floor boundary with "
            "room for a patch above it)");
    }
}

// Keeps the listed columns of row-major samples.
std::vector<float> select_dims(const std::vector<float>& m, int dims,
                               const std::vector<int>& keep) {
    const std::size_t rows = m.size() / static_cast<std::size_t>(dims);
    std::vector<float> out;
    out.reserve(rows * keep.size());
    for (std::size_t r = 0; r < rows; ++r) {
        for (const int k : keep) out.push_back(m[r * dims + k]);
    }
    return out;
}

classify::KnnRatioClassifier make_classifier(const PixelLaserModel& m) {
    if (m.standardization) {
        return classify::KnnRatioClassifier(m.traversable, m.untraversable, m.dims, m.config.knn,
                                            *m.standardization);
    }
    return classify::KnnRatioClassifier(m.traversable, m.untraversable, m.dims, m.config.knn);
}

constexpr int kRawOffsetColumns = 64;  // columns per training frame that measure the offset
// The offset fitted to the snapped rows (fit_offset_to_snapped_rows): searched within +- reach
// of the median in steps, tried only with at least this many training frames that have rays,
// and taken only when the sign test over the frames gives at most this probability.
constexpr double kOffsetFitReachPx = 8.0;
constexpr double kOffsetFitStepPx = 0.5;
constexpr int kOffsetFitMinFrames = 5;
constexpr double kOffsetFitSignificance = 0.05;

// The search's systematic offset between its raw row and the true boundary, measured on the
// training frames themselves (see ColumnSearchConfig::raw_offset_px), for each pair of
// classifier and search settings of the study: each frame's features are prepared once for all
// pairs. The study searches the whole frame (its choices were worse below the horizon:
// docs/results.md, "Raw offset below the horizon"); training calibrates below it
// (measure_raw_offset).
struct OffsetSetting {
    const classify::KnnRatioClassifier* classifier = nullptr;
    segment::ColumnSearchConfig search;
};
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

// Training's raw offset: the median of true - raw over the training frames' rays, or the
// offset fitted to their snapped rows when the frames agree on it.
double measure_raw_offset(const PixelLaserModel& model, const std::vector<LabelledFrame>& frames) {
    std::vector<double> offsets;
    const std::vector<FrameRays> rays = collect_raw_rays(model, frames, offsets);
    const double median = segment::median_offset(std::move(offsets));
    return fit_offset_to_snapped_rows(rays, median, model.config.search);
}

}  // namespace

void PixelLaserConfig::validate() const {
    features.validate();
    knn.validate();
    search.validate();
    scan.validate();
    if (patches_per_group < 1) throw std::invalid_argument("patches_per_group must be >= 1");
    if (!(augment_gain >= 1.0 && augment_gain <= 4.0)) {
        throw std::invalid_argument("augment_gain must be in [1, 4] (1 = off)");
    }
    if (!(lightmap_strength >= 0.0 && lightmap_strength <= 1.0)) {
        throw std::invalid_argument("lightmap_strength must be in [0, 1] (0 = off)");
    }
}

void PixelLaserModel::validate() const {
    config.validate();
    if (dims != config.features.dims()) {
        throw std::invalid_argument("model: dims (" + std::to_string(dims) +
                                    ") does not match the feature set (" +
                                    std::to_string(config.features.dims()) + " features)");
    }
    const auto d = static_cast<std::size_t>(dims);
    if (traversable.size() % d != 0 || untraversable.size() % d != 0) {
        throw std::invalid_argument("model: sample data is not a whole number of feature rows");
    }
    if (traversable.empty()) throw std::invalid_argument("model: no traversable samples");
    if (untraversable.empty()) throw std::invalid_argument("model: no untraversable samples");
    if (standardization && standardization->dims() != dims) {
        throw std::invalid_argument("model: standardisation does not match the feature set");
    }
}

std::vector<PatchSample> sample_training_patches(int width, int height,
                                                 const std::vector<float>& boundary_row,
                                                 int patch_size, int per_group,
                                                 std::uint64_t seed) {
    const int s = patch_size;
    if (width < s || height < s || s < 1) return {};
    std::mt19937_64 rng(seed);
    const auto uniform = [&](int lo, int hi) {  // inclusive
        return lo + static_cast<int>(rng() % static_cast<std::uint64_t>(hi - lo + 1));
    };
    // Columns with a known boundary; b = first non-floor row.
    std::vector<int> near, any;
    for (int c = 0; c < width && c < static_cast<int>(boundary_row.size()); ++c) {
        const float b = boundary_row[c];
        if (!std::isfinite(b)) continue;
        any.push_back(c);
        const int bi = static_cast<int>(b);
        if (bi - s + 1 >= 0 && bi + 1 + s <= height) near.push_back(c);
    }
    std::vector<PatchSample> out;
    const auto left_of = [&](int c) { return std::clamp(c - s / 2, 0, width - s); };
    // PixelLaser 2.1: 32 patches immediately above and 32 immediately below the boundary.
    if (!near.empty()) {
        for (int k = 0; k < per_group; ++k) {
            const int c = near[rng() % near.size()];
            const int b = static_cast<int>(boundary_row[c]);
            out.push_back({left_of(c), b - s + 1, false});
            out.push_back({left_of(c), b + 1, true});
        }
    }
    // ... and 32 further away on each side (at least one patch from the boundary).
    if (!any.empty()) {
        for (int side = 0; side < 2; ++side) {
            int made = 0;
            for (int attempt = 0; attempt < 8 * per_group && made < per_group; ++attempt) {
                const int c = any[rng() % any.size()];
                const int b = static_cast<int>(boundary_row[c]);
                if (side == 0) {
                    const int hi = b - 2 * s + 1;  // patch bottom at least s above the boundary
                    if (hi < 0) continue;
                    out.push_back({left_of(c), uniform(0, hi), false});
                } else {
                    const int lo = b + 1 + s;
                    if (lo > height - s) continue;
                    out.push_back({left_of(c), uniform(lo, height - s), true});
                }
                ++made;
            }
        }
    }
    return out;
}

namespace {
// train_pixellaser and search_setting_study for frames whose images are already normalised
// with config.lightmap_strength (the study normalises its frames once).
PixelLaserModel train_lit(const std::vector<LabelledFrame>& frames, const PixelLaserConfig& config,
                          std::uint64_t seed);
std::vector<SearchSettingScore> search_setting_study_lit(const std::vector<LabelledFrame>& train,
                                                         const std::vector<LabelledFrame>& test,
                                                         const PixelLaserConfig& config,
                                                         std::uint64_t seed);
}  // namespace

PixelLaserModel train_pixellaser(const std::vector<LabelledFrame>& frames,
                                 const PixelLaserConfig& config, std::uint64_t seed) {
    config.validate();
    return train_lit(with_illumination(frames, config.lightmap_strength), config, seed);
}

namespace {
PixelLaserModel train_lit(const std::vector<LabelledFrame>& frames, const PixelLaserConfig& config,
                          std::uint64_t seed) {
    for (std::size_t i = 1; i < frames.size(); ++i) {
        if (frames[i].bgr.size() != frames[0].bgr.size()) {
            throw std::invalid_argument("training data: frames differ in size");
        }
    }
    Samples s =
        sample_features(frames, config.features, config.search.patch_size, config.patches_per_group,
                        config.augment_gain, config.augment_keep_noise, seed);
    check_classes(s);
    PixelLaserModel model;
    model.config = config;
    model.dims = config.features.dims();
    model.traversable = std::move(s.trav);
    model.untraversable = std::move(s.untrav);
    if (config.knn.standardize) {
        model.standardization =
            classify::Standardization::fit(model.traversable, model.untraversable, model.dims);
    }
    model.image_width = frames[0].bgr.cols;
    model.image_height = frames[0].bgr.rows;
    model.config.search.raw_offset_px = measure_raw_offset(model, frames);
    return model;
}
}  // namespace

struct PixelLaserScanner::Impl {
    PixelLaserConfig config;
    CameraModel camera;
    std::optional<camera::RowRangeFit> fit;
    classify::KnnRatioClassifier classifier;
    features::PatchFeatureExtractor extractor;
    segment::ColumnSearcher searcher;
    scan::BeamLayout layout;
    std::vector<int> lefts;  // patch left edges of the layout's columns
    Result result;
    cv::Mat frame;  // header of the last scanned frame (for patch_score)
    cv::Mat lit;    // the frame after illumination normalisation (lightmap_strength > 0)
    bool have_frame = false;

    static segment::ColumnSearchConfig search_config(const PixelLaserModel& m,
                                                     const CameraModel& camera,
                                                     const scan::BeamLayout& layout) {
        segment::ColumnSearchConfig c = m.config.search;
        // No floor above the horizon: search only below it.
        c.top_row = std::max(c.top_row, layout.horizon_row);
        if (c.top_row > camera.height - c.patch_size) {
            throw std::invalid_argument(
                "camera: fewer than one patch of image rows lies below the horizon (row " +
                std::to_string(layout.horizon_row) + " of " + std::to_string(camera.height) + ")");
        }
        return c;
    }

    Impl(const PixelLaserModel& m, const CameraModel& cam, scan::BeamLayout lay)
        : config(m.config),
          camera(cam),
          classifier(make_classifier(m)),
          extractor(m.config.features),
          searcher(search_config(m, cam, lay)),
          layout(std::move(lay)),
          lefts(segment::patch_lefts(layout.columns, cam.width, m.config.search.patch_size)) {}
};

namespace {
scan::BeamLayout checked_layout(const PixelLaserModel& model, const CameraModel& camera) {
    model.validate();
    camera.validate();
    if (model.image_width > 0 &&
        (model.image_width != camera.width || model.image_height != camera.height)) {
        throw std::invalid_argument(
            "the model was trained on " + std::to_string(model.image_width) + "x" +
            std::to_string(model.image_height) + " images but the camera is " +
            std::to_string(camera.width) + "x" + std::to_string(camera.height));
    }
    return scan::beam_columns(camera, model.config.search.columns, model.config.search.patch_size);
}
}  // namespace

PixelLaserScanner::PixelLaserScanner(const PixelLaserModel& model, const CameraModel& camera)
    : impl_(std::make_unique<Impl>(model, camera, checked_layout(model, camera))) {}

PixelLaserScanner::PixelLaserScanner(const PixelLaserModel& model, const CameraModel& camera,
                                     const camera::RowRangeFit& fit)
    : PixelLaserScanner(model, camera) {
    if (!fit.ok) throw std::invalid_argument("row-range fit is not ok: " + fit.reason);
    impl_->fit = fit;
}

PixelLaserScanner::~PixelLaserScanner() = default;

const PixelLaserScanner::Result& PixelLaserScanner::scan(const cv::Mat& bgr, double stamp) {
    Impl& m = *impl_;
    if (bgr.empty() || bgr.type() != CV_8UC3 || bgr.cols != m.camera.width ||
        bgr.rows != m.camera.height) {
        throw std::invalid_argument("scan: the image must be 8-bit BGR of the camera's size " +
                                    std::to_string(m.camera.width) + "x" +
                                    std::to_string(m.camera.height));
    }
    // Features only for the patches the search can visit (the strips of its columns), lazily
    // from the bottom: the search extends them upward as needed.
    const int s = m.config.search.patch_size;
    // The frame as the model was trained on it (illumination normalised or as it is).
    const cv::Mat& image = normalise_illumination(bgr, m.config.lightmap_strength, m.lit);
    m.extractor.prepare_strips(image, m.camera.height - s, s, m.lefts);
    m.frame = image;
    m.have_frame = true;
    // PixelLaser 2.4: bottom-up column search with edge snapping.
    m.searcher.search(image, m.extractor, m.classifier, m.layout.columns, m.result.boundary);
    // PixelLaser 2.5: boundary rows -> ranges.
    m.result.scan =
        m.fit ? scan::boundary_to_scan(m.result.boundary, m.layout, *m.fit, m.config.scan, stamp)
              : scan::boundary_to_scan(m.result.boundary, m.layout, m.camera, m.config.scan, stamp);
    return m.result;
}

double PixelLaserScanner::patch_score(int x, int y) const { return patch_details(x, y).score; }

classify::KnnScore PixelLaserScanner::patch_details(int x, int y) const {
    Impl& m = *impl_;
    if (!m.have_frame) throw std::invalid_argument("patch_score: call scan() first");
    const int s = m.config.search.patch_size;
    if (x < 0 || y < 0 || x + s > m.camera.width || y + s > m.camera.height) {
        throw std::invalid_argument("patch_score: the patch does not fit in the image");
    }
    // Any patch: the strips of the search may not hold it, then prepare the whole frame.
    if (m.extractor.strip_mode() &&
        !m.extractor.patch_fits(x, std::max(y, m.extractor.prepared_top()), s)) {
        m.extractor.prepare_rows(m.frame, y);
    }
    m.extractor.extend_up(y);
    std::vector<float> f(static_cast<std::size_t>(m.extractor.dims()));
    m.extractor.compute(x, y, s, f.data());
    return m.classifier.score_details(f.data());
}

bool PixelLaserScanner::patch_traversable(int x, int y) const {
    return patch_score(x, y) >= impl_->config.knn.threshold;
}

const PixelLaserConfig& PixelLaserScanner::config() const { return impl_->config; }
const scan::BeamLayout& PixelLaserScanner::layout() const { return impl_->layout; }
std::size_t PixelLaserScanner::classified_patches() const {
    return impl_->searcher.classified_patches();
}

FeatureStudy feature_study(const std::vector<LabelledFrame>& train_in,
                           const std::vector<LabelledFrame>& test_in,
                           const PixelLaserConfig& config, std::uint64_t seed,
                           const std::vector<features::Feature>& search_set,
                           const StudyProgress& progress) {
    config.validate();
    // The frames once normalised (lightmap_strength), then every step of the study uses them.
    const std::vector<LabelledFrame> train = with_illumination(train_in, config.lightmap_strength);
    const std::vector<LabelledFrame> test = with_illumination(test_in, config.lightmap_strength);
    features::FeatureSet all = features::FeatureSet::all();
    all.hsv_smoothing = config.features.hsv_smoothing;
    const int s = config.search.patch_size;
    // The test patches are the frames as they are: augmentation is part of the training.
    const Samples tr = sample_features(train, all, s, config.patches_per_group, config.augment_gain,
                                       config.augment_keep_noise, seed);
    const Samples te =
        sample_features(test, all, s, config.patches_per_group, 1.0, false, seed + 1);
    check_classes(tr);
    if (te.trav.empty() || te.untrav.empty()) {
        throw std::invalid_argument(std::string("the test frames give no ") +
                                    (te.trav.empty() ? "floor" : "obstacle") + " patches");
    }
    const int d = all.dims();
    FeatureStudy study;
    study.hsv_smoothing = all.hsv_smoothing;
    study.augment_gain = config.augment_gain;
    study.lightmap_strength = config.lightmap_strength;
    study.given = search_set;
    study.train_patches = (tr.trav.size() + tr.untrav.size()) / d;
    study.test_patches = (te.trav.size() + te.untrav.size()) / d;
    // A set's scores on the test patches: the paper's accuracy at the configured threshold, and
    // the ROC AUC of the traversability score, which ranks the sets (see FeatureScore).
    const auto score_set = [&](const std::vector<int>& keep) {
        const int k = static_cast<int>(keep.size());
        const classify::KnnRatioClassifier clf(select_dims(tr.trav, d, keep),
                                               select_dims(tr.untrav, d, keep), k, config.knn);
        std::vector<double> trav_scores, untrav_scores;
        for (const auto* m : {&te.trav, &te.untrav}) {
            auto& scores = m == &te.trav ? trav_scores : untrav_scores;
            const std::vector<float> x = select_dims(*m, d, keep);
            for (std::size_t i = 0; i < x.size(); i += keep.size())
                scores.push_back(clf.score(x.data() + i));
        }
        const double t = config.knn.threshold;
        const auto right = std::count_if(trav_scores.begin(), trav_scores.end(),
                                         [t](double v) { return v >= t; }) +
                           std::count_if(untrav_scores.begin(), untrav_scores.end(),
                                         [t](double v) { return v < t; });
        FeatureScore score;
        for (const int i : keep) score.features.push_back(all.features[i]);
        score.accuracy = static_cast<double>(right) / static_cast<double>(study.test_patches);
        score.auc = classify::roc_auc(trav_scores, std::move(untrav_scores));
        return score;
    };
    for (int i = 0; i < d; ++i) {
        study.singles.push_back(score_set({i}));
        for (int j = i + 1; j < d; ++j) study.pairs.push_back(score_set({i, j}));
    }
    const auto best_first = [](const FeatureScore& a, const FeatureScore& b) {
        return a.auc != b.auc ? a.auc > b.auc : a.accuracy > b.accuracy;
    };
    std::stable_sort(study.singles.begin(), study.singles.end(), best_first);
    std::stable_sort(study.pairs.begin(), study.pairs.end(), best_first);
    // Forward selection from a pair while the AUC rises (ties keep the lower feature index:
    // deterministic). The path from the best pair is FeatureStudy::forward.
    const auto index_of = [&](features::Feature f) {
        return static_cast<int>(std::find(all.features.begin(), all.features.end(), f) -
                                all.features.begin());
    };
    const auto grow = [&](const FeatureScore& pair) {
        std::vector<int> chosen = {index_of(pair.features[0]), index_of(pair.features[1])};
        FeatureScore best = pair;
        std::vector<FeatureScore> path;
        while (static_cast<int>(chosen.size()) < std::min(d, FeatureStudy::kMaxForwardFeatures)) {
            int add = -1;
            for (int i = 0; i < d; ++i) {
                if (std::find(chosen.begin(), chosen.end(), i) != chosen.end()) continue;
                std::vector<int> trial = chosen;
                trial.push_back(i);
                FeatureScore score = score_set(trial);
                if (score.auc > best.auc) best = std::move(score), add = i;
            }
            if (add < 0) break;
            chosen.push_back(add);
            path.push_back(best);
        }
        return path;
    };
    study.forward = grow(study.pairs.front());
    // The candidates: where the forward selection from each of the best pairs ends, each set
    // once. Near the top the patch AUCs differ by less than their noise (the study's test
    // patches are mostly easy), so the AUC alone picks among near-tied paths; the whole search
    // on the frames both ways round decides between them (FeatureStudy::candidates).
    std::vector<std::vector<features::Feature>> candidates;
    if (search_set.empty()) {
        const std::size_t starts = std::min(study.pairs.size(), FeatureStudy::kForwardStarts);
        for (std::size_t p = 0; p < starts; ++p) {
            const std::vector<FeatureScore> path = p == 0 ? study.forward : grow(study.pairs[p]);
            std::vector<features::Feature> set =
                path.empty() ? study.pairs[p].features : path.back().features;
            const auto same_set = [&](const std::vector<features::Feature>& other) {
                return std::is_permutation(set.begin(), set.end(), other.begin(), other.end());
            };
            if (std::none_of(candidates.begin(), candidates.end(), same_set))
                candidates.push_back(std::move(set));
        }
    } else {
        candidates.push_back(search_set);
    }
    // Each candidate's search study, best first within it; the lowest best error wins, the
    // earlier candidate (from the better pair) on ties. Independent of each other, so run in
    // parallel.
    std::mutex progress_mutex;
    const auto report = [&](std::size_t slots) {
        if (!progress) return;
        const std::lock_guard<std::mutex> lock(progress_mutex);
        for (std::size_t k = 0; k < slots; ++k) progress();
    };
    report(FeatureStudy::kForwardStarts -
           std::min(FeatureStudy::kForwardStarts, candidates.size()));
    std::vector<std::vector<SearchSettingScore>> searches(candidates.size());
    tbb::parallel_for(std::size_t{0}, candidates.size(), [&](std::size_t c) {
        PixelLaserConfig with_set = config;
        with_set.features.features = candidates[c];
        searches[c] = search_setting_study_lit(train, test, with_set, seed);
        report(1);
    });
    std::size_t winner = 0;
    for (std::size_t c = 0; c < candidates.size(); ++c) {
        if (best_error(searches[c]) < best_error(searches[winner])) winner = c;
        if (search_set.empty())
            study.candidates.push_back({candidates[c], best_error(searches[c])});
    }
    study.chosen_candidate = winner;
    study.search = std::move(searches[winner]);
    return study;
}

FeatureStudy feature_study_choosing_augmentation(const std::vector<LabelledFrame>& train,
                                                 const std::vector<LabelledFrame>& test,
                                                 const PixelLaserConfig& config, double gain,
                                                 std::uint64_t seed,
                                                 const std::vector<features::Feature>& search_set,
                                                 const StudyProgress& progress) {
    PixelLaserConfig off = config;
    off.augment_gain = 1.0;
    FeatureStudy best = feature_study(train, test, off, seed, search_set, progress);
    if (gain == 1.0) return best;
    PixelLaserConfig on = config;
    on.augment_gain = gain;
    FeatureStudy augmented = feature_study(train, test, on, seed, search_set, progress);
    const auto error = [](const FeatureStudy& s) { return best_error(s.search); };
    std::vector<FeatureStudy::AugmentScore> scores = {{1.0, error(best)}, {gain, error(augmented)}};
    if (error(augmented) < error(best)) best = std::move(augmented);
    best.augment_scores = std::move(scores);
    return best;
}

std::vector<features::Feature> FeatureStudy::suggested_features() const {
    if (!given.empty()) return given;
    if (chosen_candidate < candidates.size()) return candidates[chosen_candidate].features;
    if (!forward.empty()) return forward.back().features;
    if (!pairs.empty()) return pairs.front().features;
    return {};
}

namespace {

// One direction of search_setting_study: trains on `train`, searches `test`, and adds each
// setting's counts and error sum (not yet divided) to `scores`, which hold the grid's settings
// in its order (confirm, then threshold, then thin-bar contrast, then side-edge contrast, then
// snap radius).
void add_search_scores(const std::vector<LabelledFrame>& train,
                       const std::vector<LabelledFrame>& test, const PixelLaserConfig& config,
                       std::uint64_t seed, std::vector<SearchSettingScore>& scores) {
    if (scores.size() != FeatureStudy::kSearchSettings)
        throw std::logic_error("add_search_scores: one score per setting of the grid");
    const PixelLaserModel base = train_lit(train, config, seed);
    // One classifier per threshold (the k-d trees are the same; the threshold is a member).
    std::vector<classify::KnnRatioClassifier> classifiers;
    for (const double t : FeatureStudy::kThresholdGrid) {
        PixelLaserModel m = base;
        m.config.knn.threshold = t;
        classifiers.push_back(make_classifier(m));
    }
    // The stopping rules, one per run of kRadii scores (the radius varies fastest), each with
    // its own raw offset. They search without snapping; the raw rows are snapped below with
    // each radius of the grid.
    constexpr std::size_t kRadii = FeatureStudy::kSnapRadiusGrid.size();
    std::vector<OffsetSetting> settings;
    for (std::size_t k = 0; k < scores.size(); k += kRadii) {
        const SearchSettingScore& rule = scores[k];
        const auto t = std::find(FeatureStudy::kThresholdGrid.begin(),
                                 FeatureStudy::kThresholdGrid.end(), rule.threshold) -
                       FeatureStudy::kThresholdGrid.begin();
        OffsetSetting s{&classifiers.at(static_cast<std::size_t>(t)), base.config.search};
        s.search.confirm_patches = rule.confirm_patches;
        s.search.thin_min_contrast = rule.thin_min_contrast;
        s.search.side_min_contrast = rule.side_min_contrast;
        s.search.snap_to_edge = false;
        settings.push_back(s);
    }
    const segment::ColumnSearchConfig& snap = base.config.search;
    // The study's searches keep to the whole frame, offsets and scores alike (moving them below
    // the horizon, a miss scored at the horizon or at row 0, changed its choices for the worse:
    // docs/results.md, "Raw offset below the horizon").
    const std::vector<double> offsets = measure_raw_offsets(config.features, train, settings);
    std::vector<segment::ColumnSearcher> searchers;
    for (std::size_t k = 0; k < settings.size(); ++k) {
        settings[k].search.raw_offset_px = offsets[k];
        searchers.emplace_back(settings[k].search);
    }
    features::PatchFeatureExtractor extractor(config.features);
    // Then each setting searches the test frames, each ray scored against the truth.
    segment::Boundary found;
    for (const LabelledFrame& f : test) {
        extractor.prepare(f.bgr);
        const std::vector<int> columns =
            segment::evenly_spaced_columns(f.bgr.cols, FeatureStudy::kSearchColumns);
        const float top = static_cast<float>(
            std::min(config.search.top_row, f.bgr.rows - config.search.patch_size));
        for (std::size_t k = 0; k < settings.size(); ++k) {
            searchers[k].search(f.bgr, extractor, *settings[k].classifier, columns, found);
            for (std::size_t j = 0; j < kRadii; ++j) {
                // found.rows: the raw rows (the searchers do not snap), else snapped with radius j.
                if (snap.snap_to_edge)
                    segment::snap_boundary(f.bgr, FeatureStudy::kSnapRadiusGrid[j],
                                           snap.snap_min_gradient, snap.snap_edge, found);
                SearchSettingScore& r = scores[k * kRadii + j];
                for (std::size_t i = 0; i < found.size(); ++i) {
                    const float truth = f.boundary_row[static_cast<std::size_t>(found.columns[i])];
                    const float row = found.rows[i];
                    if (!std::isfinite(truth)) {
                        // Not scored, as eval leaves out beams without a true range (the truth
                        // may also just not know: unlabelled pixels of real frames).
                        if (std::isfinite(row)) ++r.spurious;
                        continue;
                    }
                    ++r.rays;
                    if (!std::isfinite(row)) ++r.missed;
                    // A missing boundary claims "floor up to the top of the search region".
                    const float b = std::isfinite(row) ? row : top;
                    r.mean_error_px += std::abs(static_cast<double>(b) - truth);  // sum for now
                }
            }
        }
    }
}

}  // namespace

std::vector<SearchSettingScore> search_setting_study(const std::vector<LabelledFrame>& train,
                                                     const std::vector<LabelledFrame>& test,
                                                     const PixelLaserConfig& config,
                                                     std::uint64_t seed) {
    config.validate();
    return search_setting_study_lit(with_illumination(train, config.lightmap_strength),
                                    with_illumination(test, config.lightmap_strength), config,
                                    seed);
}

namespace {
std::vector<SearchSettingScore> search_setting_study_lit(const std::vector<LabelledFrame>& train,
                                                         const std::vector<LabelledFrame>& test,
                                                         const PixelLaserConfig& config,
                                                         std::uint64_t seed) {
    if (test.empty()) throw std::invalid_argument("search study: no test frames");
    for (std::size_t i = 0; i < test.size(); ++i) check_frame(test[i], i);
    std::vector<SearchSettingScore> out;
    for (const int confirm : FeatureStudy::kConfirmGrid) {
        for (const double t : FeatureStudy::kThresholdGrid) {
            for (const double thin : FeatureStudy::kThinContrastGrid) {
                for (const double side : FeatureStudy::kSideContrastGrid) {
                    for (const int radius : FeatureStudy::kSnapRadiusGrid) {
                        SearchSettingScore r;
                        r.confirm_patches = confirm;
                        r.threshold = t;
                        r.thin_min_contrast = thin;
                        r.side_min_contrast = side;
                        r.snap_radius_px = radius;
                        out.push_back(r);
                    }
                }
            }
        }
    }
    // Both ways round (two-fold cross-validation): twice the rays for the same frames, and a
    // setting must work on both halves.
    add_search_scores(train, test, config, seed, out);
    std::vector<SearchSettingScore> back = out;
    try {
        add_search_scores(test, train, config, seed, back);
        out = std::move(back);
    } catch (const std::invalid_argument&) {
        // The test frames cannot train a model (e.g. no boundary in them): one way only.
    }
    for (SearchSettingScore& r : out)
        r.mean_error_px /= static_cast<double>(std::max<std::size_t>(r.rays, 1));
    // The grid starts with the defaults, so a stable sort lets them win ties.
    std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
        return a.mean_error_px < b.mean_error_px;
    });
    return out;
}
}  // namespace

}  // namespace monoscan::pipeline

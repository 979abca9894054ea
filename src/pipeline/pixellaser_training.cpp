// PixelLaser training (2.1 - 2.3): the patches sampled around the true boundary, their
// features, the classifier's samples and standardisation, then the raw offset (raw_offset.cpp).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "camera/noise.hpp"
#include "pipeline/illumination.hpp"
#include "pipeline/pixellaser.hpp"
#include "pipeline/pixellaser_steps.hpp"

namespace monoscan::pipeline {

namespace {

// Per-frame seed: frames are sampled independently of how many patches earlier frames had.
std::uint64_t frame_seed(std::uint64_t seed, std::size_t index) {
    std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (index + 1);  // splitmix64
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

constexpr std::uint64_t kNoiseStream = 0x6e6f697365ull;  // "noise": the added noise's seeds

// The gains of PixelLaserConfig::augment_gain's copies of a frame, the frame itself first.
std::vector<double> augment_gains(double augment_gain) {
    std::vector<double> gains = {1.0};
    if (augment_gain == 1.0) return gains;
    for (const double step : PixelLaserConfig::kAugmentSteps)
        gains.push_back(std::pow(augment_gain, step));
    return gains;
}

}  // namespace

namespace detail {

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

classify::KnnRatioClassifier make_classifier(const PixelLaserModel& m) {
    if (m.standardization) {
        return classify::KnnRatioClassifier(m.traversable, m.untraversable, m.dims, m.config.knn,
                                            *m.standardization);
    }
    return classify::KnnRatioClassifier(m.traversable, m.untraversable, m.dims, m.config.knn);
}

}  // namespace detail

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
    superpixels.validate();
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

PixelLaserModel train_pixellaser(const std::vector<LabelledFrame>& frames,
                                 const PixelLaserConfig& config, std::uint64_t seed) {
    config.validate();
    return detail::train_lit(with_illumination(frames, config.lightmap_strength), config, seed);
}

namespace detail {

namespace {

// Training's steps beyond sampling, each a function so that train_lit reads as the list.
void check_same_size(const std::vector<LabelledFrame>& frames) {
    for (std::size_t i = 1; i < frames.size(); ++i) {
        if (frames[i].bgr.size() != frames[0].bgr.size()) {
            throw std::invalid_argument("training data: frames differ in size");
        }
    }
}

// PixelLaser 2.3: the samples are the classifier (nearest neighbours of each class), with the
// z-score map of their own mean and deviation when the config standardises.
PixelLaserModel model_of_samples(Samples s, const PixelLaserConfig& config, cv::Size image) {
    PixelLaserModel model;
    model.config = config;
    model.dims = config.features.dims();
    model.traversable = std::move(s.trav);
    model.untraversable = std::move(s.untrav);
    if (config.knn.standardize) {
        model.standardization =
            classify::Standardization::fit(model.traversable, model.untraversable, model.dims);
    }
    model.image_width = image.width;
    model.image_height = image.height;
    return model;
}

}  // namespace

PixelLaserModel train_lit(const std::vector<LabelledFrame>& frames, const PixelLaserConfig& config,
                          std::uint64_t seed) {
    check_same_size(frames);
    // 1. PixelLaser 2.1 + 2.2: the patches just above and below each frame's true boundary and
    // further away (and of its brightness-scaled copies), and their features.
    Samples s =
        sample_features(frames, config.features, config.search.patch_size, config.patches_per_group,
                        config.augment_gain, config.augment_keep_noise, seed);
    check_classes(s);
    // 2. PixelLaser 2.3: the kNN ratio classifier's samples and standardisation.
    PixelLaserModel model = model_of_samples(std::move(s), config, frames[0].bgr.size());
    // 3. Beyond the paper: the search's raw row offset, measured on the training frames
    // (raw_offset.cpp).
    model.config.search.raw_offset_px = measure_raw_offset(model, frames);
    return model;
}

}  // namespace detail

}  // namespace monoscan::pipeline

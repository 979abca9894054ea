#include "pipeline/illumination.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace monoscan::pipeline {

camera::BrightnessConfig illumination_config(double strength) {
    camera::BrightnessConfig c;
    c.lightmap_strength = strength;
    c.lightmap_sigma_px = 25.0;   // Plagemann IV: "strongly smoothed"; the camera module's default
    c.lightmap_max_factor = 3.0;  // a nearly black corner is not brightened into noise
    c.lightmap_downsample = 4;    // see the file comment
    return c;
}

const cv::Mat& normalise_illumination(const cv::Mat& bgr, double strength, cv::Mat& out) {
    if (!(strength >= 0.0 && strength <= 1.0))
        throw std::invalid_argument("lightmap_strength must be in [0, 1] (0 = off)");
    if (strength == 0.0) return bgr;
    // Plagemann IV: out = image * (mean(L) / L)^strength, L the blurred grey image.
    camera::lightmap_damping(bgr, out, illumination_config(strength));
    return out;
}

std::vector<LabelledFrame> with_illumination(const std::vector<LabelledFrame>& frames,
                                             double strength) {
    std::vector<LabelledFrame> out = frames;
    if (strength == 0.0) return out;
    for (LabelledFrame& f : out) {
        if (f.bgr.empty() || f.bgr.type() != CV_8UC3) continue;  // the trainer's checks say why
        cv::Mat lit;
        normalise_illumination(f.bgr, strength, lit);
        f.bgr = lit;
    }
    return out;
}

FeatureStudy feature_study_choosing_light(const std::vector<LabelledFrame>& train,
                                          const std::vector<LabelledFrame>& test,
                                          const PixelLaserConfig& config, double gain,
                                          double strength, std::uint64_t seed,
                                          const std::vector<features::Feature>& search_set,
                                          const StudyProgress& progress, const StudyPool& pool) {
    if (strength == 0.0)
        return feature_study_choosing_augmentation(train, test, config, gain, seed, search_set,
                                                   progress, pool);
    PixelLaserConfig off = config;
    off.lightmap_strength = 0.0;
    FeatureStudy best = feature_study_choosing_augmentation(train, test, off, gain, seed,
                                                            search_set, progress, pool);
    // Without augmentation: the normalised frames' brightness barely changes with the light
    // (a darker copy is normalised back), so the two would answer the same thing twice.
    PixelLaserConfig on = config;
    on.augment_gain = 1.0;
    on.lightmap_strength = strength;
    FeatureStudy lit = feature_study(train, test, on, seed, search_set, progress, pool);
    // The two-fold error of the study's best search setting (HUGE_VAL when it has none).
    const auto error = [](const FeatureStudy& s) {
        return s.search.empty() ? HUGE_VAL : s.search.front().mean_error_px;
    };
    std::vector<FeatureStudy::LightmapScore> scores = {{0.0, error(best)}, {strength, error(lit)}};
    if (error(lit) < error(best)) {
        lit.augment_scores = std::move(best.augment_scores);
        best = std::move(lit);
    }
    best.lightmap_scores = std::move(scores);
    return best;
}

}  // namespace monoscan::pipeline

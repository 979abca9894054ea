#pragma once
// The PixelLaser pipeline's steps that its files share: training (pixellaser_training.cpp), the
// raw offset (raw_offset.cpp), the scanner (pixellaser.cpp) and the feature study
// (feature_study.cpp). Internal to the pipeline module: callers use pipeline/pixellaser.hpp.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "classify/knn_classifier.hpp"
#include "features/feature_set.hpp"
#include "pipeline/pixellaser.hpp"
#include "segment/column_search.hpp"

namespace monoscan::pipeline::detail {

/// Throws std::invalid_argument naming training frame `index` when its image is not 8-bit BGR
/// or its boundary does not have one row per image column.
void check_frame(const LabelledFrame& f, std::size_t index);

/// Training samples, row-major, raw feature units.
struct Samples {
    std::vector<float> trav, untrav;
};

// PixelLaser 2.1 + 2.2: features of the sampled patches of each frame. With augment_gain, each
// frame is sampled again for each gain, scaled, as a further frame would be: copy k of frame i
// samples its own patches as frame k * n + i of a longer list (n frames), so the copies add
// patches at other places too. The unscaled frames come first and sample exactly as without.
// With keep_noise, the darker copies get back the noise that scaling took out of them
// (camera::darken_keeping_noise, at the frame's own estimated noise).
Samples sample_features(const std::vector<LabelledFrame>& frames, const features::FeatureSet& set,
                        int patch_size, int per_group, double augment_gain, bool keep_noise,
                        std::uint64_t seed);

/// Throws std::invalid_argument when a class has no samples.
void check_classes(const Samples& s);

/// The model's kNN ratio classifier (PixelLaser 2.3), with its standardisation when it has one.
classify::KnnRatioClassifier make_classifier(const PixelLaserModel& m);

/// train_pixellaser for frames whose images are already normalised with
/// config.lightmap_strength (the study normalises its frames once).
PixelLaserModel train_lit(const std::vector<LabelledFrame>& frames, const PixelLaserConfig& config,
                          std::uint64_t seed);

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
                                        const std::vector<OffsetSetting>& settings);

/// Training's raw offset: the median of true - raw over the training frames' rays, searched
/// below each frame's search_top_row, or the offset fitted to their snapped rows when the frames
/// agree on it (raw_offset.cpp).
double measure_raw_offset(const PixelLaserModel& model, const std::vector<LabelledFrame>& frames);

}  // namespace monoscan::pipeline::detail

#pragma once
// Illumination normalisation of frames before the patch features (PixelLaserConfig::
// lightmap_strength): Plagemann et al. IV's lightmap damping (camera::lightmap_damping), with
// the lightmap blurred at a quarter of the resolution (as the GP edge features do: the same
// lightmap within 2 grey levels, a tenth of the time). PixelLaser 2.2's features are raw colour
// and texture statistics, which a shadow or a dim corner changes as much as a change of
// surface does; dividing each pixel by its neighbourhood's light keeps what the surface
// reflects and drops most of what the light does.

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "camera/brightness.hpp"
#include "pipeline/pixellaser.hpp"

namespace monoscan::pipeline {

/// The damping settings used for a strength in (0, 1]: sigma 25 px, a factor within [1/3, 3],
/// the lightmap at 1/4 of the resolution.
camera::BrightnessConfig illumination_config(double strength);

/// `bgr` normalised with `strength` into `out` (reusing its buffer); strength 0 returns `bgr`
/// itself (no copy). Throws std::invalid_argument when strength is outside [0, 1] or the image
/// is not 8-bit with 1 or 3 channels.
const cv::Mat& normalise_illumination(const cv::Mat& bgr, double strength, cv::Mat& out);

/// The frames with their images normalised (strength 0: the same frames, images shared).
std::vector<LabelledFrame> with_illumination(const std::vector<LabelledFrame>& frames,
                                             double strength);

/// Beyond the paper: illumination normalisation (PixelLaserConfig::lightmap_strength) chosen
/// per environment, as the augmentation is. Runs feature_study_choosing_augmentation without
/// it, then feature_study with `strength` (> 0) and no augmentation (both answer the same
/// light changes), and returns the study with the lower two-fold error (none wins ties), both
/// errors in FeatureStudy::lightmap_scores. `strength` 0 runs the augmentation choice alone, on
/// the frames as config.lightmap_strength normalises them (a strength given by the user).
FeatureStudy feature_study_choosing_light(const std::vector<LabelledFrame>& train,
                                          const std::vector<LabelledFrame>& test,
                                          const PixelLaserConfig& config, double gain,
                                          double strength, std::uint64_t seed,
                                          const std::vector<features::Feature>& search_set = {},
                                          const StudyProgress& progress = {},
                                          const StudyPool& pool = {});

}  // namespace monoscan::pipeline

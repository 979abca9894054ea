#pragma once
// The seam between a feature extractor and the ClusterBuilders: the convolutional autoencoder
// (module autoencoder, libtorch) implements it, and so can any cheaper encoder.

#include <opencv2/core/mat.hpp>

#include "cluster/feature_map.hpp"

namespace monoscan::cluster {

class FeatureEncoder {
  public:
    virtual ~FeatureEncoder() = default;
    /// One feature vector per cell of `prepared`, the output of prepare_network_input (CV_32F,
    /// channels() of them, values in [0, 1]). Throws std::invalid_argument on another channel
    /// count or a size smaller than one cell.
    [[nodiscard]] virtual FeatureMap encode(const cv::Mat& prepared) const = 0;
    [[nodiscard]] virtual int channels() const = 0;  ///< 5 (BGR, depth, IR) or 4 (no IR)
    [[nodiscard]] virtual int dim() const = 0;       ///< floats per cell
    [[nodiscard]] virtual int cell_px() const = 0;   ///< cell edge in input pixels
};

}  // namespace monoscan::cluster

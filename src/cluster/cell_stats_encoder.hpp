#pragma once
// A simple stand-in FeatureEncoder (no network): per cell of cell_px x cell_px input pixels,
// the mean and the standard deviation of each prepared channel (B, G, R, depth[, IR]), so
// 2 x channels floats per cell, every one in [0, 1]. It has the autoencoder's grid (8x8 cells,
// Zeltner 3.2.3) and takes its place wherever no trained network is at hand: colour, depth and
// infrared level plus a little texture (the spread), without any learning.

#include <opencv2/core/mat.hpp>

#include "cluster/feature_encoder.hpp"
#include "cluster/feature_map.hpp"

namespace monoscan::cluster {

class CellStatsEncoder final : public FeatureEncoder {
  public:
    /// `channels`: 5 (with infrared) or 4; `cell_px` >= 1. Throws std::invalid_argument.
    explicit CellStatsEncoder(int channels, int cell_px = 8);
    /// Cells that do not fit whole at the right and bottom edges are left out.
    [[nodiscard]] FeatureMap encode(const cv::Mat& prepared) const override;
    [[nodiscard]] int channels() const override { return channels_; }
    [[nodiscard]] int dim() const override { return 2 * channels_; }
    [[nodiscard]] int cell_px() const override { return cell_px_; }

  private:
    int channels_;
    int cell_px_;
};

}  // namespace monoscan::cluster

#pragma once
// Standardising an encoder's features per dimension before the ClusterBuilders. The builders'
// distances (Euclidean, cosine, angle) weigh every dimension by its raw spread, so a few
// dimensions with a large range (on the garden, the network's depth- and distance-driven ones)
// dominate the feature space. Not in the thesis (its features go to the builders as the
// network gives them); an option of `cluster` (--standardise), measured in docs/cluster.md.
// The scaling is fitted once, on sample frames of the run, and then fixed, so that a cluster's
// centre means the same in every frame (clusters persist across frames, 3.2.3).

#include <memory>
#include <vector>

#include "cluster/feature_encoder.hpp"
#include "cluster/feature_map.hpp"

namespace monoscan::cluster {

struct FeatureScaling {
    std::vector<float> mean;     ///< per dimension
    std::vector<float> inv_std;  ///< per dimension; 1 where a dimension does not vary

    /// The mean and the standard deviation of each dimension over every cell of `maps`.
    /// Throws std::invalid_argument on no cells or maps of different dimensions.
    [[nodiscard]] static FeatureScaling fit(const std::vector<FeatureMap>& maps);
    /// (value - mean) * inv_std per dimension. Throws std::invalid_argument on another dimension.
    void apply(FeatureMap& map) const;
};

/// A FeatureEncoder that standardises what another one gives.
class StandardisedEncoder final : public FeatureEncoder {
  public:
    StandardisedEncoder(std::unique_ptr<FeatureEncoder> inner, FeatureScaling scaling);
    [[nodiscard]] FeatureMap encode(const cv::Mat& prepared) const override;
    [[nodiscard]] int channels() const override { return inner_->channels(); }
    [[nodiscard]] int dim() const override { return inner_->dim(); }
    [[nodiscard]] int cell_px() const override { return inner_->cell_px(); }

  private:
    std::unique_ptr<FeatureEncoder> inner_;
    FeatureScaling scaling_;
};

}  // namespace monoscan::cluster

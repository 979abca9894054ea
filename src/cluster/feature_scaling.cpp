#include "cluster/feature_scaling.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <utility>

namespace monoscan::cluster {

FeatureScaling FeatureScaling::fit(const std::vector<FeatureMap>& maps) {
    if (maps.empty() || maps.front().empty())
        throw std::invalid_argument("feature scaling: no feature cells to fit on");
    const auto dim = static_cast<std::size_t>(maps.front().dim);
    std::vector<double> sum(dim, 0.0), sum_sq(dim, 0.0);
    double n = 0.0;
    for (const FeatureMap& map : maps) {
        if (static_cast<std::size_t>(map.dim) != dim || map.values.size() != map.cells() * dim)
            throw std::invalid_argument("feature scaling: the maps differ in dimension");
        for (std::size_t i = 0; i < map.values.size(); ++i) {
            const double v = map.values[i];
            sum[i % dim] += v;
            sum_sq[i % dim] += v * v;
        }
        n += static_cast<double>(map.cells());
    }
    FeatureScaling s;
    s.mean.resize(dim);
    s.inv_std.resize(dim);
    for (std::size_t d = 0; d < dim; ++d) {
        const double mean = sum[d] / n;
        const double var = std::max(0.0, sum_sq[d] / n - mean * mean);
        s.mean[d] = static_cast<float>(mean);
        // A dimension that does not vary carries no information to weigh up: left as it is.
        s.inv_std[d] = var > 1e-12 ? static_cast<float>(1.0 / std::sqrt(var)) : 1.0F;
    }
    return s;
}

void FeatureScaling::apply(FeatureMap& map) const {
    const std::size_t dim = mean.size();
    if (static_cast<std::size_t>(map.dim) != dim || inv_std.size() != dim)
        throw std::invalid_argument("feature scaling: fitted on another feature dimension");
    for (std::size_t i = 0; i < map.values.size(); ++i)
        map.values[i] = (map.values[i] - mean[i % dim]) * inv_std[i % dim];
}

StandardisedEncoder::StandardisedEncoder(std::unique_ptr<FeatureEncoder> inner,
                                         FeatureScaling scaling)
    : inner_(std::move(inner)), scaling_(std::move(scaling)) {
    if (!inner_) throw std::invalid_argument("StandardisedEncoder needs an encoder");
    if (static_cast<int>(scaling_.mean.size()) != inner_->dim())
        throw std::invalid_argument("feature scaling: fitted on another feature dimension");
}

FeatureMap StandardisedEncoder::encode(const cv::Mat& prepared) const {
    FeatureMap map = inner_->encode(prepared);
    scaling_.apply(map);
    return map;
}

}  // namespace monoscan::cluster

#include "cluster/cluster_builder.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <stdexcept>
#include <string>

#include <opencv2/core.hpp>

#include "cluster/cluster_search.hpp"

namespace monoscan::cluster {

std::optional<BuilderKind> builder_from_name(const std::string& name) {
    if (name == "fixed") return BuilderKind::kFixed;
    if (name == "averaging") return BuilderKind::kAveraging;
    if (name == "kmeans") return BuilderKind::kKMeans;
    if (name == "simple") return BuilderKind::kSimple;
    return std::nullopt;
}

const char* builder_name(BuilderKind kind) {
    switch (kind) {
        case BuilderKind::kFixed:
            return "fixed";
        case BuilderKind::kAveraging:
            return "averaging";
        case BuilderKind::kKMeans:
            return "kmeans";
        case BuilderKind::kSimple:
            return "simple";
    }
    return "?";
}

std::optional<SearchStrategy> search_from_name(const std::string& name) {
    if (name == "fd") return SearchStrategy::kDistanceFirst;
    if (name == "bd") return SearchStrategy::kDistanceBest;
    if (name == "bcs") return SearchStrategy::kBestCosine;
    if (name == "bas") return SearchStrategy::kBestAngle;
    return std::nullopt;
}

const char* search_name(SearchStrategy strategy) {
    switch (strategy) {
        case SearchStrategy::kDistanceFirst:
            return "fd";
        case SearchStrategy::kDistanceBest:
            return "bd";
        case SearchStrategy::kBestCosine:
            return "bcs";
        case SearchStrategy::kBestAngle:
            return "bas";
    }
    return "?";
}

bool is_similarity(SearchStrategy strategy) {
    return strategy == SearchStrategy::kBestCosine || strategy == SearchStrategy::kBestAngle;
}

bool strategy_allowed(BuilderKind kind, SearchStrategy strategy) {
    // Table 3.1: "Since both of these strategies base their limits on radii, they only work for
    // the distance based search strategies."
    if (kind == BuilderKind::kFixed || kind == BuilderKind::kAveraging)
        return !is_similarity(strategy);
    return true;
}

double euclidean_distance(std::span<const float> a, std::span<const float> b) {
    double sum = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) {
        const double d = static_cast<double>(a[k]) - static_cast<double>(b[k]);
        sum += d * d;
    }
    return std::sqrt(sum);
}

double cosine_similarity(std::span<const float> a, std::span<const float> b) {
    double ab = 0.0, aa = 0.0, bb = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) {
        ab += static_cast<double>(a[k]) * b[k];
        aa += static_cast<double>(a[k]) * a[k];
        bb += static_cast<double>(b[k]) * b[k];
    }
    if (aa <= 0.0 || bb <= 0.0) return 0.0;
    return std::clamp(ab / std::sqrt(aa * bb), -1.0, 1.0);
}

double angle_similarity(std::span<const float> a, std::span<const float> b) {
    return 1.0 - std::acos(cosine_similarity(a, b)) / std::numbers::pi;  // Zeltner (3.5)
}

double Cluster::mean_radius() const {
    return hits > 0 ? radius_sum / static_cast<double>(hits) : 0.0;
}

double Cluster::stddev_radius() const {
    if (hits < 2) return 0.0;
    const double n = static_cast<double>(hits);
    const double mean = radius_sum / n;
    return std::sqrt(std::max(0.0, radius_sq_sum / n - mean * mean));
}

void ClusterConfig::validate() const {
    if (init_k < 1 || init_k > 1000) throw std::invalid_argument("ClusterConfig.init_k: 1..1000");
    if (!(fixed_factor > 0.0 && fixed_factor <= 10.0))
        throw std::invalid_argument("ClusterConfig.fixed_factor must be in (0, 10]");
    if (!(averaging_w_max >= 0.0 && averaging_w_max <= 1.0))
        throw std::invalid_argument("ClusterConfig.averaging_w_max must be in [0, 1]");
    if (!(kmeans_factor > 0.0 && kmeans_factor <= 10.0))
        throw std::invalid_argument("ClusterConfig.kmeans_factor must be in (0, 10]");
    if (!(distance_limit > 0.0 && std::isfinite(distance_limit)))
        throw std::invalid_argument("ClusterConfig.distance_limit must be positive");
    if (!(similarity_limit > 0.0 && similarity_limit < 1.0))
        throw std::invalid_argument("ClusterConfig.similarity_limit must be in (0, 1)");
    if (min_hits < 0) throw std::invalid_argument("ClusterConfig.min_hits must be >= 0");
    if (kmeans_attempts < 1 || kmeans_iterations < 1)
        throw std::invalid_argument("ClusterConfig.kmeans_attempts/iterations must be >= 1");
    if (!strategy_allowed(builder, search))
        throw std::invalid_argument(std::string("ClusterConfig.search: the ") +
                                    builder_name(builder) + " builder takes only fd and bd " +
                                    "(Zeltner Table 3.1), not " + search_name(search));
}

std::unique_ptr<ClusterBuilder> make_cluster_builder(const ClusterConfig& config) {
    config.validate();
    switch (config.builder) {
        case BuilderKind::kFixed:
        case BuilderKind::kAveraging:
            return detail::make_radius_builder(config);
        case BuilderKind::kKMeans:
            return detail::make_kmeans_builder(config);
        case BuilderKind::kSimple:
            return detail::make_simple_builder(config);
    }
    throw std::invalid_argument("ClusterConfig.builder: unknown");
}

}  // namespace monoscan::cluster

#include "cluster/cluster_search.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include <opencv2/core.hpp>

namespace monoscan::cluster::detail {

int BuilderBase::find(std::span<const float> v, std::size_t count) const {
    count = std::min(count, clusters_.size());
    int best = -1;
    double best_score = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < count; ++i) {
        const Cluster& c = clusters_[i];
        switch (config_.search) {
            case SearchStrategy::kDistanceFirst:  // (3.2): the first inside its hyper-sphere
                if (euclidean_distance(c.center, v) < c.limit) return static_cast<int>(i);
                break;
            case SearchStrategy::kDistanceBest: {  // (3.3): the nearest, if inside its limit
                const double d = euclidean_distance(c.center, v);
                if (-d > best_score) {
                    best_score = -d;
                    best = static_cast<int>(i);
                }
                break;
            }
            case SearchStrategy::kBestCosine:
            case SearchStrategy::kBestAngle: {  // (3.4), (3.5): the most similar, above limit
                const double s = config_.search == SearchStrategy::kBestCosine
                                     ? cosine_similarity(c.center, v)
                                     : angle_similarity(c.center, v);
                if (s > best_score) {
                    best_score = s;
                    best = static_cast<int>(i);
                }
                break;
            }
        }
    }
    if (best < 0) return -1;
    const double limit = clusters_[static_cast<std::size_t>(best)].limit;
    if (config_.search == SearchStrategy::kDistanceBest) return -best_score < limit ? best : -1;
    return best_score > limit ? best : -1;  // similarity: the limit is a lower bound
}

std::size_t BuilderBase::add(std::span<const float> center, double limit) {
    Cluster c;
    c.id = next_id_++;
    c.center.assign(center.begin(), center.end());
    c.limit = limit;
    clusters_.push_back(std::move(c));
    return clusters_.size() - 1;
}

int BuilderBase::index_of(int id) const {
    // Ids grow with the index (eliminated clusters leave gaps): binary search.
    const auto it = std::lower_bound(clusters_.begin(), clusters_.end(), id,
                                     [](const Cluster& c, int value) { return c.id < value; });
    return it != clusters_.end() && it->id == id ? static_cast<int>(it - clusters_.begin()) : -1;
}

void BuilderBase::update(const cv::Mat& labels, const FeatureMap& features) {
    for (int r = 0; r < features.rows; ++r) {
        const auto* row = labels.ptr<std::int32_t>(r);
        for (int c = 0; c < features.cols; ++c) {
            if (row[c] < 0) continue;
            const int i = index_of(row[c]);
            if (i < 0) continue;
            Cluster& cl = clusters_[static_cast<std::size_t>(i)];
            const double radius = euclidean_distance(cl.center, features.at(r, c));
            ++cl.hits;
            cl.radius_sum += radius;
            cl.radius_sq_sum += radius * radius;
            cl.max_radius = std::max(cl.max_radius, radius);
        }
    }
}

void BuilderBase::check(const FeatureMap& features) {
    if (features.empty()) throw std::invalid_argument("ClusterBuilder: the feature map is empty");
    features.validate();
    if (dim_ == 0) dim_ = features.dim;
    if (features.dim != dim_)
        throw std::invalid_argument("ClusterBuilder: feature dimension " +
                                    std::to_string(features.dim) + ", the first frame's was " +
                                    std::to_string(dim_));
}

void BuilderBase::kmeans(const FeatureMap& features, cv::Mat& local_labels,
                         cv::Mat& centers) const {
    const int n = static_cast<int>(features.cells());
    const cv::Mat data(n, features.dim, CV_32F, const_cast<float*>(features.values.data()));
    const int k = std::min(config_.init_k, n);
    cv::Mat labels;
    // OpenCV's k-means draws from the thread's cv::theRNG(): seed it, then put it back.
    cv::RNG& rng = cv::theRNG();
    const cv::RNG saved = rng;
    rng = cv::RNG(config_.seed + static_cast<std::uint64_t>(frames_) * 7919u);
    cv::kmeans(data, k, labels,
               cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS,
                                config_.kmeans_iterations, 1e-6),
               config_.kmeans_attempts, cv::KMEANS_PP_CENTERS, centers);
    rng = saved;
    local_labels = labels.reshape(1, features.rows);
}

double BuilderBase::mean_limit() const {
    if (clusters_.empty()) return 0.0;
    double sum = 0.0;
    for (const Cluster& c : clusters_) sum += c.limit;
    return sum / static_cast<double>(clusters_.size());
}

}  // namespace monoscan::cluster::detail

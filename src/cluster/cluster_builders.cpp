// The four ClusterBuilder implementations of Zeltner 3.2.3 / Table 3.1.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include <opencv2/core.hpp>

#include "cluster/cluster_search.hpp"

namespace monoscan::cluster::detail {

namespace {

/// A cluster's limit is derived from its radii only once this many cells were assigned to it;
/// before, it keeps the limit it was created with. The thesis leaves this open; with a
/// single cell every radius is 0 and the cluster could never match again.
constexpr long long kMinStatCells = 5;

std::span<const float> row_span(const cv::Mat& m, int r) {
    return {m.ptr<float>(r), static_cast<std::size_t>(m.cols)};
}

/// Fixed and Averaging (3.2.3): a k-means initialisation, then every cell of a frame is
/// matched (FD or BD) against all clusters, those made earlier in the same frame included; a
/// cell that matches none founds a cluster whose limit is the mean of the others' limits (the
/// "global mean"); after the frame the limits are recomputed from the radii.
class RadiusBuilder final : public BuilderBase {
  public:
    using BuilderBase::BuilderBase;

    cv::Mat label(const FeatureMap& features) override {
        check(features);
        cv::Mat labels(features.rows, features.cols, CV_32SC1, cv::Scalar(-1));
        if (clusters_.empty()) {
            // Algorithm 3, INIT: the k-means centres become the first clusters.
            cv::Mat local, centers;
            kmeans(features, local, centers);
            for (int k = 0; k < centers.rows; ++k) add(row_span(centers, k), 0.0);
            labels = local.clone();  // ids 0..k-1 equal the local indices
            update(labels, features);
            refresh(true);
        } else {
            // Algorithm 1, GETLABELS.
            for (int r = 0; r < features.rows; ++r) {
                auto* out = labels.ptr<std::int32_t>(r);
                for (int c = 0; c < features.cols; ++c) {
                    const std::span<const float> v = features.at(r, c);
                    int i = find(v, clusters_.size());
                    if (i < 0) i = static_cast<int>(add(v, mean_limit()));
                    out[c] = clusters_[static_cast<std::size_t>(i)].id;
                }
            }
            update(labels, features);
            refresh(false);
        }
        ++frames_;
        return labels;
    }

  private:
    void refresh(bool all) {
        for (Cluster& c : clusters_) {
            if (!all && c.hits < kMinStatCells) continue;
            if (config_.builder == BuilderKind::kFixed) {
                c.limit = config_.fixed_factor * c.max_radius;  // Table 3.1: 0.5 r_max
            } else {
                // Table 3.1: w1 r_max + w2 (mu_r + sigma_r), w1 + w2 = 1.
                const double w1 = config_.averaging_w_max;
                c.limit = w1 * c.max_radius + (1.0 - w1) * (c.mean_radius() + c.stddev_radius());
            }
        }
    }
};

/// k-means (3.2.3): every frame is clustered by k-means; each local cluster is matched against
/// the clusters of earlier frames (never against this frame's new ones) with 0.5 mu_r as the
/// distance limit or the fixed similarity limit; unmatched local clusters become new clusters.
class KMeansBuilder final : public BuilderBase {
  public:
    using BuilderBase::BuilderBase;

    cv::Mat label(const FeatureMap& features) override {
        check(features);
        cv::Mat local, centers;
        kmeans(features, local, centers);
        const std::size_t known = clusters_.size();
        std::vector<int> id_of(static_cast<std::size_t>(centers.rows), -1);
        for (int k = 0; k < centers.rows; ++k) {
            const int i = find(row_span(centers, k), known);
            const std::size_t index =
                i >= 0 ? static_cast<std::size_t>(i) : add(row_span(centers, k), 0.0);
            id_of[static_cast<std::size_t>(k)] = clusters_[index].id;
        }
        cv::Mat labels(features.rows, features.cols, CV_32SC1);
        for (int r = 0; r < features.rows; ++r)
            for (int c = 0; c < features.cols; ++c)
                labels.at<std::int32_t>(r, c) =
                    id_of[static_cast<std::size_t>(local.at<std::int32_t>(r, c))];
        update(labels, features);
        for (Cluster& c : clusters_)
            c.limit = is_similarity(config_.search) ? config_.similarity_limit
                                                    : config_.kmeans_factor * c.mean_radius();
        ++frames_;
        return labels;
    }
};

/// Simple (3.2.3): no initialisation, fixed limits, hit counting; clusters with fewer hits than
/// the rejection limit are eliminated after each frame (their cells become -1).
class SimpleBuilder final : public BuilderBase {
  public:
    using BuilderBase::BuilderBase;

    cv::Mat label(const FeatureMap& features) override {
        check(features);
        const double limit =
            is_similarity(config_.search) ? config_.similarity_limit : config_.distance_limit;
        cv::Mat labels(features.rows, features.cols, CV_32SC1);
        for (int r = 0; r < features.rows; ++r) {
            auto* out = labels.ptr<std::int32_t>(r);
            for (int c = 0; c < features.cols; ++c) {
                const std::span<const float> v = features.at(r, c);
                int i = find(v, clusters_.size());
                if (i < 0) i = static_cast<int>(add(v, limit));
                out[c] = clusters_[static_cast<std::size_t>(i)].id;
            }
        }
        update(labels, features);
        std::vector<int> dropped;
        for (const Cluster& c : clusters_)
            if (c.hits < config_.min_hits) dropped.push_back(c.id);
        if (!dropped.empty()) {
            std::erase_if(clusters_, [&](const Cluster& c) { return c.hits < config_.min_hits; });
            for (int r = 0; r < labels.rows; ++r) {
                auto* out = labels.ptr<std::int32_t>(r);
                for (int c = 0; c < labels.cols; ++c)
                    if (std::binary_search(dropped.begin(), dropped.end(), out[c])) out[c] = -1;
            }
        }
        ++frames_;
        return labels;
    }
};

}  // namespace

std::unique_ptr<ClusterBuilder> make_radius_builder(const ClusterConfig& config) {
    return std::make_unique<RadiusBuilder>(config);
}
std::unique_ptr<ClusterBuilder> make_kmeans_builder(const ClusterConfig& config) {
    return std::make_unique<KMeansBuilder>(config);
}
std::unique_ptr<ClusterBuilder> make_simple_builder(const ClusterConfig& config) {
    return std::make_unique<SimpleBuilder>(config);
}

}  // namespace monoscan::cluster::detail

#pragma once
// The machinery the ClusterBuilders share (Zeltner 3.2.3): GETCLUSTER's four search strategies,
// NEWCLUSTER, UPDATECLUSTERS (Algorithm 2) and the k-means step (Algorithm 3). Internal to
// the cluster module.

#include <cstddef>
#include <memory>
#include <span>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "cluster/cluster_builder.hpp"
#include "cluster/feature_map.hpp"

namespace monoscan::cluster::detail {

class BuilderBase : public ClusterBuilder {
  public:
    explicit BuilderBase(const ClusterConfig& config) : config_(config) {}
    [[nodiscard]] const std::vector<Cluster>& clusters() const override { return clusters_; }
    [[nodiscard]] int ids_created() const override { return next_id_; }
    [[nodiscard]] const ClusterConfig& config() const override { return config_; }

  protected:
    /// GETCLUSTER: the index in clusters_ (among the first `count`) that matches `v` under the
    /// configured strategy and each cluster's limit, or -1.
    [[nodiscard]] int find(std::span<const float> v, std::size_t count) const;
    /// NEWCLUSTER: appends a cluster with the next id; returns its index.
    std::size_t add(std::span<const float> center, double limit);
    /// UPDATECLUSTERS (Algorithm 2): hits and radius statistics from the cells labelled with
    /// each cluster's id (labels hold ids, -1 = none).
    void update(const cv::Mat& labels, const FeatureMap& features);
    /// Checks the map and fixes the feature dimension at the first call.
    void check(const FeatureMap& features);
    /// k-means over the map's cells (Algorithm 3's KMEANS, OpenCV's, seeded): per-cell local
    /// cluster index (CV_32S, rows x cols) and the centres (k x dim, CV_32F).
    void kmeans(const FeatureMap& features, cv::Mat& local_labels, cv::Mat& centers) const;
    [[nodiscard]] double mean_limit() const;
    [[nodiscard]] int index_of(int id) const;

    ClusterConfig config_;
    std::vector<Cluster> clusters_;
    int next_id_ = 0;
    int dim_ = 0;
    int frames_ = 0;  ///< label() calls so far
};

std::unique_ptr<ClusterBuilder> make_radius_builder(const ClusterConfig& config);
std::unique_ptr<ClusterBuilder> make_kmeans_builder(const ClusterConfig& config);
std::unique_ptr<ClusterBuilder> make_simple_builder(const ClusterConfig& config);

}  // namespace monoscan::cluster::detail

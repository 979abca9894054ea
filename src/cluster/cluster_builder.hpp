#pragma once
// The ClusterBuilders of Zeltner 3.2.3 (Algorithms 1-3, Table 3.1): exchangeable segmentation
// engines in a feature space, one feature vector per cell (FeatureMap). Each call to label()
// assigns every cell of a frame a cluster id; clusters persist across calls, so the same terrain
// keeps its id from frame to frame, and ids are never reused or renumbered.
//
//   builder    init     limit                               new clusters      strategies
//   Fixed      k-means  0.5 r_max                           mean of limits    FD, BD
//   Averaging  k-means  w1 r_max + w2 (mu_r + sigma_r)      mean of limits    FD, BD
//   k-means    k-means  0.5 mu_r (distance), fixed (sim.)   mu_r of its own   all four
//   Simple     none     fixed                               the fixed limit   all four
//
// Search strategies (GETCLUSTER): FD the first cluster, in order of creation, whose centre is
// nearer than its limit (3.2); BD the nearest cluster, if nearer than its limit (3.3); BCS the
// cluster of highest cosine similarity (3.4), if above the limit; BAS the same with the angle
// similarity 1 - acos(cos)/pi (3.5).

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "cluster/feature_map.hpp"

namespace monoscan::cluster {

enum class BuilderKind { kFixed, kAveraging, kKMeans, kSimple };
enum class SearchStrategy { kDistanceFirst, kDistanceBest, kBestCosine, kBestAngle };

/// "fixed", "averaging", "kmeans", "simple"; nullopt for another name.
[[nodiscard]] std::optional<BuilderKind> builder_from_name(const std::string& name);
[[nodiscard]] const char* builder_name(BuilderKind kind);
/// "fd", "bd", "bcs", "bas"; nullopt for another name.
[[nodiscard]] std::optional<SearchStrategy> search_from_name(const std::string& name);
[[nodiscard]] const char* search_name(SearchStrategy strategy);
/// Table 3.1: Fixed and Averaging base their limits on radii, so they take only FD and BD.
[[nodiscard]] bool strategy_allowed(BuilderKind kind, SearchStrategy strategy);
/// True for BCS and BAS: the limit is a lower bound on a similarity in [0, 1].
[[nodiscard]] bool is_similarity(SearchStrategy strategy);

/// Cosine similarity (3.4); 0 when either vector is zero. Angle similarity (3.5) from it.
[[nodiscard]] double cosine_similarity(std::span<const float> a, std::span<const float> b);
[[nodiscard]] double angle_similarity(std::span<const float> a, std::span<const float> b);
[[nodiscard]] double euclidean_distance(std::span<const float> a, std::span<const float> b);

struct ClusterConfig {
    BuilderKind builder = BuilderKind::kSimple;
    SearchStrategy search = SearchStrategy::kDistanceBest;
    int init_k = 10;  ///< k-means clusters: the initialisation and the k-means builder's frames
    double fixed_factor =
        0.5;  ///< Fixed: limit = factor * r_max (3.2.3: "0.5 ... experimentation")
    /// Averaging: w1 r_max + w2 (mu_r + sigma_r), "biased 5 : 1 in favour of the mean radius".
    double averaging_w_max = 1.0 / 6.0;
    double kmeans_factor = 0.5;  ///< k-means builder, distance strategies: factor * mu_r
    /// Simple, distance strategies: the fixed radius limit, in feature units (depends on the
    /// encoder: the thesis's network used 6.0; the cells encoder's features are in [0, 1]).
    double distance_limit = 0.08;
    /// Simple and k-means, similarity strategies: the fixed lower bound (thesis: 0.90-0.98).
    double similarity_limit = 0.95;
    /// Simple: clusters with fewer hits than this after a frame are eliminated ("rejection
    /// limit", thesis: 10); their cells become -1.
    int min_hits = 10;
    int kmeans_attempts = 3;     ///< cv::kmeans restarts
    int kmeans_iterations = 30;  ///< per attempt
    std::uint64_t seed = 1;      ///< k-means initial centres
    /// Throws std::invalid_argument naming the field (also for a strategy Table 3.1 does not
    /// allow with the builder).
    void validate() const;
};

/// A cluster (3.2.3): its centre stays the feature vector it was created from (a k-means
/// centre or a cell's vector) so that ids stay put; hits and radii grow with every frame.
struct Cluster {
    int id = 0;
    std::vector<float> center;
    double limit = 0.0;  ///< radius limit (distance) or similarity lower bound
    long long hits = 0;  ///< cells assigned over all frames
    double max_radius = 0.0;
    double radius_sum = 0.0, radius_sq_sum = 0.0;  ///< over all assigned cells
    [[nodiscard]] double mean_radius() const;
    [[nodiscard]] double stddev_radius() const;
};

class ClusterBuilder {
  public:
    virtual ~ClusterBuilder() = default;
    /// GETLABELS (Algorithm 1; the first call of a k-means-initialised builder is INIT,
    /// Algorithm 3): one cluster id per cell, CV_32SC1 of features.rows x features.cols; -1 for
    /// a cell whose cluster was eliminated (Simple). Throws std::invalid_argument on an empty or
    /// invalid map, or a dimension other than the first map's.
    [[nodiscard]] virtual cv::Mat label(const FeatureMap& features) = 0;
    /// The live clusters, in order of creation.
    [[nodiscard]] virtual const std::vector<Cluster>& clusters() const = 0;
    /// Ids handed out so far (eliminated ones included).
    [[nodiscard]] virtual int ids_created() const = 0;
    [[nodiscard]] virtual const ClusterConfig& config() const = 0;
};

/// The builder config.builder names; validates the config first.
[[nodiscard]] std::unique_ptr<ClusterBuilder> make_cluster_builder(const ClusterConfig& config);

}  // namespace monoscan::cluster

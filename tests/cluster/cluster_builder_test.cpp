#include "cluster/cluster_builder.hpp"

#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <random>
#include <set>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "cluster/cluster_metrics.hpp"

namespace monoscan::cluster {
namespace {

// Three terrains whose feature vectors point in different directions (so cosine and angle
// similarity separate them too), with a little seeded noise.
const std::vector<std::vector<float>> kTerrains = {
    {0.9f, 0.1f, 0.1f, 0.2f}, {0.1f, 0.9f, 0.1f, 0.2f}, {0.1f, 0.1f, 0.9f, 0.2f}};

/// A 6 x 9 map: column blocks of three cells per terrain, in the order `order`; `truth` gets
/// the terrain per cell.
FeatureMap make_map(const std::vector<int>& order, std::uint32_t seed, std::vector<int>& truth,
                    float noise = 0.01f) {
    FeatureMap m(6, 9, 4, 8);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-noise, noise);
    truth.clear();
    for (int r = 0; r < m.rows; ++r)
        for (int c = 0; c < m.cols; ++c) {
            const int t = order[static_cast<std::size_t>(c / 3)];
            truth.push_back(t);
            auto v = m.at(r, c);
            for (int k = 0; k < 4; ++k)
                v[static_cast<std::size_t>(k)] =
                    kTerrains[static_cast<std::size_t>(t)][static_cast<std::size_t>(k)] + u(rng);
        }
    return m;
}

std::vector<int> flat(const cv::Mat& labels) {
    std::vector<int> out;
    for (int r = 0; r < labels.rows; ++r)
        for (int c = 0; c < labels.cols; ++c) out.push_back(labels.at<std::int32_t>(r, c));
    return out;
}

/// The id most cells of terrain t got.
int majority_id(const std::vector<int>& ids, const std::vector<int>& truth, int t) {
    std::map<int, int> count;
    for (std::size_t i = 0; i < ids.size(); ++i)
        if (truth[i] == t) ++count[ids[i]];
    int best = -2, n = 0;
    for (const auto& [id, k] : count)
        if (k > n) {
            best = id;
            n = k;
        }
    return best;
}

ClusterConfig config_for(BuilderKind b, SearchStrategy s) {
    ClusterConfig c;
    c.builder = b;
    c.search = s;
    c.init_k = 3;
    c.distance_limit = 0.2;
    c.similarity_limit = 0.95;
    c.min_hits = 2;
    // Fixed's 0.5 r_max (the thesis's factor for its network) leaves most of a uniform blob
    // outside the limit, and it founds new clusters there; the known answer here needs the limit
    // to cover the blob's spread.
    c.fixed_factor = 1.5;
    return c;
}

struct Combo {
    BuilderKind builder;
    SearchStrategy search;
};

std::vector<Combo> allowed_combos() {
    std::vector<Combo> out;
    for (BuilderKind b :
         {BuilderKind::kFixed, BuilderKind::kAveraging, BuilderKind::kKMeans, BuilderKind::kSimple})
        for (SearchStrategy s : {SearchStrategy::kDistanceFirst, SearchStrategy::kDistanceBest,
                                 SearchStrategy::kBestCosine, SearchStrategy::kBestAngle})
            if (strategy_allowed(b, s)) out.push_back({b, s});
    return out;
}

TEST(ClusterBuilder, TableThreeOneAllowsTwelveCombinations) {
    EXPECT_EQ(allowed_combos().size(), 12u);
    EXPECT_FALSE(strategy_allowed(BuilderKind::kFixed, SearchStrategy::kBestCosine));
    EXPECT_FALSE(strategy_allowed(BuilderKind::kAveraging, SearchStrategy::kBestAngle));
    ClusterConfig c;
    c.builder = BuilderKind::kFixed;
    c.search = SearchStrategy::kBestAngle;
    EXPECT_THROW((void)make_cluster_builder(c), std::invalid_argument);
}

TEST(ClusterBuilder, EveryBuilderAndStrategySeparatesThreeTerrainsAndKeepsTheirIds) {
    for (const Combo& combo : allowed_combos()) {
        SCOPED_TRACE(std::string(builder_name(combo.builder)) + "/" + search_name(combo.search));
        auto builder = make_cluster_builder(config_for(combo.builder, combo.search));
        std::vector<int> truth1, truth2;
        const std::vector<int> ids1 = flat(builder->label(make_map({0, 1, 2}, 1, truth1)));
        // The second frame shows the terrains in another order and with other noise.
        const std::vector<int> ids2 = flat(builder->label(make_map({2, 0, 1}, 2, truth2)));
        for (const auto* pair : {&ids1, &ids2}) {
            const std::vector<int>& truth = pair == &ids1 ? truth1 : truth2;
            const ClusterScores s = score_clusters(*pair, truth);
            EXPECT_DOUBLE_EQ(s.purity, 1.0);
            EXPECT_GE(s.clusters, 3);
        }
        // Same terrain, same id (the k-means builder matches its new frame's centres).
        for (int t = 0; t < 3; ++t)
            EXPECT_EQ(majority_id(ids1, truth1, t), majority_id(ids2, truth2, t)) << t;
        std::set<int> distinct;
        for (int t = 0; t < 3; ++t) distinct.insert(majority_id(ids1, truth1, t));
        EXPECT_EQ(distinct.size(), 3u);
    }
}

TEST(ClusterBuilder, SameFrameAgainGivesTheSameIdsForStableBuilders) {
    // Zeltner 4.2.6: after the first encounter, Simple and Fixed repeat their output.
    for (BuilderKind b : {BuilderKind::kSimple, BuilderKind::kFixed}) {
        auto builder = make_cluster_builder(config_for(b, SearchStrategy::kDistanceFirst));
        std::vector<int> truth;
        const FeatureMap a = make_map({0, 1, 2}, 5, truth);
        const FeatureMap other = make_map({1, 1, 0}, 6, truth);
        (void)builder->label(a);
        const cv::Mat second = builder->label(a);
        (void)builder->label(other);
        const cv::Mat third = builder->label(a);
        EXPECT_DOUBLE_EQ(id_agreement(second, third), 1.0) << builder_name(b);
    }
}

TEST(ClusterBuilder, FirstMatchTakesTheOlderClusterBestMatchTheNearer) {
    // Clusters at 0.0 (id 0) and 0.9 (id 1) with radius limits of 0.5; 0.46 lies in both
    // hyper-spheres, nearer to the second.
    for (SearchStrategy s : {SearchStrategy::kDistanceFirst, SearchStrategy::kDistanceBest}) {
        ClusterConfig c = config_for(BuilderKind::kSimple, s);
        c.distance_limit = 0.5;
        c.min_hits = 0;
        auto builder = make_cluster_builder(c);
        FeatureMap one(1, 1, 1, 8);
        one.values = {0.0f};
        EXPECT_EQ(builder->label(one).at<std::int32_t>(0, 0), 0);
        one.values = {0.9f};
        EXPECT_EQ(builder->label(one).at<std::int32_t>(0, 0), 1);
        one.values = {0.6f};  // outside cluster 0, inside cluster 1
        EXPECT_EQ(builder->label(one).at<std::int32_t>(0, 0), 1) << search_name(s);
        one.values = {0.46f};
        EXPECT_EQ(builder->label(one).at<std::int32_t>(0, 0),
                  s == SearchStrategy::kDistanceFirst ? 0 : 1)
            << search_name(s);
        EXPECT_EQ(builder->ids_created(), 2);
    }
}

TEST(ClusterBuilder, SimpleEliminatesClustersBelowTheRejectionLimit) {
    ClusterConfig c = config_for(BuilderKind::kSimple, SearchStrategy::kDistanceBest);
    c.min_hits = 3;
    auto builder = make_cluster_builder(c);
    FeatureMap m(1, 5, 1, 8);
    m.values = {0.0f, 0.01f, 0.02f, 5.0f, 0.0f};  // one outlier
    const cv::Mat labels = builder->label(m);
    EXPECT_EQ(labels.at<std::int32_t>(0, 3), -1);
    EXPECT_EQ(labels.at<std::int32_t>(0, 0), 0);
    EXPECT_EQ(builder->clusters().size(), 1u);
    EXPECT_EQ(builder->ids_created(), 2);  // the eliminated id is not reused
}

/// The slow obvious reference for Simple without elimination: every cell against every
/// cluster in a plain double loop.
std::vector<int> reference_simple(const std::vector<FeatureMap>& frames, SearchStrategy s,
                                  double limit) {
    std::vector<std::vector<float>> centers;
    std::vector<int> out;
    for (const FeatureMap& f : frames)
        for (std::size_t cell = 0; cell < f.cells(); ++cell) {
            std::span<const float> v(f.values.data() + cell * 4, 4);
            int found = -1;
            double best = s == SearchStrategy::kDistanceBest ? 1e300 : -1e300;
            for (std::size_t k = 0; k < centers.size(); ++k) {
                double d = 0;
                for (int j = 0; j < 4; ++j) d += (centers[k][j] - v[j]) * (centers[k][j] - v[j]);
                d = std::sqrt(d);
                double dot = 0, na = 0, nb = 0;
                for (int j = 0; j < 4; ++j) {
                    dot += centers[k][j] * v[j];
                    na += centers[k][j] * centers[k][j];
                    nb += v[j] * v[j];
                }
                const double cosine = dot / std::sqrt(na * nb);
                const double score = s == SearchStrategy::kBestAngle
                                         ? 1.0 - std::acos(std::min(1.0, cosine)) / std::numbers::pi
                                         : cosine;
                if (s == SearchStrategy::kDistanceFirst) {
                    if (d < limit) {
                        found = static_cast<int>(k);
                        break;
                    }
                } else if (s == SearchStrategy::kDistanceBest) {
                    if (d < best) {
                        best = d;
                        found = static_cast<int>(k);
                    }
                } else if (score > best) {
                    best = score;
                    found = static_cast<int>(k);
                }
            }
            if (found >= 0 && s == SearchStrategy::kDistanceBest && !(best < limit)) found = -1;
            if (found >= 0 &&
                (s == SearchStrategy::kBestCosine || s == SearchStrategy::kBestAngle) &&
                !(best > limit))
                found = -1;
            if (found < 0) {
                centers.emplace_back(v.begin(), v.end());
                found = static_cast<int>(centers.size()) - 1;
            }
            out.push_back(found);
        }
    return out;
}

TEST(ClusterBuilder, SimpleMatchesTheSlowReferenceOnNoisyFeatures) {
    for (SearchStrategy s : {SearchStrategy::kDistanceFirst, SearchStrategy::kDistanceBest,
                             SearchStrategy::kBestCosine, SearchStrategy::kBestAngle}) {
        ClusterConfig c = config_for(BuilderKind::kSimple, s);
        c.min_hits = 0;
        c.distance_limit = 0.15;
        c.similarity_limit = s == SearchStrategy::kBestAngle ? 0.93 : 0.97;
        auto builder = make_cluster_builder(c);
        std::vector<FeatureMap> frames;
        std::vector<int> truth, got;
        for (std::uint32_t f = 0; f < 3; ++f) {
            frames.push_back(make_map({static_cast<int>(f % 3), 1, 2}, 10 + f, truth, 0.15f));
            for (int id : flat(builder->label(frames.back()))) got.push_back(id);
        }
        const double limit = is_similarity(s) ? c.similarity_limit : c.distance_limit;
        EXPECT_EQ(got, reference_simple(frames, s, limit)) << search_name(s);
        EXPECT_GT(builder->clusters().size(), 3u);  // the noise makes more than three
    }
}

TEST(ClusterBuilder, SimilaritiesHaveTheirDefiningValues) {
    const std::vector<float> a{1, 0}, b{0, 2}, c{3, 0}, d{1, 1};
    EXPECT_DOUBLE_EQ(cosine_similarity(a, c), 1.0);
    EXPECT_NEAR(cosine_similarity(a, b), 0.0, 1e-12);
    EXPECT_NEAR(angle_similarity(a, b), 0.5, 1e-12);
    EXPECT_NEAR(angle_similarity(a, d), 0.75, 1e-12);
    EXPECT_NEAR(euclidean_distance(a, b), std::sqrt(5.0), 1e-12);
}

TEST(ClusterBuilder, DeterministicForASeedAndRejectsBadMaps) {
    for (BuilderKind b : {BuilderKind::kFixed, BuilderKind::kKMeans}) {
        std::vector<int> truth;
        const FeatureMap m = make_map({0, 1, 2}, 3, truth, 0.1f);
        auto one = make_cluster_builder(config_for(b, SearchStrategy::kDistanceBest));
        auto two = make_cluster_builder(config_for(b, SearchStrategy::kDistanceBest));
        EXPECT_EQ(flat(one->label(m)), flat(two->label(m)));
        EXPECT_THROW((void)one->label(FeatureMap()), std::invalid_argument);
        EXPECT_THROW((void)one->label(FeatureMap(2, 2, 3, 8)), std::invalid_argument);  // dim
    }
}

}  // namespace
}  // namespace monoscan::cluster

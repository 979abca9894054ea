#include "classify/knn_classifier.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace monoscan::classify {
namespace {

// Two overlapping Gaussian classes with very different per-dimension scales.
std::vector<float> gaussian_samples(int n, int dims, double offset, unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> g(0.0, 1.0);
    std::vector<float> out;
    for (int i = 0; i < n; ++i) {
        for (int d = 0; d < dims; ++d) {
            const double scale = d % 2 == 0 ? 100.0 : 0.5;
            out.push_back(static_cast<float>((g(rng) + offset) * scale + 10.0 * d));
        }
    }
    return out;
}

TEST(KnnRatioClassifier, MatchesBruteForce) {
    for (const int dims : {1, 2, 6, 9}) {
        const auto trav = gaussian_samples(300, dims, 0.0, 1);
        const auto untrav = gaussian_samples(250, dims, 1.0, 2);
        const KnnConfig config{.neighbors = 7};
        const KnnRatioClassifier clf(trav, untrav, dims, config);
        const auto queries = gaussian_samples(50, dims, 0.5, 3);
        for (std::size_t i = 0; i < queries.size(); i += dims) {
            const KnnScore fast = clf.score_details(queries.data() + i);
            const KnnScore slow = brute_force_knn_score(trav, untrav, dims, config,
                                                        clf.standardization(), queries.data() + i);
            EXPECT_NEAR(fast.d_trav, slow.d_trav, 1e-4 * (1 + slow.d_trav)) << dims;
            EXPECT_NEAR(fast.d_untrav, slow.d_untrav, 1e-4 * (1 + slow.d_untrav)) << dims;
            EXPECT_NEAR(fast.score, slow.score, 1e-4 * (1 + slow.score)) << dims;
            EXPECT_EQ(clf.traversable(queries.data() + i), slow.score >= config.threshold);
        }
    }
}

// The bounded second query: for queries well inside one class, far from the other (where the
// radius cap prunes most and the lower bound decides), near the decision boundary, and with a
// class smaller than N, the decision is the exact score's.
TEST(KnnRatioClassifier, BoundedSecondQueryDecidesExactly) {
    const int dims = 6;
    const auto trav = gaussian_samples(300, dims, 0.0, 7);
    const auto untrav = gaussian_samples(300, dims, 3.0, 8);
    const auto small = gaussian_samples(4, dims, 3.0, 9);
    for (const double offset : {-1.0, 0.0, 1.5, 3.0, 4.0}) {
        const auto queries = gaussian_samples(60, dims, offset, 10);
        for (const auto* obstacles : {&untrav, &small}) {
            const KnnRatioClassifier clf(trav, *obstacles, dims, {.neighbors = 10});
            for (std::size_t i = 0; i < queries.size(); i += dims) {
                const bool exact = clf.score(queries.data() + i) >= 0.8;
                EXPECT_EQ(clf.traversable(queries.data() + i), exact) << offset;
            }
        }
    }
}

// traversable() may stop the floor query early; its decision must still be the exact one,
// also for queries whose score lies right at the threshold and for several neighbour counts.
TEST(KnnRatioClassifier, EarlyStoppingDecisionEqualsExactScore) {
    const int dims = 6;
    const auto trav = gaussian_samples(400, dims, 0.0, 4);
    const auto untrav = gaussian_samples(400, dims, 0.7, 5);
    const auto queries = gaussian_samples(200, dims, 0.35, 6);
    for (const int k : {1, 10, 128}) {
        for (const double threshold : {0.8, 1.25}) {
            const KnnConfig config{.neighbors = k, .threshold = threshold};
            const KnnRatioClassifier clf(trav, untrav, dims, config);
            int floor = 0;
            for (std::size_t i = 0; i < queries.size(); i += dims) {
                const double score = clf.score(queries.data() + i);
                const bool t = clf.traversable(queries.data() + i);
                EXPECT_EQ(t, score >= threshold) << "k " << k << " query " << i / dims;
                floor += t;
            }
            // Both answers occur, so both paths (stopped and exact) ran.
            EXPECT_GT(floor, 0);
            EXPECT_LT(floor, 200);
        }
    }
    // A query exactly between the classes: score 1, traversable for threshold 1.
    const std::vector<float> a = {0.0f, 2.0f}, b = {4.0f, 6.0f};
    const KnnRatioClassifier clf(a, b, 1, {.neighbors = 2, .threshold = 1.0, .standardize = false});
    const float q = 3.0f;
    EXPECT_DOUBLE_EQ(clf.score(&q), 1.0);
    EXPECT_TRUE(clf.traversable(&q));
}

// The mean distance the scans depend on, bit for bit: the N smallest squared distances, each
// summed over the dimensions in order in float (as nanoflann's L2_Simple_Adaptor), their
// square roots in double summed in ascending order.
double exact_float_mean(const std::vector<float>& samples, const Standardization& s, int dims,
                        const float* raw_query, int neighbors) {
    std::vector<float> q(static_cast<std::size_t>(dims)), p(q.size());
    s.apply(raw_query, q.data());
    std::vector<float> d2;
    for (std::size_t i = 0; i < samples.size(); i += static_cast<std::size_t>(dims)) {
        s.apply(samples.data() + i, p.data());
        float sum = 0.0f;
        for (int k = 0; k < dims; ++k) {
            const float diff = q[k] - p[k];
            sum += diff * diff;
        }
        d2.push_back(sum);
    }
    std::sort(d2.begin(), d2.end());
    const std::size_t n = std::min<std::size_t>(d2.size(), static_cast<std::size_t>(neighbors));
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) sum += std::sqrt(static_cast<double>(d2[i]));
    return sum / static_cast<double>(n);
}

// The k-d tree (SIMD leaves, nanoflann's splits) gives exactly the float-sorted mean distances,
// also with many duplicate samples (zero-width splits), queries on a sample, few samples per
// class, and every dimension the tree specialises or not.
TEST(KnnRatioClassifier, MeanDistancesAreTheExactFloatOnes) {
    for (const int dims : {1, 3, 6, 7}) {
        auto trav = gaussian_samples(500, dims, 0.0, 21);
        const auto untrav = gaussian_samples(37, dims, 1.0, 22);
        // 200 copies of one sample and a block of values equal in one dimension.
        for (int i = 0; i < 200; ++i) trav.insert(trav.end(), trav.begin(), trav.begin() + dims);
        for (std::size_t i = 0; i + dims <= 100u * dims; i += dims) trav[i] = 5.0f;
        auto queries = gaussian_samples(40, dims, 0.5, 23);
        queries.insert(queries.end(), trav.begin(), trav.begin() + dims);  // a duplicated sample
        for (const int k : {1, 10, 50}) {
            const KnnConfig config{.neighbors = k};
            const KnnRatioClassifier clf(trav, untrav, dims, config);
            for (std::size_t i = 0; i < queries.size(); i += dims) {
                const KnnScore s = clf.score_details(queries.data() + i);
                EXPECT_EQ(s.d_trav, exact_float_mean(trav, clf.standardization(), dims,
                                                     queries.data() + i, k))
                    << "dims " << dims << " k " << k;
                EXPECT_EQ(s.d_untrav, exact_float_mean(untrav, clf.standardization(), dims,
                                                       queries.data() + i, k))
                    << "dims " << dims << " k " << k;
            }
        }
    }
}

// traversable() first tries to prove floor from an upper bound of d_trav (the floor tree's
// first leaves) and a lower bound of d_untrav (obstacle samples within a radius). Across
// queries deep in the floor class, deep in the obstacle class and in between, thresholds
// around 1 and class sizes below N, its decision is the exact score's.
TEST(KnnRatioClassifier, FloorProbeDecidesExactly) {
    const int dims = 6;
    const auto trav = gaussian_samples(600, dims, 0.0, 31);
    const auto untrav = gaussian_samples(600, dims, 2.0, 32);
    const auto few = gaussian_samples(3, dims, 2.0, 33);
    int floor = 0, total = 0;
    for (const double offset : {-2.0, 0.0, 0.8, 1.0, 1.2, 2.0, 4.0}) {
        const auto queries = gaussian_samples(40, dims, offset, 34);
        for (const auto* obstacles : {&untrav, &few}) {
            for (const double threshold : {0.5, 0.8, 1.0, 1.5}) {
                const KnnConfig config{.neighbors = 10, .threshold = threshold};
                const KnnRatioClassifier clf(trav, *obstacles, dims, config);
                for (std::size_t i = 0; i < queries.size(); i += dims) {
                    const bool exact = clf.score(queries.data() + i) >= threshold;
                    const bool fast = clf.traversable(queries.data() + i);
                    EXPECT_EQ(fast, exact) << "offset " << offset << " threshold " << threshold;
                    floor += fast;
                    ++total;
                }
            }
        }
    }
    EXPECT_GT(floor, total / 5);
    EXPECT_LT(floor, total - total / 5);
}

TEST(KnnRatioClassifier, ScoreDirectionAndThreshold) {
    // One dimension: floor samples near 0, obstacle samples near 10.
    const std::vector<float> trav = {0.0f, 0.1f, -0.1f}, untrav = {10.0f, 10.1f, 9.9f};
    const KnnRatioClassifier clf(trav, untrav, 1, {.neighbors = 1, .standardize = false});
    const float near_floor = 1.0f, near_obstacle = 9.0f, middle = 5.0f;
    EXPECT_GT(clf.score(&near_floor), 1.0);  // d_untrav / d_trav: high = traversable
    EXPECT_TRUE(clf.traversable(&near_floor));
    EXPECT_FALSE(clf.traversable(&near_obstacle));
    EXPECT_NEAR(clf.score(&middle), 1.0, 1e-6);
    EXPECT_TRUE(clf.traversable(&middle));  // 1.0 >= 0.8: ties lean to floor
    const KnnScore s = clf.score_details(&near_obstacle);
    EXPECT_NEAR(s.d_trav, 8.9, 1e-5);
    EXPECT_NEAR(s.d_untrav, 0.9, 1e-5);
}

TEST(KnnRatioClassifier, StandardisationIsZScoreOfPooledSamples) {
    const std::vector<float> a = {0.0f, 100.0f}, b = {2.0f, 300.0f};
    const Standardization s = Standardization::fit(a, b, 2);
    EXPECT_DOUBLE_EQ(s.mean[0], 1.0);
    EXPECT_DOUBLE_EQ(s.mean[1], 200.0);
    EXPECT_DOUBLE_EQ(s.scale[0], 1.0);
    EXPECT_DOUBLE_EQ(s.scale[1], 100.0);
    float out[2];
    const float in[2] = {3.0f, 0.0f};
    s.apply(in, out);
    EXPECT_FLOAT_EQ(out[0], 2.0f);
    EXPECT_FLOAT_EQ(out[1], -2.0f);
}

TEST(KnnRatioClassifier, FewerSamplesThanNeighboursUsesAll) {
    const std::vector<float> trav = {0.0f, 2.0f}, untrav = {10.0f};
    const KnnRatioClassifier clf(trav, untrav, 1, {.neighbors = 5, .standardize = false});
    const float q = 0.0f;
    const KnnScore s = clf.score_details(&q);
    EXPECT_NEAR(s.d_trav, 1.0, 1e-6);
    EXPECT_NEAR(s.d_untrav, 10.0, 1e-6);
}

// A frame's floor references act exactly as further floor samples: with them, score() and
// traversable() give the same floats and decisions as a classifier whose floor tree holds
// them (same standardisation), across queries deep in either class and in between, neighbour
// counts above the references' count, dimensions the tree specialises or not, a reference
// lying on a query and a class smaller than N. With none, the answers are those without.
TEST(KnnRatioClassifier, FloorReferencesActAsFloorSamples) {
    for (const int dims : {3, 6}) {
        const auto trav = gaussian_samples(500, dims, 0.0, 41);
        const auto untrav = gaussian_samples(500, dims, 1.5, 42);
        const auto few = gaussian_samples(5, dims, 1.5, 43);
        auto refs = gaussian_samples(37, dims, 1.2, 44);  // a darker floor, nearer the obstacles
        // and a floor far from both: more than one block of references (kBlockLanes), some of
        // them beyond a query's N-th nearest, which the scan skips by their box.
        const auto far_refs = gaussian_samples(60, dims, -2.5, 46);
        refs.insert(refs.end(), far_refs.begin(), far_refs.end());
        for (const int k : {1, 10, 50}) {
            for (const auto* obstacles : {&untrav, &few}) {
                const KnnConfig config{.neighbors = k, .threshold = 1.0};
                const KnnRatioClassifier plain(trav, *obstacles, dims, config);
                std::vector<float> joined = trav;
                joined.insert(joined.end(), refs.begin(), refs.end());
                const KnnRatioClassifier merged(joined, *obstacles, dims, config,
                                                plain.standardization());
                FloorReferences references, none;
                plain.set_floor_references(refs.data(), refs.size() / dims, references);
                plain.set_floor_references(refs.data(), 0, none);
                ASSERT_EQ(references.size(), refs.size() / dims);
                EXPECT_TRUE(none.empty());
                int changed = 0;
                for (const double offset : {-1.0, 0.0, 1.0, 1.2, 1.5, 3.0}) {
                    auto queries = gaussian_samples(30, dims, offset, 45);
                    queries.insert(queries.end(), refs.begin(), refs.begin() + dims);
                    for (std::size_t i = 0; i < queries.size(); i += dims) {
                        const float* q = queries.data() + i;
                        const KnnScore with = plain.score_details(q, references);
                        const KnnScore want = merged.score_details(q);
                        EXPECT_EQ(with.d_trav, want.d_trav) << dims << " k " << k;
                        EXPECT_EQ(with.d_untrav, want.d_untrav);
                        EXPECT_EQ(plain.score(q, references), want.score);
                        EXPECT_EQ(plain.traversable(q, references), merged.traversable(q));
                        EXPECT_EQ(plain.traversable(q, references), want.score >= 1.0);
                        // At other thresholds too (side edges ask for twice the threshold).
                        for (const double t : {0.5, 2.0})
                            EXPECT_EQ(plain.score_at_least(q, references, t), want.score >= t);
                        EXPECT_EQ(plain.score(q, none), plain.score(q));
                        EXPECT_EQ(plain.traversable(q, none), plain.traversable(q));
                        changed += plain.traversable(q, references) != plain.traversable(q);
                    }
                }
                // The references turn some obstacle decisions into floor ones.
                if (k == 10 && obstacles == &untrav) {
                    EXPECT_GT(changed, 0) << dims;
                }
            }
        }
        refs[0] = std::nanf("");
        FloorReferences bad;
        const KnnRatioClassifier clf(trav, untrav, dims);
        EXPECT_THROW(clf.set_floor_references(refs.data(), 1, bad), std::invalid_argument);
    }
}

TEST(KnnRatioClassifier, BadInputIsRejected) {
    const std::vector<float> some = {1.0f, 2.0f}, none;
    EXPECT_THROW(KnnRatioClassifier(none, some, 1), std::invalid_argument);
    EXPECT_THROW(KnnRatioClassifier(some, none, 1), std::invalid_argument);
    EXPECT_THROW(KnnRatioClassifier({1.0f, 2.0f, 3.0f}, some, 2), std::invalid_argument);
    EXPECT_THROW(KnnRatioClassifier(some, some, 0), std::invalid_argument);
    EXPECT_THROW(KnnRatioClassifier(some, some, 1, {.neighbors = 0}), std::invalid_argument);
    EXPECT_THROW(KnnRatioClassifier(some, some, 1, {.threshold = -1.0}), std::invalid_argument);
    EXPECT_THROW(KnnRatioClassifier(some, some, 1, {}, Standardization::identity(2)),
                 std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::classify

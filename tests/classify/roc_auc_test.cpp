#include "classify/roc_auc.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace monoscan::classify {
namespace {

TEST(RocAuc, CountsOrderedPairsWithTiesHalf) {
    EXPECT_DOUBLE_EQ(roc_auc({3.0, 4.0}, {1.0, 2.0}), 1.0);  // perfectly separated
    EXPECT_DOUBLE_EQ(roc_auc({1.0, 2.0}, {3.0, 4.0}), 0.0);  // perfectly reversed
    EXPECT_DOUBLE_EQ(roc_auc({1.0}, {1.0}), 0.5);            // a tie counts half
    // Pairs (p, n): (2,1) right, (2,3) wrong, (4,1) right, (4,3) right -> 3 of 4.
    EXPECT_DOUBLE_EQ(roc_auc({2.0, 4.0}, {3.0, 1.0}), 0.75);
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_DOUBLE_EQ(roc_auc({inf, 1.0}, {inf, 0.5}), 0.625);  // (inf,inf) ties, 2.5 of 4
}

TEST(RocAuc, EqualsTheSlowPairwiseReference) {
    std::mt19937 rng(7);
    std::normal_distribution<double> g(0.0, 1.0);
    for (const int n : {1, 5, 200}) {
        std::vector<double> pos, neg;
        // Rounded scores, so that ties occur within and across the classes.
        for (int i = 0; i < n; ++i) pos.push_back(std::round(4.0 * (g(rng) + 0.7)) / 4.0);
        for (int i = 0; i < n + 3; ++i) neg.push_back(std::round(4.0 * g(rng)) / 4.0);
        EXPECT_NEAR(roc_auc(pos, neg), roc_auc_by_pairs(pos, neg), 1e-12) << n;
    }
}

TEST(RocAuc, RejectsAnEmptyClassAndNaN) {
    EXPECT_THROW(roc_auc({}, {1.0}), std::invalid_argument);
    EXPECT_THROW(roc_auc({1.0}, {}), std::invalid_argument);
    EXPECT_THROW(roc_auc({std::nan("")}, {1.0}), std::invalid_argument);
    EXPECT_THROW(roc_auc_by_pairs({1.0}, {std::nan("")}), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::classify

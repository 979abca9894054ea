#include "classify/relaxation.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace monoscan::classify {
namespace {

cv::Mat split_labels(int rows, int cols, int split) {
    cv::Mat l(rows, cols, CV_8S, cv::Scalar(1));
    l.rowRange(0, split).setTo(0);
    return l;
}

TEST(Relaxation, YamamotoCoefficientRangeAndSigns) {
    EXPECT_NEAR(yamamoto_coefficient(0.5, 0.5), 0.0, 1e-12);   // independent: no influence
    EXPECT_NEAR(yamamoto_coefficient(0.5, 1.0), 1.0, 1e-12);   // always together
    EXPECT_NEAR(yamamoto_coefficient(0.5, 0.0), -1.0, 1e-12);  // never together
    for (double p = 0.05; p < 1; p += 0.1)
        for (double q = 0.0; q <= 1.0; q += 0.1) {
            const double r = yamamoto_coefficient(p, q);
            EXPECT_GE(r, -1.0 - 1e-12);
            EXPECT_LE(r, 1.0 + 1e-12);
            EXPECT_EQ(r > 1e-12, q > p + 1e-12);
        }
}

TEST(Relaxation, CompatibilityFromCountsMatchesAHandCount) {
    // 4 x 3 grid, top row obstacle: direction 6 is (0, +1), the neighbour below.
    const Compatibility c = learn_compatibility(split_labels(4, 3, 1));
    // Priors with add-one: obstacle (3 + 1) / 14, traversable (9 + 1) / 14.
    EXPECT_NEAR(c.prior[0], 4.0 / 14, 1e-12);
    // Pairs (label of i, label of j) with j below i: (0, 1) x 3, (1, 1) x 6.
    // p(t = 0 | t' = 1) = (3 + 1) / (3 + 6 + 2) = 4/11.
    EXPECT_NEAR(c.r[6][0][1], yamamoto_coefficient(4.0 / 14, 4.0 / 11), 1e-12);
    // p(t = 1 | t' = 0) = (0 + 1) / (0 + 0 + 2) = 0.5 with add-one on an empty column.
    EXPECT_NEAR(c.r[6][1][0], yamamoto_coefficient(10.0 / 14, 0.5), 1e-12);
    EXPECT_THROW(learn_compatibility(cv::Mat(2, 2, CV_8U)), std::invalid_argument);
}

TEST(Relaxation, RemovesAnIsolatedErrorAndKeepsTheBoundary) {
    const cv::Mat truth = split_labels(12, 12, 5);
    const Compatibility c = learn_compatibility(truth);
    cv::Mat p0(12, 12, CV_32F);
    for (int y = 0; y < 12; ++y)
        for (int x = 0; x < 12; ++x) p0.at<float>(y, x) = truth.at<std::int8_t>(y, x) ? 0.7f : 0.3f;
    p0.at<float>(9, 6) = 0.4f;  // a spurious obstacle in the floor
    p0.at<float>(2, 3) = 0.6f;  // a spurious floor patch in the obstacle
    p0.at<float>(0, 0) = NAN;   // no node
    const RelaxationResult r = relax(p0, c);
    EXPECT_TRUE(r.settled);
    EXPECT_GT(r.iterations, 1);
    EXPECT_GT(r.probability.at<float>(9, 6), 0.5f);
    EXPECT_LT(r.probability.at<float>(2, 3), 0.5f);
    EXPECT_TRUE(std::isnan(r.probability.at<float>(0, 0)));
    for (int y = 0; y < 12; ++y)
        for (int x = 1; x < 12; ++x)
            EXPECT_EQ(r.probability.at<float>(y, x) >= 0.5f, truth.at<std::int8_t>(y, x) == 1)
                << y << "," << x;
    // With no compatibility (all r = 0) nothing moves.
    const RelaxationResult still = relax(p0, Compatibility{});
    EXPECT_EQ(still.iterations, 1);
    EXPECT_FLOAT_EQ(still.probability.at<float>(9, 6), 0.4f);
}

TEST(Relaxation, BadConfig) {
    RelaxationConfig cfg;
    cfg.weight = 0.5;
    EXPECT_THROW(relax(cv::Mat(2, 2, CV_32F, cv::Scalar(0.5)), Compatibility{}, cfg),
                 std::invalid_argument);
    EXPECT_THROW(relax(cv::Mat(2, 2, CV_8U), Compatibility{}), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::classify

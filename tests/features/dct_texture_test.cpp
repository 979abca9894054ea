#include "features/dct_texture.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace monoscan::features {
namespace {

/// Orthonormal 2-D DCT-II by its definition (the slow reference for cv::dct).
double dct_coefficient(const cv::Mat& p, int k, int l) {
    const int n = p.rows;
    double s = 0;
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c)
            s += p.at<float>(r, c) * std::cos(M_PI * (2 * r + 1) * k / (2.0 * n)) *
                 std::cos(M_PI * (2 * c + 1) * l / (2.0 * n));
    const double ak = k == 0 ? std::sqrt(1.0 / n) : std::sqrt(2.0 / n);
    const double al = l == 0 ? std::sqrt(1.0 / n) : std::sqrt(2.0 / n);
    return ak * al * s;
}

TEST(DctTexture, RegionLayoutFollowsThePapersExamples) {
    EXPECT_EQ(dct_region(0, 0), 0);
    // C4 = D(1,3), D(1,4), D(2,3), D(2,4) in the paper's 1-based indices.
    EXPECT_EQ(dct_region(0, 2), 4);
    EXPECT_EQ(dct_region(0, 3), 4);
    EXPECT_EQ(dct_region(1, 2), 4);
    EXPECT_EQ(dct_region(1, 3), 4);
    EXPECT_EQ(dct_region(15, 15), 12);
    std::vector<int> size(kDctFeatureCount, 0);
    for (int r = 0; r < 16; ++r)
        for (int c = 0; c < 16; ++c) ++size[static_cast<std::size_t>(dct_region(r, c))];
    const std::vector<int> expected{1, 1, 1, 1, 4, 4, 4, 16, 16, 16, 64, 64, 64};
    EXPECT_EQ(size, expected);
    EXPECT_THROW(dct_region(16, 0), std::invalid_argument);
}

TEST(DctTexture, FeaturesMatchTheDefinition) {
    cv::Mat p(16, 16, CV_32F);
    cv::RNG rng(4);
    rng.fill(p, cv::RNG::UNIFORM, 0, 180);
    const DctFeatures f = dct_features(p);
    std::vector<double> sum(13, 0), sum2(13, 0), n(13, 0);
    for (int k = 0; k < 16; ++k)
        for (int l = 0; l < 16; ++l) {
            const double d = dct_coefficient(p, k, l);
            const auto r = static_cast<std::size_t>(dct_region(k, l));
            sum[r] += d;
            sum2[r] += d * d;
            n[r] += 1;
        }
    for (std::size_t r = 0; r < 13; ++r) {
        const double m = sum[r] / n[r];
        const double expect = r < 4 ? m : sum2[r] / n[r] - m * m;
        EXPECT_NEAR(f[r], expect, 1e-3 * (1 + std::abs(expect))) << "region " << r;
    }
}

TEST(DctTexture, FlatPatchHasOnlyDcAndStripesRaiseHighFrequencyVariance) {
    const DctFeatures flat = dct_features(cv::Mat(16, 16, CV_32F, cv::Scalar(50)));
    EXPECT_NEAR(flat[0], 50 * 16, 1e-2);  // orthonormal DC = 16 * mean
    for (std::size_t k = 1; k < 13; ++k) EXPECT_NEAR(flat[k], 0, 1e-3);
    cv::Mat stripes(16, 16, CV_32F);
    for (int r = 0; r < 16; ++r)
        for (int c = 0; c < 16; ++c) stripes.at<float>(r, c) = c % 2 ? 100.0f : 0.0f;
    const DctFeatures s = dct_features(stripes);
    EXPECT_GT(s[10], 1.0);  // the finest horizontal frequencies (top-right 8x8 block)
    EXPECT_NEAR(s[11], 0, 1e-3);
}

TEST(DctTexture, GridLayoutAndBadInput) {
    cv::Mat hue(40, 48, CV_8U);
    cv::RNG(1).fill(hue, cv::RNG::UNIFORM, 0, 180);
    const cv::Mat g = dct_feature_grid(hue, 8);
    EXPECT_EQ(g.rows, 4 * 5);  // (40-16)/8+1 = 4 rows, (48-16)/8+1 = 5 columns
    EXPECT_EQ(g.cols, kDctFeatureCount);
    cv::Mat patch;
    hue(cv::Rect(16, 8, 16, 16)).convertTo(patch, CV_32F);
    const DctFeatures f = dct_features(patch);
    for (int k = 0; k < kDctFeatureCount; ++k)
        EXPECT_NEAR(g.at<float>(1 * 5 + 2, k), f[static_cast<std::size_t>(k)],
                    1e-3 * (1 + std::abs(f[static_cast<std::size_t>(k)])));
    EXPECT_THROW(dct_feature_grid(cv::Mat(8, 8, CV_8U), 8), std::invalid_argument);
    EXPECT_THROW(dct_features(cv::Mat(8, 8, CV_32F)), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::features

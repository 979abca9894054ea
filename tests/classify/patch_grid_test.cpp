#include "classify/patch_grid.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace monoscan::classify {
namespace {

TEST(PatchGrid, LabelsByTheNinetyPercentRule) {
    const PatchGrid g = PatchGrid::over(32, 16);
    EXPECT_EQ(g.nx, 3);
    EXPECT_EQ(g.ny, 1);
    Mask m(32, 16, Mask::kTraversable);
    // Patch 1 (x 8..23): 10 % obstacle pixels -> not > 90 % traversable -> no label.
    for (int v = 0; v < 16; ++v)
        for (int u = 8; u < 8 + 2; ++u) m.at(v, u) = Mask::kObstacle;
    for (int v = 0; v < 8; ++v) m.at(v, 8 + 2) = Mask::kObstacle;  // 2*16 + 8 = 40 of 256
    // Patch 2 (x 16..31): unknown pixels do not count against a class.
    for (int v = 0; v < 6; ++v)
        for (int u = 24; u < 32; ++u) m.at(v, u) = Mask::kUnknown;
    const cv::Mat l = patch_labels(m, g);
    EXPECT_EQ(l.at<std::int8_t>(0, 0), -1);  // x 0..15 holds the 40 obstacle pixels too
    EXPECT_EQ(l.at<std::int8_t>(0, 1), -1);
    EXPECT_EQ(l.at<std::int8_t>(0, 2), 1);
    EXPECT_EQ(patch_labels(Mask(32, 16, Mask::kUnknown), g).at<std::int8_t>(0, 2), -1);
    EXPECT_EQ(patch_labels(Mask(32, 16, Mask::kObstacle), g).at<std::int8_t>(0, 1), 0);
}

TEST(PatchGrid, MeansAgreeWithBruteForce) {
    const PatchGrid g = PatchGrid::over(40, 24);
    cv::Mat values(g.ny, g.nx, CV_32F);
    cv::RNG(2).fill(values, cv::RNG::UNIFORM, 0, 1);
    values.at<float>(0, 1) = NAN;
    const cv::Mat px = patch_mean_per_pixel(values, g);
    for (int v = 0; v < 24; ++v)
        for (int u = 0; u < 40; ++u) {
            double s = 0;
            int n = 0;
            for (int j = 0; j < g.ny; ++j)
                for (int i = 0; i < g.nx; ++i)
                    if (u >= i * 8 && u < i * 8 + 16 && v >= j * 8 && v < j * 8 + 16 &&
                        !std::isnan(values.at<float>(j, i)))
                        s += values.at<float>(j, i), ++n;
            if (n == 0)
                EXPECT_TRUE(std::isnan(px.at<float>(v, u)));
            else
                EXPECT_NEAR(px.at<float>(v, u), s / n, 1e-5);
        }
    cv::Mat img(24, 40, CV_32F);
    cv::RNG(3).fill(img, cv::RNG::UNIFORM, 0, 1);
    const cv::Mat pm = pixel_mean_per_patch(img, g);
    EXPECT_NEAR(pm.at<float>(1, 2), cv::mean(img(cv::Rect(16, 8, 16, 16)))[0], 1e-5);
    EXPECT_THROW(PatchGrid::over(8, 8), std::invalid_argument);
}

TEST(PatchGrid, BilinearHitsTheCentresAndInterpolatesBetween) {
    const PatchGrid g = PatchGrid::over(40, 24);  // 4 x 2 patches, centres at 7.5 + 8 i
    cv::Mat values(g.ny, g.nx, CV_32F);
    for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) values.at<float>(j, i) = static_cast<float>(i + 10 * j);
    const cv::Mat px = patch_bilinear_per_pixel(values, g);
    // Pixel 11 lies between centres 7.5 and 15.5: weight 3.5 / 8 on the second.
    EXPECT_NEAR(px.at<float>(0, 11), 3.5f / 8.0f, 1e-5);
    EXPECT_NEAR(px.at<float>(0, 0), 0.0f, 1e-6);     // before the first centre: constant
    EXPECT_NEAR(px.at<float>(23, 39), 13.0f, 1e-6);  // after the last: constant
    EXPECT_NEAR(px.at<float>(11, 31), 10.0f * 3.5f / 8.0f + 23.5f / 8.0f, 1e-5);
    EXPECT_THROW(patch_bilinear_per_pixel(cv::Mat(1, 1, CV_32F), g), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::classify

#include "features/hs_histogram.hpp"

#include <numeric>

#include <gtest/gtest.h>

namespace monoscan::features {
namespace {

TEST(HsHistogram, CountsSelectedPixels) {
    cv::Mat hsv(4, 4, CV_8UC3, cv::Scalar(10, 200, 100));
    hsv.row(0).setTo(cv::Scalar(170, 20, 100));
    cv::Mat sel(4, 4, CV_8U, cv::Scalar(255));
    sel.at<std::uint8_t>(3, 3) = 0;
    const HsHistogram h = hs_histogram(hsv, sel, 18, 8);
    EXPECT_EQ(h.pixels, 15);
    EXPECT_EQ(h.hue[1], 11);  // hue 10 -> bin 1 of 18
    EXPECT_EQ(h.hue[17], 4);  // hue 170 -> bin 17
    EXPECT_EQ(h.saturation[6], 11);
    EXPECT_EQ(h.saturation[0], 4);
    EXPECT_THROW(hs_histogram(hsv, cv::Mat(3, 3, CV_8U), 18, 8), std::invalid_argument);
    EXPECT_THROW(hs_histogram(hsv, sel, 1, 8), std::invalid_argument);
}

TEST(HsHistogram, SmoothingIsNormalisedAndCircularForHue) {
    std::vector<double> c(10, 0.0);
    c[0] = 5;
    const auto h = smooth_normalise(c, 1.0, true);
    EXPECT_NEAR(std::accumulate(h.begin(), h.end(), 0.0), 1.0, 1e-12);
    EXPECT_NEAR(h[1], h[9], 1e-12);  // wraps around
    const auto s = smooth_normalise(c, 1.0, false);
    EXPECT_GT(s[1], 0);
    EXPECT_EQ(s[9], 0);     // no wrap
    EXPECT_GT(s[0], h[0]);  // the mass that would wrap is renormalised over fewer bins
    EXPECT_EQ(smooth_normalise(std::vector<double>(5, 0.0), 1.0, true),
              std::vector<double>(5, 0.0));
}

}  // namespace
}  // namespace monoscan::features

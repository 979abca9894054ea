#include "io/plots.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace monoscan::io {
namespace {

TEST(HistogramCounts, ClampsIntoEdgeBinsAndSkipsNonFinite) {
    const std::vector<float> v{-5.f,  0.f,  0.49f, 0.5f,
                               0.99f, 1.0f, 7.f,   std::numeric_limits<float>::quiet_NaN()};
    const auto c = histogram_counts(v, 2, 0.0, 1.0);
    ASSERT_EQ(c.size(), 2u);
    EXPECT_EQ(c[0], 3);  // -5 (clamped), 0, 0.49
    EXPECT_EQ(c[1], 4);  // 0.5, 0.99, 1.0, 7 (clamped)
    EXPECT_THROW(histogram_counts(v, 0, 0, 1), std::invalid_argument);
    EXPECT_THROW(histogram_counts(v, 3, 1, 1), std::invalid_argument);
}

TEST(DrawHistogram, BarsAreDrawnWhereTheDataIs) {
    std::vector<float> v(100, 0.1f);  // all in the first of 10 bins over [0, 1]
    HistogramStyle s;
    s.bins = 10;
    s.title = "t";
    s.xlabel = "x";
    const cv::Mat img = draw_histogram(v, s);
    ASSERT_EQ(img.type(), CV_8UC3);
    EXPECT_EQ(img.cols, s.width_px);
    EXPECT_EQ(img.rows, s.height_px);
    // The bar colour (BGR 180,110,40) fills the left part of the plot but not the right.
    cv::Mat bar;
    cv::inRange(img, cv::Scalar(180, 110, 40), cv::Scalar(180, 110, 40), bar);
    const int left_half = cv::countNonZero(bar(cv::Rect(0, 0, img.cols / 2, img.rows)));
    const int right_half = cv::countNonZero(bar(cv::Rect(img.cols / 2, 0, img.cols / 2, img.rows)));
    EXPECT_GT(left_half, 1000);
    EXPECT_EQ(right_half, 0);
    EXPECT_NO_THROW(draw_histogram({}, s));  // empty data: axes only
}

TEST(OverlayBoundary, DrawsBothLinesAndKeepsTheInput) {
    const cv::Mat grey(120, 160, CV_8UC1, cv::Scalar(90));
    const std::vector<int> cols{0, 40, 80, 120, 159};
    const std::vector<float> true_rows{100, 100, 100, 100, 100};
    const std::vector<float> found_rows{60, 60, std::numeric_limits<float>::quiet_NaN(), 60, 60};
    const cv::Mat out = overlay_boundary(grey, cols, true_rows, cols, found_rows);
    ASSERT_EQ(out.type(), CV_8UC3);
    EXPECT_EQ(cv::countNonZero(grey != 90), 0);
    const auto px = [&](int r, int c) { return out.at<cv::Vec3b>(r, c); };
    EXPECT_GT(px(100, 60)[1], 150);  // green line
    EXPECT_LT(px(100, 60)[2], 100);
    EXPECT_GT(px(60, 140)[2], 200);                // red line (right of the gap)
    EXPECT_EQ(px(60, 80), cv::Vec3b(90, 90, 90));  // the NaN breaks the red line
}

TEST(TintRect, BlendsAndClips) {
    cv::Mat img(10, 10, CV_8UC3, cv::Scalar(0, 0, 0));
    tint_rect(img, cv::Rect(5, 5, 20, 20), cv::Scalar(0, 0, 200), 0.5);
    EXPECT_EQ(img.at<cv::Vec3b>(7, 7), cv::Vec3b(0, 0, 100));
    EXPECT_EQ(img.at<cv::Vec3b>(2, 2), cv::Vec3b(0, 0, 0));
}

}  // namespace
}  // namespace monoscan::io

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

TEST(DrawHistogram, NotesSitAboveTheBarsNotOnThem) {
    // Every bin as tall as the plot: any caption inside the plot would lie on a bar.
    std::vector<float> v;
    for (int b = 0; b < 10; ++b) v.push_back(0.05f + 0.1f * static_cast<float>(b));
    HistogramStyle s;
    s.bins = 10;
    s.notes = {"rays: 1234", "mean |e|: 4.24 px", "median |e|: 0.50 px", "a fourth note here"};
    const cv::Mat img = draw_histogram(v, s);
    cv::Mat bar;
    cv::inRange(img, cv::Scalar(180, 110, 40), cv::Scalar(180, 110, 40), bar);
    int top_bar = -1;
    for (int r = 0; r < img.rows && top_bar < 0; ++r)
        if (cv::countNonZero(bar.row(r)) > 0) top_bar = r;
    ASSERT_GT(top_bar, 40);
    cv::Mat ink;
    cv::inRange(img, cv::Scalar(0, 0, 0), cv::Scalar(60, 60, 60), ink);
    // Ink (the notes) between the title and the bars, none on the bars' first 60 rows.
    EXPECT_GT(cv::countNonZero(ink(cv::Rect(92, 40, img.cols - 112, top_bar - 40))), 50);
    EXPECT_EQ(cv::countNonZero(ink(cv::Rect(100, top_bar + 2, img.cols - 130, 60))), 0);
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
    // Beams 40 px apart: a dot at each beam on a thin line.
    EXPECT_GT(px(63, 40)[2], 200);                 // the dot around the beam at column 40
    EXPECT_EQ(px(63, 20), cv::Vec3b(90, 90, 90));  // the line between beams is 1 px
    EXPECT_EQ(px(63, 80), cv::Vec3b(90, 90, 90));  // no dot where the beam found nothing
    // Every column (dense): a 2 px line and no dots.
    std::vector<int> dense(160);
    std::vector<float> dense_rows(160, 60.0f);
    for (int c = 0; c < 160; ++c) dense[static_cast<std::size_t>(c)] = c;
    const cv::Mat full = overlay_boundary(grey, cols, true_rows, dense, dense_rows);
    EXPECT_EQ(full.at<cv::Vec3b>(63, 40), cv::Vec3b(90, 90, 90));
    EXPECT_GT(full.at<cv::Vec3b>(61, 40)[2], 200);
}

TEST(TintRect, BlendsAndClips) {
    cv::Mat img(10, 10, CV_8UC3, cv::Scalar(0, 0, 0));
    tint_rect(img, cv::Rect(5, 5, 20, 20), cv::Scalar(0, 0, 200), 0.5);
    EXPECT_EQ(img.at<cv::Vec3b>(7, 7), cv::Vec3b(0, 0, 100));
    EXPECT_EQ(img.at<cv::Vec3b>(2, 2), cv::Vec3b(0, 0, 0));
}

RangeScan three_beams() {
    RangeScan scan;
    scan.angle_min = 0.3;  // left, straight ahead, right
    scan.angle_increment = -0.3;
    scan.range_max = 4.0;
    scan.ranges = {2.0f, std::numeric_limits<float>::infinity(),
                   std::numeric_limits<float>::quiet_NaN()};
    return scan;
}

// The pixel (rounded) of the point at range r, bearing a, in a draw_scan of this size.
cv::Vec3b pixel_at(const cv::Mat& img, double r, double a, double range_max) {
    const cv::Point2d p =
        scan_plot_frame(img.cols, range_max).to_pixel(r * std::cos(a), r * std::sin(a));
    return img.at<cv::Vec3b>(static_cast<int>(std::lround(p.y)),
                             static_cast<int>(std::lround(p.x)));
}

TEST(DrawScan, HitsAreRedFreeBeamsGreenAndInvalidBeamsLeftOut) {
    const RangeScan scan = three_beams();
    const cv::Mat img = draw_scan(scan, 300);
    ASSERT_EQ(img.type(), CV_8UC3);
    ASSERT_EQ(img.size(), cv::Size(300, 300));
    // The hit: red, 2 m out and to the left (forward is up, left is left).
    const cv::Vec3b hit = pixel_at(img, 2.0, 0.3, 4.0);
    EXPECT_GT(hit[2], 200);
    EXPECT_LT(hit[0], 80);
    const ScanPlotFrame frame = scan_plot_frame(300, 4.0);
    const cv::Point2d p = frame.to_pixel(2.0 * std::cos(0.3), 2.0 * std::sin(0.3));
    EXPECT_NEAR(p.x, frame.robot.x - 2.0 * std::sin(0.3) * frame.pixels_per_m, 1e-9);
    EXPECT_LT(p.x, frame.robot.x);
    EXPECT_NEAR(p.y, frame.robot.y - 2.0 * std::cos(0.3) * frame.pixels_per_m, 1e-9);
    // 4 m (range_max) fits between the robot and the top edge.
    EXPECT_GT(frame.robot.y - 4.0 * frame.pixels_per_m, 0.0);
    // The free beam: light green along the forward axis, beyond the hit's range as well.
    for (const double r : {1.5, 3.3}) {
        const cv::Vec3b free = pixel_at(img, r, 0.0, 4.0);
        EXPECT_GT(free[1], free[2] + 30) << r;
        EXPECT_GT(free[1], free[0] + 30) << r;
    }
    // The NaN beam (along the field of view's right edge, a grey line): neither red nor green.
    const cv::Vec3b none = pixel_at(img, 2.5, -0.3, 4.0);
    EXPECT_EQ(none[0], none[1]);
    EXPECT_EQ(none[1], none[2]);
}

// Runs break at a beam that is not a hit and at a jump of more than 0.1 m + 5 % of the nearer
// range (2.0 -> 2.15 is one surface, 2.15 -> 3.0 is a leg before a wall).
TEST(SurfaceRuns, BreakAtGapsAndAtJumps) {
    RangeScan scan = three_beams();
    const float inf = std::numeric_limits<float>::infinity();
    scan.angle_increment = -0.05;
    scan.ranges = {2.0f, 2.15f, 3.0f, 3.05f, inf, 1.0f, std::numeric_limits<float>::quiet_NaN(),
                   1.0f};
    const auto runs = surface_runs(scan);
    const std::vector<std::vector<std::size_t>> expected = {{0, 1}, {2, 3}, {5}, {7}};
    EXPECT_EQ(runs, expected);
    scan.ranges = {inf, inf};
    EXPECT_TRUE(surface_runs(scan).empty());
}

TEST(DrawScan, RefusesWhatItCannotDraw) {
    RangeScan scan = three_beams();
    EXPECT_THROW(draw_scan(scan, 32), std::invalid_argument);
    scan.range_max = std::numeric_limits<double>::infinity();
    EXPECT_THROW(draw_scan(scan, 200), std::invalid_argument);
}

TEST(ScanPicture, TheImageWithItsBoundaryBesideTheScan) {
    const cv::Mat image(240, 320, CV_8UC3, cv::Scalar(90, 90, 90));
    const std::vector<int> columns = {10, 160, 310};
    const std::vector<float> rows = {100.f, 120.f, std::numeric_limits<float>::quiet_NaN()};
    const cv::Mat pic = scan_picture(image, columns, rows, three_beams());
    ASSERT_EQ(pic.size(), cv::Size(320 + 240, 240));
    // The boundary is drawn in red over the image, and the right part is the scan plot.
    const cv::Vec3b on_line = pic.at<cv::Vec3b>(110, 85);
    EXPECT_GT(on_line[2], 200);
    EXPECT_LT(on_line[1], 80);
    EXPECT_EQ(pic.at<cv::Vec3b>(200, 20), cv::Vec3b(90, 90, 90));
    // Below the caption the right part is the scan plot itself.
    const cv::Rect below(320, 24, 240, 216);
    cv::Mat diff;
    cv::absdiff(pic(below), draw_scan(three_beams(), 240)(cv::Rect(0, 24, 240, 216)), diff);
    EXPECT_EQ(cv::countNonZero(diff.reshape(1)), 0);
    // The caption: dark text in the plot's top left corner, more than draw_scan has there.
    const auto dark_pixels = [](const cv::Mat& m) {
        cv::Mat dark;
        cv::inRange(m, cv::Scalar(0, 0, 0), cv::Scalar(100, 100, 100), dark);
        return cv::countNonZero(dark);
    };
    EXPECT_GT(dark_pixels(pic(cv::Rect(320, 0, 120, 22))),
              dark_pixels(draw_scan(three_beams(), 240)(cv::Rect(0, 0, 120, 22))) + 30);
    // With a frame number the caption is longer.
    const cv::Mat numbered = scan_picture(image, columns, rows, three_beams(), 12);
    EXPECT_GT(dark_pixels(numbered(cv::Rect(320, 0, 240, 22))),
              dark_pixels(pic(cv::Rect(320, 0, 240, 22))));
    // A thumbnail lower than the smallest plot is padded below.
    EXPECT_EQ(scan_picture(cv::Mat(40, 60, CV_8UC3), {}, {}, three_beams()).size(),
              cv::Size(60 + 64, 64));
}

}  // namespace
}  // namespace monoscan::io

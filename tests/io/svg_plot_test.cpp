#include "io/svg_plot.hpp"

#include <cmath>
#include <limits>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io_test_util.hpp"

namespace monoscan::io {
namespace {

// Every value of attribute `name` in elements `tag` whose opening tag contains `marker`.
std::vector<double> attribute_values(const std::string& svg, const std::string& tag,
                                     const std::string& marker, const std::string& name) {
    std::vector<double> out;
    const std::regex element("<" + tag + "[^>]*>");
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), element);
         it != std::sregex_iterator(); ++it) {
        const std::string e = it->str();
        if (e.find(marker) == std::string::npos) continue;
        std::smatch m;
        if (std::regex_search(e, m, std::regex(" " + name + "=\"([-0-9.]+)\"")))
            out.push_back(std::stod(m[1].str()));
    }
    return out;
}

TEST(XmlEscape, EscapesMarkupCharacters) {
    EXPECT_EQ(xml_escape("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&#39;");
    EXPECT_EQ(xml_escape("plain"), "plain");
}

TEST(SvgNumber, DropsTrailingZerosAndNonFinite) {
    EXPECT_EQ(svg_number(1.50), "1.5");
    EXPECT_EQ(svg_number(2.0), "2");
    EXPECT_EQ(svg_number(-0.001), "0");
    EXPECT_EQ(svg_number(3.14159, 3), "3.142");
    EXPECT_EQ(svg_number(std::numeric_limits<double>::infinity()), "0");
}

TEST(SvgHistogram, BarHeightsFollowTheCountsAndNotesSitRightOfTheBars) {
    // 3 values in bin 0, 1 in bin 1, none in bin 2, 6 in bin 3 (two clamped from outside).
    const std::vector<float> v{0.1f,
                               0.2f,
                               0.3f,
                               1.5f,
                               3.5f,
                               3.6f,
                               3.7f,
                               3.8f,
                               9.f,
                               20.f,
                               std::numeric_limits<float>::quiet_NaN()};
    HistogramStyle s;
    s.bins = 4;
    s.lo = 0;
    s.hi = 4;
    s.title = "T & t";
    s.notes = {"a long note that would cover the tallest bar if it sat inside the plot"};
    const std::string svg = svg_histogram(v, s);
    const auto heights = attribute_values(svg, "rect", "class=\"bar\"", "height");
    ASSERT_EQ(heights.size(), 4u);
    EXPECT_NEAR(heights[0] / heights[3], 3.0 / 6.0, 1e-2);
    EXPECT_NEAR(heights[1] / heights[3], 1.0 / 6.0, 1e-2);
    EXPECT_EQ(heights[2], 0.0);
    EXPECT_NE(svg.find("T &amp; t"), std::string::npos);
    EXPECT_NE(svg.find("2 outside, in the edge bins"), std::string::npos);
    // No caption over a bar: every note starts right of the last bar's right edge.
    const auto xs = attribute_values(svg, "rect", "class=\"bar\"", "x");
    const auto ws = attribute_values(svg, "rect", "class=\"bar\"", "width");
    const double bars_right = xs.back() + ws.back();
    const auto note = svg.find(">a long note");
    ASSERT_NE(note, std::string::npos);
    const auto tag = svg.rfind("<text x=\"", note);
    EXPECT_GT(std::stod(svg.substr(tag + 9)), bars_right);
    s.bins = 0;
    EXPECT_THROW(svg_histogram(v, s), std::invalid_argument);
}

TEST(SvgScan, HitsSitWhereTheScanPlotFramePutsThem) {
    RangeScan scan;
    scan.angle_min = -0.5;
    scan.angle_increment = 0.5;
    scan.range_max = 4.0;
    scan.ranges = {2.0f, std::numeric_limits<float>::infinity(), 3.0f};
    const std::string svg = svg_scan(scan, 200);
    const auto cx = attribute_values(svg, "circle", "class=\"hit\"", "cx");
    const auto cy = attribute_values(svg, "circle", "class=\"hit\"", "cy");
    ASSERT_EQ(cx.size(), 2u);
    const ScanPlotFrame f = scan_plot_frame(200, 4.0);
    const cv::Point2d p0 = f.to_pixel(2.0 * std::cos(-0.5), 2.0 * std::sin(-0.5));
    const cv::Point2d p2 = f.to_pixel(3.0 * std::cos(0.5), 3.0 * std::sin(0.5));
    EXPECT_NEAR(cx[0], p0.x, 0.06);
    EXPECT_NEAR(cy[0], p0.y, 0.06);
    EXPECT_NEAR(cx[1], p2.x, 0.06);
    EXPECT_NEAR(cy[1], p2.y, 0.06);
    EXPECT_EQ(testing::count_occurrences(svg, "stroke=\"#aae6aa\""), 1);  // the one free beam
    EXPECT_THROW(svg_scan(scan, 32), std::invalid_argument);
    scan.range_max = std::numeric_limits<double>::infinity();
    EXPECT_THROW(svg_scan(scan, 200), std::invalid_argument);
}

TEST(SvgBoundaryOverlay, NanBreaksTheLineAndSparseBeamsAreDots) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const std::vector<int> cols{0, 1, 2, 3, 4};
    const std::vector<float> rows{10, 11, nan, 12, 13};
    const std::vector<int> beams{0, 20, 40};
    const std::vector<float> found{9, nan, 14};
    const std::string svg =
        svg_boundary_overlay("frames/a&b.jpg", 64, 48, cols, rows, beams, found);
    EXPECT_NE(svg.find("href=\"frames/a&amp;b.jpg\""), std::string::npos);
    EXPECT_EQ(testing::count_occurrences(svg, "<polyline fill=\"none\" stroke=\"#00c800\""),
              2);  // broken at NaN
    // A dot per found beam (sparse), and each lone point between breaks as a dot.
    EXPECT_EQ(testing::count_occurrences(svg, "<circle"), 2 + 2);
    EXPECT_NE(svg.find("viewBox=\"0 0 64 48\""), std::string::npos);
}

TEST(SvgTrajectories, CropsToTheTracksAndMarksStartAndEnd) {
    SvgTrack t{"truth", "#0a0", {Pose2(0, 0, 0), Pose2(4, 0, 0), Pose2(4, 2, 0)}};
    // A map far larger than the track must not widen the picture.
    const SvgMapImage map{"map.png", -100, -100, 200, 200};
    const std::string svg = svg_trajectories({t}, map, 640, 1.0);
    // 6 m wide (4 + two 1 m margins) in 620 px: the map image is 200 m * 620 / 6 px wide.
    const auto w = attribute_values(svg, "image", "map.png", "width");
    ASSERT_EQ(w.size(), 1u);
    EXPECT_NEAR(w[0], 200 * 620.0 / 6.0, 0.01);
    EXPECT_NE(svg.find("viewBox=\"0 0 640 "), std::string::npos);
    EXPECT_EQ(testing::count_occurrences(svg, "r=\"6\""), 1);        // start circle
    EXPECT_EQ(testing::count_occurrences(svg, "height=\"10\""), 1);  // end square
    EXPECT_NE(svg.find(" m</text>"), std::string::npos);             // scale bar
    EXPECT_NE(svg.find("truth (circle: start, square: end)"), std::string::npos);
    EXPECT_THROW(svg_trajectories({}, std::nullopt), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::io

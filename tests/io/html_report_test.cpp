#include "io/html_report.hpp"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "io_test_util.hpp"

namespace monoscan::io {
namespace {

ReportContent content() {
    ReportContent c;
    c.title = "lab <1>";
    c.paper_name = "PixelLaser";
    c.metrics = {{"boundary_px_mean", "boundary error, mean", 4.0 / 3.0, 1, 2, "px", "4.24 px"},
                 {"range_m_mean", "range error, mean", 0.0123456, 100, 1, "cm", "91.2 cm"},
                 {"range_m_median", "range error, median", std::nan(""), 100, 1, "cm", ""}};
    c.frames = {{3, 1.5, "<svg class=\"overlay\"></svg>", "<svg class=\"scan\"></svg>", "a&b"},
                {7, 3.25, "<svg class=\"overlay\"></svg>", "<svg class=\"scan\"></svg>", ""}};
    return c;
}

TEST(ReportMetricText, ScalesAndRounds) {
    EXPECT_EQ(report_metric_text({"k", "", 0.0123456, 100, 1, "cm", ""}), "1.2");
    EXPECT_EQ(report_metric_text({"k", "", 4.0 / 3.0, 1, 2, "px", ""}), "1.33");
    EXPECT_EQ(report_metric_text({"k", "", std::nan(""), 1, 2, "", ""}), "n/a");
}

TEST(HtmlReportPage, MetricsCarryTheirKeysAndFullPrecisionValues) {
    const std::string page = html_report_page(content());
    EXPECT_NE(page.find("<title>lab &lt;1&gt;</title>"), std::string::npos);
    EXPECT_NE(page.find("data-key=\"boundary_px_mean\" data-value=\"1.3333333333333333\""),
              std::string::npos);
    EXPECT_NE(page.find("data-key=\"range_m_median\" data-value=\"null\""), std::string::npos);
    EXPECT_NE(page.find(">1.2 cm</td>"), std::string::npos);
    EXPECT_NE(page.find(">4.24 px</td>"), std::string::npos);
    EXPECT_NE(page.find(">n/a cm</td>"), std::string::npos);
}

TEST(HtmlReportPage, OneHiddenFramePerFrameWithItsNumberAndStamp) {
    const std::string page = html_report_page(content());
    EXPECT_EQ(testing::count_occurrences(page, "<div class=\"frame\" hidden"), 2);
    EXPECT_NE(page.find("data-frame=\"7\" data-stamp=\"3.250\""), std::string::npos);
    EXPECT_NE(page.find("frame 3, stamp 1.500 s. a&amp;b"), std::string::npos);
    EXPECT_NE(page.find("id=\"slider\""), std::string::npos);
    // Nothing from the network: no http(s) URL but the SVG namespace.
    EXPECT_EQ(page.find("https://"), std::string::npos);
    EXPECT_EQ(testing::count_occurrences(page, "http://"),
              testing::count_occurrences(page, "http://www.w3.org/2000/svg"));
}

TEST(HtmlReportPage, NoViewerWithoutFrames) {
    ReportContent c = content();
    c.frames.clear();
    EXPECT_EQ(html_report_page(c).find("id=\"slider\""), std::string::npos);
}

}  // namespace
}  // namespace monoscan::io

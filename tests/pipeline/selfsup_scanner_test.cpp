// A trained self-supervised model used as a scanner (Maier et al. IV-B/IV-C -> RangeScan): the
// restored model classifies exactly as the trained one, and I_p becomes boundary rows and
// ranges with unknown never reported as free.

#include "pipeline/selfsup_scanner.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "../classify/selfsup_synthetic.hpp"

namespace monoscan::pipeline {
namespace {

namespace syn = classify::testing;

CameraModel small_camera() {
    CameraModel cam;
    cam.width = 96;
    cam.height = 64;
    cam.fx = cam.fy = 80.0;
    cam.cx = 47.5;
    cam.cy = 31.5;
    cam.mounting.height_m = 0.3;
    cam.mounting.pitch_rad = 0.35;
    return cam;
}

scan::ScanConfig scan_config() {
    scan::ScanConfig c;
    c.range_min_m = 0.05;
    c.range_max_m = 10.0;
    return c;
}

TEST(SelfSupScan, ProbabilityImageToBoundaryAndRanges) {
    const CameraModel cam = small_camera();
    const scan::BeamLayout layout = scan::beam_columns(cam, 0, 16);
    cv::Mat ip(cam.height, cam.width, CV_32F, cv::Scalar(1.0f));
    ip.rowRange(0, 40).setTo(0.0f);  // obstacle above row 40 everywhere
    const SelfSupScan s = scan_from_probability(ip, layout, cam, scan_config(), 2.5);
    ASSERT_EQ(s.rows.size(), layout.columns.size());
    EXPECT_DOUBLE_EQ(s.scan.stamp, 2.5);
    for (std::size_t i = 0; i < s.rows.size(); ++i) {
        EXPECT_NEAR(s.rows[i], 39.0f, 1.0f) << i;
        EXPECT_TRUE(std::isfinite(s.scan.ranges[i])) << i;
    }
    // Unknown where the floor ends: NaN beams, never +inf.
    ip.rowRange(0, 40).setTo(std::numeric_limits<float>::quiet_NaN());
    const SelfSupScan u = scan_from_probability(ip, layout, cam, scan_config(), 0.0);
    for (const float r : u.scan.ranges) EXPECT_TRUE(std::isnan(r));
    EXPECT_THROW(scan_from_probability(cv::Mat(10, 10, CV_32F), layout, cam, scan_config(), 0.0),
                 std::invalid_argument);
}

TEST(SelfSupScanner, ARestoredModelClassifiesExactlyAsTheTrainedOne) {
    const CameraModel cam = small_camera();
    classify::FusedConfig cfg;
    classify::FusedClassifier trained(cfg);
    const cv::Mat frame = syn::frame(syn::Difference::kColour);
    ASSERT_TRUE(trained.train(frame, syn::labels()).status.ok);
    classify::FusedOutput expected;
    const cv::Mat other = syn::frame(syn::Difference::kColour, 24, 7);
    trained.classify_all(other, expected);
    for (const SelfSupOutput out :
         {SelfSupOutput::kColour, SelfSupOutput::kTexture, SelfSupOutput::kFused}) {
        SelfSupScanner scanner(trained.parts(), cfg, out, cam, scan_config(), 0);
        const SelfSupScanner::Result r = scanner.scan(other, 1.0);
        const cv::Mat& want = out == SelfSupOutput::kColour    ? expected.colour
                              : out == SelfSupOutput::kTexture ? expected.texture
                                                               : expected.relaxed;
        EXPECT_EQ(cv::norm(r.probability, want, cv::NORM_INF), 0.0) << to_string(out);
        EXPECT_EQ(r.scan.scan.ranges.size(), scanner.layout().columns.size());
        // The boundary of the 24-row obstacle sits near row 23 in the colour frame.
        int near = 0;
        for (const float row : r.scan.rows) near += std::abs(row - 23.0f) <= 8.0f;
        EXPECT_GT(near, static_cast<int>(r.scan.rows.size()) * 3 / 4) << to_string(out);
        SelfSupPixelScores scores;
        scores.add(r, syn::labels(24));
        EXPECT_GT(scores.output.accuracy(), 0.9) << to_string(out);
        EXPECT_EQ(scores.combined.total(), scores.output.total());
    }
    EXPECT_EQ(parse_selfsup_output("texture"), SelfSupOutput::kTexture);
    EXPECT_THROW(parse_selfsup_output("laser"), std::invalid_argument);
    CameraModel wide = cam;
    wide.width = 128;
    EXPECT_THROW(
        SelfSupScanner(trained.parts(), cfg, SelfSupOutput::kFused, wide, scan_config(), 0),
        std::invalid_argument);
    EXPECT_THROW(classify::FusedClassifier(cfg).parts(), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::pipeline

#include "mapping/scan_cut.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace monoscan::mapping {
namespace {

RangeScan laser() {  // 181 beams over 180 degrees, 1 degree apart
    RangeScan s;
    s.angle_min = -std::numbers::pi / 2;
    s.angle_increment = std::numbers::pi / 180;
    s.range_min = 0.1;
    s.range_max = 80.0;
    for (int i = 0; i < 181; ++i) s.ranges.push_back(1.0f + 0.1f * float(i));
    return s;
}

TEST(ScanCut, KeepsTheCentralSixtyDegreesAndShortensRange) {
    RangeScan s = laser();
    s.ranges[90] = 2.0f;    // straight ahead, within 4 m
    s.ranges[100] = 90.0f;  // invalid reading
    s.ranges[80] = std::numeric_limits<float>::infinity();
    const RangeScan cut = cut_scan(s, {std::numbers::pi / 3, 4.0});
    ASSERT_EQ(cut.size(), 61u);  // -30..30 degrees inclusive
    EXPECT_NEAR(cut.angle_min, -std::numbers::pi / 6, 1e-9);
    EXPECT_DOUBLE_EQ(cut.range_max, 4.0);
    EXPECT_FLOAT_EQ(cut.ranges[30], 2.0f);
    EXPECT_TRUE(std::isnan(cut.ranges[40]));  // stays invalid
    EXPECT_TRUE(std::isinf(cut.ranges[20]));  // free stays free
    EXPECT_TRUE(std::isinf(cut.ranges[60]));  // 1 + 12 m: beyond 4 m -> free to 4 m
}

TEST(ScanCut, NoCutKeepsEverythingAndEmptyFovThrows) {
    const RangeScan s = laser();
    const RangeScan same = cut_scan(s, {});
    EXPECT_EQ(same.ranges, s.ranges);
    RangeScan off = s;
    off.angle_min = 1.0;
    off.ranges.resize(3);
    EXPECT_THROW(cut_scan(off, {0.1, 0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::mapping

#include "core/range_scan.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace monoscan {
namespace {

RangeScan make_scan() {
    RangeScan s;
    s.angle_min = -0.5;
    s.angle_increment = 0.25;
    s.range_min = 0.1;
    s.range_max = 4.0;
    s.ranges = {1.0f, std::numeric_limits<float>::infinity(), std::nanf(""), 5.0f, 0.05f};
    return s;
}

TEST(RangeScan, LaserScanSemantics) {
    const RangeScan s = make_scan();
    EXPECT_DOUBLE_EQ(s.angle(2), 0.0);
    EXPECT_DOUBLE_EQ(s.angle_max(), 0.5);
    EXPECT_TRUE(s.is_hit(0));
    EXPECT_FALSE(s.is_hit(1));
    EXPECT_TRUE(s.is_free(1));
    EXPECT_FALSE(s.is_hit(2));
    EXPECT_FALSE(s.is_free(2));
    EXPECT_FALSE(s.is_hit(3));  // beyond range_max
    EXPECT_FALSE(s.is_hit(4));  // below range_min
}

TEST(RangeScan, ValidateRejectsInconsistentFields) {
    RangeScan s = make_scan();
    EXPECT_NO_THROW(s.validate());
    s.sigmas = {0.1f};
    EXPECT_THROW(s.validate(), std::invalid_argument);
    s = make_scan();
    s.range_max = 0.0;
    EXPECT_THROW(s.validate(), std::invalid_argument);
    s = make_scan();
    s.angle_increment = 0.0;
    EXPECT_THROW(s.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan

#include "classify/pixel_confusion.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace monoscan::classify {
namespace {

TEST(PixelConfusion, CountsRowsAsTrueClassTraversableFirst) {
    Mask truth(4, 1, Mask::kTraversable);
    truth.at(0, 2) = Mask::kObstacle;
    truth.at(0, 3) = Mask::kUnknown;
    cv::Mat p = (cv::Mat_<float>(1, 4) << 0.9f, 0.2f, 0.5f, 0.0f);
    PixelConfusion c;
    c.add(p, truth);
    EXPECT_EQ(c.counts[0][0], 1);  // trav -> trav
    EXPECT_EQ(c.counts[0][1], 1);  // trav -> obstacle
    EXPECT_EQ(c.counts[1][0], 1);  // obstacle -> trav (0.5 counts as traversable)
    EXPECT_EQ(c.counts[1][1], 0);
    EXPECT_EQ(c.total(), 3);
    EXPECT_NEAR(c.accuracy(), 1.0 / 3, 1e-12);
    EXPECT_NEAR(c.rates()[0][1], 0.5, 1e-12);
    p.at<float>(0, 0) = NAN;
    PixelConfusion d;
    d.add(p, truth);
    EXPECT_EQ(d.unscored, 1);
    c.add(d);
    EXPECT_EQ(c.total(), 5);
    EXPECT_TRUE(std::isnan(PixelConfusion{}.accuracy()));
    EXPECT_THROW(c.add(cv::Mat(1, 3, CV_32F), truth), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::classify

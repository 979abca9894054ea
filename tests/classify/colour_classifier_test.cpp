#include "classify/colour_classifier.hpp"

#include <gtest/gtest.h>

#include "classify/fusion.hpp"
#include "selfsup_synthetic.hpp"

namespace monoscan::classify {
namespace {

TEST(ColourClassifier, SeparatesColoursAndFollowsEquation3) {
    ColourClassifier c;
    ASSERT_TRUE(c.train(testing::frame(testing::Difference::kColour), testing::labels()).ok);
    cv::Mat p;
    c.classify(testing::frame(testing::Difference::kColour, 20, 2), p);
    EXPECT_LT(labelled_error(p, testing::labels(20)), 0.01);
    // The table is P(h|t)P(s|t) normalised over t: values in [0, 1], 0.5 where no class has mass.
    double lo = 1, hi = 0;
    cv::minMaxLoc(c.table(), &lo, &hi);
    EXPECT_GE(lo, 0.0);
    EXPECT_LE(hi, 1.0);
    EXPECT_FLOAT_EQ(c.table().at<float>(c.config().hue_bins / 2 + 10, 0), 0.5f);
}

TEST(ColourClassifier, CannotTellTextureAndRefusesOneClass) {
    ColourClassifier c;
    ASSERT_TRUE(c.train(testing::frame(testing::Difference::kNone), testing::labels()).ok);
    cv::Mat p;
    c.classify(testing::frame(testing::Difference::kNone, 32, 3), p);
    EXPECT_GT(labelled_error(p, testing::labels()), 0.2);
    ColourClassifier d;
    const TrainStatus s = d.train(testing::frame(testing::Difference::kColour), testing::labels(0));
    EXPECT_FALSE(s.ok);
    EXPECT_NE(s.reason.find("obstacle"), std::string::npos);
    EXPECT_FALSE(d.trained());
    EXPECT_THROW(d.classify(testing::frame(testing::Difference::kColour), p),
                 std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::classify

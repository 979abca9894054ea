#include "selfsup/retrain_trigger.hpp"

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

namespace monoscan::selfsup {
namespace {

cv::Mat two_colour(cv::Scalar top, cv::Scalar bottom, int split) {
    cv::Mat m(60, 80, CV_8UC3, top);
    m.rowRange(split, 60).setTo(bottom);
    cv::Mat noise(m.size(), CV_8UC3);
    cv::randn(noise, 0, 6);
    return m + noise;
}

TEST(RetrainTrigger, FiresOnANewFloorNotOnSimilarFrames) {
    RetrainTrigger t;
    const cv::Mat train = two_colour({40, 40, 200}, {200, 120, 40}, 30);  // red wall, blue floor
    EXPECT_EQ(t.check(train).state, TriggerState::kNoReference);
    EXPECT_TRUE(t.check(train).retrain());
    t.set_reference(train);
    // Same colours, a bit more floor (the robot moved): similar.
    const TriggerDecision same = t.check(two_colour({40, 40, 200}, {200, 120, 40}, 26));
    EXPECT_EQ(same.state, TriggerState::kSimilar);
    EXPECT_GT(same.correlation, 0.5);
    EXPECT_FALSE(same.retrain());
    // A green carpet over the floor: changed.
    const TriggerDecision carpet = t.check(two_colour({40, 40, 200}, {40, 200, 40}, 30));
    EXPECT_EQ(carpet.state, TriggerState::kChanged);
    EXPECT_LT(carpet.correlation, 0.5);
    EXPECT_TRUE(carpet.retrain());
}

TEST(RetrainTrigger, BlackFrameIsBlindNotAChange) {
    RetrainTrigger t;
    t.set_reference(two_colour({40, 40, 200}, {200, 120, 40}, 30));
    const TriggerDecision d = t.check(cv::Mat(60, 80, CV_8UC3, cv::Scalar(2, 2, 2)));
    EXPECT_EQ(d.state, TriggerState::kBlind);
    EXPECT_FALSE(d.retrain());
    EXPECT_NE(d.reason.find("black"), std::string::npos);
    EXPECT_THROW(t.check(cv::Mat(10, 10, CV_8UC1)), std::invalid_argument);
    RetrainConfig bad;
    bad.min_correlation = 2;
    EXPECT_THROW(RetrainTrigger{bad}, std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::selfsup

#include "cluster/movement.hpp"

#include <cstdint>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

namespace monoscan::cluster {
namespace {

/// A 2 m wall with 2 mm noise; in the fan-on image a 20 x 20 patch (grass) moved by 30 mm,
/// one pixel jumped by 30 mm (noise), a far region changed (beyond 4 m), and a hole opened.
struct Pair {
    cv::Mat off, on;
};

Pair synthetic_pair() {
    Pair p;
    p.off = cv::Mat(60, 80, CV_16UC1, cv::Scalar(2000));
    std::mt19937 rng(4);
    std::normal_distribution<float> noise(0.0f, 2.0f);
    for (int y = 0; y < 60; ++y)
        for (int x = 0; x < 80; ++x)
            p.off.at<std::uint16_t>(y, x) = static_cast<std::uint16_t>(2000 + noise(rng));
    p.off(cv::Rect(60, 0, 20, 20)).setTo(5000);  // far background
    p.on = p.off.clone();
    p.on(cv::Rect(10, 30, 20, 20)) += cv::Scalar(30);  // the moving patch
    p.on.at<std::uint16_t>(5, 5) += 30;                // a single-pixel outlier
    p.on(cv::Rect(60, 0, 20, 20)).setTo(5200);         // far values change: ignored
    p.on(cv::Rect(40, 5, 8, 8)).setTo(0);              // a hole in one image only
    return p;
}

TEST(Movement, FindsTheMovingPatchAndNothingElse) {
    const Pair p = synthetic_pair();
    const cv::Mat moving = detect_movement(p.off, p.on);
    ASSERT_EQ(moving.type(), CV_8UC1);
    // The patch, shrunk by the 3 x 3 erosion, is found whole; nothing outside it.
    EXPECT_EQ(cv::countNonZero(moving(cv::Rect(11, 31, 18, 18))), 18 * 18);
    EXPECT_EQ(cv::countNonZero(moving), 18 * 18);
    EXPECT_EQ(moving.at<std::uint8_t>(5, 5), 0);
}

TEST(Movement, LargeJumpsAreClippedAndTheThresholdHolds) {
    Pair p = synthetic_pair();
    p.on(cv::Rect(10, 30, 20, 20)) += cv::Scalar(400);  // now 430 mm: beyond max_jump_mm
    EXPECT_EQ(cv::countNonZero(detect_movement(p.off, p.on)), 0);
    MovementConfig high;
    high.threshold_mm = 40;
    EXPECT_EQ(cv::countNonZero(detect_movement(synthetic_pair().off, synthetic_pair().on, high)),
              0);
}

TEST(Movement, BadInputIsNamed) {
    const cv::Mat a(10, 10, CV_16UC1, cv::Scalar(1000));
    try {
        (void)detect_movement(a, cv::Mat(12, 10, CV_16UC1, cv::Scalar(1000)));
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("10x12"), std::string::npos) << e.what();
    }
    EXPECT_THROW((void)detect_movement(a, cv::Mat()), std::invalid_argument);
    MovementConfig bad;
    bad.threshold_mm = 300;
    EXPECT_THROW((void)detect_movement(a, a, bad), std::invalid_argument);
}

TEST(Movement, FanTestRunsOffThenOnAndReportsUnknownWithoutAnAnswer) {
    const Pair p = synthetic_pair();
    SimulatedFan fan;
    int captures = 0;
    auto capture = [&](bool on) {
        ++captures;
        EXPECT_EQ(fan.speed(), on ? 100 : 0);
        return on ? p.on : p.off;
    };
    const FanTestResult ok = run_fan_test(fan, capture);
    EXPECT_EQ(ok.status, FanTestStatus::kOk);
    EXPECT_EQ(captures, 2);
    EXPECT_EQ(fan.speed(), 0);  // switched off again
    EXPECT_EQ(cv::countNonZero(ok.moving), 18 * 18);

    SimulatedFan silent(false);
    const FanTestResult unknown = run_fan_test(silent, capture);
    EXPECT_EQ(unknown.status, FanTestStatus::kUnknown);
    EXPECT_NE(unknown.reason.find("did not answer"), std::string::npos);
    EXPECT_THROW((void)fan.set_speed(101), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::cluster

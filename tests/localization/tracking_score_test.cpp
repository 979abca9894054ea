#include "localization/tracking_score.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <gtest/gtest.h>

namespace monoscan::localization {
namespace {

TEST(TrackingScore, MeansAfterTheSkipAndTheFirstConvergedStepNearTheTruth) {
    TrackingScore score({.skip = 2, .converged_error_m = 0.2});
    const Pose2 truth(1.0, 2.0, 0.0);
    score.add(0, Pose2(4.0, 2.0, 0.0), truth, true);   // converged far from the truth: not counted
    score.add(1, Pose2(1.1, 2.0, 0.0), truth, false);  // near, not converged
    score.add(2, Pose2(1.0, 2.3, 0.1), truth, true);   // converged, but 0.3 m off
    score.add(3, Pose2(1.0, 2.1, -0.3), truth, true);  // the first: converged and 0.1 m off
    const TrackingScoreResult r = score.result();
    EXPECT_EQ(r.converged_at, 3);
    EXPECT_EQ(r.counted, 2);
    EXPECT_NEAR(r.mean_position_m, (0.3 + 0.1) / 2, 1e-12);
    EXPECT_NEAR(r.mean_heading_rad, (0.1 + 0.3) / 2, 1e-12);
}

TEST(TrackingScore, HeadingErrorWrapsAroundPi) {
    TrackingScore score({.skip = 0});
    score.add(0, Pose2(0, 0, std::numbers::pi - 0.05), Pose2(0, 0, -std::numbers::pi + 0.05),
              false);
    EXPECT_NEAR(score.result().mean_heading_rad, 0.1, 1e-12);
    EXPECT_EQ(score.result().converged_at, -1);
}

TEST(TrackingScore, NothingCountedIsNaNAndBadInputIsRefused) {
    TrackingScore score;
    score.add(0, Pose2(0, 0, 0), Pose2(0, 0, 0), true);  // inside the default skip of 20
    EXPECT_TRUE(std::isnan(score.result().mean_position_m));
    EXPECT_EQ(score.result().converged_at, 0);
    EXPECT_THROW(score.add(1, Pose2(std::numeric_limits<double>::quiet_NaN(), 0, 0), Pose2(), true),
                 std::invalid_argument);
    EXPECT_THROW(TrackingScore({.skip = -1}), std::invalid_argument);
    EXPECT_THROW(TrackingScore({.converged_error_m = 0}), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::localization

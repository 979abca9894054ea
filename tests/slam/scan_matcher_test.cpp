#include "slam/scan_matcher.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "slam_world.hpp"

namespace monoscan::slam {
namespace {

TEST(ScanLikelihood, HillClimbRecoversAnOffsetPose) {
    const auto world = testing::make_world();
    const Pose2 truth(3.0, 1.0, 0.3);
    ScanMatchConfig config;
    ScanLikelihood likelihood(config);
    DistanceMap map(config.resolution_m, config.max_distance_m);
    likelihood.set_scan(testing::cast(world, truth));
    likelihood.insert(map, truth);
    const Pose2 next(3.3, 1.1, 0.4);  // the robot moved; odometry says it is elsewhere
    likelihood.set_scan(testing::cast(world, next));
    for (const Pose2& start : {Pose2(3.4, 1.0, 0.45), Pose2(3.2, 1.2, 0.35)}) {
        const auto m = likelihood.hill_climb(map, start, 1.0, {});
        EXPECT_NEAR(m.pose.x, next.x, 0.015);
        EXPECT_NEAR(m.pose.y, next.y, 0.015);
        EXPECT_NEAR(m.pose.theta, next.theta, 0.005);
        EXPECT_GT(m.objective, likelihood.log_likelihood(map, start));
    }
}

TEST(ScanLikelihood, WideBeamSigmaFlattensTheLikelihood) {
    const auto world = testing::make_world();
    const Pose2 truth(3.0, 1.0, 0.3);
    ScanLikelihood likelihood(ScanMatchConfig{});
    DistanceMap map(0.05, 0.3);
    RangeScan scan = testing::cast(world, truth);
    likelihood.set_scan(scan);
    likelihood.insert(map, truth);
    const Pose2 off(3.08, 1.0, 0.3);
    const double sharp =
        likelihood.log_likelihood(map, truth) - likelihood.log_likelihood(map, off);
    scan.sigmas.assign(scan.size(), 0.3f);  // camera-like far beams
    likelihood.set_scan(scan);
    const double wide = likelihood.log_likelihood(map, truth) - likelihood.log_likelihood(map, off);
    EXPECT_GT(sharp, 0.0);
    EXPECT_GT(wide, 0.0);
    EXPECT_LT(wide, 0.2 * sharp);
}

TEST(ScanLikelihood, UsesOnlyReturns) {
    RangeScan scan = testing::cast(testing::make_world(), Pose2(3, 1, 0));
    scan.ranges[0] = std::numeric_limits<float>::quiet_NaN();
    scan.ranges[1] = std::numeric_limits<float>::infinity();
    scan.ranges[2] = 100.0f;  // beyond range_max: invalid
    ScanMatchConfig config;
    config.beams = 1000;
    config.fill_gap_m = 0.0;  // end points only
    ScanLikelihood likelihood(config);
    likelihood.set_scan(scan);
    EXPECT_EQ(likelihood.beam_count(), scan.size() - 3);
    EXPECT_EQ(likelihood.map_points().size(), scan.size() - 3);
    config.beams = 0;
    EXPECT_THROW(ScanLikelihood{config}, std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::slam

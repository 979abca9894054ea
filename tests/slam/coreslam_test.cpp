#include "slam/coreslam.hpp"

#include <gtest/gtest.h>

#include "localization/odometry_noise.hpp"
#include "localization/trajectory_error.hpp"
#include "slam_world.hpp"

namespace monoscan::slam {
namespace {

TEST(CoreSlam, BeatsOdometryInATinyWorld) {
    const auto truth = testing::make_loop();
    const auto odometry = localization::noisy_odometry_rtr(
        truth, localization::RtrOdometryNoise{0.04, 0.02, 0.04, 0.01}, 7);
    CoreSlamConfig config;
    config.iterations = 400;
    CoreSlam slam(config);
    const auto world = testing::make_world();
    for (std::size_t i = 0; i < truth.size(); ++i)
        slam.update(odometry[i], testing::cast(world, truth[i]));
    ASSERT_EQ(slam.trajectory().size(), truth.size());
    const double core = localization::absolute_trajectory_error(slam.trajectory(), truth).rmse_m;
    const double odom = localization::absolute_trajectory_error(odometry, truth).rmse_m;
    EXPECT_LT(core, 0.08);
    EXPECT_LT(core, odom / 2);
}

TEST(CoreSlam, RejectsAbsurdPoses) {
    CoreSlam slam(CoreSlamConfig{});
    const auto world = testing::make_world();
    EXPECT_THROW(slam.update(Pose2(1e300, 0, 0), testing::cast(world, Pose2(3, 1, 0))),
                 std::invalid_argument);
    CoreSlamConfig bad;
    bad.quality = 0;
    EXPECT_THROW(CoreSlam{bad}, std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::slam

#include "sim/sensors.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "sim/renderer.hpp"
#include "test_world.hpp"

namespace monoscan::sim {
namespace {

TEST(Laser, AgreesWithTheCameraGroundTruthOnTheSameObstacles) {
    RenderConfig rc;
    rc.parallel = false;
    rc.light_map_cell_m = 0.2;
    const Renderer renderer(testing::small_room(), testing::small_camera(), rc);
    LaserConfig lc;
    lc.beams = 1801;  // 0.1 degree
    lc.noise_sigma_m = 0.0;
    lc.height_m = 0.1;  // below the top of every grounded obstacle
    std::vector<double> errors;
    for (const Pose2& pose : {Pose2(1.0, 1.0, 0.3), Pose2(5.0, 4.0, -2.5), Pose2(1.5, 2.5, -0.2)}) {
        const RenderedFrame f = renderer.render(pose, 0.0, 1);
        Rng rng(1);
        const RangeScan scan = simulate_laser(renderer.scene(), pose, lc, rng);
        for (std::size_t u = 0; u < f.foot_robot.size(); ++u) {
            if (!std::isfinite(f.floor_range_m[u])) continue;
            const double bearing = std::atan2(f.foot_robot[u].y(), f.foot_robot[u].x());
            const auto i = static_cast<std::size_t>(
                std::lround((bearing - scan.angle_min) / scan.angle_increment));
            ASSERT_LT(i + 1, scan.size());
            ASSERT_GT(i, 0u);
            // Skip depth edges, where the nearest beam may see the other side.
            if (std::abs(scan.ranges[i - 1] - scan.ranges[i + 1]) > 0.05) continue;
            errors.push_back(std::abs(scan.ranges[i] - f.floor_range_m[u]));
        }
    }
    ASSERT_GT(errors.size(), 200u);
    std::sort(errors.begin(), errors.end());
    EXPECT_LT(errors[errors.size() / 2], 0.005);
    EXPECT_LT(errors[errors.size() * 95 / 100], 0.02);
}

TEST(Laser, GeometryNoiseAndLimits) {
    const Scene scene(testing::small_room());
    LaserConfig lc;
    lc.noise_sigma_m = 0.0;
    Rng rng(3);
    // From (1, 1) facing +x: the beam straight ahead hits the wall at x = 5.95 (inner face).
    RangeScan scan = simulate_laser(scene, Pose2(1.0, 2.0, 0.0), lc, rng);
    ASSERT_EQ(scan.size(), 361u);
    EXPECT_NEAR(scan.angle_min, -M_PI / 2, 1e-12);
    EXPECT_NEAR(scan.angle_max(), M_PI / 2, 1e-12);
    EXPECT_NEAR(scan.ranges[180], 4.95, 1e-5);
    EXPECT_NEAR(scan.ranges[360], 2.95, 1e-5);  // left: wall at y = 4.95
    lc.range_max_m = 2.0;
    scan = simulate_laser(scene, Pose2(1.0, 2.0, 0.0), lc, rng);
    EXPECT_TRUE(std::isinf(scan.ranges[180]));
    EXPECT_NO_THROW(scan.validate());
    lc.beams = 1;
    EXPECT_THROW(simulate_laser(scene, Pose2(), lc, rng), std::invalid_argument);
}

TEST(Sweep, PointsLieOnSurfaces) {
    const Scene scene(testing::small_room());
    SweepConfig sc;
    sc.noise_sigma_m = 0.0;
    Rng rng(5);
    const Pose2 pose(1.0, 1.0, 0.3);
    const auto points = simulate_sweep(scene, pose, sc, rng);
    ASSERT_GT(points.size(), 2000u);
    int floor = 0;
    for (const auto& p : points) {
        const Eigen::Vector2d w = pose * Eigen::Vector2d(p.x(), p.y());
        const bool on_floor = std::abs(p.z()) < 1e-4;
        const bool on_obstacle = scene.distance_to_obstacle(w) < 1e-4;
        EXPECT_TRUE(on_floor || on_obstacle) << p.transpose();
        floor += on_floor ? 1 : 0;
    }
    EXPECT_GT(floor, 500);
}

TEST(Odometry, NoiselessOdometryIsTheRelativeTruth) {
    OdometryNoise none{0, 0, 0, 0};
    Odometry odom(none);
    Rng rng(1);
    const Pose2 start(1.0, 2.0, 0.5);
    odom.update(start, rng);
    const Pose2 truth[] = {{1.2, 2.1, 0.6}, {1.5, 2.3, 0.9}, {1.4, 2.6, 2.0}};
    for (const Pose2& t : truth) {
        const Pose2 o = odom.update(t, rng);
        const Pose2 expected = start.between(t);
        EXPECT_NEAR(o.x, expected.x, 1e-9);
        EXPECT_NEAR(o.y, expected.y, 1e-9);
        EXPECT_NEAR(normalize_angle(o.theta - expected.theta), 0.0, 1e-9);
    }
}

TEST(Odometry, NoiseGrowsWithDistanceAndIsSeeded) {
    auto drive = [](std::uint64_t seed) {
        Odometry odom;
        Rng rng(seed);
        Pose2 p;
        for (int i = 0; i <= 100; ++i) p = odom.update(Pose2(0.05 * i, 0.0, 0.0), rng);
        return p;
    };
    const Pose2 a = drive(1), b = drive(1), c = drive(2);
    EXPECT_EQ(a.x, b.x);
    EXPECT_NE(a.x, c.x);
    EXPECT_NEAR(a.x, 5.0, 0.5);
    EXPECT_GT(std::abs(a.x - 5.0) + std::abs(a.y) + std::abs(c.x - 5.0) + std::abs(c.y), 1e-4);
}

}  // namespace
}  // namespace monoscan::sim

// The experiments of Maier et al. V-B..V-C in the simulator: the retraining trigger fires on the
// carpet of Fig. 7 and not on look-alike obstacles; robot A's and B's sweeps in Table II.
#include "drive/travel_time.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "drive/camera_scans.hpp"
#include "io/world_yaml.hpp"
#include "pipeline/selfsup_online.hpp"
#include "selfsup/image_labels.hpp"
#include "sim/random.hpp"
#include "sim/renderer.hpp"
#include "sim/sensors.hpp"

namespace monoscan::drive {
namespace {

sim::World retrain_world(const char* name) {
    return io::load_world(std::string(MONOSCAN_TEST_DATA) + "/../../data/worlds/" + name);
}

sim::RenderConfig fast(sim::RenderConfig c) {
    c.parallel = false;
    c.light_map_cell_m = 0.1;
    return c;
}

/// Frames along the route y = 2 every `step_m` from x = 1 through the self-supervised runner
/// with labels from the sweep at each pose; the x of every retraining after the first training.
std::vector<double> retrain_positions(const sim::World& world, double step_m, int frames) {
    const CameraModel cam = scaled_camera(world.camera, 160, 120);
    const sim::Renderer renderer(world, cam, fast(world.render));
    pipeline::SelfSupRunner runner({}, cam);
    sim::Rng rng(7);
    std::vector<double> at;
    for (int i = 0; i < frames; ++i) {
        const Pose2 pose(1.0 + step_m * i, 2.0, 0.0);
        const sim::RenderedFrame f = renderer.render(pose, i, 11 + i);
        const pipeline::LabelSource labels = [&](int) -> std::optional<selfsup::ImageLabels> {
            return selfsup::labels_from_points(
                sim::simulate_sweep(renderer.scene(), pose, sim::SweepConfig{}, rng), cam);
        };
        const pipeline::SelfSupFrame out = runner.step(i, f.image, i, labels);
        if (i > 0)
            std::printf("%s x=%.1f correlation %.3f\n", world.name.c_str(), pose.x,
                        out.correlation);
        if (i == 0) {
            EXPECT_TRUE(runner.learned()) << world.name << ": the first sweep trains the floor";
            continue;
        }
        if (out.trained_here) at.push_back(pose.x);
    }
    return at;
}

TEST(RetrainingWorlds, TheTriggerFiresOnTheCarpetAndNotOnLookAlikeObstacles) {
    // Maier et al. Fig. 7: the floor changes at x = 5.5 (the carpet fills the view about 1 m
    // before it); in the look-alike world six more boxes of the known materials appear instead.
    const std::vector<double> carpet =
        retrain_positions(retrain_world("retrain-carpet.yaml"), 1.0, 9);
    ASSERT_FALSE(carpet.empty()) << "no retraining on the carpet";
    EXPECT_GE(carpet.front(), 3.5);
    EXPECT_LE(carpet.front(), 6.5);
    EXPECT_LE(carpet.size(), 2u);
    const std::vector<double> look =
        retrain_positions(retrain_world("retrain-lookalike.yaml"), 1.0, 9);
    EXPECT_TRUE(look.empty()) << "retrained at x = " << (look.empty() ? 0.0 : look.front());
}

TEST(RandomObstacles, AreSeededApartAndClearOfStartAndGoal) {
    const sim::World base = retrain_world("retrain-lookalike.yaml");
    RandomObstacles ro;
    ro.count = 3;
    ro.lo = {5.5, 1.5};
    ro.hi = {10.0, 2.5};
    ro.keep_clear = {{1.0, 2.0}, {11.0, 2.0}};
    ro.seed = 4;
    const sim::World a = with_random_obstacles(base, ro);
    const sim::World b = with_random_obstacles(base, ro);
    ASSERT_EQ(a.boxes.size(), base.boxes.size() + 3);
    EXPECT_FALSE(find_world_problem(a).has_value());
    for (std::size_t i = base.boxes.size(); i < a.boxes.size(); ++i) {
        EXPECT_EQ(a.boxes[i].center, b.boxes[i].center);  // the same seed, the same boxes
        EXPECT_GE((a.boxes[i].center - ro.keep_clear[1]).norm(), ro.keep_clear_m);
        for (std::size_t j = base.boxes.size(); j < i; ++j)
            EXPECT_GE((a.boxes[i].center - a.boxes[j].center).norm(), ro.min_gap_m);
    }
    ro.seed = 5;
    EXPECT_NE(with_random_obstacles(base, ro).boxes.back().center, a.boxes.back().center);
    ro.count = 20;  // cannot be 1.5 m apart in a 4.5 x 1 m area
    EXPECT_THROW(with_random_obstacles(base, ro), std::invalid_argument);
}

TEST(TravelTime, SweepEveryDistanceCountsItsStopsAndTheCameraRobotSweepsLess) {
    sim::World world = retrain_world("retrain-lookalike.yaml");
    world.render.shadows = false;
    const CameraModel cam = scaled_camera(world.camera, 160, 120);
    const sim::Renderer renderer(world, cam, fast(world.render));
    TravelConfig cfg;
    cfg.drive.duration_s = 40.0;
    cfg.drive.rate_hz = 2.0;  // half the frames of the default, for test time
    cfg.selfsup.scan.range_max_m = 5.0;
    const Pose2 start(1.0, 2.0, 0.0);
    const Eigen::Vector2d goal(4.6, 2.0);
    const TravelResult a = travel(renderer, start, goal, SweepPolicy::kEveryDistance, cfg);
    ASSERT_TRUE(a.reached);
    EXPECT_EQ(a.sweeps, 1 + static_cast<int>(std::floor(a.distance_m / cfg.sweep_every_m)));
    EXPECT_NEAR(a.travel_time_s, a.drive_time_s + 10.0 * a.sweeps, 1e-9);
    EXPECT_GE(a.distance_m, (goal - Eigen::Vector2d(1.0, 2.0)).norm() - cfg.drive.goal_tolerance_m);
    const TravelResult b = travel(renderer, start, goal, SweepPolicy::kOnTrigger, cfg);
    ASSERT_TRUE(b.reached);
    EXPECT_GE(b.sweeps, 1);
    EXPECT_LT(b.sweeps, a.sweeps);
    EXPECT_GT(b.camera_frames, b.range_only_frames);
    EXPECT_LT(b.travel_time_s, a.travel_time_s);
    EXPECT_DOUBLE_EQ(b.sweep_at_s.front(), 0.0);  // the first frame trains
}

TEST(TravelTime, RejectsABadConfig) {
    TravelConfig cfg;
    cfg.sweep_every_m = 0.0;
    EXPECT_THROW(cfg.validate(), std::invalid_argument);
    cfg = {};
    cfg.sweep_time_s = -1.0;
    EXPECT_THROW(cfg.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::drive

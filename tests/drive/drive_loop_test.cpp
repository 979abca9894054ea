#include "drive/drive_loop.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "test_worlds.hpp"

namespace monoscan::drive {
namespace {

struct Rig {
    sim::World world;
    sim::Renderer renderer;
    TruthScanSource source;
    explicit Rig(sim::World w)
        : world(std::move(w)),
          renderer(world, scaled_camera(world.camera, 80, 60), world.render),
          source(renderer, 24, scan::ScanConfig{}) {}
};

// Few frames keep the sanitizer build fast: 2 Hz is enough at 0.3 m/s (15 cm per step, stop
// distance 0.45 m).
DriveConfig config_for(double seconds, double rate_hz = 2.0) {
    DriveConfig c;
    c.duration_s = seconds;
    c.rate_hz = rate_hz;
    return c;
}

TEST(Drive, WandersAnOpenRoomWithoutCollision) {
    Rig rig(testing::empty_room(8.0));
    const DriveResult r =
        drive(rig.renderer.scene(), rig.world.start, rig.source, config_for(40.0));
    EXPECT_EQ(r.collisions, 0);
    EXPECT_GT(r.min_clearance_m, 0.0);
    EXPECT_GT(r.distance_m, 5.0);  // it kept moving (0.3 m/s at most)
    EXPECT_EQ(r.frames, 80);
    ASSERT_EQ(r.steps.size(), 81u);
    EXPECT_DOUBLE_EQ(r.steps.back().time_s, 40.0);
    for (const auto& s : r.steps) EXPECT_FALSE(s.touching);
}

TEST(Drive, TurnsAwayFromAWallAhead) {
    sim::World w = testing::empty_room(6.0);
    w.start = Pose2(4.8, 3.0, 0.0);  // 1.15 m from the wall's face, heading straight at it
    Rig rig(w);
    const DriveResult r = drive(rig.renderer.scene(), w.start, rig.source, config_for(12.0, 4.0));
    EXPECT_EQ(r.collisions, 0);
    EXPECT_GT(r.min_clearance_m, 0.0);
    // It turned: at some point it headed more than 60 degrees away from the wall.
    double max_turn = 0.0;
    for (const auto& s : r.steps) max_turn = std::max(max_turn, std::abs(s.pose.theta));
    EXPECT_GT(max_turn, std::numbers::pi / 3);
    // And it stopped before the wall: the x it reached is well short of contact.
    double max_x = 0.0;
    for (const auto& s : r.steps) max_x = std::max(max_x, s.pose.x);
    EXPECT_LT(max_x, 5.95 - 0.2);
}

TEST(Drive, ReachesGoals) {
    Rig rig(testing::empty_room(6.0));
    const std::vector<Eigen::Vector2d> goals = {{4.2, 4.2}, {2.0, 2.0}};
    const DriveResult r =
        drive(rig.renderer.scene(), Pose2(3.0, 3.0, 0.0), rig.source, config_for(35.0), goals);
    EXPECT_EQ(r.collisions, 0);
    EXPECT_GE(r.goals_reached, 2);
}

// A blind source (every beam free) drives the robot into the wall: the collision is counted
// once, the robot never enters the wall, backs off and turns.
class BlindSource final : public ScanSource {
  public:
    const RangeScan& scan(const Pose2&, double) override {
        scan_.angle_min = -0.5;
        scan_.angle_increment = 0.1;
        scan_.range_max = 5.0;
        scan_.ranges.assign(11, std::numeric_limits<float>::infinity());
        return scan_;
    }

  private:
    RangeScan scan_;
};

TEST(Drive, CountsAndRecoversFromCollisions) {
    const sim::Scene scene(testing::empty_room(6.0));
    BlindSource blind;
    DriveConfig c = config_for(8.0, 4.0);
    c.wander_drift_rad = 0.0;
    const DriveResult r = drive(scene, Pose2(4.8, 3.0, 0.0), blind, c);
    EXPECT_GE(r.collisions, 1);
    EXPECT_NEAR(r.min_obstacle_distance_m, c.robot_radius_m, 0.01);  // stopped at contact
    int first = -1;
    for (std::size_t i = 0; i < r.steps.size(); ++i)
        if (r.steps[i].new_contact) {
            first = static_cast<int>(i);
            break;
        }
    ASSERT_GE(first, 0);
    EXPECT_TRUE(r.steps[first].touching);
    // Backing off follows the contact.
    ASSERT_LT(first + 1, static_cast<int>(r.steps.size()));
    EXPECT_LT(r.steps[first + 1].linear_mps, 0.0);
    EXPECT_GT(r.steps[first + 4].obstacle_distance_m, c.robot_radius_m + 0.1);
}

TEST(Drive, RejectsAStartInCollision) {
    const sim::Scene scene(testing::empty_room(6.0));
    BlindSource blind;
    EXPECT_THROW(drive(scene, Pose2(0.1, 3.0, 0.0), blind, config_for(1.0)), std::invalid_argument);
    DriveConfig bad = config_for(1.0);
    bad.rate_hz = 0.0;
    EXPECT_THROW(drive(scene, Pose2(3.0, 3.0, 0.0), blind, bad), std::invalid_argument);
}

// A scripted path that drives into the east wall twice (and grazes along it once in between).
TEST(CountContacts, CountsEachContactOnce) {
    const sim::Scene scene(testing::empty_room(6.0));
    const DriveConfig c;
    std::vector<Pose2> path;
    // The wall's face is at x = 5.95; contact when x > 5.75.
    for (const double x : {5.0, 5.5, 5.7, 5.8, 5.85, 5.8, 5.76, 5.5, 5.0, 5.6, 5.9, 5.9, 5.0})
        path.emplace_back(x, 3.0, 0.0);
    const PathContacts pc = count_contacts(scene, path, c);
    EXPECT_EQ(pc.contacts, 2);
    const std::vector<bool> expected = {false, false, false, true, true, true, true,
                                        false, false, false, true, true, false};
    EXPECT_EQ(pc.touching, expected);
    EXPECT_NEAR(pc.distance_m[0], 0.95, 1e-6);
    // A graze that stays within the release distance is the same contact.
    ContactCounter counter(scene, c);
    EXPECT_TRUE(counter.update(0.19));
    EXPECT_FALSE(counter.update(0.21));  // clearance 1 cm < release 2 cm: still touching
    EXPECT_FALSE(counter.update(0.19));
    EXPECT_EQ(counter.contacts(), 1);
    EXPECT_FALSE(counter.update(0.3));  // released
    EXPECT_TRUE(counter.update(0.1));
    EXPECT_EQ(counter.contacts(), 2);
}

}  // namespace
}  // namespace monoscan::drive

namespace monoscan::drive {
namespace {

RangeScan one_hit_scan(float range) {
    RangeScan s;
    s.angle_min = -0.1;
    s.angle_increment = 0.1;
    s.range_max = 5.0;
    s.ranges = {std::numeric_limits<float>::infinity(), range,
                std::numeric_limits<float>::quiet_NaN()};
    return s;
}

TEST(ObstacleMemory, KeepsRecentPointsInTheWorldFrame) {
    ObstacleMemory memory(2.0, 36);                       // 10 degree bins
    memory.add(one_hit_scan(1.0f), Pose2(0, 0, 0), 0.0);  // a point at (1, 0)
    EXPECT_EQ(memory.size(), 1u);
    // Turned 90 degrees left: the point is now on the right, at bearing -90 degrees.
    RangeScan empty = one_hit_scan(std::numeric_limits<float>::infinity());
    const RangeScan& c = memory.combined(empty, Pose2(0, 0, std::numbers::pi / 2));
    ASSERT_EQ(c.size(), 36u);
    EXPECT_NO_THROW(c.validate());
    int hits = 0, free = 0;
    for (std::size_t i = 0; i < c.size(); ++i) {
        if (c.is_hit(i)) {
            ++hits;
            EXPECT_NEAR(c.angle(i), -std::numbers::pi / 2, 0.09);
            EXPECT_NEAR(c.ranges[i], 1.0, 1e-6);
        }
        if (c.is_free(i)) {
            ++free;
            EXPECT_NEAR(c.angle(i), 0.0, 0.2);  // the current scan's free beams, ahead
        }
    }
    EXPECT_EQ(hits, 1);
    EXPECT_GE(free, 1);
    // A current hit and a remembered point in the same bin: the nearer wins.
    memory.add(one_hit_scan(2.0f), Pose2(0, 0, 0), 1.0);
    const RangeScan& d = memory.combined(one_hit_scan(1.5f), Pose2(0, 0, 0));
    EXPECT_NEAR(d.ranges[18], 1.0, 1e-6);  // bearing 0
    // Points older than memory_s are forgotten.
    memory.add(one_hit_scan(std::numeric_limits<float>::infinity()), Pose2(0, 0, 0), 2.5);
    EXPECT_EQ(memory.size(), 1u);
    EXPECT_THROW(ObstacleMemory(-1.0, 36), std::invalid_argument);
    EXPECT_THROW(ObstacleMemory(1.0, 4), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::drive

namespace monoscan::drive {
namespace {

TEST(DropLoneNearHits, KeepsConfirmedAndFarHits) {
    RangeScan s;
    s.angle_min = -0.2;
    s.angle_increment = 0.1;
    s.range_max = 5.0;
    const float inf = std::numeric_limits<float>::infinity();
    // lone near (edge), free, confirmed pair, free, lone far, lone near (middle), free
    s.ranges = {0.44f, inf, 0.6f, 0.7f, inf, 2.5f, inf, 0.5f, inf};
    EXPECT_EQ(drop_lone_near_hits(s, 1.0, 0.2), 2);
    EXPECT_TRUE(std::isnan(s.ranges[0]));
    EXPECT_FLOAT_EQ(s.ranges[2], 0.6f);
    EXPECT_FLOAT_EQ(s.ranges[3], 0.7f);
    EXPECT_FLOAT_EQ(s.ranges[5], 2.5f);
    EXPECT_TRUE(std::isnan(s.ranges[7]));
    EXPECT_TRUE(std::isinf(s.ranges[1]));
}

}  // namespace
}  // namespace monoscan::drive

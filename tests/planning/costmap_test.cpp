#include "planning/costmap.hpp"

#include <gtest/gtest.h>

namespace monoscan::planning {
namespace {

// A 21 x 11 grid of 10 cm cells, free, with one occupied cell at (10, 5) and unknown column 0.
mapping::OccupancyGrid tiny_world() {
    mapping::OccupancyGrid g(mapping::GridGeometry(0.1, Eigen::Vector2d::Zero(), 21, 11), -2.0f);
    g.at({10, 5}) = 2.0f;
    for (int y = 0; y < 11; ++y) g.at({0, y}) = 0.0f;
    return g;
}

TEST(Costmap, InflationTable) {
    PlanningConfig c;
    c.robot_radius_m = 0.2;
    c.safety_margin_m = 0.2;
    const Costmap m = make_costmap(tiny_world(), mapping::MappingConfig{}, c);
    auto pen = [&](int x, int y) { return m.penalty[m.geometry.offset({x, y})]; };
    // distance 0, 0.1, 0.1*sqrt2 -> blocked; 0.2 -> band edge (penalty 1); 0.3 -> 0.5; >= 0.4 -> 0.
    EXPECT_EQ(pen(10, 5), Costmap::kBlocked);
    EXPECT_EQ(pen(11, 5), Costmap::kBlocked);
    EXPECT_EQ(pen(11, 6), Costmap::kBlocked);
    EXPECT_NEAR(pen(12, 5), 1.0f, 1e-5);
    EXPECT_NEAR(pen(13, 5), 0.5f, 1e-5);
    EXPECT_NEAR(pen(14, 5), 0.0f, 1e-5);
    EXPECT_NEAR(pen(18, 5), 0.0f, 1e-5);
    EXPECT_EQ(pen(0, 3), Costmap::kBlocked);  // unknown
    EXPECT_NEAR(m.clearance_m[m.geometry.offset({13, 9})], 0.5f, 1e-5);
    c.unknown_is_obstacle = false;
    EXPECT_NE(make_costmap(tiny_world(), mapping::MappingConfig{}, c).penalty[0],
              Costmap::kBlocked);
}

}  // namespace
}  // namespace monoscan::planning

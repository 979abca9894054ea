#include "drive/true_map.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "test_worlds.hpp"

namespace monoscan::drive {
namespace {

using mapping::CellState;

CellState state_at(const TrueMap& m, double x, double y) {
    const auto cell = m.grid.geometry().cell_of({x, y});
    return mapping::cell_state(m.grid.value_or_fill(cell), m.config);
}

TEST(TrueMap, MatchesTheSceneCellByCell) {
    const sim::Scene scene(sim::testing::small_room());
    TrueMapConfig config;
    config.resolution_m = 0.1;
    const TrueMap m = rasterize_true_map(scene, config);
    const auto& g = m.grid.geometry();
    EXPECT_DOUBLE_EQ(m.config.resolution_m, 0.1);
    // Covers the obstacles plus the margin, on the lattice through the origin.
    EXPECT_LE(g.origin().x(), scene.bounds_min().x() - config.margin_m + 1e-9);
    EXPECT_GE(g.origin().x() + g.width() * 0.1, scene.bounds_max().x() + config.margin_m - 1e-9);
    EXPECT_NEAR(std::remainder(g.origin().x(), 0.1), 0.0, 1e-9);
    // Slow reference: every cell against the scene's distance at its centre.
    for (int y = 0; y < g.height(); ++y)
        for (int x = 0; x < g.width(); ++x) {
            const Eigen::Vector2d c = g.center_of({x, y});
            const bool occupied = scene.distance_to_obstacle(c, config.below_height_m) <= 0.05;
            ASSERT_EQ(mapping::cell_state(m.grid.at({x, y}), m.config),
                      occupied ? CellState::kOccupied : CellState::kFree)
                << x << "," << y;
        }
}

TEST(TrueMap, ThinLegsMarkAndTableTopsDoNot) {
    const TrueMap m = rasterize_true_map(sim::Scene(sim::testing::small_room()));
    EXPECT_EQ(state_at(m, 2.6, 1.5), CellState::kOccupied);  // 1.2 cm chair leg
    EXPECT_EQ(state_at(m, 3.0, 2.5), CellState::kOccupied);  // box
    EXPECT_EQ(state_at(m, 2.0, 4.0), CellState::kFree);      // table top at 0.7 m
    EXPECT_EQ(state_at(m, 1.0, 1.0), CellState::kFree);
    EXPECT_EQ(state_at(m, 0.0, 2.5), CellState::kOccupied);  // wall
}

TEST(TrueMap, RejectsBadConfigAndEmptyScenes) {
    TrueMapConfig bad;
    bad.resolution_m = -1;
    EXPECT_THROW(rasterize_true_map(sim::Scene(sim::testing::small_room()), bad),
                 std::invalid_argument);
    sim::World w = sim::testing::small_room();
    w.walls.clear();
    w.boxes.clear();
    w.cylinders.clear();
    EXPECT_THROW(rasterize_true_map(sim::Scene(w)), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::drive

namespace monoscan::drive {
namespace {

TEST(TrueMap, ReachableFromLeavesTheOutsideOfAClosedRoomUnknown) {
    const sim::Scene scene(sim::testing::small_room());
    TrueMapConfig config;
    config.reachable_from = Eigen::Vector2d(1.0, 1.0);
    const TrueMap m = rasterize_true_map(scene, config);
    const auto state = [&](double x, double y) {
        return mapping::cell_state(m.grid.value_or_fill(m.grid.geometry().cell_of({x, y})),
                                   m.config);
    };
    EXPECT_EQ(state(1.0, 1.0), mapping::CellState::kFree);
    EXPECT_EQ(state(5.0, 4.5), mapping::CellState::kFree);      // far side of the room
    EXPECT_EQ(state(-0.3, 2.0), mapping::CellState::kUnknown);  // outside the walls
    EXPECT_EQ(state(0.0, 2.0), mapping::CellState::kOccupied);
    config.reachable_from = Eigen::Vector2d(3.0, 2.5);  // inside a box
    EXPECT_THROW(rasterize_true_map(scene, config), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::drive

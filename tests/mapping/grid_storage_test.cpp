#include "mapping/grid_storage.hpp"

#include <gtest/gtest.h>

namespace monoscan::mapping {
namespace {

TEST(Grid, GrowthKeepsValuesAtTheirWorldPositions) {
    Grid<int> grid(GridGeometry(0.25, Eigen::Vector2d(1.0, 1.0), 3, 2), -1);
    int v = 0;
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 3; ++x) grid.at({x, y}) = v++;
    const Grid<int> before = grid;
    EXPECT_FALSE(grid.grow_to_include({1.1, 1.1}, {1.2, 1.2}, 5));
    EXPECT_TRUE(grid.grow_to_include({0.0, 0.3}, {2.1, 1.1}, 1));
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 3; ++x) {
            const Eigen::Vector2d w = before.geometry().center_of({x, y});
            EXPECT_EQ(grid.at(grid.geometry().cell_of(w)), before.at({x, y}));
        }
    int filled = 0;
    for (int c : grid.cells()) filled += c == -1;
    EXPECT_EQ(filled, static_cast<int>(grid.geometry().cell_count()) - 6);
    EXPECT_EQ(grid.value_or_fill({-100, 0}), -1);
}

}  // namespace
}  // namespace monoscan::mapping

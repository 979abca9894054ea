#include "mapping/grid_geometry.hpp"

#include <gtest/gtest.h>

namespace monoscan::mapping {
namespace {

TEST(GridGeometry, CellWorldRoundTrip) {
    const GridGeometry g(0.1, Eigen::Vector2d(-1.0, 2.0), 20, 10);
    // Expected-state table: world point -> cell.
    struct Row {
        double x, y;
        CellIndex cell;
    };
    const Row rows[] = {{-1.0, 2.0, {0, 0}},   {-0.95, 2.05, {0, 0}}, {-0.9 + 1e-9, 2.0, {1, 0}},
                        {0.95, 2.95, {19, 9}}, {-1.01, 2.0, {-1, 0}}, {1.0 + 1e-9, 3.0, {20, 10}}};
    for (const Row& r : rows) {
        EXPECT_EQ(g.cell_of({r.x, r.y}), r.cell) << r.x << "," << r.y;
    }
    for (int y = 0; y < g.height(); ++y)
        for (int x = 0; x < g.width(); ++x)
            EXPECT_EQ(g.cell_of(g.center_of({x, y})), (CellIndex{x, y}));
    EXPECT_TRUE(g.contains(CellIndex{19, 9}));
    EXPECT_FALSE(g.contains(CellIndex{20, 9}));
    EXPECT_FALSE(g.contains(CellIndex{0, -1}));
    EXPECT_EQ(g.offset({3, 2}), 2u * 20u + 3u);
}

TEST(GridGeometry, GrowthKeepsLatticeAndAddsMargin) {
    const GridGeometry g(0.5, Eigen::Vector2d(0.0, 0.0), 4, 4);   // covers [0,2) x [0,2)
    EXPECT_EQ(g.grown_to_include({0.1, 0.1}, {1.9, 1.9}, 3), g);  // inside: unchanged
    const GridGeometry grown = g.grown_to_include({-0.2, 0.5}, {1.0, 3.2}, 2);
    // x grows left by 1 cell (+2 margin), y grows up to cell 6 (+2 margin); others unchanged.
    EXPECT_DOUBLE_EQ(grown.origin().x(), -1.5);
    EXPECT_DOUBLE_EQ(grown.origin().y(), 0.0);
    EXPECT_EQ(grown.width(), 7);
    EXPECT_EQ(grown.height(), 9);
    // The old cells map to whole-cell offsets.
    EXPECT_EQ(grown.cell_of(g.center_of({0, 0})), (CellIndex{3, 0}));
}

TEST(GridGeometry, EmptyGrowsToBoxPlusMargin) {
    const GridGeometry g(0.05, Eigen::Vector2d::Zero(), 0, 0);
    const GridGeometry grown = g.grown_to_include({0.0, 0.0}, {0.099, 0.049}, 1);
    EXPECT_EQ(grown.width(), 4);   // cells -1..2
    EXPECT_EQ(grown.height(), 3);  // cells -1..1
    EXPECT_TRUE(grown.contains(Eigen::Vector2d(0.0, 0.0)));
}

TEST(GridGeometry, RejectsBadInput) {
    EXPECT_THROW(GridGeometry(0.0, Eigen::Vector2d::Zero(), 1, 1), std::invalid_argument);
    EXPECT_THROW(GridGeometry(0.1, Eigen::Vector2d::Zero(), -1, 1), std::invalid_argument);
    const GridGeometry g(0.1, Eigen::Vector2d::Zero(), 1, 1);
    EXPECT_THROW(g.grown_to_include({0, 0}, {INFINITY, 0}, 1), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::mapping

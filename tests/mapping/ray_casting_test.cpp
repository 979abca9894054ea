#include "mapping/ray_casting.hpp"

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>
#include <utility>
#include <vector>

namespace monoscan::mapping {
namespace {

struct Visit {
    CellIndex cell;
    double enter, exit;
};

std::vector<Visit> trace(const GridGeometry& g, Eigen::Vector2d a, Eigen::Vector2d b) {
    std::vector<Visit> out;
    traverse_segment(g, a, b, [&](CellIndex c, double e0, double e1) {
        out.push_back({c, e0, e1});
    });
    return out;
}

TEST(RayCasting, HandBuiltTable) {
    const GridGeometry g(1.0, Eigen::Vector2d::Zero(), 10, 10);
    // Horizontal ray inside row 0 from x=0.5 to x=3.5: cells 0..3, entering at 0, .5, 1.5, 2.5.
    const auto v = trace(g, {0.5, 0.5}, {3.5, 0.5});
    ASSERT_EQ(v.size(), 4u);
    const double enter[] = {0.0, 0.5, 1.5, 2.5}, exit[] = {0.5, 1.5, 2.5, 3.0};
    for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(v[i].cell, (CellIndex{i, 0}));
        EXPECT_NEAR(v[i].enter, enter[i], 1e-12);
        EXPECT_NEAR(v[i].exit, exit[i], 1e-12);
    }
    // Through a corner exactly: (0.5,0.5) -> (2.5,2.5) visits only the diagonal cells.
    const auto d = trace(g, {0.5, 0.5}, {2.5, 2.5});
    ASSERT_EQ(d.size(), 3u);
    EXPECT_EQ(d[1].cell, (CellIndex{1, 1}));
    EXPECT_EQ(d[2].cell, (CellIndex{2, 2}));
    // Zero-length segment: the one cell.
    const auto z = trace(g, {4.2, 4.2}, {4.2, 4.2});
    ASSERT_EQ(z.size(), 1u);
    EXPECT_EQ(z[0].cell, (CellIndex{4, 4}));
    // Backwards along y.
    const auto back = trace(g, {0.5, 3.5}, {0.5, 1.2});
    ASSERT_EQ(back.size(), 3u);
    EXPECT_EQ(back[2].cell, (CellIndex{0, 1}));
}

// Reference: sample the segment densely and collect the cells the samples fall in.
TEST(RayCasting, MatchesDenseSamplingOnRandomSegments) {
    const GridGeometry g(0.05, Eigen::Vector2d(-1.0, -1.0), 40, 40);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-0.99, 0.99);
    for (int trial = 0; trial < 100; ++trial) {
        const Eigen::Vector2d a(u(rng), u(rng)), b(u(rng), u(rng));
        const auto visits = trace(g, a, b);
        std::set<std::pair<int, int>> traced;
        double previous_exit = 0.0;
        for (const Visit& v : visits) {
            traced.insert({v.cell.x, v.cell.y});
            EXPECT_NEAR(v.enter, previous_exit, 1e-9);  // contiguous, in order
            EXPECT_LE(v.enter, v.exit + 1e-12);
            previous_exit = v.exit;
        }
        EXPECT_NEAR(previous_exit, (b - a).norm(), 1e-9);
        EXPECT_EQ(visits.front().cell, g.cell_of(a));
        EXPECT_EQ(visits.back().cell, g.cell_of(b));
        std::set<std::pair<int, int>> sampled;
        const int n = 5000;
        for (int i = 0; i <= n; ++i) {
            const CellIndex c = g.cell_of(a + (b - a) * (double(i) / n));
            sampled.insert({c.x, c.y});
        }
        // Every sampled cell is traced; every traced cell with real length inside is sampled.
        for (const auto& c : sampled) EXPECT_TRUE(traced.count(c)) << trial;
        for (const Visit& v : visits) {
            if (v.exit - v.enter > 2.0 * (b - a).norm() / n) {  // longer than a sample step
                EXPECT_TRUE(sampled.count({v.cell.x, v.cell.y})) << trial;
            }
        }
        // The lengths inside cells are the exact clipped lengths: compare with the fraction of
        // midpoint samples that fell into each cell.
        std::map<std::pair<int, int>, int> inside;
        for (int i = 0; i < n; ++i) {
            const CellIndex c = g.cell_of(a + (b - a) * ((i + 0.5) / n));
            ++inside[{c.x, c.y}];
        }
        const double step = (b - a).norm() / n;
        for (const Visit& v : visits) {
            const int count = inside[std::make_pair(v.cell.x, v.cell.y)];
            EXPECT_NEAR(count * step, v.exit - v.enter, 2.0 * step);
        }
    }
}

}  // namespace
}  // namespace monoscan::mapping

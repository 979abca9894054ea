#include "slam/distance_map.hpp"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Core>

namespace monoscan::slam {
namespace {

// Slow obvious reference: distance from a cell centre to the nearest point, saturated.
double brute_distance(const std::vector<Eigen::Vector2d>& points, Eigen::Vector2d c, double max_d) {
    double best = max_d;
    for (const auto& p : points) best = std::min(best, (p - c).norm());
    return best;
}

std::vector<Eigen::Vector2d> random_points(int n, unsigned seed, double lo, double hi) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(lo, hi);
    std::vector<Eigen::Vector2d> p;
    for (int i = 0; i < n; ++i) p.emplace_back(u(rng), u(rng));
    return p;
}

TEST(DistanceMap, CellsHoldTheDistanceToTheNearestPoint) {
    DistanceMap map(0.05, 0.3);
    const auto points = random_points(40, 1, -3.0, 3.0);  // spans negative block coordinates
    for (const auto& p : points) ASSERT_TRUE(map.add_point(p.x(), p.y()));
    for (int iy = -70; iy < 70; iy += 3)
        for (int ix = -70; ix < 70; ix += 3) {
            const Eigen::Vector2d c((ix + 0.5) * 0.05, (iy + 0.5) * 0.05);
            const double expected = brute_distance(points, c, 0.3);
            // Quantisation: the point's position to 1/16 cell (0.0022 m per axis).
            EXPECT_NEAR(map.cell_distance(ix, iy), expected, 0.0032) << ix << "," << iy;
        }
}

TEST(DistanceMap, ReadsInterpolateAndSaturate) {
    DistanceMap map(0.05, 0.3);
    EXPECT_FLOAT_EQ(map.distance(1.0, 1.0), 0.3f);  // empty map: far everywhere
    map.add_point(0.025, 0.025);                    // a cell centre
    EXPECT_NEAR(map.distance(0.025, 0.025), 0.0, 0.005);
    EXPECT_NEAR(map.distance(0.125, 0.025), 0.1, 0.005);    // two cells east, on centres
    EXPECT_NEAR(map.distance(0.100, 0.025), 0.075, 0.005);  // between centres: linear
    EXPECT_FLOAT_EQ(map.distance(2.0, 2.0), 0.3f);
    EXPECT_FALSE(map.add_point(std::nan(""), 0.0));
    EXPECT_FALSE(map.add_point(1e300, 0.0));
    EXPECT_THROW(DistanceMap(0.0, 0.3), std::invalid_argument);
    EXPECT_THROW(DistanceMap(0.05, 0.01), std::invalid_argument);
    EXPECT_THROW(DistanceMap(0.05, 0.5), std::invalid_argument);
}

TEST(DistanceMap, CopyOnWriteMatchesAPlainCopy) {
    const auto common = random_points(200, 2, -4.0, 4.0);
    const auto only_a = random_points(50, 3, 0.0, 2.0);
    const auto only_b = random_points(50, 4, -6.0, -3.0);  // grows b's table
    DistanceMap a(0.05, 0.25);
    for (const auto& p : common) a.add_point(p.x(), p.y());
    const std::size_t blocks = a.block_count();
    DistanceMap b = a;  // shares every block
    EXPECT_EQ(DistanceMap::distinct_blocks({&a, &b}), blocks);
    for (const auto& p : only_a) a.add_point(p.x(), p.y());
    for (const auto& p : only_b) b.add_point(p.x(), p.y());
    // References built from scratch, without sharing.
    DistanceMap ra(0.05, 0.25), rb(0.05, 0.25);
    for (const auto& p : common) ra.add_point(p.x(), p.y()), rb.add_point(p.x(), p.y());
    for (const auto& p : only_a) ra.add_point(p.x(), p.y());
    for (const auto& p : only_b) rb.add_point(p.x(), p.y());
    for (int iy = -140; iy < 100; ++iy)
        for (int ix = -140; ix < 100; ++ix) {
            ASSERT_EQ(a.cell_distance(ix, iy), ra.cell_distance(ix, iy)) << ix << "," << iy;
            ASSERT_EQ(b.cell_distance(ix, iy), rb.cell_distance(ix, iy)) << ix << "," << iy;
        }
    // Only the blocks the two wrote after the copy exist twice.
    const std::size_t distinct = DistanceMap::distinct_blocks({&a, &b});
    EXPECT_LT(distinct, a.block_count() + b.block_count());
    EXPECT_GT(distinct, blocks);
}

}  // namespace
}  // namespace monoscan::slam

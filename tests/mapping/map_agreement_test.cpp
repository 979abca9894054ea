#include "mapping/map_agreement.hpp"

#include <gtest/gtest.h>

namespace monoscan::mapping {
namespace {

TEST(MapAgreement, CountsKnownCellsNearThePath) {
    const GridGeometry g(0.1, Eigen::Vector2d::Zero(), 20, 10);
    OccupancyGrid truth(g, -2.0f), estimate(g, -2.0f);
    for (int y = 0; y < 10; ++y) truth.at({19, y}) = 2.0f;    // wall on the right
    for (int y = 0; y < 5; ++y) estimate.at({19, y}) = 2.0f;  // half of it found
    estimate.at({0, 0}) = 0.0f;                               // unknown: not compared
    const MappingConfig c;
    const std::vector<Eigen::Vector2d> path{{0.05, 0.05}};
    const MapAgreement all = map_agreement(estimate, c, truth, c, path, 10.0);
    EXPECT_EQ(all.compared, 199u);
    EXPECT_EQ(all.agreeing, 194u);
    EXPECT_EQ(all.occupied_compared, 10u);
    EXPECT_EQ(all.occupied_agreeing, 5u);
    const MapAgreement near = map_agreement(estimate, c, truth, c, path, 0.5);
    EXPECT_EQ(near.agreeing, near.compared);  // the wall is 1.9 m away
    EXPECT_GT(near.compared, 10u);
}

}  // namespace
}  // namespace monoscan::mapping

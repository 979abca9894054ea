#include "localization/likelihood_field.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "synthetic_world.hpp"

namespace monoscan::localization {
namespace {

TEST(LikelihoodField, DistancesMatchBruteForceAndSaturate) {
    const mapping::OccupancyGrid room = testing::make_room();
    const LikelihoodField field(room, mapping::MappingConfig{}, 0.8);
    const auto& g = room.geometry();
    std::vector<Eigen::Vector2d> surface;  // occupied cells next to a non-occupied one
    std::size_t occupied = 0;
    auto occ = [&](int x, int y) {
        return !g.contains(mapping::CellIndex{x, y}) || room.at({x, y}) > 1.0f;
    };
    for (int y = 0; y < g.height(); ++y)
        for (int x = 0; x < g.width(); ++x) {
            if (!occ(x, y)) continue;
            ++occupied;
            if (!occ(x - 1, y) || !occ(x + 1, y) || !occ(x, y - 1) || !occ(x, y + 1))
                surface.push_back(g.center_of({x, y}));
        }
    EXPECT_EQ(field.occupied_count(), occupied);
    for (int y = 0; y < g.height(); y += 7)
        for (int x = 0; x < g.width(); x += 7) {
            const Eigen::Vector2d p = g.center_of({x, y});
            double best = INFINITY;
            for (const auto& o : surface) best = std::min(best, (o - p).norm());
            EXPECT_NEAR(field.distance(p.x(), p.y()), std::min(best, 0.8), 1e-5);
        }
    EXPECT_FLOAT_EQ(field.distance(100.0, 0.0), 0.8f);  // outside the map
    EXPECT_TRUE(field.is_free(3.0, 2.0));
    EXPECT_FALSE(field.is_free(4.3, 1.0));    // inside the box
    EXPECT_FALSE(field.is_free(-0.45, 2.0));  // unknown
    EXPECT_THROW(LikelihoodField(room, mapping::MappingConfig{}, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::localization

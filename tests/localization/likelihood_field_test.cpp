#include "localization/likelihood_field.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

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

// Sphere tracing against the slow obvious reference: the minimum over dense samples.
TEST(LikelihoodField, MinDistanceAlongMatchesDenseSampling) {
    const mapping::OccupancyGrid room = testing::make_room();
    const LikelihoodField field(room, mapping::MappingConfig{}, 2.0);
    const double res = room.geometry().resolution();
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> ux(-0.3, 6.3), uy(-0.3, 4.3);
    int crossings = 0;
    for (int trial = 0; trial < 300; ++trial) {
        const double x0 = ux(rng), y0 = uy(rng), x1 = ux(rng), y1 = uy(rng);
        const int samples = 4000;
        float dense = INFINITY;
        for (int k = 0; k <= samples; ++k) {
            const double t = double(k) / samples;
            dense = std::min(dense, field.distance(x0 + t * (x1 - x0), y0 + t * (y1 - y0)));
        }
        const float traced = field.min_distance_along(x0, y0, x1, y1);
        EXPECT_GE(traced, dense - 1e-6f) << trial;
        // Near surfaces (where the sensor model looks) half-cell steps: at most a cell's worth
        // above the true minimum, and a ray that crosses a surface cell is never reported clear
        // of it. Far from them the long steps may pass the closest point.
        if (dense < 0.3f) {
            EXPECT_LE(traced, dense + res + 1e-6) << trial;
        }
        if (dense == 0.0f) {
            EXPECT_LE(traced, res + 1e-6) << trial;
        }
        crossings += dense == 0.0f;
    }
    EXPECT_GT(crossings, 100);
    EXPECT_FLOAT_EQ(field.min_distance_along(3.0, 2.0, 3.0, 2.0), field.distance(3.0, 2.0));
}

// The interleaved traces give the single trace's values bit for bit, whatever the mix of
// lanes (blocked, zero-length, leaving the map) and a count that is not a multiple of the lanes.
TEST(LikelihoodField, MinDistancesAlongMatchesOneByOne) {
    const mapping::OccupancyGrid room = testing::make_room();
    const LikelihoodField field(room, mapping::MappingConfig{}, 2.0);
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> ux(-1.0, 7.0), uy(-1.0, 5.0);
    std::vector<LikelihoodField::Segment> segments;
    for (int k = 0; k < 3 * int(LikelihoodField::kTraceLanes) + 5; ++k)
        segments.push_back({ux(rng), uy(rng), ux(rng), uy(rng)});
    segments[3].x1_m = segments[3].x0_m;  // zero length
    segments[3].y1_m = segments[3].y0_m;
    segments[5] = {-3.0, -3.0, -1.0, 9.0};  // misses the map
    segments[6] = {1.0, 1.0, INFINITY, 2.0};
    segments[7] = {1.0, NAN, 2.0, 2.0};
    std::vector<float> out(segments.size(), -2.0f);
    field.min_distances_along(segments, out);
    int blocked = 0;
    for (std::size_t k = 0; k < segments.size(); ++k) {
        const auto& s = segments[k];
        EXPECT_EQ(out[k], field.min_distance_along(s.x0_m, s.y0_m, s.x1_m, s.y1_m)) << k;
        blocked += out[k] == 0.0f;
    }
    EXPECT_EQ(out[5], 2.0f);
    EXPECT_EQ(out[6], 2.0f);
    EXPECT_EQ(out[7], 2.0f);
    EXPECT_GT(blocked, 3);
    EXPECT_LT(blocked, int(segments.size()) - 3);
    std::vector<float> short_out(2);
    EXPECT_THROW(field.min_distances_along(segments, short_out), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::localization

#include "mapping/distance_transform.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace monoscan::mapping {
namespace {

TEST(DistanceTransform, MatchesBruteForceOnRandomGrids) {
    std::mt19937 rng(3);
    for (int trial = 0; trial < 20; ++trial) {
        const int w = 5 + trial * 3, h = 4 + trial * 2;
        std::vector<std::uint8_t> sites(static_cast<std::size_t>(w) * h, 0);
        std::bernoulli_distribution b(trial % 2 ? 0.02 : 0.2);
        for (auto& s : sites) s = b(rng);
        const auto dist = distance_transform(sites, w, h);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                double best = INFINITY;
                for (int sy = 0; sy < h; ++sy)
                    for (int sx = 0; sx < w; ++sx)
                        if (sites[sy * w + sx]) best = std::min(best, std::hypot(x - sx, y - sy));
                if (std::isinf(best)) {
                    EXPECT_TRUE(std::isinf(dist[y * w + x]));
                } else {
                    EXPECT_NEAR(dist[y * w + x], best, 1e-4) << trial << " " << x << "," << y;
                }
            }
    }
}

TEST(DistanceTransform, NoSitesIsInfinityAndBadSizesThrow) {
    const auto d = distance_transform(std::vector<std::uint8_t>(12, 0), 4, 3);
    for (float v : d) EXPECT_TRUE(std::isinf(v));
    EXPECT_TRUE(distance_transform({}, 0, 0).empty());
    EXPECT_THROW(distance_transform(std::vector<std::uint8_t>(5, 0), 2, 2), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::mapping

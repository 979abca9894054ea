#include "mapping/reflection_map.hpp"

#include "mapping/log_odds_update.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "mapping_test_util.hpp"

namespace monoscan::mapping {
namespace {

using testing::one_beam;
using testing::unit_config;

ReflectionCounts at(const ReflectionMap& m, double x, double y) {
    return m.value_or_fill(m.geometry().cell_of({x, y}));
}

// Sharp beams are the plain counting model: a hit where the beam ends, misses before.
TEST(ReflectionMap, SharpBeamIsPlainCounting) {
    const MappingConfig c = unit_config();
    ReflectionMap map = make_reflection_map(c);
    insert_reflection_scan(one_beam(3.0f, 20.0f), Pose2(0.5, 0.5, 0.0), c, map);
    insert_reflection_scan(one_beam(1.0f, 20.0f), Pose2(0.5, 0.5, 0.0), c, map);
    const struct {
        double x;
        float hits, misses;
    } table[] = {{0.5, 0, 2}, {1.5, 1, 1}, {2.5, 0, 1}, {3.5, 1, 0}, {4.5, 0, 0}};
    for (const auto& row : table) {
        EXPECT_NEAR(at(map, row.x, 0.5).hits, row.hits, 1e-6) << row.x;
        EXPECT_NEAR(at(map, row.x, 0.5).misses, row.misses, 1e-6) << row.x;
    }
    EXPECT_NEAR(*reflection_probability(at(map, 1.5, 0.5)), 0.5, 1e-6);
    EXPECT_FALSE(reflection_probability(at(map, 4.5, 0.5)).has_value());
}

// Eqs. 5-6: the hit mass spreads over the cells by the Gaussian; in total one hit per beam,
// and the misses of a cell are the mass beyond it.
TEST(ReflectionMap, GaussianBeamIntegratesItsPredictiveDistribution) {
    const MappingConfig c = unit_config(0.1);
    ReflectionMap map = make_reflection_map(c);
    const double r = 2.0, sigma = 0.3;
    insert_reflection_scan(one_beam(float(r), 20.0f, float(sigma)), Pose2(0.05, 0.05, 0.0), c, map);
    double total_hits = 0.0;
    for (const auto& counts : map.cells()) total_hits += counts.hits;
    EXPECT_NEAR(total_hits, 1.0, 0.01);  // all but the mass beyond 3 sigma
    // The cell x in [2.0, 2.1) spans distances [1.95, 2.05) from the sensor.
    const ReflectionCounts cell = at(map, 2.05, 0.05);
    EXPECT_NEAR(cell.hits, normal_cdf(0.05 / sigma) - normal_cdf(-0.05 / sigma), 1e-5);
    EXPECT_NEAR(cell.misses, 1.0 - normal_cdf(0.05 / sigma), 1e-5);
    EXPECT_NEAR(at(map, 0.55, 0.05).misses, 1.0, 1e-4);
}

TEST(ReflectionMap, InfiniteBeamsMissUpToRangeMax) {
    const MappingConfig c = unit_config();
    ReflectionMap map = make_reflection_map(c);
    insert_reflection_scan(one_beam(std::numeric_limits<float>::infinity(), 3.0f),
                           Pose2(0.5, 0.5, 0.0), c, map);
    EXPECT_FLOAT_EQ(at(map, 3.5, 0.5).misses, 1.0f);
    EXPECT_FLOAT_EQ(at(map, 4.5, 0.5).misses, 0.0f);
    for (const auto& counts : map.cells()) EXPECT_EQ(counts.hits, 0.0f);
}

TEST(ReflectionMap, BadInput) {
    const MappingConfig c = unit_config();
    ReflectionMap map = make_reflection_map(unit_config(0.5));
    EXPECT_THROW(insert_reflection_scan(one_beam(1.0f, 20.0f), Pose2(), c, map),
                 std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::mapping

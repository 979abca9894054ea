#include "mapping/log_odds_update.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mapping_test_util.hpp"

namespace monoscan::mapping {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
using testing::one_beam;
using testing::unit_config;

float at(const OccupancyGrid& g, double x, double y) {
    return g.value_or_fill(g.geometry().cell_of({x, y}));
}

TEST(LogOdds, ProbabilityConversionsAndStates) {
    EXPECT_NEAR(probability_from_log_odds(log_odds_from_probability(0.7)), 0.7, 1e-6);
    const MappingConfig c;
    EXPECT_EQ(cell_state(0.0f, c), CellState::kUnknown);
    EXPECT_EQ(cell_state(log_odds_from_probability(0.9), c), CellState::kOccupied);
    EXPECT_EQ(cell_state(log_odds_from_probability(0.1), c), CellState::kFree);
    EXPECT_EQ(cell_state(log_odds_from_probability(0.5001), c), CellState::kUnknown);
}

// Expected-state table for one sharp beam from (0.5, 0.5) along +x with range 3.
TEST(LogOddsInserter, SharpBeamTable) {
    LogOddsInserter inserter(unit_config());
    OccupancyGrid grid = make_occupancy_grid(unit_config());
    inserter.insert(one_beam(3.0f, 10.0f), Pose2(0.5, 0.5, 0.0), grid);
    const float miss = log_odds_from_probability(0.4), hit = log_odds_from_probability(0.7);
    const struct {
        double x, y;
        float expected;
    } table[] = {{0.5, 0.5, miss}, {1.5, 0.5, miss}, {2.5, 0.5, miss}, {3.5, 0.5, hit},
                 {4.5, 0.5, 0.0f}, {1.5, 1.5, 0.0f}, {-0.5, 0.5, 0.0f}};
    for (const auto& row : table) EXPECT_NEAR(at(grid, row.x, row.y), row.expected, 1e-6) << row.x;
}

TEST(LogOddsInserter, InfiniteBeamClearsToRangeMaxAndNaNIsSkipped) {
    LogOddsInserter inserter(unit_config());
    OccupancyGrid grid = make_occupancy_grid(unit_config());
    inserter.insert(one_beam(kInf, 2.0f), Pose2(0.5, 0.5, 0.0), grid);
    const float miss = log_odds_from_probability(0.4);
    EXPECT_NEAR(at(grid, 0.5, 0.5), miss, 1e-6);
    EXPECT_NEAR(at(grid, 1.5, 0.5), miss, 1e-6);
    EXPECT_NEAR(at(grid, 2.5, 0.5), miss, 1e-6);  // the cell holding range_max
    EXPECT_EQ(at(grid, 3.5, 0.5), 0.0f);

    OccupancyGrid other = make_occupancy_grid(unit_config());
    inserter.insert(one_beam(kNaN, 10.0f), Pose2(0.5, 0.5, 0.0), other);
    inserter.insert(one_beam(50.0f, 10.0f), Pose2(0.5, 0.5, 0.0),
                    other);  // beyond range_max: invalid
    for (float v : other.cells()) EXPECT_EQ(v, 0.0f);
}

TEST(LogOddsInserter, UncertainEndMarksLess) {
    MappingConfig c = unit_config();
    c.resolution_m = 0.1;
    LogOddsInserter inserter(c);
    OccupancyGrid sharp = make_occupancy_grid(c), fuzzy = make_occupancy_grid(c);
    inserter.insert(one_beam(2.0f, 10.0f, 0.01f), Pose2(0.05, 0.05, 0.0), sharp);
    inserter.insert(one_beam(2.0f, 10.0f, 0.5f), Pose2(0.05, 0.05, 0.0), fuzzy);
    const double end_x = 2.05;
    const float hit = log_odds_from_probability(0.7);
    EXPECT_NEAR(at(sharp, end_x, 0.05), hit, 1e-3);
    // w_hit = erf(0.05 / (sqrt(2) * 0.5)) = 0.0797
    EXPECT_NEAR(at(fuzzy, end_x, 0.05), hit * std::erf(0.05 / (std::sqrt(2.0) * 0.5)), 1e-5);
    // Just in front of the end, the fuzzy beam clears about half as much; far in front, fully.
    const float miss = log_odds_from_probability(0.4);
    EXPECT_NEAR(at(sharp, 1.95, 0.05), miss, 1e-4);
    EXPECT_GT(at(fuzzy, 1.95, 0.05), 0.6f * miss);
    EXPECT_LT(at(fuzzy, 1.95, 0.05), 0.4f * miss);
    EXPECT_NEAR(at(fuzzy, 0.25, 0.05), miss, 1e-4);
}

TEST(LogOddsInserter, HitsWinOverGrazingMissesAndValuesClamp) {
    LogOddsInserter inserter(unit_config());
    OccupancyGrid grid = make_occupancy_grid(unit_config());
    // Beam 0 ends in cell (3,0); beam 1 passes through (3,0) further on.
    RangeScan s = one_beam(3.0f, 10.0f);
    s.angle_increment = 0.01;
    s.ranges = {3.0f, 6.0f};
    for (int i = 0; i < 20; ++i) inserter.insert(s, Pose2(0.5, 0.5, 0.0), grid);
    EXPECT_FLOAT_EQ(at(grid, 3.5, 0.5), 4.0f);   // clamped at log_odds_max
    EXPECT_FLOAT_EQ(at(grid, 1.5, 0.5), -4.0f);  // clamped at log_odds_min
}

TEST(LogOddsInserter, GridGrowsToHoldFarScans) {
    LogOddsInserter inserter(unit_config());
    OccupancyGrid grid = make_occupancy_grid(unit_config());
    inserter.insert(one_beam(2.0f, 10.0f), Pose2(0.5, 0.5, 0.0), grid);
    inserter.insert(one_beam(2.0f, 10.0f), Pose2(-20.5, 30.5, 3.14159265), grid);
    EXPECT_NEAR(at(grid, 2.5, 0.5), log_odds_from_probability(0.7), 1e-6);
    EXPECT_NEAR(at(grid, -22.5, 30.5), log_odds_from_probability(0.7), 1e-6);
    EXPECT_TRUE(grid.geometry().contains(Eigen::Vector2d(-22.5, 30.5)));
}

TEST(LogOddsInserter, BadInput) {
    LogOddsInserter inserter(unit_config());
    OccupancyGrid grid = make_occupancy_grid(unit_config());
    RangeScan s = one_beam(1.0f, 10.0f);
    s.sigmas = {0.1f, 0.2f};
    EXPECT_THROW(inserter.insert(s, Pose2(), grid), std::invalid_argument);
    OccupancyGrid wrong = make_occupancy_grid(MappingConfig{});
    EXPECT_THROW(inserter.insert(one_beam(1.0f, 10.0f), Pose2(), wrong), std::invalid_argument);
    RangeScan empty = one_beam(1.0f, 10.0f);
    empty.ranges.clear();
    EXPECT_NO_THROW(inserter.insert(empty, Pose2(), grid));
    MappingConfig bad;
    bad.p_hit = 2.0;
    EXPECT_THROW(LogOddsInserter{bad}, std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::mapping

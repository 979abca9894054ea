#include "mapping/log_odds_update.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "mapping/ray_casting.hpp"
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

// The slow obvious reference of the update rule (log_odds_update.hpp), written from the model
// rather than for speed: exact w_hit / w_free (erfc, no table), each cell changed at most once
// per scan, hit cells first, then every beam in order through traverse_segment.
void reference_insert(const MappingConfig& c, const RangeScan& scan, const Pose2& pose,
                      OccupancyGrid& grid) {
    const Eigen::Vector2d origin(pose.x, pose.y);
    Eigen::Vector2d lo = origin, hi = origin;
    for (std::size_t i = 0; i < scan.size(); ++i) {
        if (!scan.is_hit(i) && !scan.is_free(i)) continue;
        const Eigen::Vector2d e =
            beam_end(scan, i, pose, scan.is_hit(i) ? scan.ranges[i] : scan.range_max);
        lo = lo.cwiseMin(e);
        hi = hi.cwiseMax(e);
    }
    grid.grow_to_include(lo, hi, c.growth_margin_cells);
    std::vector<char> changed(grid.cells().size(), 0);
    auto add = [&](CellIndex cell, double delta) {
        const std::size_t k = grid.geometry().offset(cell);
        changed[k] = 1;
        float& v = grid.cells()[k];
        v = std::clamp(v + static_cast<float>(delta), static_cast<float>(c.log_odds_min),
                       static_cast<float>(c.log_odds_max));
        if (v == 0.0f) v = delta > 0 ? 1e-6f : -1e-6f;
    };
    const GridGeometry& g = grid.geometry();
    const double hit = log_odds_from_probability(c.p_hit),
                 miss = log_odds_from_probability(c.p_miss);
    for (std::size_t i = 0; i < scan.size(); ++i) {
        if (!scan.is_hit(i)) continue;
        const CellIndex cell = g.cell_of(beam_end(scan, i, pose, scan.ranges[i]));
        if (changed[g.offset(cell)]) continue;
        const double sigma = beam_sigma(scan, i, c.default_sigma_m);
        add(cell,
            (sigma > 0 ? std::erf(0.5 * c.resolution_m / (std::numbers::sqrt2 * sigma)) : 1.0) *
                hit);
    }
    for (std::size_t i = 0; i < scan.size(); ++i) {
        const bool is_hit = scan.is_hit(i);
        if (!is_hit && !scan.is_free(i)) continue;
        const double r = is_hit ? scan.ranges[i] : scan.range_max;
        const double sigma = is_hit ? beam_sigma(scan, i, c.default_sigma_m) : 0.0;
        traverse_segment(g, origin, beam_end(scan, i, pose, r),
                         [&](CellIndex cell, double, double exit_m) {
                             if (changed[g.offset(cell)]) return;
                             const bool cut = sigma > 0 && exit_m > r - c.sigma_cutoff * sigma;
                             add(cell, (cut ? 1.0 - normal_cdf((exit_m - r) / sigma) : 1.0) * miss);
                         });
    }
}

// Camera-like scans (640 beams over 60 degrees, sigmas growing with range, a few +inf and NaN
// beams) from poses along a path, inserted by the inserter and by the reference: the same
// cells change, by the same amounts up to the w_free table's interpolation.
TEST(LogOddsInserter, MatchesReferenceOnScanSequence) {
    MappingConfig c;
    c.growth_margin_cells = 8;
    LogOddsInserter inserter(c);
    OccupancyGrid fast = make_occupancy_grid(c), slow = make_occupancy_grid(c);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int n = 0; n < 12; ++n) {
        const Pose2 pose(0.37 * n + 0.01, 0.21 * n - 0.5, 0.4 * n);
        RangeScan s;
        s.angle_min = -std::numbers::pi / 6;
        s.angle_increment = std::numbers::pi / 3 / 639;
        s.range_min = 0.1;
        s.range_max = 4.0;
        for (int i = 0; i < 640; ++i) {
            const double kind = u(rng);
            const float r = static_cast<float>(0.3 + 3.9 * u(rng));  // some beyond range_max
            s.ranges.push_back(kind < 0.1 ? kInf : kind < 0.13 ? kNaN : r);
            s.sigmas.push_back(i % 50 == 7 ? kNaN : 0.02f + 0.01f * r * r);
        }
        inserter.insert(s, pose, fast);
        reference_insert(c, s, pose, slow);
        ASSERT_EQ(fast.geometry(), slow.geometry()) << n;
        int changed = 0;
        for (std::size_t k = 0; k < fast.cells().size(); ++k) {
            ASSERT_EQ(fast.cells()[k] == 0.0f, slow.cells()[k] == 0.0f) << n << " " << k;
            ASSERT_NEAR(fast.cells()[k], slow.cells()[k], 2e-3) << n << " " << k;
            changed += fast.cells()[k] != 0.0f;
        }
        EXPECT_GT(changed, 1000);
    }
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

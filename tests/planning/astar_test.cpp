#include "planning/astar.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <queue>
#include <random>

namespace monoscan::planning {
namespace {

// The slow obvious reference: Dijkstra with the same moves and step costs.
double dijkstra(const Costmap& m, double inflation_cost, mapping::CellIndex s,
                mapping::CellIndex t) {
    const int w = m.geometry.width(), h = m.geometry.height();
    const double res = m.geometry.resolution();
    std::vector<double> dist(m.geometry.cell_count(), INFINITY);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> q;
    dist[s.y * w + s.x] = 0.0;
    q.push({0.0, s.y * w + s.x});
    auto blocked = [&](int x, int y) { return !m.traversable({x, y}); };
    while (!q.empty()) {
        auto [d, k] = q.top();
        q.pop();
        if (d > dist[k]) continue;
        const int x = k % w, y = k / w;
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                if (!dx && !dy) continue;
                const int nx = x + dx, ny = y + dy;
                if (nx < 0 || ny < 0 || nx >= w || ny >= h || blocked(nx, ny)) continue;
                if (dx && dy && (blocked(nx, y) || blocked(x, ny))) continue;
                const double len = (dx && dy) ? std::sqrt(2.0) * res : res;
                const double step =
                    len * (1.0 + inflation_cost * 0.5 *
                                     (double(m.penalty[k]) + double(m.penalty[ny * w + nx])));
                if (d + step < dist[ny * w + nx]) {
                    dist[ny * w + nx] = d + step;
                    q.push({d + step, ny * w + nx});
                }
            }
    }
    return dist[t.y * w + t.x];
}

mapping::OccupancyGrid random_world(std::mt19937& rng, int w, int h, double obstacle_p) {
    mapping::OccupancyGrid g(mapping::GridGeometry(0.1, Eigen::Vector2d::Zero(), w, h), -2.0f);
    std::bernoulli_distribution b(obstacle_p);
    for (float& v : g.cells())
        if (b(rng)) v = 2.0f;
    return g;
}

// Plans s -> t and checks it against Dijkstra: no path exactly when Dijkstra finds none;
// otherwise optimal up to the integer step costs' rounding (half a unit of 1/4096 cell per cell
// share), never cheaper than the optimum, from s to t in 8-connected steps through traversable
// cells. Returns whether a path was found.
bool expect_plan_matches_dijkstra(GridPlanner& planner, const Costmap& m, double inflation_cost,
                                  mapping::CellIndex s, mapping::CellIndex t) {
    const PlanResult r = planner.plan(s, t);
    const double ref = dijkstra(m, inflation_cost, s, t);
    if (std::isinf(ref)) {
        EXPECT_EQ(r.status, PlanStatus::kNoPath);
        return false;
    }
    EXPECT_TRUE(r.found());
    if (!r.found()) return false;
    EXPECT_GE(r.cost, ref - 1e-9 * (1.0 + ref));
    EXPECT_LE(r.cost, ref * (1.0 + 3e-4));
    EXPECT_EQ(r.cells.front(), s);
    EXPECT_EQ(r.cells.back(), t);
    for (std::size_t i = 1; i < r.cells.size(); ++i) {
        EXPECT_LE(std::abs(r.cells[i].x - r.cells[i - 1].x), 1);
        EXPECT_LE(std::abs(r.cells[i].y - r.cells[i - 1].y), 1);
        EXPECT_TRUE(m.traversable(r.cells[i]));
    }
    return true;
}

TEST(GridPlanner, CostEqualsDijkstraOnRandomGrids) {
    std::mt19937 rng(17);
    PlanningConfig c;
    c.robot_radius_m = 0.0;
    c.safety_margin_m = 0.25;
    int found = 0, unreachable = 0;
    for (int trial = 0; trial < 40; ++trial) {
        const auto world = random_world(rng, 30, 25, trial % 2 ? 0.1 : 0.3);
        const Costmap m = make_costmap(world, mapping::MappingConfig{}, c);
        GridPlanner planner(m, c.inflation_cost);
        for (int q = 0; q < 5; ++q) {
            std::uniform_int_distribution<int> ux(0, 29), uy(0, 24);
            const mapping::CellIndex s{ux(rng), uy(rng)}, t{ux(rng), uy(rng)};
            if (!m.traversable(s) || !m.traversable(t)) continue;
            if (expect_plan_matches_dijkstra(planner, m, c.inflation_cost, s, t))
                ++found;
            else
                ++unreachable;
        }
    }
    EXPECT_GT(found, 50);
    EXPECT_GT(unreachable, 0);
}

// Walls of random segments with a wide safety band and strong inflation (so f spreads over many
// radix-heap buckets and the heap holds many stale entries), many plans on one planner (the
// heap and the stamps are reused): the cost still equals Dijkstra's.
TEST(GridPlanner, CostEqualsDijkstraWithStrongInflationAndReuse) {
    std::mt19937 rng(23);
    mapping::OccupancyGrid g(mapping::GridGeometry(0.05, Eigen::Vector2d::Zero(), 70, 60), -2.0f);
    std::uniform_int_distribution<int> ux(0, 69), uy(0, 59), ulen(3, 25);
    for (int k = 0; k < 25; ++k) {
        const int x = ux(rng), y = uy(rng), len = ulen(rng);
        for (int i = 0; i < len; ++i) {
            const int cx = k % 2 ? x + i : x, cy = k % 2 ? y : y + i;
            if (cx < 70 && cy < 60) g.at({cx, cy}) = 2.0f;
        }
    }
    for (const double inflation : {5.0, 60.0}) {
        PlanningConfig c;
        c.robot_radius_m = 0.05;
        c.safety_margin_m = 0.4;
        c.inflation_cost = inflation;
        const Costmap m = make_costmap(g, mapping::MappingConfig{}, c);
        GridPlanner planner(m, c.inflation_cost);
        int found = 0;
        for (int q = 0; q < 30; ++q) {
            const mapping::CellIndex s{ux(rng), uy(rng)}, t{ux(rng), uy(rng)};
            if (!m.traversable(s) || !m.traversable(t)) continue;
            found += expect_plan_matches_dijkstra(planner, m, c.inflation_cost, s, t);
        }
        EXPECT_GT(found, 10) << inflation;
    }
}

TEST(GridPlanner, ReportsBlockedOutsideAndDisconnected) {
    mapping::OccupancyGrid g(mapping::GridGeometry(0.1, Eigen::Vector2d::Zero(), 20, 10), -2.0f);
    for (int y = 0; y < 10; ++y) g.at({10, y}) = 2.0f;  // a wall splits the map
    PlanningConfig c;
    c.robot_radius_m = 0.15;
    const Costmap m = make_costmap(g, mapping::MappingConfig{}, c);
    GridPlanner planner(m, c.inflation_cost);
    EXPECT_EQ(planner.plan({2, 2}, {15, 2}).status, PlanStatus::kNoPath);
    EXPECT_EQ(planner.plan({10, 2}, {2, 2}).status, PlanStatus::kStartBlocked);
    EXPECT_EQ(planner.plan({2, 2}, {11, 2}).status, PlanStatus::kGoalBlocked);
    EXPECT_EQ(planner.plan({-1, 2}, {2, 2}).status, PlanStatus::kStartOutside);
    EXPECT_EQ(planner.plan({2, 2}, {2, 40}).status, PlanStatus::kGoalOutside);
    const PlanResult ok =
        planner.plan_world(Eigen::Vector2d(0.25, 0.25), Eigen::Vector2d(0.75, 0.85));
    ASSERT_TRUE(ok.found());
    // Cells (2,2) -> (7,8): the octile distance is 5 diagonal + 1 straight step.
    EXPECT_GE(ok.length_m, 0.1 * (1 + 5 * std::sqrt(2.0)) - 1e-9);
    EXPECT_GE(ok.cost, ok.length_m);
    // The planner is reusable.
    EXPECT_TRUE(planner.plan({1, 1}, {8, 8}).found());
    EXPECT_TRUE(std::string(to_string(PlanStatus::kStartBlocked)).find("start") == 0);
}

}  // namespace
}  // namespace monoscan::planning

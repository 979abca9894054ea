#include "planning/astar.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace monoscan::planning {

const char* to_string(PlanStatus s) {
    switch (s) {
        case PlanStatus::kFound:
            return "found";
        case PlanStatus::kNoPath:
            return "no path";
        case PlanStatus::kStartOutside:
            return "start outside the map";
        case PlanStatus::kGoalOutside:
            return "goal outside the map";
        case PlanStatus::kStartBlocked:
            return "start in an obstacle (or too close, or unknown)";
        case PlanStatus::kGoalBlocked:
            return "goal in an obstacle (or too close, or unknown)";
    }
    return "?";
}

GridPlanner::GridPlanner(const Costmap& costmap, double inflation_cost)
    : costmap_(costmap), inflation_cost_(inflation_cost) {
    const std::size_t n = costmap.geometry.cell_count();
    g_.resize(n);
    parent_.resize(n);
    seen_.assign(n, 0);
    closed_.assign(n, 0);
    heap_.reserve(n);
}

PlanResult GridPlanner::plan_world(const Eigen::Vector2d& start_m, const Eigen::Vector2d& goal_m) {
    return plan(costmap_.geometry.cell_of(start_m), costmap_.geometry.cell_of(goal_m));
}

PlanResult GridPlanner::plan(mapping::CellIndex start, mapping::CellIndex goal) {
    const mapping::GridGeometry& geo = costmap_.geometry;
    PlanResult result;
    if (!geo.contains(start))
        result.status = PlanStatus::kStartOutside;
    else if (!geo.contains(goal))
        result.status = PlanStatus::kGoalOutside;
    else if (!costmap_.traversable(start))
        result.status = PlanStatus::kStartBlocked;
    else if (!costmap_.traversable(goal))
        result.status = PlanStatus::kGoalBlocked;
    else
        result.status = PlanStatus::kNoPath;
    if (result.status != PlanStatus::kNoPath) return result;

    if (++generation_ == 0) {  // wrapped: reset the stamps once every 4 billion plans
        std::fill(seen_.begin(), seen_.end(), 0u);
        std::fill(closed_.begin(), closed_.end(), 0u);
        generation_ = 1;
    }
    const std::uint32_t gen = generation_;
    const int w = geo.width(), h = geo.height();
    const double res = geo.resolution();
    const float* penalty = costmap_.penalty.data();
    const double diag = std::numbers::sqrt2;
    auto heuristic = [&](int x, int y) {  // octile distance, metres
        const double dx = std::abs(x - goal.x), dy = std::abs(y - goal.y);
        return res * ((dx + dy) + (diag - 2.0) * std::min(dx, dy));
    };
    auto heap_less = [](const HeapEntry& a, const HeapEntry& b) {
        return a.f > b.f || (a.f == b.f && a.g < b.g);
    };
    const std::int32_t start_k = static_cast<std::int32_t>(geo.offset(start));
    const std::int32_t goal_k = static_cast<std::int32_t>(geo.offset(goal));
    heap_.clear();
    g_[start_k] = 0.0;
    parent_[start_k] = -1;
    seen_[start_k] = gen;
    heap_.push_back({heuristic(start.x, start.y), 0.0, start_k});

    static constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
    static constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
    bool found = false;
    while (!heap_.empty()) {
        std::pop_heap(heap_.begin(), heap_.end(), heap_less);
        const std::int32_t k = heap_.back().cell;
        heap_.pop_back();
        if (closed_[k] == gen) continue;  // a stale duplicate entry
        closed_[k] = gen;
        ++result.expanded;
        if (k == goal_k) {
            found = true;
            break;
        }
        const int x = k % w, y = k / w;
        const double g = g_[k];
        for (int dir = 0; dir < 8; ++dir) {
            const int nx = x + kDx[dir], ny = y + kDy[dir];
            if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
            const std::int32_t nk = ny * w + nx;
            if (penalty[nk] == Costmap::kBlocked || closed_[nk] == gen) continue;
            if (dir >= 4 && (penalty[y * w + nx] == Costmap::kBlocked ||
                             penalty[ny * w + x] == Costmap::kBlocked))
                continue;  // no corner cutting
            const double length = dir >= 4 ? diag * res : res;
            const double step = length * (1.0 + inflation_cost_ * 0.5 * (penalty[k] + penalty[nk]));
            const double ng = g + step;
            if (seen_[nk] == gen && g_[nk] <= ng) continue;
            seen_[nk] = gen;
            g_[nk] = ng;
            parent_[nk] = k;
            heap_.push_back({ng + heuristic(nx, ny), ng, nk});
            std::push_heap(heap_.begin(), heap_.end(), heap_less);
        }
    }
    if (!found) return result;
    result.status = PlanStatus::kFound;
    result.cost = g_[goal_k];
    for (std::int32_t k = goal_k; k != -1; k = parent_[k]) result.cells.push_back({k % w, k / w});
    std::reverse(result.cells.begin(), result.cells.end());
    for (std::size_t i = 1; i < result.cells.size(); ++i) {
        const bool diagonal = result.cells[i].x != result.cells[i - 1].x &&
                              result.cells[i].y != result.cells[i - 1].y;
        result.length_m += diagonal ? diag * res : res;
    }
    return result;
}

}  // namespace monoscan::planning

#include "planning/astar.hpp"

#include <algorithm>
#include <bit>
#include <cassert>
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

namespace {
constexpr std::int64_t kStraight = GridPlanner::kUnitsPerCell;
const std::int64_t kDiagonal = std::llround(std::numbers::sqrt2 * double(kStraight));
}  // namespace

GridPlanner::GridPlanner(const Costmap& costmap, double inflation_cost)
    : costmap_(costmap), inflation_cost_(inflation_cost) {
    const int w = costmap.geometry.width(), h = costmap.geometry.height();
    padded_width_ = w + 2;
    const std::size_t n = static_cast<std::size_t>(w + 2) * static_cast<std::size_t>(h + 2);
    shares_.assign(n, {-1, -1});
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float p = costmap.penalty[static_cast<std::size_t>(y) * w + x];
            if (p == Costmap::kBlocked) continue;
            // Half of the penalty term of a step's cost, in units, rounded once per cell.
            const double share = 0.5 * inflation_cost * double(p);
            shares_[static_cast<std::size_t>(y + 1) * padded_width_ + (x + 1)] = {
                static_cast<std::int32_t>(std::lround(share * double(kStraight))),
                static_cast<std::int32_t>(std::lround(share * double(kDiagonal)))};
        }
    nodes_.assign(n, {0, -1, 0});
}

void GridPlanner::RadixHeap::clear() {
    for (auto& bucket : buckets_) bucket.clear();
    last_ = 0;
    size_ = 0;
}

void GridPlanner::RadixHeap::push(HeapEntry e) {
    assert(e.key >= last_);  // a monotone queue: see the class comment
    buckets_[std::bit_width(e.key ^ last_)].push_back(e);
    ++size_;
}

GridPlanner::HeapEntry GridPlanner::RadixHeap::pop() {
    if (buckets_[0].empty()) {
        std::size_t b = 1;
        while (buckets_[b].empty()) ++b;
        std::vector<HeapEntry>& from = buckets_[b];
        std::uint64_t min = from.front().key;
        for (const HeapEntry& e : from) min = std::min(min, e.key);
        last_ = min;
        // Every entry shares the bits above b - 1 with the new minimum, so each lands in a
        // lower bucket; the order within each bucket (pushed order) is kept.
        for (const HeapEntry& e : from) buckets_[std::bit_width(e.key ^ last_)].push_back(e);
        from.clear();
    }
    const HeapEntry top = buckets_[0].back();
    buckets_[0].pop_back();
    --size_;
    return top;
}

PlanResult GridPlanner::plan_world(const Eigen::Vector2d& start_m, const Eigen::Vector2d& goal_m) {
    return plan(costmap_.geometry.cell_of(start_m), costmap_.geometry.cell_of(goal_m));
}

double GridPlanner::path_cost(const std::vector<mapping::CellIndex>& cells) const {
    const mapping::GridGeometry& geo = costmap_.geometry;
    double cost = 0.0;
    for (std::size_t i = 1; i < cells.size(); ++i) {
        const bool diagonal = cells[i].x != cells[i - 1].x && cells[i].y != cells[i - 1].y;
        const double length = (diagonal ? std::numbers::sqrt2 : 1.0) * geo.resolution();
        const double pa = costmap_.penalty[geo.offset(cells[i - 1])];
        const double pb = costmap_.penalty[geo.offset(cells[i])];
        cost += length * (1.0 + inflation_cost_ * 0.5 * (pa + pb));
    }
    return cost;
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

    if (++generation_ >= (1u << 31)) {  // wrapped: reset the stamps once every 2 billion plans
        for (Node& node : nodes_) node.stamp = 0;
        generation_ = 1;
    }
    const std::uint32_t open = 2 * generation_, closed = open + 1;
    const int pw = padded_width_;
    const Share* shares = shares_.data();
    Node* nodes = nodes_.data();
    const int gx = goal.x + 1, gy = goal.y + 1;
    auto heuristic = [&](int x, int y) {  // octile distance in units: exact integers
        const std::int64_t dx = std::abs(x - gx), dy = std::abs(y - gy);
        return kStraight * std::max(dx, dy) + (kDiagonal - kStraight) * std::min(dx, dy);
    };
    auto key = [](std::int64_t f) { return static_cast<std::uint64_t>(f); };
    const std::int32_t start_k = (start.y + 1) * pw + (start.x + 1);
    const std::int32_t goal_k = gy * pw + gx;
    heap_.clear();
    nodes[start_k] = {0, -1, open};
    heap_.push({key(heuristic(start.x + 1, start.y + 1)), start_k});
    // Straight moves first (0..3), then diagonals (4..7) with their two side cells.
    const std::int32_t offset[8] = {1, -1, pw, -pw, pw + 1, -pw + 1, pw - 1, -pw - 1};
    const int dx_of[8] = {1, -1, 0, 0, 1, 1, -1, -1};
    const int dy_of[8] = {0, 0, 1, -1, 1, -1, 1, -1};
    bool found = false;
    while (!heap_.empty()) {
        const std::int32_t k = heap_.pop().cell;
        Node& node = nodes[k];
        if (node.stamp == closed) continue;  // a stale duplicate entry
        node.stamp = closed;
        ++result.expanded;
        if (k == goal_k) {
            found = true;
            break;
        }
        const int x = k % pw, y = k / pw;
        const std::int64_t gk = node.g;
        const Share own = shares[k];
        for (int dir = 0; dir < 8; ++dir) {
            const std::int32_t nk = k + offset[dir];
            const bool diag = dir >= 4;
            const Share s = shares[nk];
            if (s.straight < 0) continue;  // blocked, or the border
            Node& next = nodes[nk];
            if (next.stamp == closed) continue;
            if (diag &&
                (shares[k + dx_of[dir]].straight < 0 || shares[k + dy_of[dir] * pw].straight < 0))
                continue;  // no corner cutting
            const std::int64_t ng = gk + (diag ? kDiagonal + own.diagonal + s.diagonal
                                               : kStraight + own.straight + s.straight);
            if (next.stamp == open && next.g <= ng) continue;
            next = {ng, k, open};
            heap_.push({key(ng + heuristic(x + dx_of[dir], y + dy_of[dir])), nk});
        }
    }
    if (!found) return result;
    result.status = PlanStatus::kFound;
    for (std::int32_t k = goal_k; k != -1; k = nodes[k].parent)
        result.cells.push_back({k % pw - 1, k / pw - 1});
    std::reverse(result.cells.begin(), result.cells.end());
    const double res = geo.resolution();
    for (std::size_t i = 1; i < result.cells.size(); ++i) {
        const bool diagonal_step = result.cells[i].x != result.cells[i - 1].x &&
                                   result.cells[i].y != result.cells[i - 1].y;
        result.length_m += diagonal_step ? std::numbers::sqrt2 * res : res;
    }
    result.cost = path_cost(result.cells);
    return result;
}

}  // namespace monoscan::planning

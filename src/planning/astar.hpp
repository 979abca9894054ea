#pragma once
// A* on a costmap: 8-connected moves (diagonals only when both side cells are traversable, so
// paths never cut a blocked corner), octile-distance heuristic (admissible and consistent
// because every step costs at least its length), radix heap on the integer f. Moving between
// neighbouring cells a and b costs length_m * (1 + inflation_cost * (penalty_a + penalty_b) / 2).
// The search runs on integer step costs (kUnitsPerCell per straight cell step, each cell's share
// rounded once), so the path it returns is optimal to within half a unit per step
// (relative 1.3e-4); PlanResult::cost is that path's exact cost. Ties on f go to the entry pushed
// last (a child of the node just expanded: the deeper one). All search state is allocated once per
// costmap (on a grid padded with a blocked border, so neighbours need no bounds checks); plan()
// reuses it (generation stamps, so no clearing). Not thread-safe; one planner per thread.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "planning/costmap.hpp"

namespace monoscan::planning {

enum class PlanStatus {
    kFound,
    kNoPath,        ///< start and goal are valid but not connected
    kStartOutside,  ///< start is outside the map
    kGoalOutside,
    kStartBlocked,  ///< start is in (or too close to) an obstacle, or unknown
    kGoalBlocked,
};

const char* to_string(PlanStatus status);

struct PlanResult {
    PlanStatus status = PlanStatus::kNoPath;
    std::vector<mapping::CellIndex> cells;  ///< start ... goal when found
    double cost = 0.0;                      ///< metres, including inflation penalties
    double length_m = 0.0;                  ///< geometric length of the cell path
    int expanded = 0;                       ///< nodes taken off the heap
    bool found() const { return status == PlanStatus::kFound; }
};

class GridPlanner {
  public:
    /// Keeps a reference to `costmap` (must outlive the planner).
    GridPlanner(const Costmap& costmap, double inflation_cost);

    PlanResult plan(mapping::CellIndex start, mapping::CellIndex goal);
    /// World coordinates (metres), through the costmap's geometry.
    PlanResult plan_world(const Eigen::Vector2d& start_m, const Eigen::Vector2d& goal_m);

    /// Integer cost of one straight step between two zero-penalty cells.
    static constexpr std::int64_t kUnitsPerCell = 4096;

  private:
    struct HeapEntry {
        std::uint64_t key;  ///< f = g + h, units
        std::int32_t cell;  ///< offset in the padded grid
    };
    /// A radix heap (Ahuja et al. 1990): keys never fall below the last popped one, which
    /// holds because the integer octile heuristic is consistent with the integer step costs.
    /// Bucket b > 0 holds keys whose highest bit differing from the last popped key is b - 1;
    /// bucket 0 holds keys equal to it (popped last-in first-out). Push is O(1), an entry
    /// moves down at most 64 times in all, and buckets keep their capacity between plans.
    class RadixHeap {
      public:
        void clear();
        bool empty() const { return size_ == 0; }
        /// Precondition: e.key >= the last popped key.
        void push(HeapEntry e);
        HeapEntry pop();  ///< precondition: !empty()

      private:
        std::vector<HeapEntry> buckets_[65];
        std::uint64_t last_ = 0;
        std::size_t size_ = 0;
    };
    /// The exact cost (metres) of a path of unpadded cells.
    double path_cost(const std::vector<mapping::CellIndex>& cells) const;

    const Costmap& costmap_;
    double inflation_cost_;
    int padded_width_ = 0;
    /// Per padded cell: its share of a straight / diagonal step's cost in units (the step
    /// costs base + share_a + share_b), -1 when blocked (and on the border).
    struct Share {
        std::int32_t straight, diagonal;
    };
    /// Per padded cell search state, together so a neighbour costs one cache line.
    struct Node {
        std::int64_t g;       ///< cost from the start, units
        std::int32_t parent;  ///< padded offset, -1 at the start
        std::uint32_t stamp;  ///< 2 * generation: g/parent set in this plan; + 1: expanded
    };
    std::vector<Share> shares_;
    std::vector<Node> nodes_;
    RadixHeap heap_;
    std::uint32_t generation_ = 0;
};

}  // namespace monoscan::planning

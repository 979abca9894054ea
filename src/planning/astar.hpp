#pragma once
// A* on a costmap: 8-connected moves (diagonals only when both side cells are traversable, so
// paths never cut a blocked corner), octile-distance heuristic (admissible and consistent
// because every step costs at least its length), binary heap. Moving between neighbouring
// cells a and b costs length_m * (1 + inflation_cost * (penalty_a + penalty_b) / 2). All
// search state is allocated once per costmap; plan() reuses it (generation stamps, so no
// clearing). Not thread-safe; one planner per thread.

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

  private:
    struct HeapEntry {
        double f;  ///< g + h
        double g;  ///< ties on f go to the larger g (deeper node): far fewer expansions
        std::int32_t cell;
    };
    const Costmap& costmap_;
    double inflation_cost_;
    std::vector<double> g_;
    std::vector<std::int32_t> parent_;
    std::vector<std::uint32_t> seen_;    ///< generation in which g_/parent_ were set
    std::vector<std::uint32_t> closed_;  ///< generation in which the cell was expanded
    std::vector<HeapEntry> heap_;
    std::uint32_t generation_ = 0;
};

}  // namespace monoscan::planning

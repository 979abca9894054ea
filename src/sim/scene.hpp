#pragma once
// The ray-casting form of a World: every obstacle is a vertical prism (a rotated rectangle or
// a circle in plan, spanning [z_min, z_max]), so a 3-D ray is cast by walking its 2-D footprint
// through a uniform grid over the plan and checking heights where it crosses a shape. The
// floor is the plane z = 0; an optional ceiling closes the room from above.
//
// A Scene is immutable after construction and safe to use from several threads at once.

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sim/world.hpp"

namespace monoscan::sim {

/// One obstacle in plan. Rectangles: `axis` is the unit direction of the local x axis,
/// `half` the half sizes along local x and y. Circles: `half.x()` is the radius.
struct Prism {
    enum class Shape { kRect, kCircle };
    Shape shape = Shape::kRect;
    Eigen::Vector2d center{0, 0};
    Eigen::Vector2d axis{1, 0};
    Eigen::Vector2d half{0.5, 0.5};
    double z_min = 0.0, z_max = 1.0;
    int material = 0;
    double bound_radius = 0.0;  ///< circle around `center` containing the shape
};

enum class Surface { kNone, kFloor, kCeiling, kSide, kTop, kBottom };

struct Hit {
    double t = std::numeric_limits<double>::infinity();  ///< ray parameter of the hit
    Surface surface = Surface::kNone;
    int prism = -1;  ///< index into Scene::prisms(), -1 for floor/ceiling/none
    Eigen::Vector3d normal{0, 0, 1};
    double tangent = 0.0;  ///< texture coordinate along a side face, metres
    bool hit() const { return surface != Surface::kNone; }
};

class Scene {
  public:
    /// Throws std::invalid_argument with find_world_problem()'s message when the world is bad.
    explicit Scene(World world);

    const World& world() const { return world_; }
    const std::vector<Prism>& prisms() const { return prisms_; }
    /// Plan bounds of all obstacles (min x, min y) and (max x, max y).
    const Eigen::Vector2d& bounds_min() const { return min_; }
    const Eigen::Vector2d& bounds_max() const { return max_; }

    /// First surface hit by origin + t * direction for t in (0, t_max]: floor, ceiling or an
    /// obstacle side/top/bottom. `direction` need not be unit length.
    /// `clear_until_t`: the caller's promise that the ray's plan footprint meets no obstacle
    /// before t = clear_until_t (e.g. from a bound on obstacle distances per bearing); the
    /// grid walk then starts there. The hit is the same as without it.
    Hit cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
             double t_max = std::numeric_limits<double>::infinity(),
             double clear_until_t = 0.0) const;
    /// The floor or ceiling hit of the ray, ignoring every obstacle: what cast() returns when
    /// the caller knows that no obstacle is in the way.
    Hit cast_floor_ceiling(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                           double t_max = std::numeric_limits<double>::infinity()) const;
    /// True when an obstacle blocks the open segment from `from` to `to` (floor excluded).
    bool occluded(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const;

    /// Signed plan distance from `point` to the nearest obstacle that reaches below
    /// `below_height_m` (negative inside one); +inf when there is none.
    double distance_to_obstacle(
        const Eigen::Vector2d& point,
        double below_height_m = std::numeric_limits<double>::infinity()) const;
    /// True when a disc of `radius_m` at `point` touches such an obstacle (a collision).
    bool in_collision(const Eigen::Vector2d& point, double radius_m = 0.0,
                      double below_height_m = std::numeric_limits<double>::infinity()) const;

    /// Index of a prism whose footprint contains `point` (lowest index first), or -1. Fast:
    /// looks only at the grid cell of the point.
    int prism_at(const Eigen::Vector2d& point) const;

    /// Index of the obstacle reaching below `below_height_m` nearest to `point` in plan, or -1.
    int nearest_obstacle(const Eigen::Vector2d& point,
                         double below_height_m = std::numeric_limits<double>::infinity()) const;
    /// The world item a prism was made from, as find_world_problem() names items: "walls[2]",
    /// "boxes[0]", "cylinders[5]".
    std::string item_name(int prism) const;

  private:
    template <bool kAnyHit>
    Hit traverse(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_max,
                 bool include_floor, double walk_from_t = 0.0) const;

    World world_;
    std::vector<Prism> prisms_;
    Eigen::Vector2d min_{0, 0}, max_{0, 0};
    double cell_ = 0.25;  ///< grid cell size, metres
    double inv_cell_ = 4.0;
    int nx_ = 1, ny_ = 1;
    std::vector<int> cell_start_;  ///< CSR: prisms of cell c are cell_items_[start[c]..start[c+1])
    std::vector<int> cell_items_;
    /// Per cell: the chessboard distance (in cells, at most 255) to the nearest cell holding a
    /// prism, 0 for such a cell; every cell closer than that is empty, so a ray may jump the
    /// whole empty square around its cell in one step.
    std::vector<std::uint8_t> empty_reach_;
};

/// Intersects the 3-D ray origin + t * direction with one prism; fills `hit` and returns true
/// when it enters the prism at some t in (t_min, hit.t).
bool intersect_prism(const Prism& prism, const Eigen::Vector3d& origin,
                     const Eigen::Vector3d& direction, double t_min, Hit& hit);

/// Signed plan distance from `point` to the prism's footprint (negative inside).
double prism_distance(const Prism& prism, const Eigen::Vector2d& point);

/// The prism of each kind of world item.
Prism to_prism(const Wall& wall);
Prism to_prism(const Box& box);
Prism to_prism(const Cylinder& cylinder);
/// True when the two prisms share volume deeper than `tolerance_m` (touching is allowed).
bool prisms_overlap(const Prism& a, const Prism& b, double tolerance_m = 1e-3);

}  // namespace monoscan::sim

#include "sim/scene.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "sim/geometry_util.hpp"

namespace monoscan::sim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Plan half extents of the prism's axis-aligned bounding box.
Eigen::Vector2d aabb_half(const Prism& p) {
    if (p.shape == Prism::Shape::kCircle) return {p.half.x(), p.half.x()};
    const double ax = std::abs(p.axis.x()), ay = std::abs(p.axis.y());
    return {ax * p.half.x() + ay * p.half.y(), ay * p.half.x() + ax * p.half.y()};
}

std::array<Eigen::Vector2d, 4> rect_corners(const Prism& p) {
    const Eigen::Vector2d u = p.axis * p.half.x(), v = perp(p.axis) * p.half.y();
    return {p.center + u + v, p.center - u + v, p.center - u - v, p.center + u - v};
}

}  // namespace

Prism to_prism(const Wall& wall) {
    Prism p;
    const Eigen::Vector2d along = wall.to - wall.from;
    const double length = along.norm();
    p.center = 0.5 * (wall.from + wall.to);
    p.axis = along / length;
    // Half the thickness added at each end closes the corners where walls meet; a zero
    // thickness still gets 5 mm so that rays cannot slip through.
    const double half_thickness = std::max(0.5 * wall.thickness_m, 0.0025);
    p.half = {0.5 * length + half_thickness, half_thickness};
    p.z_min = 0.0;
    p.z_max = wall.height_m;
    p.material = wall.material;
    p.bound_radius = p.half.norm();
    return p;
}

Prism to_prism(const Box& box) {
    Prism p;
    p.center = box.center;
    p.axis = {std::cos(box.yaw_rad), std::sin(box.yaw_rad)};
    p.half = 0.5 * box.size_m;
    p.z_min = box.z_min_m;
    p.z_max = box.z_min_m + box.height_m;
    p.material = box.material;
    p.bound_radius = p.half.norm();
    return p;
}

Prism to_prism(const Cylinder& c) {
    Prism p;
    p.shape = Prism::Shape::kCircle;
    p.center = c.center;
    p.half = {c.radius_m, c.radius_m};
    p.z_min = c.z_min_m;
    p.z_max = c.z_min_m + c.height_m;
    p.material = c.material;
    p.bound_radius = c.radius_m;
    return p;
}

double prism_distance(const Prism& p, const Eigen::Vector2d& point) {
    const Eigen::Vector2d rel = point - p.center;
    if (p.shape == Prism::Shape::kCircle) return rel.norm() - p.half.x();
    const Eigen::Vector2d q(std::abs(rel.dot(p.axis)) - p.half.x(),
                            std::abs(rel.dot(perp(p.axis))) - p.half.y());
    const Eigen::Vector2d outside = q.cwiseMax(0.0);
    return outside.norm() + std::min(std::max(q.x(), q.y()), 0.0);
}

bool prisms_overlap(const Prism& a, const Prism& b, double tol) {
    if (std::min(a.z_max, b.z_max) - std::max(a.z_min, b.z_min) <= tol) return false;
    using S = Prism::Shape;
    if (a.shape == S::kCircle && b.shape == S::kCircle)
        return (a.center - b.center).norm() < a.half.x() + b.half.x() - tol;
    if (a.shape == S::kCircle) return prism_distance(b, a.center) < a.half.x() - tol;
    if (b.shape == S::kCircle) return prism_distance(a, b.center) < b.half.x() - tol;
    // Separating axis test on the four edge normals of two rectangles.
    const auto ca = rect_corners(a), cb = rect_corners(b);
    for (const Eigen::Vector2d& axis : {a.axis, perp(a.axis), b.axis, perp(b.axis)}) {
        double amin = kInf, amax = -kInf, bmin = kInf, bmax = -kInf;
        for (int k = 0; k < 4; ++k) {
            amin = std::min(amin, ca[k].dot(axis));
            amax = std::max(amax, ca[k].dot(axis));
            bmin = std::min(bmin, cb[k].dot(axis));
            bmax = std::max(bmax, cb[k].dot(axis));
        }
        if (std::min(amax, bmax) - std::max(amin, bmin) <= tol) return false;
    }
    return true;
}

bool intersect_prism(const Prism& p, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                     double t_min, Hit& hit) {
    const Eigen::Vector2d rel(o.x() - p.center.x(), o.y() - p.center.y());
    const Eigen::Vector2d dir(d.x(), d.y());
    double t_enter = -kInf, t_exit = kInf;
    // Rectangles: the ray in local coordinates and the face it enters through.
    double pos[2] = {0, 0}, vel[2] = {0, 0};
    int enter_axis = -1;
    double enter_sign = 0.0;
    if (p.shape == Prism::Shape::kRect) {
        const Eigen::Vector2d ax = p.axis, ay = perp(p.axis);
        pos[0] = rel.dot(ax);
        pos[1] = rel.dot(ay);
        vel[0] = dir.dot(ax);
        vel[1] = dir.dot(ay);
        for (int i = 0; i < 2; ++i) {
            const double h = p.half[i];
            if (std::abs(vel[i]) < 1e-15) {
                if (std::abs(pos[i]) > h) return false;
                continue;
            }
            double t1 = (-h - pos[i]) / vel[i], t2 = (h - pos[i]) / vel[i];
            double sign = -1.0;  // entering through the -h face when moving in +
            if (t1 > t2) {
                std::swap(t1, t2);
                sign = 1.0;
            }
            if (t1 > t_enter) {
                t_enter = t1;
                enter_axis = i;
                enter_sign = sign;
            }
            t_exit = std::min(t_exit, t2);
            if (t_enter > t_exit) return false;
        }
    } else {
        const double r = p.half.x();
        const double a = dir.squaredNorm();
        const double c = rel.squaredNorm() - r * r;
        if (a < 1e-30) {
            if (c > 0.0) return false;
        } else {
            const double b = rel.dot(dir);
            const double disc = b * b - a * c;
            if (disc < 0.0) return false;
            const double s = std::sqrt(disc);
            t_enter = (-b - s) / a;
            t_exit = (-b + s) / a;
        }
    }
    if (t_exit <= t_min) return false;
    // Side face: the ray enters the footprint at a height inside the prism. The normal and
    // texture coordinate are worked out only for an accepted hit (atan2 is dear).
    if (t_enter > t_min && t_enter < hit.t) {
        const double z = o.z() + t_enter * d.z();
        if (z >= p.z_min && z <= p.z_max) {
            Eigen::Vector2d enter_normal(0, 0);
            double tangent_at_enter = 0.0;
            if (p.shape == Prism::Shape::kRect) {
                if (enter_axis >= 0) {
                    enter_normal = enter_sign * (enter_axis == 0 ? p.axis : perp(p.axis));
                    // Along the face: the other local coordinate, offset per face so that
                    // opposite faces do not show the same texture.
                    const int other = 1 - enter_axis;
                    tangent_at_enter = pos[other] + t_enter * vel[other] +
                                       (enter_axis * 2 + (enter_sign > 0 ? 1 : 0)) * 7.31;
                }
            } else {
                const double r = p.half.x();
                const Eigen::Vector2d at = rel + t_enter * dir;
                enter_normal = at / r;
                tangent_at_enter = std::atan2(at.y(), at.x()) * r;
            }
            hit.t = t_enter;
            hit.surface = Surface::kSide;
            hit.normal = {enter_normal.x(), enter_normal.y(), 0.0};
            hit.tangent = tangent_at_enter;
            return true;
        }
    }
    // Top or bottom face: the ray crosses the prism's top/bottom plane inside the footprint.
    const double lo = std::max(t_enter, t_min);
    if (d.z() < 0.0) {
        const double t_top = (p.z_max - o.z()) / d.z();
        if (t_top >= lo && t_top <= t_exit && t_top < hit.t) {
            hit.t = t_top;
            hit.surface = Surface::kTop;
            hit.normal = {0, 0, 1};
            return true;
        }
    } else if (d.z() > 0.0 && p.z_min > 0.0) {
        const double t_bottom = (p.z_min - o.z()) / d.z();
        if (t_bottom >= lo && t_bottom <= t_exit && t_bottom < hit.t) {
            hit.t = t_bottom;
            hit.surface = Surface::kBottom;
            hit.normal = {0, 0, -1};
            return true;
        }
    }
    return false;
}

Scene::Scene(World world) : world_(std::move(world)) {
    if (auto problem = find_world_problem(world_))
        throw std::invalid_argument("world '" + world_.name + "': " + problem->item + ": " +
                                    problem->message);
    for (const Wall& w : world_.walls) prisms_.push_back(to_prism(w));
    for (const Box& b : world_.boxes) prisms_.push_back(to_prism(b));
    for (const Cylinder& c : world_.cylinders) prisms_.push_back(to_prism(c));

    min_ = Eigen::Vector2d(kInf, kInf);
    max_ = -min_;
    for (const Prism& p : prisms_) {
        const Eigen::Vector2d h = aabb_half(p);
        min_ = min_.cwiseMin(p.center - h);
        max_ = max_.cwiseMax(p.center + h);
    }
    if (prisms_.empty()) min_ = max_ = Eigen::Vector2d::Zero();
    min_ -= Eigen::Vector2d::Constant(0.05);
    max_ += Eigen::Vector2d::Constant(0.05);
    const Eigen::Vector2d extent = max_ - min_;
    cell_ = std::max(0.2, std::sqrt(extent.x() * extent.y() / 65536.0));
    inv_cell_ = 1.0 / cell_;
    nx_ = std::max(1, static_cast<int>(std::ceil(extent.x() / cell_)));
    ny_ = std::max(1, static_cast<int>(std::ceil(extent.y() / cell_)));

    // CSR fill: a prism goes into every cell its footprint may touch (cells whose centre lies
    // within half a diagonal of the shape).
    std::vector<std::vector<int>> cells(static_cast<std::size_t>(nx_) * ny_);
    const double reach = 0.7072 * cell_ + 1e-9;
    for (int i = 0; i < static_cast<int>(prisms_.size()); ++i) {
        const Prism& p = prisms_[i];
        const Eigen::Vector2d h = aabb_half(p);
        const int x0 = std::max(0, static_cast<int>((p.center.x() - h.x() - min_.x()) / cell_));
        const int x1 =
            std::min(nx_ - 1, static_cast<int>((p.center.x() + h.x() - min_.x()) / cell_));
        const int y0 = std::max(0, static_cast<int>((p.center.y() - h.y() - min_.y()) / cell_));
        const int y1 =
            std::min(ny_ - 1, static_cast<int>((p.center.y() + h.y() - min_.y()) / cell_));
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                const Eigen::Vector2d centre = min_ + cell_ * Eigen::Vector2d(x + 0.5, y + 0.5);
                if (prism_distance(p, centre) <= reach)
                    cells[static_cast<std::size_t>(y) * nx_ + x].push_back(i);
            }
    }
    cell_start_.assign(cells.size() + 1, 0);
    for (std::size_t c = 0; c < cells.size(); ++c)
        cell_start_[c + 1] = cell_start_[c] + static_cast<int>(cells[c].size());
    cell_items_.reserve(static_cast<std::size_t>(cell_start_.back()));
    for (const auto& c : cells) cell_items_.insert(cell_items_.end(), c.begin(), c.end());

    // Chessboard distance to the nearest occupied cell: two passes over the 8-neighbourhood
    // are exact for max(|dx|, |dy|). Capped at 255, which only makes the skips shorter.
    empty_reach_.assign(cells.size(), 255);
    for (std::size_t c = 0; c < cells.size(); ++c)
        if (!cells[c].empty()) empty_reach_[c] = 0;
    auto relax = [&](int x, int y, int dx, int dy) {
        const int qx = x + dx, qy = y + dy;
        if (qx < 0 || qx >= nx_ || qy < 0 || qy >= ny_) return;
        auto& here = empty_reach_[static_cast<std::size_t>(y) * nx_ + x];
        const int via = empty_reach_[static_cast<std::size_t>(qy) * nx_ + qx] + 1;
        if (via < here) here = static_cast<std::uint8_t>(via);
    };
    for (int y = 0; y < ny_; ++y)
        for (int x = 0; x < nx_; ++x) {
            relax(x, y, -1, 0);
            relax(x, y, -1, -1);
            relax(x, y, 0, -1);
            relax(x, y, 1, -1);
        }
    for (int y = ny_ - 1; y >= 0; --y)
        for (int x = nx_ - 1; x >= 0; --x) {
            relax(x, y, 1, 0);
            relax(x, y, 1, 1);
            relax(x, y, 0, 1);
            relax(x, y, -1, 1);
        }
}

template <bool kAnyHit>
Hit Scene::traverse(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_max,
                    bool include_floor, double walk_from_t) const {
    constexpr double kTMin = 1e-7;
    Hit best;
    if (include_floor) {
        best = cast_floor_ceiling(o, d, t_max);
    } else {
        best.t = t_max;
    }
    if (prisms_.empty()) return best;

    // Clip the footprint to the grid. The walk only decides which cells to look at (the hits
    // come from intersect_prism), so it multiplies by reciprocals instead of dividing.
    const bool moves_x = std::abs(d.x()) > 1e-15, moves_y = std::abs(d.y()) > 1e-15;
    const double inv_x = moves_x ? 1.0 / d.x() : 0.0, inv_y = moves_y ? 1.0 / d.y() : 0.0;
    double t0 = std::max(kTMin, walk_from_t), t1 = best.t;
    const double pos[2] = {o.x(), o.y()}, inv[2] = {inv_x, inv_y};
    const bool moves[2] = {moves_x, moves_y};
    const double lo[2] = {min_.x(), min_.y()}, hi[2] = {max_.x(), max_.y()};
    for (int i = 0; i < 2; ++i) {
        if (!moves[i]) {
            if (pos[i] < lo[i] || pos[i] > hi[i]) return best;
            continue;
        }
        double a = (lo[i] - pos[i]) * inv[i], b = (hi[i] - pos[i]) * inv[i];
        if (a > b) std::swap(a, b);
        t0 = std::max(t0, a);
        t1 = std::min(t1, b);
    }
    if (t0 > t1) return best;

    // 2-D DDA over the cells the footprint crosses (Amanatides & Woo).
    const double sx = o.x() + t0 * d.x(), sy = o.y() + t0 * d.y();
    int ix = std::clamp(static_cast<int>((sx - min_.x()) * inv_cell_), 0, nx_ - 1);
    int iy = std::clamp(static_cast<int>((sy - min_.y()) * inv_cell_), 0, ny_ - 1);
    const int step_x = d.x() > 0 ? 1 : -1, step_y = d.y() > 0 ? 1 : -1;
    const double delta_x = moves_x ? cell_ * std::abs(inv_x) : kInf;
    const double delta_y = moves_y ? cell_ * std::abs(inv_y) : kInf;
    // Ray parameter where the ray crosses the grid line at cell index `i` (x or y).
    auto cross_x = [&](int i) { return moves_x ? (min_.x() + i * cell_ - o.x()) * inv_x : kInf; };
    auto cross_y = [&](int i) { return moves_y ? (min_.y() + i * cell_ - o.y()) * inv_y : kInf; };
    double next_x = cross_x(ix + (step_x > 0 ? 1 : 0));
    double next_y = cross_y(iy + (step_y > 0 ? 1 : 0));
    // A prism is always tested in the cell where the ray meets it, so a cell may skip prisms
    // whose height range the ray does not reach within the cell, and prisms it tested in an
    // earlier cell (same result again): the hit stays exactly the same.
    double t_in = t0;
    std::array<int, 4> tested{-1, -1, -1, -1};
    unsigned n_tested = 0;
    for (;;) {
        const int c = iy * nx_ + ix;
        const int reach = empty_reach_[static_cast<std::size_t>(c)];
        if (reach >= 3) {
            // Empty-space skipping: the square of cells within reach - 1 of this one holds no
            // prism, so the ray jumps to where it leaves the square. Nothing in it can be hit;
            // the floor or ceiling is already in `best`.
            const int r = reach - 1;
            const double tx = cross_x(step_x > 0 ? ix + r + 1 : ix - r);
            const double ty = cross_y(step_y > 0 ? iy + r + 1 : iy - r);
            const double t_leave = std::min(tx, ty);
            if (best.t <= t_leave || t_leave > t1) break;
            if (tx <= ty) {
                ix += step_x * (r + 1);
                const double y = (o.y() + t_leave * d.y() - min_.y()) * inv_cell_;
                iy =
                    std::clamp(static_cast<int>(y), std::max(iy - r, 0), std::min(iy + r, ny_ - 1));
                if (ix < 0 || ix >= nx_) break;
            } else {
                iy += step_y * (r + 1);
                const double x = (o.x() + t_leave * d.x() - min_.x()) * inv_cell_;
                ix =
                    std::clamp(static_cast<int>(x), std::max(ix - r, 0), std::min(ix + r, nx_ - 1));
                if (iy < 0 || iy >= ny_) break;
            }
            next_x = cross_x(ix + (step_x > 0 ? 1 : 0));
            next_y = cross_y(iy + (step_y > 0 ? 1 : 0));
            t_in = t_leave;
            continue;
        }
        const double t_exit = std::min(next_x, next_y);
        const double z_a = o.z() + t_in * d.z(), z_b = o.z() + std::min(t_exit, best.t) * d.z();
        const double z_lo = std::min(z_a, z_b) - 1e-6, z_hi = std::max(z_a, z_b) + 1e-6;
        for (int k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
            const int i = cell_items_[k];
            const Prism& prism = prisms_[i];
            if (prism.z_min > z_hi || prism.z_max < z_lo) continue;
            if (i == tested[0] || i == tested[1] || i == tested[2] || i == tested[3]) continue;
            tested[n_tested++ & 3u] = i;
            if (intersect_prism(prism, o, d, kTMin, best)) {
                best.prism = i;
                if constexpr (kAnyHit) return best;
            }
        }
        if (best.t <= t_exit || t_exit > t1) break;
        t_in = t_exit;
        if (next_x < next_y) {
            ix += step_x;
            next_x += delta_x;
            if (ix < 0 || ix >= nx_) break;
        } else {
            iy += step_y;
            next_y += delta_y;
            if (iy < 0 || iy >= ny_) break;
        }
    }
    return best;
}

Hit Scene::cast_floor_ceiling(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                              double t_max) const {
    constexpr double kTMin = 1e-7;
    Hit best;
    best.t = t_max;
    if (d.z() < 0.0) {
        const double t = -o.z() / d.z();
        if (t > kTMin && t < best.t) {
            best.t = t;
            best.surface = Surface::kFloor;
            best.normal = {0, 0, 1};
        }
    } else if (d.z() > 0.0 && world_.ceiling_height_m) {
        const double t = (*world_.ceiling_height_m - o.z()) / d.z();
        if (t > kTMin && t < best.t) {
            best.t = t;
            best.surface = Surface::kCeiling;
            best.normal = {0, 0, -1};
        }
    }
    return best;
}

Hit Scene::cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double t_max,
                double clear_until_t) const {
    return traverse<false>(origin, direction, t_max, true, clear_until_t);
}

bool Scene::occluded(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const {
    return traverse<true>(from, to - from, 1.0 - 1e-6, false).hit();
}

double Scene::distance_to_obstacle(const Eigen::Vector2d& point, double below_height_m) const {
    const int i = nearest_obstacle(point, below_height_m);
    return i < 0 ? kInf : prism_distance(prisms_[static_cast<std::size_t>(i)], point);
}

int Scene::nearest_obstacle(const Eigen::Vector2d& point, double below_height_m) const {
    double best = kInf;
    int index = -1;
    for (std::size_t i = 0; i < prisms_.size(); ++i) {
        if (!(prisms_[i].z_min < below_height_m)) continue;
        const double d = prism_distance(prisms_[i], point);
        if (d < best) {
            best = d;
            index = static_cast<int>(i);
        }
    }
    return index;
}

std::string Scene::item_name(int prism) const {
    // Prisms are the walls, then the boxes, then the cylinders (constructor).
    auto i = static_cast<std::size_t>(prism);
    if (i < world_.walls.size()) return "walls[" + std::to_string(i) + "]";
    i -= world_.walls.size();
    if (i < world_.boxes.size()) return "boxes[" + std::to_string(i) + "]";
    i -= world_.boxes.size();
    return "cylinders[" + std::to_string(i) + "]";
}

int Scene::prism_at(const Eigen::Vector2d& point) const {
    const Eigen::Vector2d rel = (point - min_) / cell_;
    if (rel.x() < 0 || rel.y() < 0 || rel.x() >= nx_ || rel.y() >= ny_) return -1;
    const int c = static_cast<int>(rel.y()) * nx_ + static_cast<int>(rel.x());
    for (int k = cell_start_[c]; k < cell_start_[c + 1]; ++k)
        if (prism_distance(prisms_[cell_items_[k]], point) < 0.0) return cell_items_[k];
    return -1;
}

bool Scene::in_collision(const Eigen::Vector2d& point, double radius_m,
                         double below_height_m) const {
    return distance_to_obstacle(point, below_height_m) < radius_m;
}

}  // namespace monoscan::sim

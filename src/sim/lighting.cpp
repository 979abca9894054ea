#include "sim/lighting.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "sim/geometry_util.hpp"

namespace monoscan::sim {

namespace {

constexpr int kTop = 4, kBottom = 5;

/// Points on a light's unit disc: a Vogel spiral, the first four spread over the quadrants so
/// they make a good early test for "fully lit" / "fully shadowed".
const std::array<Eigen::Vector2d, 12>& light_samples() {
    static const std::array<Eigen::Vector2d, 12> samples = [] {
        std::array<Eigen::Vector2d, 12> s;
        const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
        const int order[12] = {11, 5, 8, 2, 0, 1, 3, 4, 6, 7, 9, 10};
        for (std::size_t k = 0; k < 12; ++k) {
            const int i = order[k];
            const double r = std::sqrt((i + 0.5) / 12.0), a = i * golden;
            s[k] = {r * std::cos(a), r * std::sin(a)};
        }
        return s;
    }();
    return samples;
}

/// Fraction of the light's disc visible from `from`: 4 shadow rays, all 12 in the penumbra.
double visible_fraction(const Scene& scene, const Eigen::Vector3d& from, const PointLight& l) {
    const auto& samples = light_samples();
    auto lit = [&](std::size_t k) {
        const Eigen::Vector3d q =
            l.position + l.radius_m * Eigen::Vector3d(samples[k].x(), samples[k].y(), 0.0);
        return scene.occluded(from, q) ? 0 : 1;
    };
    int count = 0;
    for (std::size_t k = 0; k < 4; ++k) count += lit(k);
    if (count == 0 || count == 4) return count / 4.0;
    for (std::size_t k = 4; k < 12; ++k) count += lit(k);
    return count / 12.0;
}

/// World point and outward normal of face coordinates (u, v) on face `face` of prism `p`
/// (LightMaps::FaceIndex numbering).
void face_point(const Prism& p, int face, double u, double v, Eigen::Vector3d& point,
                Eigen::Vector3d& normal) {
    const Eigen::Vector2d ax = p.axis, ay = perp(p.axis);
    Eigen::Vector2d xy, n2(0, 0);
    double z = v;
    if (face == kTop || face == kBottom) {
        xy = p.center + ax * u + ay * v;
        z = face == kTop ? p.z_max : p.z_min;
    } else if (p.shape == Prism::Shape::kCircle) {
        n2 = {std::cos(u), std::sin(u)};
        xy = p.center + p.half.x() * n2;
    } else {
        const double sign = face % 2 == 0 ? 1.0 : -1.0;
        if (face < 2) {
            n2 = sign * ax;
            xy = p.center + n2 * p.half.x() + ay * u;
        } else {
            n2 = sign * ay;
            xy = p.center + n2 * p.half.y() + ax * u;
        }
    }
    point = {xy.x(), xy.y(), z};
    if (face == kTop)
        normal = {0, 0, 1};
    else if (face == kBottom)
        normal = {0, 0, -1};
    else
        normal = {n2.x(), n2.y(), 0.0};
}

}  // namespace

void LightingConfig::validate() const {
    if (!(cell_m >= 0.01 && cell_m <= 1.0))
        throw std::invalid_argument("lighting: cell_m must be in [0.01, 1] m");
}

Eigen::Vector3f direct_irradiance(const Scene& scene, const Eigen::Vector3d& point,
                                  const Eigen::Vector3d& normal, bool shadows) {
    // Shadow rays start just off the surface so that they do not hit it.
    const Eigen::Vector3d from = point + 1e-4 * normal;
    Eigen::Vector3f e = Eigen::Vector3f::Zero();
    for (const PointLight& l : scene.world().lights) {
        const Eigen::Vector3d to = l.position - from;
        const double d2 = to.squaredNorm();
        // Lambert: irradiance = I cos(incidence) / d^2.
        const double direct = l.intensity * normal.dot(to) / (std::sqrt(d2) * d2);
        if (direct < 1e-3) continue;
        const double visible = shadows ? visible_fraction(scene, from, l) : 1.0;
        e += static_cast<float>(direct * visible) *
             Eigen::Vector3f(l.color[0], l.color[1], l.color[2]);
    }
    return e;
}

LightMaps::Grid LightMaps::make_grid(double u0, double u1, double v0, double v1, int min_nu,
                                     double u_metres) const {
    Grid g;
    const double cell = config_.cell_m;
    g.nu = std::max(min_nu, static_cast<int>(std::ceil((u1 - u0) * u_metres / cell)) + 1);
    g.nv = std::max(2, static_cast<int>(std::ceil((v1 - v0) / cell)) + 1);
    g.u0 = u0;
    g.v0 = v0;
    g.du = (u1 - u0) / (g.nu - 1);
    g.dv = (v1 - v0) / (g.nv - 1);
    return g;
}

LightMaps::LightMaps(const Scene& scene, const LightingConfig& config)
    : scene_(scene), config_(config) {
    config_.validate();
    const World& w = scene_.world();

    // The floor: the scene bounds plus a margin, at most ~1.5 M nodes.
    const Eigen::Vector2d lo = scene_.bounds_min() - Eigen::Vector2d::Constant(0.5);
    const Eigen::Vector2d extent = scene_.bounds_max() + Eigen::Vector2d::Constant(0.5) - lo;
    const double floor_cell = std::max(config_.cell_m, std::sqrt(extent.x() * extent.y() / 1.5e6));
    floor_.nu = static_cast<int>(std::ceil(extent.x() / floor_cell)) + 1;
    floor_.nv = static_cast<int>(std::ceil(extent.y() / floor_cell)) + 1;
    floor_.u0 = lo.x();
    floor_.v0 = lo.y();
    floor_.du = floor_.dv = floor_cell;
    std::size_t total = static_cast<std::size_t>(floor_.nu) * floor_.nv;

    // One grid per obstacle face.
    std::vector<std::pair<int, int>> owner;  // per face: prism, face number
    face_index_.assign(scene_.prisms().size(), FaceIndex{-1, -1, -1, -1, -1, -1});
    for (std::size_t i = 0; i < scene_.prisms().size(); ++i) {
        const Prism& p = scene_.prisms()[i];
        auto add = [&](int face, const Grid& g) {
            Grid grid = g;
            grid.offset = total;
            total += static_cast<std::size_t>(grid.nu) * grid.nv;
            face_index_[i][static_cast<std::size_t>(face)] = static_cast<int>(faces_.size());
            faces_.push_back(grid);
            owner.emplace_back(static_cast<int>(i), face);
        };
        const double hx = p.half.x(), hy = p.shape == Prism::Shape::kCircle ? hx : p.half.y();
        if (p.shape == Prism::Shape::kCircle) {
            // u = angle, at least every 15 degrees; the last column repeats the first, so no
            // wrap-around is needed.
            add(0, make_grid(-std::numbers::pi, std::numbers::pi, p.z_min, p.z_max, 25, hx));
        } else {
            add(0, make_grid(-hy, hy, p.z_min, p.z_max, 2));
            add(1, make_grid(-hy, hy, p.z_min, p.z_max, 2));
            add(2, make_grid(-hx, hx, p.z_min, p.z_max, 2));
            add(3, make_grid(-hx, hx, p.z_min, p.z_max, 2));
        }
        add(kTop, make_grid(-hx, hx, -hy, hy, 2));
        if (p.z_min > 0.0) add(kBottom, make_grid(-hx, hx, -hy, hy, 2));
    }
    values_.assign(total, Eigen::Vector3f::Zero());

    const std::size_t n_floor = static_cast<std::size_t>(floor_.nu) * floor_.nv;
    for_blocks(total, std::size_t{256}, config_.parallel, [&](std::size_t begin, std::size_t end) {
        for (std::size_t k = begin; k < end; ++k) {
            if (k < n_floor) {
                const int x = static_cast<int>(k % static_cast<std::size_t>(floor_.nu));
                const int y = static_cast<int>(k / static_cast<std::size_t>(floor_.nu));
                const Eigen::Vector3d p(floor_.u0 + x * floor_.du, floor_.v0 + y * floor_.dv, 0.0);
                // Bounced light is weaker close to the foot of an obstacle (contact shadow) and
                // under an overhang (table top, seat); inside a standing obstacle the floor is
                // never seen.
                const double near = scene_.distance_to_obstacle(p.head<2>(), 0.05);
                if (near < 0.0) continue;
                double ao = 1.0 - 0.45 * std::exp(-near / 0.12);
                if (scene_.prism_at(p.head<2>()) >= 0) ao *= 0.65;
                values_[k] =
                    Eigen::Vector3f::Constant(static_cast<float>(w.ambient * ao)) +
                    direct_irradiance(scene_, p, Eigen::Vector3d(0, 0, 1), config_.shadows);
                continue;
            }
            // The face owning node k: the last face whose offset is <= k.
            const auto it =
                std::upper_bound(faces_.begin(), faces_.end(), k,
                                 [](std::size_t value, const Grid& g) { return value < g.offset; });
            const auto f = static_cast<std::size_t>(it - faces_.begin()) - 1;
            const Grid& g = faces_[f];
            const std::size_t local = k - g.offset;
            const int i = static_cast<int>(local % static_cast<std::size_t>(g.nu));
            const int j = static_cast<int>(local / static_cast<std::size_t>(g.nu));
            Eigen::Vector3d point, normal;
            face_point(scene_.prisms()[static_cast<std::size_t>(owner[f].first)], owner[f].second,
                       g.u0 + i * g.du, g.v0 + j * g.dv, point, normal);
            values_[k] = direct_irradiance(scene_, point, normal, config_.shadows);
        }
    });
}

Eigen::Vector3f LightMaps::sample(const Grid& g, double u, double v) const {
    const double gu = std::clamp((u - g.u0) / g.du, 0.0, g.nu - 1.001);
    const double gv = std::clamp((v - g.v0) / g.dv, 0.0, g.nv - 1.001);
    const int iu = static_cast<int>(gu), iv = static_cast<int>(gv);
    const auto fu = static_cast<float>(gu - iu), fv = static_cast<float>(gv - iv);
    const std::size_t i = g.offset + static_cast<std::size_t>(iv) * g.nu + iu;
    const auto nu = static_cast<std::size_t>(g.nu);
    const Eigen::Vector3f a = values_[i] + fu * (values_[i + 1] - values_[i]);
    const Eigen::Vector3f b = values_[i + nu] + fu * (values_[i + nu + 1] - values_[i + nu]);
    return a + fv * (b - a);
}

Eigen::Vector3f LightMaps::floor(double x, double y) const { return sample(floor_, x, y); }

Eigen::Vector3f LightMaps::surface(int prism, Surface surface, const Eigen::Vector3d& p,
                                   const Eigen::Vector3d& normal) const {
    const Prism& pr = scene_.prisms()[static_cast<std::size_t>(prism)];
    const Eigen::Vector2d rel = p.head<2>() - pr.center;
    const Eigen::Vector2d ax = pr.axis, ay = perp(pr.axis);
    const double lx = rel.dot(ax), ly = rel.dot(ay);
    int face = kTop;
    double u = lx, v = ly;
    if (surface == Surface::kBottom) {
        face = kBottom;
    } else if (surface == Surface::kSide) {
        v = p.z();
        if (pr.shape == Prism::Shape::kCircle) {
            face = 0;
            u = std::atan2(rel.y(), rel.x());
        } else {
            const double nx = normal.head<2>().dot(ax), ny = normal.head<2>().dot(ay);
            if (std::abs(nx) >= std::abs(ny)) {
                face = nx > 0.0 ? 0 : 1;
                u = ly;
            } else {
                face = ny > 0.0 ? 2 : 3;
                u = lx;
            }
        }
    }
    const int index = face_index_[static_cast<std::size_t>(prism)][static_cast<std::size_t>(face)];
    if (index < 0) return Eigen::Vector3f::Zero();
    return sample(faces_[static_cast<std::size_t>(index)], u, v);
}

}  // namespace monoscan::sim

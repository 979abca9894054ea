#pragma once
// Direct light from a world's point lights with soft shadows, baked once per world (the world
// is static) into light maps: one over the floor and one per face of every obstacle (each side
// face of a box or wall, the side of a cylinder, tops and the bottoms of floating obstacles).
// A map node's irradiance sums, over the lights, intensity * cos(incidence) / d^2 times the
// fraction of the light's disc visible from the node (shadow rays to 4 points of the disc, 12 in
// the penumbra), so walls, boxes and cylinders receive shadows as the floor does. Rendering then
// costs one bilinear look-up per pixel instead of a shadow ray per light.
//
// Immutable after construction; safe to use from several threads at once.

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "sim/scene.hpp"

namespace monoscan::sim {

struct LightingConfig {
    bool shadows = true;    ///< shadow rays while baking (false: every light fully visible)
    double cell_m = 0.04;   ///< node spacing of the floor and face maps, metres
    bool parallel = true;   ///< bake on several cores (the maps do not depend on it)
    void validate() const;  ///< throws std::invalid_argument naming the field
};

/// Direct irradiance (linear RGB, no ambient) at `point` on a surface with unit normal
/// `normal`; with `shadows`, each light is weighted by the visible fraction of its disc. The
/// reference the light maps are baked from.
Eigen::Vector3f direct_irradiance(const Scene& scene, const Eigen::Vector3d& point,
                                  const Eigen::Vector3d& normal, bool shadows);

class LightMaps {
  public:
    /// Bakes the maps of `scene` (which must outlive this object). Throws std::invalid_argument
    /// for a bad config.
    LightMaps(const Scene& scene, const LightingConfig& config);

    /// Floor irradiance at world (x, y): ambient (darkened near the foot of obstacles, a
    /// contact shadow) plus direct light with shadows; bilinear between nodes.
    Eigen::Vector3f floor(double x, double y) const;

    /// Direct irradiance (no ambient) at world point `p` on obstacle face `surface` (kSide,
    /// kTop or kBottom) of prism `prism`, with `normal` the face's outward normal there (as
    /// Scene::cast reports it); bilinear between nodes of that face's map.
    Eigen::Vector3f surface(int prism, Surface surface, const Eigen::Vector3d& p,
                            const Eigen::Vector3d& normal) const;

    /// Number of map nodes (floor + faces), for tests and benchmarks.
    std::size_t nodes() const { return values_.size(); }

  private:
    /// A regular grid of nodes over a face: node (i, j) sits at face coordinates
    /// (u0 + i * du, v0 + j * dv).
    struct Grid {
        int nu = 2, nv = 2;
        double u0 = 0, v0 = 0, du = 1, dv = 1;
        std::size_t offset = 0;  ///< first node in values_
    };
    /// Faces of one prism: rectangles have sides +x, -x, +y, -y (local axes) = 0..3; a circle
    /// has one side (u = angle) = 0; 4 = top, 5 = bottom (only when floating). -1 = absent.
    using FaceIndex = std::array<int, 6>;

    /// Nodes at most cell_m apart over [u0, u1] x [v0, v1]; one unit of u is `u_metres` long.
    Grid make_grid(double u0, double u1, double v0, double v1, int min_nu,
                   double u_metres = 1.0) const;
    Eigen::Vector3f sample(const Grid& grid, double u, double v) const;

    const Scene& scene_;
    LightingConfig config_;
    Grid floor_;
    std::vector<Grid> faces_;
    std::vector<FaceIndex> face_index_;  ///< per prism
    std::vector<Eigen::Vector3f> values_;
};

}  // namespace monoscan::sim

#pragma once
// A simulated indoor world (docs/worlds.md): a floor plane z = 0 with a material, and obstacles
// that are vertical prisms standing on (or floating above) the floor: walls (segments with a
// thickness), boxes (rotated rectangles) and cylinders (including 1-3 cm chair and easel legs).
// Lights are points with a disc radius (for soft shadows) plus an ambient term. All lengths in
// metres, angles in radians, colours linear RGB in [0, 1].
//
// A World is plain data; find_world_problem() checks it and names the first bad item, so the
// YAML reader (io/world_yaml.hpp) can turn that into an error with a file and line.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/camera_model.hpp"
#include "core/pose2.hpp"

namespace monoscan::sim {

using Rgb = std::array<float, 3>;  ///< linear RGB, each in [0, 1]

/// The procedural texture families (sim/texture.hpp describes each).
enum class MaterialKind { kCarpet, kWood, kTiles, kConcrete, kPaint, kWallpaper, kGrass, kMetal };

/// Parses "carpet", "wood", ... ; nullopt for an unknown name.
std::optional<MaterialKind> material_kind_from_name(const std::string& name);
const char* material_kind_name(MaterialKind kind);

struct Material {
    std::string name;
    MaterialKind kind = MaterialKind::kPaint;
    Rgb color{0.5f, 0.5f, 0.5f};   ///< mean albedo
    Rgb color2{0.3f, 0.3f, 0.3f};  ///< secondary colour (flecks, grout, grain, pattern)
    double scale_m = 0.1;          ///< characteristic texture size (blotches, planks, tiles)
    double contrast = 0.3;         ///< relative amplitude of the texture, 0 = flat
    double roughness = 0.8;        ///< 1 = purely diffuse, 0 = glossy (adds a highlight)
    /// Tall grass, bushes (Zeltner 3.2.4's pseudo-obstacles): solid to depth and colour, but
    /// traversable, and they sway when a fan blows on them (sim/rgbd_ir.hpp).
    bool vegetation = false;
    /// Reflectance in the Kinect's near infrared, 0..1; < 0 = the mean of `color`.
    double ir_reflectance = -1.0;
};

/// A wall: a segment from `from` to `to` extruded to `height_m`, `thickness_m` thick.
struct Wall {
    Eigen::Vector2d from{0, 0}, to{1, 0};
    double height_m = 2.5;
    double thickness_m = 0.1;
    int material = 0;  ///< index into World::materials
};

/// A box: a rectangle of size (x, y) centred at `center`, turned by `yaw_rad`, spanning heights
/// [z_min_m, z_min_m + height_m] (z_min_m > 0 for table tops and chair seats).
struct Box {
    Eigen::Vector2d center{0, 0};
    Eigen::Vector2d size_m{0.5, 0.5};
    double yaw_rad = 0.0;
    double height_m = 0.5;
    double z_min_m = 0.0;
    int material = 0;
};

struct Cylinder {
    Eigen::Vector2d center{0, 0};
    double radius_m = 0.1;
    double height_m = 0.5;
    double z_min_m = 0.0;
    int material = 0;
};

/// A patch of another floor covering, e.g. a carpet laid over part of the route (the world of
/// Maier et al. Fig. 7, whose floor changes midway): an axis-aligned rectangle of the plane
/// z = 0 with its own material. It is still floor: flat, traversable, lit by the floor's light
/// map; only its colour and texture differ.
struct FloorRegion {
    Eigen::Vector2d min_m{0, 0}, max_m{1, 1};  ///< corners, min_m < max_m on both axes
    int material = 0;                          ///< index into World::materials
};

struct PointLight {
    Eigen::Vector3d position{0, 0, 2.5};
    double intensity = 2.0;  ///< irradiance on a surface facing it 1 m away, before colour
    double radius_m = 0.15;  ///< size of the emitter (soft shadow penumbra)
    Rgb color{1.0f, 1.0f, 1.0f};
};

/// Rendering effects; every one can be switched in the world file or on the command line.
/// An omnidirectional (catadioptric) camera in place of the perspective projection: the image
/// holds a ring around its centre, as camera::OmniUnwarper reads it (Plagemann et al. IV).
/// An image point at radius r from the centre and at angle theta on the image (counter-
/// clockwise from the +u axis, OmniUnwarper's convention) sees along robot bearing theta (0 =
/// forward) at an elevation that grows linearly with r (an equiangular mirror), from
/// elevation_inner_deg at the inner radius to elevation_outer_deg at the outer one. The single
/// viewpoint is the camera mounting's position; the camera's intrinsics and orientation are not
/// used, only its image size.
struct OmniProjection {
    double inner_radius_px = 40.0;       ///< for a 640x480 image; the robot's reflection inside
    double outer_radius_px = 220.0;      ///< the mirror's rim
    double elevation_inner_deg = -60.0;  ///< ray elevation at the inner radius (< 0 looks down)
    double elevation_outer_deg = 5.0;    ///< at the outer radius
};

struct RenderConfig {
    bool shadows = true;             ///< soft shadows from point lights (floor and obstacles)
    double vignetting = 0.35;        ///< brightness loss at the image corners, 0..1
    bool auto_exposure = true;       ///< scale exposure so the frame mean hits the target
    double exposure_target = 0.22;   ///< linear mean luminance auto-exposure aims for
    double exposure_drift = 0.12;    ///< relative amplitude of slow exposure hunting over time
    double exposure_period_s = 7.0;  ///< period of that hunting
    double noise_read = 0.008;       ///< read noise, linear units (0 = off)
    double noise_shot = 0.010;       ///< shot noise variance per unit signal (0 = off)
    double blur_sigma_px = 0.6;      ///< optical softness (0 = off)
    int motion_blur_samples = 0;     ///< 0/1 = off; n sub-poses over the shutter time
    double shutter_s = 0.03;         ///< exposure time, for motion blur
    int jpeg_quality = 0;            ///< 0 = off, else JPEG round trip at this quality
    double depth_min_m = 0.5;        ///< Kinect-like depth range
    double depth_max_m = 4.5;
    double range_max_m = 5.0;        ///< floor ranges beyond are +inf (ground truth)
    double light_map_cell_m = 0.04;  ///< light map node spacing, floor and faces (shadow detail)
    bool parallel = true;            ///< render rows on several cores (output identical)
    std::optional<OmniProjection> omni;  ///< set: an omnidirectional image instead of perspective

    /// Throws std::invalid_argument naming the field.
    void validate() const;
};

/// A Kinect v2-like RGB-D + infrared sensor (Zeltner 3.1.2; sim/rgbd_ir.hpp). When a world has
/// one, `monoscan sim` also writes an infrared image, the material of every pixel and a second
/// depth image with the robot's fan blowing; the colour image is black outside its smaller
/// field of view.
struct RgbdIrSensor {
    /// The colour camera's field of view inside the depth/IR one, as the fraction of the image
    /// cut off on each side (left/right, top/bottom). Kinect v2: the colour image registered to
    /// the depth grid leaves bands without colour.
    double colour_margin_x = 0.0;
    double colour_margin_y = 0.08;
    double ir_gain = 0.6;        ///< IR irradiance scale: reflectance * cos / (z/1 m)^2 * gain
    double fan_sway_m = 0.04;    ///< vegetation displacement at the fan (distance 0)
    double fan_falloff_m = 1.5;  ///< displacement falls off as exp(-distance / falloff)
    double fan_patch_px = 6.0;   ///< size of the independently moving leaf patches, pixels
};

struct World {
    std::string name;  ///< e.g. "lab"
    std::string description;
    std::vector<Material> materials;
    int floor_material = 0;
    std::vector<FloorRegion> floor_regions;  ///< later regions lie over earlier ones
    std::vector<Wall> walls;
    std::vector<Box> boxes;
    std::vector<Cylinder> cylinders;
    std::vector<PointLight> lights;
    double ambient = 0.25;                   ///< irradiance from everywhere (bounced light)
    std::optional<double> ceiling_height_m;  ///< a ceiling seen where rays rise above the walls
    Rgb ceiling_color{0.8f, 0.8f, 0.78f};
    std::optional<RgbdIrSensor> rgbd_ir;  ///< set: infrared, materials and fan depth too

    CameraModel camera = default_camera();  ///< the robot's camera unless overridden
    RenderConfig render;
    Pose2 start;                             ///< where trajectories start
    std::vector<Eigen::Vector2d> waypoints;  ///< the scripted path (may be empty)

    /// A 640x480 webcam, 60 degrees horizontal field of view, k1 = -0.1, 0.3 m above the floor,
    /// pitched down 15 degrees.
    static CameraModel default_camera();
    /// The material of the floor at (x, y): the last floor region containing it, else
    /// floor_material.
    int floor_material_at(double x, double y) const;
    /// True when material `m` is the floor's or a floor region's.
    bool is_floor_material(int m) const;
    /// Index of the material called `name`, or -1.
    int find_material(const std::string& name) const;
};

/// A problem with one item of a world: `item` is e.g. "boxes[2]" or "camera", matching the
/// YAML keys, so a reader can point at the line.
struct WorldProblem {
    std::string item;
    std::string message;
};

/// The simulator's world limit: every coordinate within +-kMaxWorldCoordinateM of the origin,
/// every size and height at most kMaxWorldSizeM. A 1 km square holds any building a camera robot
/// is simulated in; past it the light maps and the scene grid would need more memory than a
/// machine has, and a 1e9 m wall is a typo, not a world.
inline constexpr double kMaxWorldCoordinateM = 500.0;
inline constexpr double kMaxWorldSizeM = 1000.0;

/// The first problem found (degenerate or overlapping geometry, bad material index, a camera
/// below the floor, no floor material...), or nullopt when the world is usable.
std::optional<WorldProblem> find_world_problem(const World& world);

}  // namespace monoscan::sim

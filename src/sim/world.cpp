#include "sim/world.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "sim/scene.hpp"

namespace monoscan::sim {

namespace {

constexpr struct {
    MaterialKind kind;
    const char* name;
} kKindNames[] = {
    {MaterialKind::kCarpet, "carpet"}, {MaterialKind::kWood, "wood"},
    {MaterialKind::kTiles, "tiles"},   {MaterialKind::kConcrete, "concrete"},
    {MaterialKind::kPaint, "paint"},   {MaterialKind::kWallpaper, "wallpaper"},
    {MaterialKind::kGrass, "grass"},   {MaterialKind::kMetal, "metal"},
};

bool finite_rgb(const Rgb& c) {
    for (float v : c)
        if (!std::isfinite(v) || v < 0.0f || v > 1.0f) return false;
    return true;
}

std::string indexed(const char* list, std::size_t i) {
    return std::string(list) + "[" + std::to_string(i) + "]";
}

}  // namespace

std::optional<MaterialKind> material_kind_from_name(const std::string& name) {
    for (const auto& k : kKindNames)
        if (name == k.name) return k.kind;
    return std::nullopt;
}

const char* material_kind_name(MaterialKind kind) {
    for (const auto& k : kKindNames)
        if (kind == k.kind) return k.name;
    return "?";
}

void RenderConfig::validate() const {
    auto require = [](bool ok, const char* field, const char* why) {
        if (!ok) throw std::invalid_argument(std::string("render: ") + field + " " + why);
    };
    require(vignetting >= 0.0 && vignetting <= 1.0, "vignetting", "must be in [0, 1]");
    require(exposure_target > 0.0 && exposure_target < 1.0, "exposure_target", "must be in (0, 1)");
    require(exposure_drift >= 0.0 && exposure_drift < 1.0, "exposure_drift", "must be in [0, 1)");
    require(exposure_period_s > 0.0, "exposure_period_s", "must be positive");
    require(noise_read >= 0.0 && noise_shot >= 0.0, "noise_read/noise_shot",
            "must not be negative");
    require(blur_sigma_px >= 0.0 && blur_sigma_px <= 5.0, "blur_sigma_px", "must be in [0, 5]");
    require(motion_blur_samples >= 0 && motion_blur_samples <= 32, "motion_blur_samples",
            "must be in [0, 32]");
    require(shutter_s >= 0.0, "shutter_s", "must not be negative");
    require(jpeg_quality >= 0 && jpeg_quality <= 100, "jpeg_quality", "must be in [0, 100]");
    require(depth_min_m > 0.0 && depth_max_m > depth_min_m && depth_max_m < 65.0,
            "depth_min_m/depth_max_m", "must satisfy 0 < min < max < 65");
    require(range_max_m > 0.0, "range_max_m", "must be positive");
    require(light_map_cell_m >= 0.01 && light_map_cell_m <= 1.0, "light_map_cell_m",
            "must be in [0.01, 1] m");
    if (omni) {
        require(omni->inner_radius_px >= 0.0 && omni->outer_radius_px > omni->inner_radius_px + 1.0,
                "omni.inner_radius_px/outer_radius_px", "must satisfy 0 <= inner < outer - 1");
        require(omni->elevation_inner_deg > -90.0 &&
                    omni->elevation_outer_deg > omni->elevation_inner_deg &&
                    omni->elevation_outer_deg < 90.0,
                "omni.elevation_inner_deg/elevation_outer_deg",
                "must satisfy -90 < inner < outer < 90");
    }
}

CameraModel World::default_camera() {
    CameraModel cam;
    cam.width = 640;
    cam.height = 480;
    cam.fx = cam.fy = 320.0 / std::tan(30.0 * std::numbers::pi / 180.0);  // 60 degree HFOV
    cam.cx = 319.5;
    cam.cy = 239.5;
    cam.distortion = {-0.1, 0.0, 0.0, 0.0, 0.0};
    cam.mounting.height_m = 0.30;
    cam.mounting.pitch_rad = 15.0 * std::numbers::pi / 180.0;
    return cam;
}

int World::floor_material_at(double x, double y) const {
    for (auto it = floor_regions.rbegin(); it != floor_regions.rend(); ++it)
        if (x >= it->min_m.x() && x < it->max_m.x() && y >= it->min_m.y() && y < it->max_m.y())
            return it->material;
    return floor_material;
}

bool World::is_floor_material(int m) const {
    if (m == floor_material) return true;
    for (const FloorRegion& r : floor_regions)
        if (r.material == m) return true;
    return false;
}

int World::find_material(const std::string& material_name) const {
    for (std::size_t i = 0; i < materials.size(); ++i)
        if (materials[i].name == material_name) return static_cast<int>(i);
    return -1;
}

std::optional<WorldProblem> find_world_problem(const World& w) {
    const int n_materials = static_cast<int>(w.materials.size());
    auto bad_material = [&](int m) { return m < 0 || m >= n_materials; };
    // Finite and inside the world limit (kMaxWorldCoordinateM): the messages say "finite and
    // within +-500 m".
    auto finite2 = [](const Eigen::Vector2d& p) {
        return std::isfinite(p.x()) && std::isfinite(p.y()) &&
               std::abs(p.x()) <= kMaxWorldCoordinateM && std::abs(p.y()) <= kMaxWorldCoordinateM;
    };
    auto size_ok = [](double v) { return v <= kMaxWorldSizeM; };
    const std::string within = " (within +-" + std::to_string(int(kMaxWorldCoordinateM)) +
                               " m of the origin, the world limit)";
    const std::string at_most =
        "must be at most " + std::to_string(int(kMaxWorldSizeM)) + " m (the world limit)";

    if (w.materials.empty()) return WorldProblem{"materials", "the world defines no material"};
    for (const Material& m : w.materials) {
        const std::string item = "materials." + m.name;
        if (!finite_rgb(m.color) || !finite_rgb(m.color2))
            return WorldProblem{item, "colours must be three numbers in [0, 1]"};
        if (!(m.scale_m > 0.0) || !std::isfinite(m.scale_m))
            return WorldProblem{item, "scale must be a positive length in metres"};
        if (!(m.contrast >= 0.0 && m.contrast <= 1.0))
            return WorldProblem{item, "contrast must be in [0, 1]"};
        if (!(m.roughness >= 0.0 && m.roughness <= 1.0))
            return WorldProblem{item, "roughness must be in [0, 1]"};
        if (!(m.ir_reflectance <= 1.0) || !std::isfinite(m.ir_reflectance))
            return WorldProblem{item, "ir_reflectance must be in [0, 1] (or < 0: from colour)"};
    }
    if (w.materials.size() > 254)
        return WorldProblem{"materials", "at most 254 materials (the material image is 8-bit)"};
    if (const auto& k = w.rgbd_ir) {
        if (!(k->colour_margin_x >= 0.0 && k->colour_margin_x < 0.5 && k->colour_margin_y >= 0.0 &&
              k->colour_margin_y < 0.5))
            return WorldProblem{"rgbd_ir", "colour_margin must be in [0, 0.5) on each axis"};
        if (!(k->ir_gain > 0.0 && k->ir_gain < 1e6))
            return WorldProblem{"rgbd_ir", "ir_gain must be positive"};
        if (!(k->fan_sway_m >= 0.0 && k->fan_sway_m <= 1.0))
            return WorldProblem{"rgbd_ir", "fan_sway_m must be in [0, 1] m"};
        if (!(k->fan_falloff_m > 0.0 && k->fan_falloff_m <= 100.0))
            return WorldProblem{"rgbd_ir", "fan_falloff_m must be in (0, 100] m"};
        if (!(k->fan_patch_px >= 1.0 && k->fan_patch_px <= 1000.0))
            return WorldProblem{"rgbd_ir", "fan_patch_px must be in [1, 1000]"};
    }
    if (bad_material(w.floor_material)) return WorldProblem{"floor", "unknown floor material"};
    for (std::size_t i = 0; i < w.floor_regions.size(); ++i) {
        const FloorRegion& fr = w.floor_regions[i];
        const std::string item = indexed("regions", i);
        if (!finite2(fr.min_m) || !finite2(fr.max_m))
            return WorldProblem{item, "corners must be finite" + within};
        if (!(fr.min_m.x() < fr.max_m.x() && fr.min_m.y() < fr.max_m.y()))
            return WorldProblem{item, "min must be below max on both axes"};
        if (bad_material(fr.material)) return WorldProblem{item, "unknown material"};
    }

    std::vector<Prism> solids;  // boxes and cylinders, for the overlap check
    std::vector<std::string> solid_items;
    for (std::size_t i = 0; i < w.walls.size(); ++i) {
        const Wall& wall = w.walls[i];
        const std::string item = indexed("walls", i);
        if (!finite2(wall.from) || !finite2(wall.to))
            return WorldProblem{item, "end points must be finite" + within};
        if ((wall.to - wall.from).norm() < 0.01)
            return WorldProblem{item, "degenerate wall: its end points are less than 1 cm apart"};
        if (!(wall.height_m > 0.0)) return WorldProblem{item, "height must be positive"};
        if (!size_ok(wall.height_m)) return WorldProblem{item, "height " + at_most};
        if (!(wall.thickness_m >= 0.0 && wall.thickness_m < 2.0))
            return WorldProblem{item, "thickness must be in [0, 2) m"};
        if (bad_material(wall.material)) return WorldProblem{item, "unknown material"};
    }
    for (std::size_t i = 0; i < w.boxes.size(); ++i) {
        const Box& b = w.boxes[i];
        const std::string item = indexed("boxes", i);
        if (!finite2(b.center) || !std::isfinite(b.yaw_rad))
            return WorldProblem{item, "centre and yaw must be finite" + within};
        if (!(b.size_m.x() >= 0.005 && b.size_m.y() >= 0.005))
            return WorldProblem{item, "degenerate box: both sizes must be at least 5 mm"};
        if (!size_ok(b.size_m.x()) || !size_ok(b.size_m.y()) || !size_ok(b.height_m) ||
            !size_ok(b.z_min_m))
            return WorldProblem{item, "sizes, height and z_min " + at_most};
        if (!(b.height_m > 0.0)) return WorldProblem{item, "height must be positive"};
        if (!(b.z_min_m >= 0.0)) return WorldProblem{item, "z_min must not be below the floor"};
        if (bad_material(b.material)) return WorldProblem{item, "unknown material"};
        solids.push_back(to_prism(b));
        solid_items.push_back(item);
    }
    for (std::size_t i = 0; i < w.cylinders.size(); ++i) {
        const Cylinder& c = w.cylinders[i];
        const std::string item = indexed("cylinders", i);
        if (!finite2(c.center)) return WorldProblem{item, "centre must be finite" + within};
        if (!(c.radius_m >= 0.002))
            return WorldProblem{item, "degenerate cylinder: radius must be at least 2 mm"};
        if (!size_ok(c.radius_m) || !size_ok(c.height_m) || !size_ok(c.z_min_m))
            return WorldProblem{item, "radius, height and z_min " + at_most};
        if (!(c.height_m > 0.0)) return WorldProblem{item, "height must be positive"};
        if (!(c.z_min_m >= 0.0)) return WorldProblem{item, "z_min must not be below the floor"};
        if (bad_material(c.material)) return WorldProblem{item, "unknown material"};
        solids.push_back(to_prism(c));
        solid_items.push_back(item);
    }
    for (std::size_t i = 0; i < solids.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
            if (prisms_overlap(solids[i], solids[j]))
                return WorldProblem{solid_items[i], "overlaps " + solid_items[j]};
    for (std::size_t i = 0; i < w.lights.size(); ++i) {
        const PointLight& l = w.lights[i];
        const std::string item = indexed("lights", i);
        if (!finite2(l.position.head<2>()) || !std::isfinite(l.position.z()) ||
            l.position.z() <= 0.0 || !size_ok(l.position.z()))
            return WorldProblem{item, "position must be finite and above the floor" + within};
        if (!(l.intensity >= 0.0) || !(l.radius_m >= 0.0))
            return WorldProblem{item, "intensity and radius must not be negative"};
        if (!finite_rgb(l.color)) return WorldProblem{item, "colour must be in [0, 1]"};
    }
    if (!(w.ambient >= 0.0)) return WorldProblem{"ambient", "must not be negative"};
    if (w.ceiling_height_m && !(*w.ceiling_height_m > 0.0))
        return WorldProblem{"ceiling", "height must be positive"};
    if (w.ceiling_height_m && !size_ok(*w.ceiling_height_m))
        return WorldProblem{"ceiling", "height " + at_most};
    if (!finite2({w.start.x, w.start.y}) || !std::isfinite(w.start.theta))
        return WorldProblem{"start", "must be finite" + within};
    if (!(w.camera.mounting.height_m > 0.0))
        return WorldProblem{"camera", "is below the floor (height " +
                                          std::to_string(w.camera.mounting.height_m) + " m)"};
    if (w.ceiling_height_m && w.camera.mounting.height_m >= *w.ceiling_height_m)
        return WorldProblem{"camera", "is above the ceiling"};
    try {
        w.camera.validate();
    } catch (const std::invalid_argument& e) {
        return WorldProblem{"camera", e.what()};
    }
    try {
        w.render.validate();
    } catch (const std::invalid_argument& e) {
        // validate() prefixes its message with the item name already.
        std::string message = e.what();
        if (message.starts_with("render: ")) message.erase(0, 8);
        return WorldProblem{"render", message};
    }
    for (std::size_t i = 0; i < w.waypoints.size(); ++i)
        if (!finite2(w.waypoints[i]))
            return WorldProblem{indexed("waypoints", i), "must be finite" + within};
    return std::nullopt;
}

}  // namespace monoscan::sim

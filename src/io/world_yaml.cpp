#include "io/world_yaml.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "core/error.hpp"
#include "sim/builtin_worlds.hpp"

namespace monoscan::io {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// Reads YAML nodes into a World, remembering the line of every item so that problems found
/// later (sim::find_world_problem) can point at it.
class WorldReader {
  public:
    explicit WorldReader(std::string source) : source_(std::move(source)) {}

    [[noreturn]] void fail(const YAML::Node& node, const std::string& item,
                           const std::string& message) const {
        const int line = node.IsDefined() ? node.Mark().line + 1 : 0;
        throw Error(source_, line > 0 ? line : 0, item + ": " + message);
    }

    void only_keys(const YAML::Node& node, const std::string& item,
                   std::initializer_list<const char*> keys) const {
        if (!node.IsMap()) fail(node, item, "must be a map");
        const std::set<std::string> allowed(keys.begin(), keys.end());
        for (const auto& kv : node) {
            const std::string key = key_name(kv.first, item);
            if (!allowed.count(key)) fail(kv.first, item, "unknown key '" + key + "'");
        }
    }

    /// A key that is a map, a list or empty (YAML's `? ` keys) names nothing: refused here,
    /// not left to yaml-cpp's "bad conversion".
    std::string key_name(const YAML::Node& key, const std::string& item) const {
        if (!key.IsScalar()) fail(key, item, "a key is not a plain name");
        return key.Scalar();
    }

    double number(const YAML::Node& node, const std::string& item, const char* key) const {
        const YAML::Node v = node[key];
        try {
            const double x = v.as<double>();
            if (!std::isfinite(x)) fail(v, item, std::string(key) + " must be finite");
            return x;
        } catch (const YAML::Exception&) {
            fail(v.IsDefined() ? v : node, item, std::string(key) + " must be a number");
        }
    }
    double number_or(const YAML::Node& node, const std::string& item, const char* key,
                     double fallback) const {
        return node[key] ? number(node, item, key) : fallback;
    }
    std::vector<double> numbers(const YAML::Node& v, const std::string& item, const char* key,
                                std::size_t n) const {
        if (!v.IsSequence() || v.size() != n)
            fail(v, item,
                 std::string(key) + " must be a list of " + std::to_string(n) + " numbers");
        std::vector<double> out;
        for (const auto& e : v) {
            try {
                out.push_back(e.as<double>());
            } catch (const YAML::Exception&) {
                fail(e, item, std::string(key) + " must contain numbers");
            }
            if (!std::isfinite(out.back())) fail(e, item, std::string(key) + " must be finite");
        }
        return out;
    }
    Eigen::Vector2d vec2(const YAML::Node& node, const std::string& item, const char* key) const {
        if (!node[key]) fail(node, item, std::string("missing ") + key);
        const auto v = numbers(node[key], item, key, 2);
        return {v[0], v[1]};
    }
    sim::Rgb rgb(const YAML::Node& node, const std::string& item, const char* key,
                 const sim::Rgb& fallback) const {
        if (!node[key]) return fallback;
        const auto v = numbers(node[key], item, key, 3);
        return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
    }
    int material(const YAML::Node& node, const std::string& item, const sim::World& w) const {
        if (!node["material"]) fail(node, item, "missing material");
        const auto name = node["material"].as<std::string>();
        const int m = w.find_material(name);
        if (m < 0) fail(node["material"], item, "unknown material '" + name + "'");
        return m;
    }
    void remember(const std::string& item, const YAML::Node& node) {
        lines_[item] = node.Mark().line + 1;
    }
    int line_of(const std::string& item) const {
        const auto it = lines_.find(item);
        return it == lines_.end() ? 0 : it->second;
    }
    const std::string& source() const { return source_; }

  private:
    std::string source_;
    std::map<std::string, int> lines_;
};

void read_materials(WorldReader& r, const YAML::Node& node, sim::World& w) {
    if (!node || !node.IsMap()) r.fail(node, "materials", "must be a map of name: {type, ...}");
    for (const auto& kv : node) {
        sim::Material m;
        m.name = r.key_name(kv.first, "materials");
        const std::string item = "materials." + m.name;
        const YAML::Node& v = kv.second;
        r.only_keys(v, item,
                    {"type", "color", "color2", "scale", "contrast", "roughness", "vegetation",
                     "ir_reflectance"});
        if (!v["type"]) r.fail(v, item, "missing type");
        const auto type = v["type"].as<std::string>();
        const auto kind = sim::material_kind_from_name(type);
        if (!kind)
            r.fail(v["type"], item,
                   "unknown material type '" + type +
                       "' (carpet, wood, tiles, concrete, paint, wallpaper, grass, metal)");
        m.kind = *kind;
        m.color = r.rgb(v, item, "color", m.color);
        m.color2 = r.rgb(v, item, "color2", m.color2);
        m.scale_m = r.number_or(v, item, "scale", m.scale_m);
        m.contrast = r.number_or(v, item, "contrast", m.contrast);
        m.roughness = r.number_or(v, item, "roughness", m.roughness);
        m.ir_reflectance = r.number_or(v, item, "ir_reflectance", m.ir_reflectance);
        if (const YAML::Node veg = v["vegetation"]) {
            try {
                m.vegetation = veg.as<bool>();
            } catch (const YAML::Exception&) {
                r.fail(veg, item, "vegetation must be true or false");
            }
        }
        r.remember(item, kv.first);
        w.materials.push_back(m);
    }
}

void read_camera(WorldReader& r, const YAML::Node& v, CameraModel& cam) {
    const std::string item = "camera";
    r.only_keys(v, item,
                {"width", "height", "hfov_deg", "fx", "fy", "cx", "cy", "k1", "k2", "p1", "p2",
                 "k3", "height_m", "pitch_deg", "roll_deg", "yaw_deg", "x_m", "y_m"});
    cam.width = static_cast<int>(r.number_or(v, item, "width", cam.width));
    cam.height = static_cast<int>(r.number_or(v, item, "height", cam.height));
    if (v["width"] || v["height"]) {  // keep the default field of view at a new size
        cam.cx = 0.5 * cam.width - 0.5;
        cam.cy = 0.5 * cam.height - 0.5;
        cam.fx = cam.fy = 0.5 * cam.width / std::tan(30.0 * kDeg);
    }
    if (v["hfov_deg"]) {
        const double hfov = r.number(v, item, "hfov_deg");
        if (!(hfov > 1.0 && hfov < 179.0))
            r.fail(v["hfov_deg"], item, "hfov_deg must be in (1, 179)");
        cam.fx = cam.fy = 0.5 * cam.width / std::tan(0.5 * hfov * kDeg);
    }
    cam.fx = r.number_or(v, item, "fx", cam.fx);
    cam.fy = r.number_or(v, item, "fy", cam.fy);
    cam.cx = r.number_or(v, item, "cx", cam.cx);
    cam.cy = r.number_or(v, item, "cy", cam.cy);
    const char* dist[5] = {"k1", "k2", "p1", "p2", "k3"};
    for (std::size_t i = 0; i < 5; ++i)
        cam.distortion[i] = r.number_or(v, item, dist[i], cam.distortion[i]);
    cam.mounting.height_m = r.number_or(v, item, "height_m", cam.mounting.height_m);
    cam.mounting.pitch_rad =
        r.number_or(v, item, "pitch_deg", cam.mounting.pitch_rad / kDeg) * kDeg;
    cam.mounting.roll_rad = r.number_or(v, item, "roll_deg", cam.mounting.roll_rad / kDeg) * kDeg;
    cam.mounting.yaw_rad = r.number_or(v, item, "yaw_deg", cam.mounting.yaw_rad / kDeg) * kDeg;
    cam.mounting.x_m = r.number_or(v, item, "x_m", cam.mounting.x_m);
    cam.mounting.y_m = r.number_or(v, item, "y_m", cam.mounting.y_m);
}

void read_rgbd_ir(WorldReader& r, const YAML::Node& v, sim::RgbdIrSensor& k) {
    const std::string item = "rgbd_ir";
    if (!v.IsMap()) r.fail(v, item, "must be a map (rgbd_ir: {colour_margin: [x, y], ...})");
    r.only_keys(v, item,
                {"colour_margin", "ir_gain", "fan_sway_m", "fan_falloff_m", "fan_patch_px"});
    if (v["colour_margin"]) {
        const auto m = r.numbers(v["colour_margin"], item, "colour_margin", 2);
        k.colour_margin_x = m[0];
        k.colour_margin_y = m[1];
    }
    k.ir_gain = r.number_or(v, item, "ir_gain", k.ir_gain);
    k.fan_sway_m = r.number_or(v, item, "fan_sway_m", k.fan_sway_m);
    k.fan_falloff_m = r.number_or(v, item, "fan_falloff_m", k.fan_falloff_m);
    k.fan_patch_px = r.number_or(v, item, "fan_patch_px", k.fan_patch_px);
}

void read_render(WorldReader& r, const YAML::Node& v, sim::RenderConfig& c) {
    const std::string item = "render";
    r.only_keys(v, item,
                {"shadows", "vignetting", "auto_exposure", "exposure_target", "exposure_drift",
                 "exposure_period_s", "noise_read", "noise_shot", "blur_sigma_px",
                 "motion_blur_samples", "shutter_s", "jpeg_quality", "depth_min_m", "depth_max_m",
                 "range_max_m", "light_map_cell_m", "omni"});
    auto flag = [&](const char* key, bool& out) {
        if (!v[key]) return;
        try {
            out = v[key].as<bool>();
        } catch (const YAML::Exception&) {
            r.fail(v[key], item, std::string(key) + " must be true or false");
        }
    };
    flag("shadows", c.shadows);
    flag("auto_exposure", c.auto_exposure);
    c.vignetting = r.number_or(v, item, "vignetting", c.vignetting);
    c.exposure_target = r.number_or(v, item, "exposure_target", c.exposure_target);
    c.exposure_drift = r.number_or(v, item, "exposure_drift", c.exposure_drift);
    c.exposure_period_s = r.number_or(v, item, "exposure_period_s", c.exposure_period_s);
    c.noise_read = r.number_or(v, item, "noise_read", c.noise_read);
    c.noise_shot = r.number_or(v, item, "noise_shot", c.noise_shot);
    c.blur_sigma_px = r.number_or(v, item, "blur_sigma_px", c.blur_sigma_px);
    c.motion_blur_samples =
        static_cast<int>(r.number_or(v, item, "motion_blur_samples", c.motion_blur_samples));
    c.shutter_s = r.number_or(v, item, "shutter_s", c.shutter_s);
    c.jpeg_quality = static_cast<int>(r.number_or(v, item, "jpeg_quality", c.jpeg_quality));
    c.depth_min_m = r.number_or(v, item, "depth_min_m", c.depth_min_m);
    c.depth_max_m = r.number_or(v, item, "depth_max_m", c.depth_max_m);
    c.range_max_m = r.number_or(v, item, "range_max_m", c.range_max_m);
    c.light_map_cell_m = r.number_or(v, item, "light_map_cell_m", c.light_map_cell_m);
    if (const YAML::Node o = v["omni"]) {  // an omnidirectional camera (docs/worlds.md)
        const std::string omni_item = "render.omni";
        r.only_keys(
            o, omni_item,
            {"inner_radius_px", "outer_radius_px", "elevation_inner_deg", "elevation_outer_deg"});
        sim::OmniProjection p;
        p.inner_radius_px = r.number_or(o, omni_item, "inner_radius_px", p.inner_radius_px);
        p.outer_radius_px = r.number_or(o, omni_item, "outer_radius_px", p.outer_radius_px);
        p.elevation_inner_deg =
            r.number_or(o, omni_item, "elevation_inner_deg", p.elevation_inner_deg);
        p.elevation_outer_deg =
            r.number_or(o, omni_item, "elevation_outer_deg", p.elevation_outer_deg);
        c.omni = p;
    }
}

template <typename Fn>
void read_list(WorldReader& r, const YAML::Node& root, const char* key, const Fn& fn) {
    const YAML::Node list = root[key];
    if (!list) return;
    if (!list.IsSequence()) r.fail(list, key, "must be a list");
    for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string item = std::string(key) + "[" + std::to_string(i) + "]";
        r.remember(item, list[i]);
        fn(list[i], item);
    }
}

sim::World parse_node(WorldReader& r, const YAML::Node& root) {
    sim::World w;
    r.only_keys(root, "world",
                {"name", "description", "materials", "floor", "walls", "boxes", "cylinders",
                 "lights", "ceiling", "camera", "render", "start", "waypoints", "rgbd_ir"});
    w.name = root["name"] ? root["name"].as<std::string>() : std::string("unnamed");
    if (root["description"]) w.description = root["description"].as<std::string>();
    read_materials(r, root["materials"], w);
    const YAML::Node floor = root["floor"];
    if (!floor) r.fail(root, "floor", "missing (floor: {material: <name>})");
    r.only_keys(floor, "floor", {"material", "regions"});
    w.floor_material = r.material(floor, "floor", w);
    r.remember("floor", floor);
    // Patches of another covering (a carpet laid over part of the route).
    read_list(r, floor, "regions", [&](const YAML::Node& v, const std::string& item) {
        r.only_keys(v, item, {"min", "max", "material"});
        sim::FloorRegion fr;
        fr.min_m = r.vec2(v, item, "min");
        fr.max_m = r.vec2(v, item, "max");
        fr.material = r.material(v, item, w);
        w.floor_regions.push_back(fr);
    });

    read_list(r, root, "walls", [&](const YAML::Node& v, const std::string& item) {
        r.only_keys(v, item, {"from", "to", "height", "thickness", "material"});
        sim::Wall wall;
        wall.from = r.vec2(v, item, "from");
        wall.to = r.vec2(v, item, "to");
        wall.height_m = r.number_or(v, item, "height", wall.height_m);
        wall.thickness_m = r.number_or(v, item, "thickness", wall.thickness_m);
        wall.material = r.material(v, item, w);
        w.walls.push_back(wall);
    });
    read_list(r, root, "boxes", [&](const YAML::Node& v, const std::string& item) {
        r.only_keys(v, item, {"center", "size", "height", "yaw_deg", "z_min", "material"});
        sim::Box b;
        b.center = r.vec2(v, item, "center");
        b.size_m = r.vec2(v, item, "size");
        b.height_m = r.number_or(v, item, "height", b.height_m);
        b.yaw_rad = r.number_or(v, item, "yaw_deg", 0.0) * kDeg;
        b.z_min_m = r.number_or(v, item, "z_min", 0.0);
        b.material = r.material(v, item, w);
        w.boxes.push_back(b);
    });
    read_list(r, root, "cylinders", [&](const YAML::Node& v, const std::string& item) {
        r.only_keys(v, item, {"center", "radius", "height", "z_min", "material"});
        sim::Cylinder c;
        c.center = r.vec2(v, item, "center");
        c.radius_m = r.number(v, item, "radius");
        c.height_m = r.number_or(v, item, "height", c.height_m);
        c.z_min_m = r.number_or(v, item, "z_min", 0.0);
        c.material = r.material(v, item, w);
        w.cylinders.push_back(c);
    });
    if (const YAML::Node lights = root["lights"]) {
        r.only_keys(lights, "lights", {"ambient", "points"});
        w.ambient = r.number_or(lights, "lights", "ambient", w.ambient);
        r.remember("ambient", lights);
        read_list(r, lights, "points", [&](const YAML::Node& v, const std::string& item) {
            r.only_keys(v, item, {"position", "intensity", "radius", "color"});
            sim::PointLight l;
            if (!v["position"]) r.fail(v, item, "missing position");
            const auto p = r.numbers(v["position"], item, "position", 3);
            l.position = {p[0], p[1], p[2]};
            l.intensity = r.number_or(v, item, "intensity", l.intensity);
            l.radius_m = r.number_or(v, item, "radius", l.radius_m);
            l.color = r.rgb(v, item, "color", l.color);
            w.lights.push_back(l);
        });
        // find_world_problem names lights[i]; the reader registered them as points[i].
        for (std::size_t i = 0; i < w.lights.size(); ++i)
            if (lights["points"] && lights["points"][i])
                r.remember("lights[" + std::to_string(i) + "]", lights["points"][i]);
    }
    if (const YAML::Node c = root["ceiling"]) {
        r.only_keys(c, "ceiling", {"height", "color"});
        w.ceiling_height_m = r.number(c, "ceiling", "height");
        w.ceiling_color = r.rgb(c, "ceiling", "color", w.ceiling_color);
        r.remember("ceiling", c);
    }
    if (const YAML::Node c = root["camera"]) {
        read_camera(r, c, w.camera);
        r.remember("camera", c);
    }
    if (const YAML::Node c = root["render"]) {
        read_render(r, c, w.render);
        r.remember("render", c);
    }
    if (const YAML::Node k = root["rgbd_ir"]) {  // a Kinect v2-like sensor (docs/worlds.md)
        sim::RgbdIrSensor sensor;
        read_rgbd_ir(r, k, sensor);
        w.rgbd_ir = sensor;
        r.remember("rgbd_ir", k);
    }
    if (const YAML::Node s = root["start"]) {
        r.only_keys(s, "start", {"pose"});
        const auto p = r.numbers(s["pose"], "start", "pose", 3);
        w.start = Pose2(p[0], p[1], p[2] * kDeg);
        r.remember("start", s);
    }
    if (const YAML::Node wp = root["waypoints"]) {
        if (!wp.IsSequence()) r.fail(wp, "waypoints", "must be a list of [x, y]");
        for (std::size_t i = 0; i < wp.size(); ++i) {
            const std::string item = "waypoints[" + std::to_string(i) + "]";
            const auto p = r.numbers(wp[i], item, "point", 2);
            r.remember(item, wp[i]);
            w.waypoints.emplace_back(p[0], p[1]);
        }
    }
    if (auto problem = sim::find_world_problem(w))
        throw Error(r.source(), r.line_of(problem->item), problem->item + ": " + problem->message);
    return w;
}

}  // namespace

sim::World parse_world(std::string_view yaml, const std::string& source) {
    WorldReader reader(source);
    YAML::Node root;
    try {
        root = YAML::Load(std::string(yaml));
    } catch (const YAML::ParserException& e) {
        throw Error(source, e.mark.line + 1, "malformed YAML: " + e.msg);
    }
    if (!root.IsMap()) throw Error(source, 1, "a world file must be a YAML map");
    try {
        return parse_node(reader, root);
    } catch (const YAML::Exception& e) {
        throw Error(source, e.mark.line + 1, "bad value: " + e.msg);
    }
}

sim::World read_world_file(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path.string(), 0, "cannot open world file");
    std::stringstream text;
    text << in.rdbuf();
    return parse_world(text.str(), path.string());
}

sim::World load_world(const std::string& name_or_path) {
    if (const auto text = sim::builtin_world_yaml(name_or_path))
        return parse_world(*text, "worlds/" + name_or_path + ".yaml");
    const std::filesystem::path path(name_or_path);
    if (std::filesystem::exists(path)) return read_world_file(path);
    std::string names;
    for (const auto& n : sim::builtin_world_names()) names += (names.empty() ? "" : ", ") + n;
    throw Error(name_or_path, 0,
                "unknown world: not a built-in world (" + names + ") and no such file");
}

}  // namespace monoscan::io

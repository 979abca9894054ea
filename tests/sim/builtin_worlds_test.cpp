#include "sim/builtin_worlds.hpp"

#include <gtest/gtest.h>

#include "io/world_yaml.hpp"
#include "sim/renderer.hpp"

namespace monoscan::sim {
namespace {

TEST(BuiltinWorlds, TheFourShipped) {
    const auto names = builtin_world_names();
    for (const char* n : {"corridors", "hall", "lab", "playpen", "garden"})
        EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
    EXPECT_FALSE(builtin_world_yaml("atlantis"));
}

TEST(BuiltinWorlds, EachLoadsRendersAndHasAFloorLikeObstacle) {
    for (const auto& name : builtin_world_names()) {
        const World w = io::load_world(name);
        EXPECT_EQ(w.name, name);
        EXPECT_GE(w.waypoints.size(), 2u) << name;
        // Every world has an obstacle material close to the floor's colour and texture kind.
        const Material& floor = w.materials[static_cast<std::size_t>(w.floor_material)];
        bool floor_like = false;
        for (std::size_t i = 0; i < w.materials.size(); ++i) {
            if (static_cast<int>(i) == w.floor_material) continue;
            const Material& m = w.materials[i];
            float diff = 0.0f;
            for (int c = 0; c < 3; ++c)
                diff = std::max(diff, std::abs(m.color[c] - floor.color[c]));
            if (diff < 0.05f) floor_like = true;
        }
        EXPECT_TRUE(floor_like) << name;
        CameraModel cam = w.camera;
        cam.width = 80;
        cam.height = 60;
        cam.fx *= 0.125;
        cam.fy *= 0.125;
        cam.cx = 39.5;
        cam.cy = 29.5;
        RenderConfig rc = w.render;
        rc.parallel = false;
        rc.light_map_cell_m = 0.25;  // fast: shadows are not under test here
        rc.shadows = false;
        const Renderer r(w, cam, rc);
        EXPECT_FALSE(r.scene().in_collision({w.start.x, w.start.y}, 0.2, 0.5)) << name;
        for (const auto& p : w.waypoints)
            EXPECT_FALSE(r.scene().in_collision(p, 0.2, 0.5)) << name << " " << p.transpose();
        const RenderedFrame f = r.render(w.start, 0.0, 1);
        int floor_px = 0;
        for (auto m : f.mask.data) floor_px += m == Mask::kTraversable ? 1 : 0;
        EXPECT_GT(floor_px, 80 * 60 / 5) << name;
    }
}

}  // namespace
}  // namespace monoscan::sim

#include "sim/lighting.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "sim/random.hpp"
#include "sim/renderer.hpp"
#include "test_world.hpp"

namespace monoscan::sim {
namespace {

// A wall along x = 3 facing a light at the origin, 1.5 m up, and a tall post between them that
// hides the part of the wall around y = +1.5; the part around y = -1.5 is its mirror image.
World shadow_world() {
    World w;
    w.name = "shadow-test";
    w.materials = {testing::small_room().materials[1]};
    w.walls.push_back({{3.0, -2.2}, {3.0, 2.2}, 2.5, 0.1, 0});
    w.boxes.push_back({{1.5, 0.75}, {0.3, 0.3}, 0.0, 2.5, 0.0, 0});
    w.lights.push_back({{0.0, 0.0, 1.5}, 3.0, 0.05, {1, 1, 1}});
    w.ambient = 0.2;
    return w;
}

LightingConfig config(bool shadows) {
    LightingConfig c;
    c.shadows = shadows;
    c.cell_m = 0.1;  // coarse and fast: the tests look at points far from shadow edges
    c.parallel = false;
    return c;
}

TEST(Lighting, PointBehindAnOccluderIsDarkerThanTheSameSurfaceUnoccluded) {
    const Scene scene(shadow_world());
    const LightMaps maps(scene, config(true));
    const Eigen::Vector3d facing_light(-1, 0, 0);  // the wall's face toward the light
    const Eigen::Vector3d wall_x(3.0 - 0.05, 0, 0);
    const Eigen::Vector3d hidden = wall_x + Eigen::Vector3d(0, 1.5, 1.5);
    const Eigen::Vector3d open = wall_x + Eigen::Vector3d(0, -1.5, 1.5);
    ASSERT_TRUE(scene.occluded(hidden, scene.world().lights[0].position));
    ASSERT_FALSE(scene.occluded(open, scene.world().lights[0].position));
    const float e_hidden = maps.surface(0, Surface::kSide, hidden, facing_light).x();
    const float e_open = maps.surface(0, Surface::kSide, open, facing_light).x();
    EXPECT_GT(e_open, 0.2f);
    EXPECT_LT(e_hidden, 0.1f * e_open);
    // Without shadows the two mirror points get the same light.
    const LightMaps flat(scene, config(false));
    EXPECT_NEAR(flat.surface(0, Surface::kSide, hidden, facing_light).x(),
                flat.surface(0, Surface::kSide, open, facing_light).x(), 1e-3f * e_open);
    // The post's own faces: the side toward the light is lit, the far side is not.
    EXPECT_GT(maps.surface(1, Surface::kSide, {1.35, 0.75, 1.0}, {-1, 0, 0}).x(), 0.2f);
    EXPECT_EQ(maps.surface(1, Surface::kSide, {1.65, 0.75, 1.0}, {1, 0, 0}).x(), 0.0f);
}

TEST(Lighting, TheRenderedImageShowsTheShadowOnTheWall) {
    // The camera looks at the wall past the post; with fixed exposure and no noise the pixel of
    // the shadowed wall point is darker than the pixel of its unoccluded mirror point.
    World w = shadow_world();
    w.materials[0].contrast = 0.0;  // flat paint: only light differs
    RenderConfig rc;
    rc.parallel = false;
    rc.light_map_cell_m = 0.1;
    rc.auto_exposure = false;
    rc.noise_read = rc.noise_shot = rc.vignetting = rc.blur_sigma_px = 0.0;
    const Renderer renderer(w, testing::small_camera(), rc);
    const Pose2 T_world_robot(-1.5, 0.0, 0.0);
    const RenderedFrame f = renderer.render(T_world_robot, 0.0, 1);
    auto pixel_of = [&](const Eigen::Vector3d& p_world) {
        const Eigen::Vector2d xy = T_world_robot.inverse() * Eigen::Vector2d(p_world.head<2>());
        const Eigen::Vector3d p_robot(xy.x(), xy.y(), p_world.z());
        const auto px =
            renderer.camera().project(renderer.camera().T_robot_camera().inverse() * p_robot);
        EXPECT_TRUE(px && renderer.camera().contains(*px));
        const cv::Vec3b& v =
            f.image.at<cv::Vec3b>(static_cast<int>(px->y()), static_cast<int>(px->x()));
        return v[0] + v[1] + v[2];
    };
    const int hidden = pixel_of({2.95, 1.5, 0.5}), open = pixel_of({2.95, -1.5, 0.5});
    EXPECT_LT(hidden + 60, open) << hidden << " vs " << open;
}

TEST(Lighting, ATableTopShadowsTheFloorAndABoxUnderIt) {
    World w = shadow_world();
    w.walls.clear();
    w.boxes = {{{0.0, 0.0}, {1.0, 1.0}, 0.0, 0.03, 0.7, 0},  // table top under the light
               {{0.0, 0.0}, {0.2, 0.2}, 0.0, 0.2, 0.0, 0}};  // a low box under it
    w.lights[0].position = {0.0, 0.0, 2.0};
    const Scene scene(w);
    const LightMaps lit(scene, config(true)), flat(scene, config(false));
    const Eigen::Vector3d top(0.0, 0.0, 0.2);
    EXPECT_GT(flat.surface(1, Surface::kTop, top, {0, 0, 1}).x(), 0.5f);
    EXPECT_EQ(lit.surface(1, Surface::kTop, top, {0, 0, 1}).x(), 0.0f);
    EXPECT_LT(lit.floor(0.3, 0.0).x(), flat.floor(0.3, 0.0).x() - 0.5f);
    // The table top itself is lit from above, and its underside only by ambient light.
    EXPECT_GT(lit.surface(0, Surface::kTop, {0.2, 0.2, 0.73}, {0, 0, 1}).x(), 0.5f);
    EXPECT_EQ(lit.surface(0, Surface::kBottom, {0.2, 0.2, 0.7}, {0, 0, -1}).x(), 0.0f);
}

TEST(Lighting, MapsMatchTheDirectReferenceAwayFromShadowEdges) {
    // Without shadows the light field is smooth, so bilinear look-ups between nodes must agree
    // with direct_irradiance() at random points of every face kind.
    const Scene scene(testing::small_room());
    const LightMaps maps(scene, config(false));
    Rng rng(5);
    int checked = 0;
    for (int prism = 0; prism < static_cast<int>(scene.prisms().size()); ++prism) {
        const Prism& p = scene.prisms()[static_cast<std::size_t>(prism)];
        for (int k = 0; k < 20; ++k) {
            // A random point on the side (circle) or on a random rectangle face, mid-height.
            const double z = p.z_min + (0.1 + 0.8 * rng.uniform()) * (p.z_max - p.z_min);
            Eigen::Vector2d n2, xy;
            if (p.shape == Prism::Shape::kCircle) {
                const double a = 6.283185307 * rng.uniform();
                n2 = {std::cos(a), std::sin(a)};
                xy = p.center + p.half.x() * n2;
            } else {
                const Eigen::Vector2d ax = p.axis, ay(-ax.y(), ax.x());
                const int face = static_cast<int>(rng.uniform() * 4.0) % 4;
                const double s = 2.0 * rng.uniform() - 1.0, sign = face % 2 ? -1.0 : 1.0;
                n2 = face < 2 ? sign * ax : sign * ay;
                xy = face < 2 ? p.center + n2 * p.half.x() + ay * (s * p.half.y())
                              : p.center + n2 * p.half.y() + ax * (s * p.half.x());
            }
            const Eigen::Vector3d point(xy.x(), xy.y(), z), normal(n2.x(), n2.y(), 0.0);
            const Eigen::Vector3f ref = direct_irradiance(scene, point, normal, false);
            const Eigen::Vector3f got = maps.surface(prism, Surface::kSide, point, normal);
            EXPECT_NEAR(got.x(), ref.x(), 0.03f * ref.x() + 0.01f) << "prism " << prism;
            ++checked;
        }
        const Eigen::Vector3d top(p.center.x(), p.center.y(), p.z_max);
        EXPECT_NEAR(maps.surface(prism, Surface::kTop, top, {0, 0, 1}).x(),
                    direct_irradiance(scene, top, {0, 0, 1}, false).x(), 0.02f);
    }
    EXPECT_GT(checked, 100);
}

TEST(Lighting, BadConfigNamesTheField) {
    const Scene scene(testing::small_room());
    LightingConfig c;
    c.cell_m = 0.0;
    try {
        const LightMaps maps(scene, c);
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("cell_m"), std::string::npos);
    }
}

}  // namespace
}  // namespace monoscan::sim

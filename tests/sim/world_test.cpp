#include "sim/world.hpp"

#include <gtest/gtest.h>

#include "test_world.hpp"

namespace monoscan::sim {
namespace {

TEST(World, SmallRoomIsValid) { EXPECT_FALSE(find_world_problem(testing::small_room())); }

TEST(World, MaterialNamesRoundTrip) {
    for (const char* name :
         {"carpet", "wood", "tiles", "concrete", "paint", "wallpaper", "grass", "metal"}) {
        const auto kind = material_kind_from_name(name);
        ASSERT_TRUE(kind) << name;
        EXPECT_STREQ(material_kind_name(*kind), name);
    }
    EXPECT_FALSE(material_kind_from_name("marble"));
}

TEST(World, DefaultCameraIsASixtyDegreeWebcam) {
    const CameraModel cam = World::default_camera();
    EXPECT_EQ(cam.width, 640);
    EXPECT_EQ(cam.height, 480);
    EXPECT_NEAR(2.0 * std::atan(320.0 / cam.fx) * 180.0 / M_PI, 60.0, 1e-9);
    EXPECT_DOUBLE_EQ(cam.distortion[0], -0.1);
    EXPECT_DOUBLE_EQ(cam.mounting.height_m, 0.3);
}

struct BadCase {
    const char* name;
    void (*spoil)(World&);
    const char* item;
    const char* words;
};

class WorldProblems : public ::testing::TestWithParam<BadCase> {};

TEST_P(WorldProblems, NameTheItem) {
    World w = testing::small_room();
    GetParam().spoil(w);
    const auto problem = find_world_problem(w);
    ASSERT_TRUE(problem);
    EXPECT_EQ(problem->item, GetParam().item);
    EXPECT_NE(problem->message.find(GetParam().words), std::string::npos) << problem->message;
}

INSTANTIATE_TEST_SUITE_P(
    Bad, WorldProblems,
    ::testing::Values(
        BadCase{"degenerate_wall", [](World& w) { w.walls[2].to = w.walls[2].from; }, "walls[2]",
                "degenerate"},
        BadCase{"overlapping_boxes", [](World& w) { w.boxes[1].center = w.boxes[0].center; },
                "boxes[1]", "overlaps boxes[0]"},
        BadCase{"box_over_cylinder", [](World& w) { w.cylinders[0].center = w.boxes[0].center; },
                "cylinders[0]", "overlaps boxes[0]"},
        BadCase{"camera_below_floor", [](World& w) { w.camera.mounting.height_m = -0.1; }, "camera",
                "below the floor"},
        BadCase{"unknown_material", [](World& w) { w.boxes[0].material = 7; }, "boxes[0]",
                "unknown material"},
        BadCase{"zero_radius", [](World& w) { w.cylinders[1].radius_m = 0.0; }, "cylinders[1]",
                "degenerate"},
        BadCase{"light_under_floor", [](World& w) { w.lights[0].position.z() = -1.0; }, "lights[0]",
                "above the floor"},
        BadCase{"bad_render", [](World& w) { w.render.vignetting = 2.0; }, "render", "vignetting"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(World, StackedBoxesDoNotOverlap) {
    World w = testing::small_room();
    Box top = w.boxes[0];
    top.z_min_m = w.boxes[0].height_m;  // resting on the first box
    w.boxes.push_back(top);
    EXPECT_FALSE(find_world_problem(w));
}

TEST(RenderConfig, ValidateNamesTheField) {
    RenderConfig c;
    c.jpeg_quality = 101;
    try {
        c.validate();
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("jpeg_quality"), std::string::npos);
    }
}

}  // namespace
}  // namespace monoscan::sim

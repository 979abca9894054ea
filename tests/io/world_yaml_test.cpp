#include "io/world_yaml.hpp"

#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "io_test_util.hpp"
#include "sim/builtin_worlds.hpp"

namespace monoscan::io {
namespace {

const char* kMinimal = R"(name: tiny
materials:
  rug: {type: carpet, color: [0.3, 0.3, 0.3], scale: 0.1}
  paint: {type: paint, color: [0.7, 0.7, 0.7]}
floor: {material: rug}
walls:
  - {from: [0, 0], to: [4, 0], height: 2.0, material: paint}
boxes:
  - {center: [2, 2], size: [0.5, 0.5], height: 0.4, yaw_deg: 30, material: paint}
  - {center: [3, 2], size: [0.5, 0.5], height: 0.4, material: rug}
cylinders:
  - {center: [1, 3], radius: 0.015, height: 0.45, material: paint}
lights:
  ambient: 0.2
  points:
    - {position: [2, 2, 2.5], intensity: 3}
camera: {height_m: 0.4, pitch_deg: 10, width: 320, height: 240}
render: {shadows: false, jpeg_quality: 80}
start: {pose: [0.5, 0.5, 90]}
waypoints: [[0.5, 0.5], [3, 0.5]]
)";

/// The error message thrown by parsing `yaml`.
std::string error_of(const std::string& yaml) {
    try {
        parse_world(yaml, "w.yaml");
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
}

TEST(WorldYaml, ParsesEveryPart) {
    const sim::World w = parse_world(kMinimal, "w.yaml");
    EXPECT_EQ(w.name, "tiny");
    ASSERT_EQ(w.materials.size(), 2u);
    EXPECT_EQ(w.materials[0].kind, sim::MaterialKind::kCarpet);
    EXPECT_EQ(w.floor_material, 0);
    ASSERT_EQ(w.walls.size(), 1u);
    ASSERT_EQ(w.boxes.size(), 2u);
    EXPECT_NEAR(w.boxes[0].yaw_rad, M_PI / 6, 1e-12);
    EXPECT_EQ(w.boxes[1].material, 0);
    ASSERT_EQ(w.cylinders.size(), 1u);
    EXPECT_DOUBLE_EQ(w.cylinders[0].radius_m, 0.015);
    ASSERT_EQ(w.lights.size(), 1u);
    EXPECT_DOUBLE_EQ(w.ambient, 0.2);
    EXPECT_DOUBLE_EQ(w.camera.mounting.height_m, 0.4);
    EXPECT_EQ(w.camera.width, 320);
    EXPECT_NEAR(2.0 * std::atan(160.0 / w.camera.fx), M_PI / 3, 1e-9);  // 60 degrees kept
    EXPECT_FALSE(w.render.shadows);
    EXPECT_EQ(w.render.jpeg_quality, 80);
    EXPECT_NEAR(w.start.theta, M_PI / 2, 1e-12);
    EXPECT_EQ(w.waypoints.size(), 2u);
}

TEST(WorldYaml, ErrorsNameFileLineAndItem) {
    EXPECT_EQ(
        error_of(replace(kMinimal, "height: 0.4, material: rug", "height: 0.4, material: oak")),
        "w.yaml:10: boxes[1]: unknown material 'oak'");
    EXPECT_THAT(error_of(replace(kMinimal, "type: paint", "type: marble")),
                ::testing::StartsWith("w.yaml:4: materials.paint: unknown mater"));
    EXPECT_EQ(error_of(replace(kMinimal, "to: [4, 0]", "to: [0, 0]")),
              "w.yaml:7: walls[0]: degenerate wall: its end points are less than 1 cm apart");
    EXPECT_EQ(error_of(replace(kMinimal, "center: [3, 2]", "center: [2.3, 2]")),
              "w.yaml:10: boxes[1]: overlaps boxes[0]");
    EXPECT_THAT(error_of(replace(kMinimal, "height_m: 0.4", "height_m: -0.2")),
                ::testing::StartsWith("w.yaml:17: camera: is below the flo"));
    EXPECT_EQ(error_of(replace(kMinimal, "yaw_deg: 30", "yaw: 30")),
              "w.yaml:9: boxes[0]: unknown key 'yaw'");
    EXPECT_EQ(error_of(replace(kMinimal, "radius: 0.015", "radius: thin")),
              "w.yaml:12: cylinders[0]: radius must be a number");
    EXPECT_NE(error_of("name: [unclosed").find("w.yaml:"), std::string::npos);
    // Keys that are lists (YAML's `? ` keys): one line at the key, not yaml-cpp's conversion.
    EXPECT_EQ(error_of(replace(kMinimal, "  paint: {type", "  ? [paint]\n  : {type")),
              "w.yaml:4: materials: a key is not a plain name");
    EXPECT_EQ(error_of(replace(kMinimal, "yaw_deg: 30", "? [yaw]\n    : 30")),
              "w.yaml:9: boxes[0]: a key is not a plain name");
    EXPECT_NE(error_of(replace(kMinimal, "floor: {material: rug}", "")).find("floor"),
              std::string::npos);
}

TEST(WorldYaml, ReadsAnOmnidirectionalCamera) {
    EXPECT_FALSE(parse_world(kMinimal, "w.yaml").render.omni);
    const sim::World w =
        parse_world(replace(kMinimal, "jpeg_quality: 80}",
                            "jpeg_quality: 80, omni: {inner_radius_px: 20, outer_radius_px: 110, "
                            "elevation_inner_deg: -70}}"),
                    "w.yaml");
    ASSERT_TRUE(w.render.omni);
    EXPECT_DOUBLE_EQ(w.render.omni->inner_radius_px, 20.0);
    EXPECT_DOUBLE_EQ(w.render.omni->outer_radius_px, 110.0);
    EXPECT_DOUBLE_EQ(w.render.omni->elevation_inner_deg, -70.0);
    EXPECT_DOUBLE_EQ(w.render.omni->elevation_outer_deg, sim::OmniProjection{}.elevation_outer_deg);
    EXPECT_EQ(error_of(replace(kMinimal, "jpeg_quality: 80}", "omni: {radius: 3}}")),
              "w.yaml:18: render.omni: unknown key 'radius'");
    EXPECT_THAT(error_of(replace(kMinimal, "jpeg_quality: 80}",
                                 "omni: {inner_radius_px: 90, outer_radius_px: 50}}")),
                ::testing::HasSubstr("omni.inner_radius_px/outer_radius_px"));
}

TEST(WorldYaml, LoadsBuiltinsByNameAndFilesByPath) {
    for (const auto& name : sim::builtin_world_names()) EXPECT_NO_THROW(load_world(name)) << name;
    const auto dir = testing::scratch_dir();
    testing::write_text(dir / "tiny.yaml", kMinimal);
    EXPECT_EQ(load_world((dir / "tiny.yaml").string()).name, "tiny");
    try {
        load_world("atlantis");
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("atlantis"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("lab"), std::string::npos);
    }
}

}  // namespace
}  // namespace monoscan::io

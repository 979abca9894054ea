#include "sim/rgbd_ir.hpp"

#include <cmath>
#include <cstdint>
#include <stdexcept>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "io/world_yaml.hpp"
#include "sim/renderer.hpp"

namespace monoscan::sim {
namespace {

World two_materials() {
    World w;
    Material lawn;
    lawn.name = "lawn";
    Material grass;
    grass.name = "tall_grass";
    grass.vegetation = true;
    Material rock;
    rock.name = "rock";
    w.materials = {lawn, grass, rock};
    w.floor_material = 0;
    return w;
}

TEST(RgbdIr, ColourFieldOfViewFromTheMargins) {
    RgbdIrSensor s;
    s.colour_margin_x = 0.1;
    s.colour_margin_y = 0.25;
    EXPECT_EQ(colour_fov(s, {320, 240}), cv::Rect(32, 60, 256, 120));
    cv::Mat image(4, 4, CV_8UC3, cv::Scalar::all(200));
    black_outside(image, cv::Rect(1, 1, 2, 2));
    EXPECT_EQ(image.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 0));
    EXPECT_EQ(image.at<cv::Vec3b>(1, 1), cv::Vec3b(200, 200, 200));
}

TEST(RgbdIr, FloorAndVegetationAreTraversableOtherMaterialsNot) {
    const World w = two_materials();
    cv::Mat material = (cv::Mat_<std::uint8_t>(1, 4) << 0, 1, 2, 3);
    const cv::Mat t = traversable_truth(material, w);
    EXPECT_EQ(t.at<std::uint8_t>(0, 0), 128);
    EXPECT_EQ(t.at<std::uint8_t>(0, 1), 255);  // lawn (the floor)
    EXPECT_EQ(t.at<std::uint8_t>(0, 2), 255);  // tall grass
    EXPECT_EQ(t.at<std::uint8_t>(0, 3), 0);    // rock
    material.at<std::uint8_t>(0, 0) = 9;
    EXPECT_THROW((void)traversable_truth(material, w), std::invalid_argument);
}

TEST(RgbdIr, VegetationMovesUnderTheFanRigidMaterialOnlyByNoise) {
    const World w = two_materials();
    RgbdIrSensor s;
    cv::Mat depth(60, 60, CV_16UC1, cv::Scalar(1000));
    cv::Mat material(60, 60, CV_8UC1, cv::Scalar(3));  // rock
    material(cv::Rect(0, 0, 30, 60)).setTo(2);         // tall grass on the left
    depth(cv::Rect(30, 0, 30, 30)).setTo(3000);        // farther rock
    depth.at<std::uint16_t>(59, 59) = 0;               // a hole
    const cv::Mat on = fan_depth(depth, material, w, s, 7);
    EXPECT_EQ(cv::countNonZero(on != fan_depth(depth, material, w, s, 7)), 0);  // seeded
    EXPECT_GT(cv::countNonZero(on != fan_depth(depth, material, w, s, 8)), 0);
    EXPECT_EQ(on.at<std::uint16_t>(59, 59), 0);
    // Near grass: every patch moves by at least half the envelope minus the noise.
    const double envelope_mm = s.fan_sway_m * std::exp(-1.0 / s.fan_falloff_m) * 1000.0;
    cv::Mat diff;
    cv::absdiff(on, depth, diff);
    double min_grass = 0, max_rock = 0;
    cv::minMaxLoc(diff(cv::Rect(0, 0, 30, 60)), &min_grass);
    cv::minMaxLoc(diff(cv::Rect(30, 30, 30, 29)), nullptr, &max_rock);
    EXPECT_GT(min_grass, 0.5 * envelope_mm - 10.0);
    EXPECT_LT(max_rock, 10.0);  // 1 m: noise sigma about 1.6 mm
}

TEST(RgbdIr, GardenRendersInfraredAndMaterialsOthersDoNot) {
    const World garden = io::load_world("garden");
    ASSERT_TRUE(garden.rgbd_ir);
    CameraModel cam = garden.camera;
    RenderConfig rc = garden.render;
    rc.parallel = false;
    rc.shadows = false;
    rc.light_map_cell_m = 0.25;
    const Renderer r(garden, cam, rc);
    const RenderedFrame f = r.render(garden.start, 0.0, 3);
    ASSERT_EQ(f.infrared.type(), CV_16UC1);
    ASSERT_EQ(f.material.type(), CV_8UC1);
    // The material image agrees with the mask: the floor's material exactly where it is floor.
    const auto floor_id = static_cast<std::uint8_t>(garden.floor_material + 1);
    int agree = 0;
    for (int v = 0; v < f.material.rows; ++v)
        for (int u = 0; u < f.material.cols; ++u)
            agree += (f.material.at<std::uint8_t>(v, u) == floor_id) ==
                             (f.mask.at(v, u) == Mask::kTraversable)
                         ? 1
                         : 0;
    EXPECT_EQ(agree, f.material.rows * f.material.cols);
    // Active IR falls off with distance: near floor (bottom rows) is brighter than far floor.
    const double near = cv::mean(f.infrared.row(f.infrared.rows - 2))[0];
    const double far = cv::mean(f.infrared.row(f.infrared.rows / 2))[0];
    EXPECT_GT(near, 1.5 * far);

    const World lab = io::load_world("lab");
    CameraModel small = lab.camera;
    small.width = 80;
    small.height = 60;
    small.fx *= 0.125;
    small.fy *= 0.125;
    small.cx = 39.5;
    small.cy = 29.5;
    RenderConfig lrc = lab.render;
    lrc.parallel = false;
    lrc.shadows = false;
    lrc.light_map_cell_m = 0.25;
    const Renderer lr(lab, small, lrc);
    EXPECT_TRUE(lr.render(lab.start, 0.0, 1).infrared.empty());
}

}  // namespace
}  // namespace monoscan::sim

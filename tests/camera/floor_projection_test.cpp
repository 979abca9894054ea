#include "camera/floor_projection.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace monoscan::camera {
namespace {

TEST(FloorProjection, PixelFloorPixelRoundTrip) {
    CameraModel cam;
    cam.mounting.height_m = 0.25;
    cam.mounting.pitch_rad = 15 * std::numbers::pi / 180;
    cam.mounting.roll_rad = 0.02;
    cam.distortion = {-0.2, 0.05, 0.0, 0.0, 0.0};
    int hits = 0;
    for (int v = 0; v < cam.height; v += 20)
        for (int u = 0; u < cam.width; u += 20) {
            const auto floor = pixel_to_floor(cam, {u, v});
            if (!floor) continue;
            ++hits;
            const auto back = floor_to_pixel(cam, *floor);
            ASSERT_TRUE(back.has_value());
            EXPECT_LT((*back - Eigen::Vector2d(u, v)).norm(), 1e-6);
        }
    EXPECT_GT(hits, 300);
}

TEST(FloorProjection, LevelCameraCentreRowIsHorizon) {
    CameraModel cam;  // level: the principal row looks at the horizon
    EXPECT_FALSE(pixel_to_floor(cam, {cam.cx, cam.cy - 1}).has_value());
    const auto below = pixel_to_floor(cam, {cam.cx, cam.cy + 50});
    ASSERT_TRUE(below.has_value());
    // Similar triangles: range = height * fy / (row - cy).
    EXPECT_NEAR(below->x(), cam.mounting.height_m * cam.fy / 50.0, 1e-9);
    EXPECT_NEAR(below->y(), 0.0, 1e-9);
}

}  // namespace
}  // namespace monoscan::camera

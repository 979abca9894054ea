#include "camera/ipm.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <opencv2/imgproc.hpp>

#include "camera/floor_projection.hpp"
#include "camera/range_model.hpp"
#include "core/units.hpp"

namespace monoscan::camera {
namespace {

CameraModel distorted_tilted_camera() {
    CameraModel cam;
    cam.fx = 530, cam.fy = 528, cam.cx = 322, cam.cy = 241;
    cam.distortion = {-0.2, 0.05, 0.001, -0.0005, 0.01};
    cam.mounting.height_m = 0.4;
    cam.mounting.pitch_rad = 14 * kDeg;
    cam.mounting.roll_rad = 3 * kDeg;
    return cam;
}

TEST(Ipm, FloorPointsRoundTripWithinATenthOfAPixel) {
    const CameraModel cam = distorted_tilted_camera();
    int n = 0;
    for (int v = 0; v < cam.height; v += 7)
        for (int u = 0; u < cam.width; u += 7) {
            const auto f = pixel_to_floor(cam, {u, v});
            if (!f) continue;
            const auto back = floor_to_pixel(cam, *f);
            ASSERT_TRUE(back);
            ASSERT_LT((*back - Eigen::Vector2d(u, v)).norm(), 0.1);
            ++n;
        }
    EXPECT_GT(n, 2000);
}

TEST(Ipm, HorizonSeparatesFloorFromSky) {
    const CameraModel cam = distorted_tilted_camera();
    for (double u : {0.0, 160.0, 322.0, 639.0}) {
        const auto h = horizon_row(cam, u);
        ASSERT_TRUE(h) << u;
        EXPECT_TRUE(pixel_to_floor(cam, {u, *h + 0.05}).has_value()) << u;
        EXPECT_FALSE(pixel_to_floor(cam, {u, *h - 0.05}).has_value()) << u;
    }
    CameraModel level;  // pinhole, pitch 0: the horizon is the principal row
    EXPECT_NEAR(*horizon_row(level, level.cx), level.cy, 1e-6);
}

TEST(Ipm, HomographyMatchesProjectionWithoutDistortion) {
    CameraModel cam = distorted_tilted_camera();
    cam.distortion = {};
    const cv::Matx33d H = floor_homography(cam);
    for (double x : {0.6, 1.5, 4.0})
        for (double y : {-1.0, 0.0, 0.7}) {
            const cv::Vec3d p = H * cv::Vec3d(x, y, 1.0);
            const auto px = floor_to_pixel(cam, {x, y});
            ASSERT_TRUE(px);
            EXPECT_NEAR(p[0] / p[2], px->x(), 1e-6);
            EXPECT_NEAR(p[1] / p[2], px->y(), 1e-6);
        }
}

TEST(Ipm, BirdsEyeViewPutsFloorMarksWhereTheyAre) {
    const CameraModel cam = distorted_tilted_camera();
    // A bright dot painted on the floor at (1.5, 0.3) in the camera image.
    cv::Mat image(cam.height, cam.width, CV_8UC1, cv::Scalar(0));
    const auto px = floor_to_pixel(cam, {1.5, 0.3});
    ASSERT_TRUE(px);
    cv::circle(
        image,
        cv::Point(static_cast<int>(std::lround(px->x())), static_cast<int>(std::lround(px->y()))),
        3, cv::Scalar(255), -1);
    BirdsEyeConfig cfg;
    cfg.metres_per_pixel = 0.02;
    const BirdsEyeView view(cam, cfg);
    cv::Mat top;
    view.apply(image, top);
    EXPECT_EQ(top.size(), view.size());
    cv::Point max_loc;
    cv::minMaxLoc(top, nullptr, nullptr, nullptr, &max_loc);
    const Eigen::Vector2d at = view.floor_point(max_loc.x, max_loc.y);
    EXPECT_NEAR(at.x(), 1.5, 0.05);
    EXPECT_NEAR(at.y(), 0.3, 0.05);
    const Eigen::Vector2d back = view.pixel_of(at);
    EXPECT_NEAR(back.x(), max_loc.x, 1e-9);
    EXPECT_NEAR(back.y(), max_loc.y, 1e-9);
    EXPECT_THROW(BirdsEyeView(cam, BirdsEyeConfig{0.0}), std::invalid_argument);
}

TEST(Ipm, RangeTableAndCutoff) {
    CameraModel cam;  // level pinhole: D = h fy / (v - cy), footprint ~ D^2 / (h fy)
    cam.mounting.height_m = 0.3;
    const auto table = range_table(cam, cam.cx, 1.0);
    ASSERT_FALSE(table.empty());
    EXPECT_EQ(table.front().row, cam.height - 1);
    for (std::size_t i = 1; i < table.size(); ++i) {
        EXPECT_GT(table[i].range_m, table[i - 1].range_m);
        EXPECT_GE(table[i].sigma_m, table[i - 1].sigma_m);
    }
    EXPECT_GT(table.back().row, cam.cy);
    const auto cutoff = cutoff_range(cam, cam.cx, 0.05);
    ASSERT_TRUE(cutoff);
    EXPECT_NEAR(*cutoff, std::sqrt(0.05 * 0.3 * cam.fy), 0.02 * *cutoff);
    EXPECT_FALSE(cutoff_range(cam, cam.cx, 1e-5).has_value());  // the bottom pixel is larger
    EXPECT_THROW(cutoff_range(cam, cam.cx, 0.0), std::invalid_argument);
}

TEST(Ipm, CameraLookingAboveTheHorizonSeesNoFloor) {
    CameraModel cam;
    cam.mounting.pitch_rad = -40 * kDeg;  // looking up: every row is above the horizon
    EXPECT_TRUE(range_table(cam, cam.cx).empty());
    EXPECT_FALSE(cutoff_range(cam, cam.cx, 0.05).has_value());
    const cv::Mat coords = floor_coordinates(cam);
    EXPECT_TRUE(std::isnan(coords.at<cv::Vec2f>(cam.height - 1, 0)[0]));
}

TEST(Ipm, FloorCoordinatesMatchPixelToFloor) {
    CameraModel cam = distorted_tilted_camera();
    cam.width = 64, cam.height = 48, cam.fx = cam.fy = 53, cam.cx = 31.5, cam.cy = 23.5;
    const cv::Mat coords = floor_coordinates(cam);
    for (int v = 0; v < cam.height; v += 5)
        for (int u = 0; u < cam.width; u += 5) {
            const auto f = pixel_to_floor(cam, {u, v});
            const cv::Vec2f c = coords.at<cv::Vec2f>(v, u);
            if (!f) {
                EXPECT_TRUE(std::isnan(c[0]));
                continue;
            }
            EXPECT_NEAR(c[0], f->x(), 1e-4 * (1 + f->x()));
            EXPECT_NEAR(c[1], f->y(), 1e-4 * (1 + std::abs(f->y())));
        }
}

}  // namespace
}  // namespace monoscan::camera

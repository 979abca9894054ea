// Motion blur (Maier et al. V-B: the humanoid's camera blurs while it walks) and floor regions
// (Fig. 7: a carpet laid over part of the route), by property.
#include <cmath>
#include <cstdio>
#include <vector>
#include "core/mask.hpp"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/renderer.hpp"
#include "sim/world.hpp"
#include "test_world.hpp"

namespace monoscan::sim {
namespace {

RenderConfig blur_config(int samples) {
    RenderConfig c;
    c.parallel = false;
    c.light_map_cell_m = 0.08;
    c.auto_exposure = false;  // the same exposure for every frame, so only the blur differs
    c.exposure_drift = 0.0;
    c.noise_read = 0.0;
    c.noise_shot = 0.0;
    c.motion_blur_samples = samples;
    return c;
}

/// Mean absolute difference of neighbouring grey pixels along x (dx) or y.
double mean_gradient(const cv::Mat& bgr, bool along_x) {
    cv::Mat grey, g;
    cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
    grey.convertTo(grey, CV_32F);
    cv::Sobel(grey, g, CV_32F, along_x ? 1 : 0, along_x ? 0 : 1, 3);
    return cv::mean(cv::abs(g))[0];
}

const Pose2 kPose(1.5, 2.4, -0.1);

TEST(MotionBlur, AStillRobotGivesTheUnblurredImage) {
    const Renderer sharp(testing::small_room(), testing::small_camera(), blur_config(0));
    const Renderer blurred(testing::small_room(), testing::small_camera(), blur_config(8));
    const RenderedFrame a = sharp.render(kPose, 0.0, 3);
    const RenderedFrame b = blurred.render(kPose, 0.0, 3, &kPose);  // shutter opened here too
    cv::Mat diff;
    cv::absdiff(a.image, b.image, diff);
    double max_diff = 0.0;
    cv::minMaxLoc(diff.reshape(1), nullptr, &max_diff);
    EXPECT_LE(max_diff, 1.0);  // float rounding of the average of eight equal images
}

TEST(MotionBlur, BlurGrowsWithSpeedAndFollowsTheImageMotion) {
    // A turn in place moves the image sideways by about fx * dtheta pixels: horizontal detail
    // is smeared, more the faster the turn, while vertical detail stays (not a fixed kernel).
    const Renderer r(testing::small_room(), testing::small_camera(), blur_config(12));
    const double fx = r.camera().fx;
    std::vector<double> gx, gy;
    for (const double image_motion_px : {0.0, 3.0, 10.0}) {
        const Pose2 open(kPose.x, kPose.y, kPose.theta + image_motion_px / fx);
        const RenderedFrame f = r.render(kPose, 0.0, 3, &open);
        gx.push_back(mean_gradient(f.image, true));
        gy.push_back(mean_gradient(f.image, false));
        std::printf("%4.1f px of image motion: mean |d/dx| %.2f, |d/dy| %.2f\n", image_motion_px,
                    gx.back(), gy.back());
    }
    EXPECT_LT(gx[1], gx[0]);
    EXPECT_LT(gx[2], gx[1]);
    EXPECT_LT(gx[2], 0.85 * gx[0]);
    // Horizontal detail is lost faster than vertical detail (the blur is along the motion).
    EXPECT_LT(gx[2] / gx[0], gy[2] / gy[0] - 0.05);
}

TEST(MotionBlur, DrivingForwardBlursLessThanTurningAtTheSameShutter) {
    // 0.3 m/s for 30 ms is 9 mm: the image barely moves; 0.8 rad/s for 30 ms is 6.6 px at
    // this 160 px camera.
    const Renderer r(testing::small_room(), testing::small_camera(), blur_config(12));
    const RenderedFrame still = r.render(kPose, 0.0, 3, &kPose);
    const Pose2 drive_open(kPose.x - 0.009 * std::cos(kPose.theta),
                           kPose.y - 0.009 * std::sin(kPose.theta), kPose.theta);
    const Pose2 turn_open(kPose.x, kPose.y, kPose.theta - 0.8 * 0.03);
    const double g0 = mean_gradient(still.image, true);
    const double g_drive = mean_gradient(r.render(kPose, 0.0, 3, &drive_open).image, true);
    const double g_turn = mean_gradient(r.render(kPose, 0.0, 3, &turn_open).image, true);
    EXPECT_GT(g_drive, 0.95 * g0);
    EXPECT_LT(g_turn, g_drive);
}

TEST(FloorRegions, ACarpetRegionChangesTheFloorColourButStaysFloor) {
    World w = testing::small_room();
    Material rug{"rug", MaterialKind::kCarpet, {0.1f, 0.2f, 0.5f}, {0.3f, 0.4f, 0.6f}, 0.1, 0.3,
                 1.0};
    w.materials.push_back(rug);
    const Renderer plain(w, testing::small_camera(), blur_config(0));
    w.floor_regions.push_back({{0.0, 0.0}, {6.0, 5.0}, static_cast<int>(w.materials.size()) - 1});
    ASSERT_FALSE(find_world_problem(w).has_value());
    EXPECT_EQ(w.floor_material_at(1.0, 1.0), w.floor_regions[0].material);
    EXPECT_EQ(w.floor_material_at(7.0, 1.0), w.floor_material);
    EXPECT_TRUE(w.is_floor_material(w.floor_regions[0].material));
    const Renderer carpeted(w, testing::small_camera(), blur_config(0));
    const RenderedFrame a = plain.render(kPose, 0.0, 3);
    const RenderedFrame b = carpeted.render(kPose, 0.0, 3);
    int floor_px = 0, bluer = 0;
    for (int v = 0; v < a.mask.height; ++v)
        for (int u = 0; u < a.mask.width; ++u) {
            ASSERT_EQ(a.mask.at(v, u), b.mask.at(v, u));  // the same geometry and labels
            if (a.mask.at(v, u) != Mask::kTraversable) continue;
            ++floor_px;
            const cv::Vec3b pa = a.image.at<cv::Vec3b>(v, u), pb = b.image.at<cv::Vec3b>(v, u);
            if (pb[0] - pb[2] > pa[0] - pa[2] + 20) ++bluer;  // BGR: blue minus red
        }
    ASSERT_GT(floor_px, 1000);
    EXPECT_GT(bluer, floor_px * 9 / 10);
}

TEST(FloorRegions, BadRegionsAreNamed) {
    World w = testing::small_room();
    w.floor_regions.push_back({{2.0, 0.0}, {1.0, 5.0}, 0});
    auto p = find_world_problem(w);
    ASSERT_TRUE(p.has_value());
    EXPECT_EQ(p->item, "regions[0]");
    w.floor_regions[0] = {{0.0, 0.0}, {1.0, 1.0}, 99};
    p = find_world_problem(w);
    ASSERT_TRUE(p.has_value());
    EXPECT_EQ(p->message, "unknown material");
}

}  // namespace
}  // namespace monoscan::sim

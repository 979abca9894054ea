#include "drive/camera_scans.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "test_worlds.hpp"

namespace monoscan::drive {
namespace {

TEST(ScaledCamera, KeepsTheFieldOfView) {
    const CameraModel cam = sim::World::default_camera();
    const CameraModel small = scaled_camera(cam, 160, 120);
    EXPECT_EQ(small.width, 160);
    EXPECT_EQ(small.height, 120);
    // The image edges (pixel edge -0.5 and width - 0.5) map to the same normalised coordinates.
    EXPECT_NEAR((-0.5 - small.cx) / small.fx, (-0.5 - cam.cx) / cam.fx, 1e-12);
    EXPECT_NEAR((159.5 - small.cx) / small.fx, (639.5 - cam.cx) / cam.fx, 1e-12);
    EXPECT_NEAR((119.5 - small.cy) / small.fy, (479.5 - cam.cy) / cam.fy, 1e-12);
    EXPECT_NO_THROW(small.validate());
    EXPECT_THROW(scaled_camera(cam, 4, 120), std::invalid_argument);
}

// Facing a wall 1.45 m ahead (inner face at x = 5.95), each beam's truth range is the floor
// distance to the wall along its bearing.
TEST(TruthScanSource, RangesFollowTheCameraGeometry) {
    const sim::World world = testing::empty_room(6.0);
    const sim::Renderer renderer(world, sim::testing::small_camera(), world.render);
    TruthScanSource source(renderer, 16, scan::ScanConfig{});
    const RangeScan& scan = source.scan(Pose2(4.5, 3.0, 0.0), 0.0);
    ASSERT_EQ(scan.size(), 16u);
    for (std::size_t i = 0; i < scan.size(); ++i) {
        ASSERT_TRUE(scan.is_hit(i)) << i;
        EXPECT_NEAR(scan.ranges[i], 1.45 / std::cos(scan.angle(i)), 0.08) << i;
    }
    EXPECT_GE(source.last_scan_ms(), 0.0);
}

// PixelLaser trained on a few frames of a plain room (painted walls on carpet) finds the walls:
// its scans agree with the truth scans at the same poses on most beams.
TEST(CameraScanSource, AgreesWithTheTruthOnMostBeams) {
    const sim::World world = testing::empty_room(5.0);
    const sim::Renderer renderer(world, scaled_camera(world.camera, 320, 240), world.render);
    const std::vector<Pose2> train_poses = {{2.5, 2.5, 0.0}, {1.5, 1.5, 1.6}, {3.5, 3.0, 3.0}};
    std::vector<pipeline::LabelledFrame> frames;
    for (std::size_t i = 0; i < train_poses.size(); ++i) {
        const sim::RenderedFrame f = renderer.render(train_poses[i], 0.0, i + 1);
        frames.push_back({f.image, f.boundary_row});
    }
    const pipeline::PixelLaserModel model =
        pipeline::train_pixellaser(frames, pipeline::PixelLaserConfig{}, 1);
    CameraScanSource camera(renderer, model, 24, 7);
    TruthScanSource truth(renderer, 24, scan::ScanConfig{});
    int agree = 0, total = 0;
    for (const Pose2& p : {Pose2(3.0, 2.0, 0.3), Pose2(1.5, 2.0, -2.0)}) {
        const RangeScan& t = truth.scan(p, 0.0);
        const RangeScan c = camera.scan(p, 0.0);
        ASSERT_EQ(c.size(), t.size());
        EXPECT_DOUBLE_EQ(c.angle_min, t.angle_min);
        EXPECT_DOUBLE_EQ(c.angle_increment, t.angle_increment);
        for (std::size_t i = 0; i < t.size(); ++i) {
            ++total;
            const bool both_free = t.is_free(i) && c.is_free(i);
            const bool close = t.is_hit(i) && c.is_hit(i) &&
                               std::abs(c.ranges[i] - t.ranges[i]) < 0.15 * t.ranges[i] + 0.05;
            agree += both_free || close;
        }
        EXPECT_GT(camera.last_scan_ms(), 0.0);
    }
    EXPECT_GE(agree, 0.8 * total) << agree << " of " << total;
}

TEST(CameraScanSource, RejectsAModelOfAnotherImageSize) {
    sim::World world = testing::empty_room(4.0);
    const sim::Renderer renderer(world, sim::testing::small_camera(), world.render);
    const sim::RenderedFrame f = renderer.render(world.start, 0.0, 1);
    pipeline::PixelLaserModel model =
        pipeline::train_pixellaser({{f.image, f.boundary_row}}, pipeline::PixelLaserConfig{}, 1);
    model.image_width = 320;
    model.image_height = 240;
    EXPECT_THROW(CameraScanSource(renderer, model, 16, 1), std::invalid_argument);
    model.image_width = 160;
    model.image_height = 120;
    EXPECT_THROW(CameraScanSource(renderer, model, -1, 1), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::drive

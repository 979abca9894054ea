#include "pipeline/flood_scanner.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "../segment/floor_scene.hpp"
#include "camera/ipm.hpp"

namespace monoscan::pipeline {
namespace {

using testing::render_room;
using testing::room_camera;
using testing::wall_ahead;

TEST(FloodScanner, RangesOfAWallAheadAndTheCutFromTheCamera) {
    const CameraModel cam = room_camera();
    FloodScannerConfig config;
    config.cell_m = 0.2;  // cut well beyond the wall
    FloodScanner scanner(config, cam);
    EXPECT_NEAR(scanner.range_max_m(),
                std::min(5.0, *camera::cutoff_range(cam, cam.cx, config.cell_m)), 1e-9);
    const auto frame = render_room(cam, {wall_ahead(1.5)}, {70, 90, 120}, 20, 1);
    const FloodScanResult& r = scanner.scan(frame.bgr, 2.5);
    ASSERT_EQ(r.scan.size(), static_cast<std::size_t>(cam.width));
    EXPECT_EQ(r.scan.stamp, 2.5);
    int near = 0;
    for (std::size_t i = 0; i < r.scan.size(); ++i) {
        // The wall x = 1.5: range = 1.5 / cos(bearing).
        const double expected = 1.5 / std::cos(r.scan.angle(i));
        near += std::abs(r.scan.ranges[i] - expected) < 0.05;
        EXPECT_TRUE(std::isfinite(r.scan.sigmas[i]));
    }
    EXPECT_GT(near, 0.95 * cam.width);
    EXPECT_FALSE(r.walls.segments.empty());
}

TEST(FloodScanner, ABlindFrameIsAllNaNNeverFree) {
    const CameraModel cam = room_camera();
    FloodScanner scanner({}, cam);
    const cv::Mat black(cam.height, cam.width, CV_8UC3, cv::Scalar(1, 1, 1));
    const FloodScanResult& r = scanner.scan(black, 0.0);
    EXPECT_EQ(r.status, segment::FloodStatus::kBlind);
    EXPECT_EQ(r.unknown_beams, cam.width);
    for (float v : r.scan.ranges) EXPECT_TRUE(std::isnan(v));
    EXPECT_TRUE(r.walls.segments.empty());
}

TEST(FloodScanner, LeakingColumnsAreNaNNotInfinite) {
    const CameraModel cam = room_camera();
    FloodScannerConfig config;
    config.cell_m = 0.2;  // no beam of this room is beyond the cut
    FloodScanner scanner(config, cam);
    // The left wall has the floor's colour: the fill climbs it above the horizon.
    std::vector<testing::RoomWall> walls = {wall_ahead(1.5),
                                            {Eigen::Vector2d(0, 1), 0.6, {70, 90, 120}}};
    const auto frame = render_room(cam, walls, {70, 90, 120}, 0, 2);
    const FloodScanResult& r = scanner.scan(frame.bgr, 0.0);
    EXPECT_EQ(r.status, segment::FloodStatus::kLeak);
    EXPECT_GT(r.unknown_beams, 0);
    // Nothing here is free to range_max, but the leak's fringe: a column beside the flagged
    // ones where the fill climbed the wall without reaching the horizon (a known limit of the
    // horizon guard, docs/flood.md). Infinite beams only there, within 3 beams of a NaN one.
    int nan = 0;
    for (std::size_t i = 0; i < r.scan.size(); ++i) {
        nan += std::isnan(r.scan.ranges[i]);
        if (!std::isinf(r.scan.ranges[i])) continue;
        bool beside = false;
        for (std::size_t j = (i >= 3 ? i - 3 : 0); j < std::min(r.scan.size(), i + 4); ++j)
            beside = beside || std::isnan(r.scan.ranges[j]);
        EXPECT_TRUE(beside) << "beam " << i;
    }
    EXPECT_EQ(nan, r.unknown_beams);
}

}  // namespace
}  // namespace monoscan::pipeline

#include "segment/wall_segments.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "floor_scene.hpp"
#include "segment/flood_fill_floor.hpp"

namespace monoscan::segment {
namespace {

constexpr double kDegW = std::numbers::pi / 180.0;

// Direction modulo pi, in [-pi/2, pi/2).
double undirected(double a) {
    double d = std::fmod(a, std::numbers::pi);
    if (d < -std::numbers::pi / 2) d += std::numbers::pi;
    if (d >= std::numbers::pi / 2) d -= std::numbers::pi;
    return d;
}

TEST(FitWall, PointsOnALineGiveItsDirectionAndExtent) {
    std::vector<Eigen::Vector2d> pts;
    for (int k = 0; k <= 10; ++k) pts.emplace_back(1.0 + 0.1 * k, 2.0 + 0.05 * k);
    const WallSegment s = fit_wall(pts);
    EXPECT_NEAR(s.angle(), std::atan2(0.05, 0.1), 1e-9);
    EXPECT_NEAR(s.length(), std::hypot(1.0, 0.5), 1e-9);
    EXPECT_NEAR((s.a - pts.front()).norm(), 0.0, 1e-9);
    // Order does not change the line (property).
    std::reverse(pts.begin(), pts.end());
    EXPECT_NEAR(undirected(fit_wall(pts).angle() - s.angle()), 0.0, 1e-9);
}

TEST(WallsFromContour, ContourOfFewerThanThreePointsHasNoWalls) {
    const CameraModel cam = testing::room_camera();
    const WallResult r = walls_from_contour({{3, 4}, {5, 6}}, cam, {}, {});
    EXPECT_EQ(r.status, WallStatus::kContourTooShort);
    EXPECT_TRUE(r.segments.empty());
    EXPECT_EQ(walls_from_contour({}, cam, {}, {}).status, WallStatus::kContourTooShort);
}

// The wall 2 m ahead, turned by yaw: one segment on its line with its direction.
class WallAhead : public ::testing::TestWithParam<double> {};

TEST_P(WallAhead, TheFloorContourGivesTheWallsLineInMetres) {
    const double yaw = GetParam() * kDegW;
    const CameraModel cam = testing::room_camera();
    FloodFillFloor flood({}, cam);
    const auto frame =
        testing::render_room(cam, {testing::wall_ahead(2.0, yaw)}, {70, 90, 120}, 20, 7);
    const FloodFillResult& f = flood.segment(frame.bgr);
    const WallResult r = walls_from_contour(f.contour, cam, f.column_unknown, {});
    ASSERT_EQ(r.status, WallStatus::kOk);
    ASSERT_GE(r.segments.size(), 1u);
    const WallSegment* longest = &r.segments.front();
    for (const auto& s : r.segments)
        if (s.length() > longest->length()) longest = &s;
    // The wall's direction is the normal turned a quarter.
    EXPECT_NEAR(undirected(longest->angle() - (yaw + std::numbers::pi / 2)), 0.0, 1.0 * kDegW);
    const Eigen::Vector2d n(std::cos(yaw), std::sin(yaw));
    EXPECT_NEAR(n.dot(longest->a), 2.0, 0.06);
    EXPECT_NEAR(n.dot(longest->b), 2.0, 0.06);
    EXPECT_GT(longest->length(), 1.0);
}
INSTANTIATE_TEST_SUITE_P(Yaws, WallAhead, ::testing::Values(0.0, 10.0, -20.0));

TEST(WallsFromContour, AShortThresholdKeepsWhatALongOneDrops) {
    const CameraModel cam = testing::room_camera();
    FloodFillFloor flood({}, cam);
    const auto frame = testing::render_room(cam, {testing::wall_ahead(2.0)}, {70, 90, 120}, 20, 8);
    const FloodFillResult& f = flood.segment(frame.bgr);
    WallConfig c;
    c.min_length_m = 0.3;
    const auto some = walls_from_contour(f.contour, cam, f.column_unknown, c);
    c.min_length_m = 50.0;
    const auto none = walls_from_contour(f.contour, cam, f.column_unknown, c);
    EXPECT_FALSE(some.segments.empty());
    EXPECT_TRUE(none.segments.empty());
}

// A scan of a square room (4 x 4 m, robot at (1, 1.5) turned 20 deg) with a 0.3 m box.
RangeScan square_room_scan(double noise_m, unsigned seed) {
    RangeScan s;
    s.angle_min = -std::numbers::pi / 2;
    s.angle_increment = std::numbers::pi / 360;
    s.range_max = 8.0;
    std::mt19937 rng(seed);
    std::normal_distribution<double> n(0.0, noise_m);
    const double theta = 20 * kDegW, px = 1.0, py = 1.5;
    for (int i = 0; i <= 360; ++i) {
        const double a = theta + s.angle(static_cast<std::size_t>(i));
        const double dx = std::cos(a), dy = std::sin(a);
        double t = 1e9;
        if (dx > 0) t = std::min(t, (4 - px) / dx);
        if (dx < 0) t = std::min(t, -px / dx);
        if (dy > 0) t = std::min(t, (4 - py) / dy);
        if (dy < 0) t = std::min(t, -py / dy);
        // The box: the square [2.5, 2.8] x [2.0, 2.3] seen as its west face x = 2.5.
        if (dx > 0) {
            const double tb = (2.5 - px) / dx, yb = py + tb * dy;
            if (yb >= 2.0 && yb <= 2.3) t = std::min(t, tb);
        }
        s.ranges.push_back(static_cast<float>(t + n(rng)));
    }
    return s;
}

TEST(WallsFromScan, TheWallsOfASquareRoomAndNotTheBox) {
    const RangeScan scan = square_room_scan(0.01, 3);
    const WallResult r = walls_from_scan(scan, {});
    ASSERT_EQ(r.status, WallStatus::kOk);
    ASSERT_GE(r.segments.size(), 3u);
    for (const auto& s : r.segments) {
        // In the world every wall is axis-aligned: robot-frame direction + 20 deg.
        const double d = undirected(2 * (s.angle() + 20 * kDegW)) / 2;  // modulo a quarter
        EXPECT_NEAR(d, 0.0, 1.0 * kDegW) << s.a.transpose() << " -> " << s.b.transpose();
        EXPECT_GE(s.length(), WallConfig{}.min_length_m);
    }
}

TEST(WallsFromScan, TooFewHitsHaveNoWalls) {
    RangeScan s;
    s.angle_increment = 0.01;
    s.range_max = 5;
    s.ranges = {1.0f, INFINITY, NAN, 2.0f};
    EXPECT_EQ(walls_from_scan(s, {}).status, WallStatus::kContourTooShort);
}

TEST(WallConfig, ValidateNamesTheField) {
    WallConfig c;
    c.epsilon_px = -1;
    try {
        c.validate();
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("epsilon_px"), std::string::npos);
    }
}

}  // namespace
}  // namespace monoscan::segment

#include "segment/flood_fill_floor.hpp"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "floor_scene.hpp"
#include "segment/mask_boundary.hpp"

namespace monoscan::segment {
namespace {

using testing::render_room;
using testing::room_camera;
using testing::RoomWall;
using testing::wall_ahead;

const cv::Vec3b kCarpet{70, 90, 120};

// Share of columns whose boundary is within tol rows of the truth (both known).
double share_within(const std::vector<float>& found, const std::vector<float>& truth, float tol) {
    int n = 0, ok = 0;
    for (std::size_t c = 0; c < truth.size(); ++c) {
        if (std::isnan(truth[c])) continue;
        ++n;
        ok += !std::isnan(found[c]) && std::abs(found[c] - truth[c]) <= tol;
    }
    return n ? double(ok) / n : 0.0;
}

// A room: a wall 2 m ahead and side walls 1.2 m to either side.
std::vector<RoomWall> room() {
    return {wall_ahead(2.0),
            {Eigen::Vector2d(0, 1), 1.2, {150, 160, 170}},
            {Eigen::Vector2d(0, -1), 1.2, {190, 170, 160}}};
}

TEST(FloodFillFloor, FindsTheFloorOfARenderedRoomToTheRow) {
    const CameraModel cam = room_camera();
    FloodFillFloor flood({}, cam);
    const auto frame = render_room(cam, room(), kCarpet, 25, 1);
    const FloodFillResult& r = flood.segment(frame.bgr);
    EXPECT_EQ(r.status, FloodStatus::kOk);
    EXPECT_EQ(r.unknown_columns, 0);
    EXPECT_GT(r.canny_high, r.canny_low);
    const auto rows = boundary_from_mask(r.floor);
    EXPECT_GT(share_within(rows, frame.boundary, 1.0f), 0.95);
    EXPECT_GE(r.contour.size(), 3u);
}

TEST(FloodFillFloor, AFullSizeFrameIsSegmentedAtHalfSizeAndScaledBack) {
    const CameraModel cam = room_camera(640, 480);
    FloodFillFloor flood({}, cam);
    EXPECT_EQ(flood.scale(), 2);
    const auto frame = render_room(cam, room(), kCarpet, 25, 11);
    const FloodFillResult& r = flood.segment(frame.bgr);
    ASSERT_EQ(r.floor.width, 640);
    ASSERT_EQ(r.column_unknown.size(), 640u);
    EXPECT_EQ(r.status, FloodStatus::kOk);
    // Half resolution: the boundary to within two full-size rows.
    EXPECT_GT(share_within(boundary_from_mask(r.floor), frame.boundary, 2.0f), 0.95);
    for (const cv::Point& p : r.contour) {
        EXPECT_GE(p.x, 0);
        EXPECT_LT(p.x, 640);
        EXPECT_LT(p.y, 480);
    }
    FloodFillConfig full;
    full.work_width_px = 0;  // never scaled
    EXPECT_EQ(FloodFillFloor(full, cam).scale(), 1);
}

TEST(FloodFillFloor, CannyThresholdsFollowTheFrameNotFixedNumbers) {
    const CameraModel cam = room_camera();
    FloodFillFloor quiet({}, cam), loud({}, cam);
    const auto a = render_room(cam, room(), kCarpet, 10, 2);
    const auto b = render_room(cam, room(), kCarpet, 40, 2);
    const double ha = quiet.segment(a.bgr).canny_high, hb = loud.segment(b.bgr).canny_high;
    EXPECT_GT(hb, ha);  // a rougher floor raises the threshold
    // ... and the rough floor is still segmented.
    EXPECT_GT(share_within(boundary_from_mask(loud.last().floor), b.boundary, 1.0f), 0.9);
}

TEST(FloodFillFloor, ABlackFrameIsBlindNotFree) {
    const CameraModel cam = room_camera();
    FloodFillFloor flood({}, cam);
    const cv::Mat black(cam.height, cam.width, CV_8UC3, cv::Scalar(2, 2, 2));
    const FloodFillResult& r = flood.segment(black);
    EXPECT_EQ(r.status, FloodStatus::kBlind);
    EXPECT_EQ(r.unknown_columns, cam.width);
    cv::Mat p;
    flood.classify(black, p);
    EXPECT_EQ(cv::countNonZero(p == p), 0);  // every pixel NaN (unknown)
    for (float row : boundary_from_mask(r.floor)) EXPECT_TRUE(std::isnan(row));
}

TEST(FloodFillFloor, ADarkFrameIsBrightenedAndStillSegmented) {
    const CameraModel cam = room_camera();
    FloodFillFloor flood({}, cam);
    const auto bright = render_room(cam, room(), kCarpet, 25, 3);
    flood.segment(bright.bgr);  // learns the seed
    const auto dark = render_room(cam, room(), kCarpet, 25, 4, 0.3);
    const FloodFillResult& r = flood.segment(dark.bgr);
    EXPECT_GT(r.gain, 1.5);
    EXPECT_NE(r.status, FloodStatus::kBlind);
    EXPECT_GT(share_within(boundary_from_mask(r.floor), dark.boundary, 2.0f), 0.9);
    // Darker still, beyond the gain: blind.
    const auto black = render_room(cam, room(), kCarpet, 25, 4, 0.04);
    EXPECT_EQ(flood.segment(black.bgr).status, FloodStatus::kBlind);
}

TEST(FloodFillFloor, AFrameWithoutEdgesIsFlaggedAboveTheHorizonNotFree) {
    const CameraModel cam = room_camera();
    FloodFillFloor flood({}, cam);
    const cv::Mat flat(cam.height, cam.width, CV_8UC3, cv::Scalar(90, 100, 110));
    const FloodFillResult& r = flood.segment(flat);
    EXPECT_EQ(r.status, FloodStatus::kNoEdges);
    EXPECT_EQ(r.edge_pixels, 0);
    // The fill runs to the horizon everywhere: every column is a leak, unknown.
    EXPECT_EQ(r.unknown_columns, cam.width);
}

TEST(FloodFillFloor, ALeakThroughAGapFlagsOnlyTheLeakingColumns) {
    const CameraModel cam = room_camera();
    FloodFillFloor flood({}, cam);
    // The left wall, 0.6 m away, has the floor's colour: no edge separates them there.
    std::vector<RoomWall> walls = room();
    walls[1].offset = 0.6;
    walls[1].colour = kCarpet;
    const auto frame = render_room(cam, walls, kCarpet, 0, 5);
    const FloodFillResult& r = flood.segment(frame.bgr);
    EXPECT_EQ(r.status, FloodStatus::kLeak);
    EXPECT_GT(r.unknown_columns, 0);
    EXPECT_LT(r.unknown_columns, cam.width / 2);
    // Flagged columns are unknown from top to bottom; the left of the image holds them.
    int left = 0;
    for (int c = 0; c < cam.width; ++c)
        if (r.column_unknown[c]) {
            EXPECT_EQ(r.floor.at(cam.height - 1, c), Mask::kUnknown);
            left += c < cam.width / 2;
        }
    EXPECT_EQ(left, r.unknown_columns);
    // The other columns still find the wall ahead.
    const auto rows = boundary_from_mask(r.floor);
    int near = 0, known = 0;
    for (int c = cam.width / 2; c < cam.width; ++c) {
        if (std::isnan(frame.boundary[c])) continue;
        ++known;
        near += std::abs(rows[c] - frame.boundary[c]) <= 1.0f;
    }
    EXPECT_GT(near, 0.9 * known);
}

TEST(FloodFillFloor, NoFloorInFrontAfterLearningIsReportedNotGuessed) {
    const CameraModel cam = room_camera();
    FloodFillFloor flood({}, cam);
    for (unsigned k = 0; k < 5; ++k)
        flood.segment(render_room(cam, room(), kCarpet, 25, 10 + k).bgr);
    // A reddish box fills the bottom of the image: not the learned floor.
    auto frame = render_room(cam, room(), kCarpet, 25, 20);
    frame.bgr(cv::Rect(0, cam.height / 2, cam.width, cam.height / 2))
        .setTo(cv::Scalar(40, 60, 160));
    const FloodFillResult& r = flood.segment(frame.bgr);
    EXPECT_EQ(r.status, FloodStatus::kNoFloorInFront);
    EXPECT_EQ(r.unknown_columns, cam.width);
}

TEST(FloodFillFloor, TheSeedAdaptsToSlowLightChangesButNotToAnotherFloor) {
    const CameraModel cam = room_camera();
    FloodFillFloor flood({}, cam);
    double scale = 1.0;
    for (unsigned k = 0; k < 40; ++k, scale *= 0.98) {  // the light fades by 2 % a frame
        const auto f = render_room(cam, room(), kCarpet, 20, 30 + k, scale);
        EXPECT_NE(flood.segment(f.bgr).status, FloodStatus::kNoFloorInFront) << "frame " << k;
    }
    EXPECT_LT(flood.seed_colour().value()[2], 0.7 * 120);  // it followed the light
    const auto other = render_room(cam, room(), cv::Vec3b(120, 90, 60), 20, 99, scale);
    EXPECT_EQ(flood.segment(other.bgr).status, FloodStatus::kNoFloorInFront);
}

TEST(FloodFillFloor, ClassifyIsTheMaskAsProbability) {
    const CameraModel cam = room_camera();
    FloodFillFloor flood({}, cam);
    const auto frame = render_room(cam, room(), kCarpet, 25, 6);
    cv::Mat p;
    flood.classify(frame.bgr, p);
    ASSERT_EQ(p.type(), CV_32FC1);
    EXPECT_EQ(boundary_from_probability(p), boundary_from_mask(flood.last().floor));
    EXPECT_EQ(flood.name(), "flood");
}

TEST(FloodFillFloor, RejectsBadInputAndConfig) {
    const CameraModel cam = room_camera();
    FloodFillFloor flood({}, cam);
    EXPECT_THROW(flood.segment(cv::Mat(10, 10, CV_8UC3)), std::invalid_argument);
    EXPECT_THROW(flood.segment(cv::Mat(cam.height, cam.width, CV_8UC1)), std::invalid_argument);
    FloodFillConfig bad;
    bad.fill_range = 0;
    try {
        FloodFillFloor f(bad, cam);
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("fill_range"), std::string::npos);
    }
    CameraModel up = cam;
    up.mounting.pitch_rad = -0.6;  // looks up: the patch in front sees no floor
    EXPECT_THROW(FloodFillFloor({}, up), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::segment

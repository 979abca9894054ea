#include "pipeline/selfsup_online.hpp"

#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace monoscan::pipeline {
namespace {

/// A 160x120 camera 0.4 m up, 20 deg down; frames with a red wall above row `split` and a blue
/// floor below it (drawn directly, so the floor/obstacle split is known per pixel).
CameraModel camera() {
    CameraModel c;
    c.width = 160;
    c.height = 120;
    c.fx = c.fy = 130;
    c.cx = 79.5;
    c.cy = 59.5;
    c.mounting.height_m = 0.4;
    c.mounting.pitch_rad = 20.0 * M_PI / 180.0;
    return c;
}

cv::Mat frame(int split, cv::Scalar floor_bgr = {200, 110, 40}, int seed = 1) {
    cv::Mat m(120, 160, CV_8UC3, cv::Scalar(40, 40, 190));
    m.rowRange(split, 120).setTo(floor_bgr);
    cv::Mat noise(m.size(), CV_8UC3);
    cv::RNG(static_cast<std::uint64_t>(seed)).fill(noise, cv::RNG::NORMAL, 0, 8);
    return m + noise;
}

Mask mask(int split) {
    Mask m(160, 120, Mask::kTraversable);
    for (int v = 0; v < split; ++v)
        for (int u = 0; u < 160; ++u) m.at(v, u) = Mask::kObstacle;
    return m;
}

LabelSource from_masks(int split, int* calls) {
    return [split, calls](int) -> std::optional<selfsup::ImageLabels> {
        ++*calls;
        selfsup::ImageLabels l;
        l.ground.status = selfsup::GroundStatus::kOk;
        l.mask = mask(split);
        return l;
    };
}

TEST(SelfSupOnline, TrainsOnceClassifiesAndRetrainsOnANewFloor) {
    SelfSupRunner r({}, camera());
    int calls = 0;
    const auto labels = from_masks(60, &calls);
    const SelfSupFrame f0 = r.step(0, frame(60), 0.0, labels);
    EXPECT_TRUE(f0.model_updated);
    EXPECT_EQ(f0.mode, FrameMode::kCamera);
    ASSERT_TRUE(r.learned());
    const SelfSupFrame f1 = r.step(1, frame(70, {200, 110, 40}, 2), 0.1, labels);
    EXPECT_FALSE(f1.trained_here);
    EXPECT_EQ(calls, 1);
    // The boundary per column is near row 70 and the beams see the wall's foot.
    int near = 0;
    for (std::size_t i = 0; i < f1.rows.size(); ++i) near += std::abs(f1.rows[i] - 70.0f) <= 8.0f;
    EXPECT_GT(near, static_cast<int>(f1.rows.size()) * 9 / 10);
    int hits = 0;
    for (std::size_t i = 0; i < f1.scan.size(); ++i) hits += f1.scan.is_hit(i);
    EXPECT_GT(hits, static_cast<int>(f1.scan.size()) / 2);
    // A green carpet: the histogram correlation drops below 0.5 and it retrains.
    const SelfSupFrame f2 = r.step(2, frame(60, {40, 200, 40}, 3), 0.2, labels);
    EXPECT_TRUE(f2.trained_here);
    EXPECT_NE(f2.event.find("correlation"), std::string::npos);
    EXPECT_EQ(calls, 2);
}

TEST(SelfSupOnline, FallsBackToTheRangeSensorAndNeverReportsUnknownAsFree) {
    SelfSupRunner r({}, camera());
    int calls = 0;
    // Labels with one class only: no model; the frame's labels are I_p.
    const SelfSupFrame f0 = r.step(0, frame(60), 0.0, from_masks(0, &calls));
    EXPECT_EQ(f0.mode, FrameMode::kRangeOnly);
    EXPECT_NE(f0.event.find("cannot train"), std::string::npos);
    // No range data at all: I_p unknown, every beam NaN (not +inf).
    const LabelSource none = [](int) { return std::optional<selfsup::ImageLabels>(); };
    const SelfSupFrame f1 = r.step(1, frame(60), 0.1, none);
    for (std::size_t i = 0; i < f1.scan.size(); ++i) EXPECT_TRUE(std::isnan(f1.scan.ranges[i]));
    // A black frame is blind.
    const SelfSupFrame f2 = r.step(2, cv::Mat(120, 160, CV_8UC3, cv::Scalar(0, 0, 0)), 0.2, none);
    EXPECT_EQ(f2.mode, FrameMode::kBlind);
    EXPECT_NE(f2.event.find("black"), std::string::npos);
    EXPECT_THROW(r.step(3, cv::Mat(10, 10, CV_8UC3), 0.3, none), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::pipeline

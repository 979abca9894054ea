#include "pipeline/evaluation.hpp"

#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

namespace monoscan::pipeline {
namespace {
constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

TEST(SummarizeAbs, HandComputedValues) {
    const std::vector<float> e{-3.f, 1.f, 2.f, -4.f, kNaN};
    const ErrorSummary s = summarize_abs(e);
    EXPECT_EQ(s.count, 4u);
    EXPECT_DOUBLE_EQ(s.mean, 2.5);
    EXPECT_DOUBLE_EQ(s.median, 2.5);  // (2 + 3) / 2
    EXPECT_DOUBLE_EQ(s.max, 4.0);
    EXPECT_DOUBLE_EQ(s.p90, 4.0);
    const ErrorSummary odd = summarize_abs(std::vector<float>{5.f, -1.f, 2.f});
    EXPECT_DOUBLE_EQ(odd.median, 2.0);
    EXPECT_TRUE(std::isnan(summarize_abs({}).mean));
}

// A 6-column image; the scan uses columns 0, 2, 4, 5.
TEST(ScanEvaluator, BoundaryAndRangeErrorsByHand) {
    const std::vector<float> true_row{100, 101, 102, kNaN, 104, 105};
    const std::vector<float> true_range{1.0f, 1.0f, 2.0f, kInf, 4.5f, 9.0f};
    const std::vector<std::uint8_t> thin{0, 0, 1, 0, 1, 0};
    const std::vector<int> columns{0, 2, 4, 5};
    const std::vector<float> found_row{103, 100, kNaN, 104};
    const std::vector<float> found_raw{110, 100, 90, kNaN};
    // beam 0: 1.2 vs 1.0; beam 1: 2.05 vs 2.0 (thin, within 10 cm); beam 2: +inf vs 4.5 ->
    // clamped to range_max 5 -> 0.5 (thin, not within); beam 3: true 9 > range_max: unscored.
    const std::vector<float> found_range{1.2f, 2.05f, kInf, 3.0f};
    EvaluationConfig cfg;
    cfg.range_max_m = 5.0;
    cfg.missed_row_px = 60.0;
    ScanEvaluator ev(cfg);
    ev.add_frame({columns, found_row, found_raw, found_range, true_row, true_range, thin});
    const EvaluationResult r = ev.result();
    EXPECT_EQ(r.frames, 1);
    EXPECT_EQ(r.rays, 4u);
    // Boundary: |103-100| = 3, |100-102| = 2, |104-105| = 1; beam 2 has no boundary: missed.
    EXPECT_EQ(r.boundary_px.count, 3u);
    EXPECT_DOUBLE_EQ(r.boundary_px.mean, 2.0);
    EXPECT_DOUBLE_EQ(r.boundary_px.median, 2.0);
    EXPECT_EQ(r.boundary_missed, 1u);
    // With the missed ray scored at the horizon row 60: 3, 2, |60-104| = 44, 1.
    EXPECT_EQ(r.boundary_px_with_missed.count, 4u);
    EXPECT_DOUBLE_EQ(r.boundary_px_with_missed.mean, 12.5);
    EXPECT_DOUBLE_EQ(r.boundary_px_with_missed.median, 2.5);
    ASSERT_EQ(r.boundary_errors_px.size(), 3u);
    EXPECT_FLOAT_EQ(r.boundary_errors_px[0], 3.f);  // signed found - true
    EXPECT_FLOAT_EQ(r.boundary_errors_px[1], -2.f);
    // Raw: 10, 2, 14 -> mean 26/3.
    EXPECT_EQ(r.boundary_px_raw.count, 3u);
    EXPECT_NEAR(r.boundary_px_raw.mean, 26.0 / 3.0, 1e-6);
    // Range: 0.2, 0.05, 0.5.
    EXPECT_EQ(r.range_m.count, 3u);
    EXPECT_NEAR(r.range_m.mean, 0.75 / 3.0, 1e-6);
    EXPECT_NEAR(r.range_m.median, 0.2, 1e-6);
    EXPECT_EQ(r.thin_rays, 2u);
    EXPECT_EQ(r.thin_rays_within_tol, 1u);
    EXPECT_TRUE(std::isnan(r.patch_accuracy));
}

TEST(ScanEvaluator, SpuriousAndInvalid) {
    const std::vector<float> true_row{kNaN, 50};
    const std::vector<float> true_range{kInf, 1.0f};
    const std::vector<int> columns{0, 1};
    const std::vector<float> found_row{40, 50};
    const std::vector<float> found_range{2.0f, kNaN};
    ScanEvaluator ev;
    ev.add_frame({columns, found_row, {}, found_range, true_row, true_range, {}});
    const auto r = ev.result();
    EXPECT_EQ(r.boundary_spurious, 1u);
    EXPECT_EQ(r.range_invalid, 1u);
    EXPECT_EQ(r.range_m.count, 0u);
    EXPECT_EQ(r.boundary_px_raw.count, 0u);
}

TEST(ScanEvaluator, ConfusionMatrixRowsAreTrueClass) {
    ScanEvaluator ev;
    const std::vector<PatchOutcome> patches{{true, true},   {true, true},  {true, false},
                                            {false, false}, {false, true}, {false, false}};
    ev.add_patches(patches);
    const auto r = ev.result();
    EXPECT_EQ(r.confusion[0][0], 2u);  // traversable -> traversable
    EXPECT_EQ(r.confusion[0][1], 1u);  // traversable -> obstacle
    EXPECT_EQ(r.confusion[1][0], 1u);  // obstacle -> traversable
    EXPECT_EQ(r.confusion[1][1], 2u);
    EXPECT_DOUBLE_EQ(r.patch_accuracy, 4.0 / 6.0);
}

TEST(ScanEvaluator, AccumulatesOverFrames) {
    const std::vector<float> true_row{10, 10};
    const std::vector<float> true_range{1.f, 1.f};
    const std::vector<int> columns{0, 1};
    ScanEvaluator ev;
    for (int f = 0; f < 3; ++f) {
        const std::vector<float> found_row{10.f + static_cast<float>(f), 10.f};
        const std::vector<float> found_range{1.f, 1.f};
        ev.add_frame({columns, found_row, {}, found_range, true_row, true_range, {}});
    }
    const auto r = ev.result();
    EXPECT_EQ(r.frames, 3);
    EXPECT_EQ(r.boundary_px.count, 6u);
    EXPECT_DOUBLE_EQ(r.boundary_px.mean, 3.0 / 6.0);
    EXPECT_DOUBLE_EQ(r.range_m.mean, 0.0);
}

// One ray per group, errors found - true: 1 (within 3 px), -8 (3-20 px), 30 (short stop),
// -25 (run past), a thin leg off by 40, a missed boundary, and a ray without a true boundary.
TEST(ScanEvaluator, RayGroupsSplitTheErrorByHand) {
    const std::vector<float> true_row{100, 100, 100, 100, 100, 100, kNaN};
    const std::vector<float> true_range{1.f, 1.f, 1.f, 1.f, 1.f, 2.f, kInf};
    const std::vector<std::uint8_t> thin{0, 0, 0, 0, 1, 0, 0};
    const std::vector<int> columns{0, 1, 2, 3, 4, 5, 6};
    const std::vector<float> found_row{101, 92, 130, 75, 60, kNaN, 50};
    const std::vector<float> found_range{1.1f, 1.2f, 0.5f, 3.0f, 4.0f, kInf, 3.f};
    ScanEvaluator ev;
    ev.add_frame({columns, found_row, {}, found_range, true_row, true_range, thin});
    const auto r = ev.result();
    const auto g = [&](RayGroup k) { return r.groups[static_cast<std::size_t>(k)]; };
    const std::vector<std::pair<RayGroup, double>> px{
        {RayGroup::kWithin, 1},   {RayGroup::kNear, 8},  {RayGroup::kShortStop, 30},
        {RayGroup::kRunPast, 25}, {RayGroup::kThin, 40}, {RayGroup::kMissed, 0}};
    // Range errors: 0.1, 0.2, 0.5, 2.0, 3.0 and the missed +inf scored as range_max 5 - 2.
    const std::vector<double> metres{0.1, 0.2, 0.5, 2.0, 3.0, 3.0};
    double px_sum = 0.0, m_sum = 0.0;
    for (std::size_t k = 0; k < px.size(); ++k) {
        EXPECT_EQ(g(px[k].first).rays, 1u) << ray_group_name(px[k].first);
        EXPECT_DOUBLE_EQ(g(px[k].first).boundary_px_sum, px[k].second);
        EXPECT_EQ(g(px[k].first).range_beams, 1u);
        EXPECT_NEAR(g(px[k].first).range_m_sum, metres[k], 1e-6);
        px_sum += g(px[k].first).boundary_px_sum;
        m_sum += g(px[k].first).range_m_sum;
    }
    // The groups add up to the totals behind the means (the ray without truth is in none).
    EXPECT_NEAR(px_sum, r.boundary_px.mean * static_cast<double>(r.boundary_px.count), 1e-4);
    EXPECT_NEAR(m_sum, r.range_m.mean * static_cast<double>(r.range_m.count), 1e-4);
    EXPECT_STREQ(ray_group_name(RayGroup::kShortStop), "short_stop");
}

TEST(ScanEvaluator, RejectsInconsistentInput) {
    const std::vector<float> true_row{10, 10};
    const std::vector<float> true_range{1.f, 1.f};
    const std::vector<float> one{1.f};
    const std::vector<float> two{1.f, 1.f};
    const std::vector<int> columns{0, 1};
    const std::vector<int> outside{0, 7};
    ScanEvaluator ev;
    EXPECT_THROW(ev.add_frame({columns, one, {}, two, true_row, true_range, {}}),
                 std::invalid_argument);
    EXPECT_THROW(ev.add_frame({outside, two, {}, two, true_row, true_range, {}}),
                 std::invalid_argument);
    EvaluationConfig bad;
    bad.range_max_m = 0;
    EXPECT_THROW(ScanEvaluator{bad}, std::invalid_argument);
    EvaluationConfig crossed;
    crossed.near_px = 30.0;  // above far_px
    EXPECT_THROW(ScanEvaluator{crossed}, std::invalid_argument);
    EvaluationConfig above;
    above.missed_row_px = -1.0;
    EXPECT_THROW(ScanEvaluator{above}, std::invalid_argument);
}

TEST(ReferenceFromMask, BoundaryAndRangeFollowTheMask) {
    CameraModel cam;
    cam.width = 8;
    cam.height = 40;
    cam.fx = cam.fy = 20;
    cam.cx = 3.5;
    cam.cy = 10;  // horizon at row 10
    cam.mounting.height_m = 0.3;
    Mask mask(8, 40, Mask::kTraversable);
    for (int r = 0; r < 30; ++r) mask.at(r, 0) = Mask::kObstacle;  // boundary at row 29
    for (int r = 0; r < 5; ++r) mask.at(r, 1) = Mask::kObstacle;   // above the horizon
    for (int r = 0; r < 20; ++r) mask.at(r, 2) = Mask::kUnknown;   // unknown above row 20
    mask.at(39, 3) = Mask::kUnknown;                               // nothing known at all
    // column 4..7: floor everywhere -> +inf
    const ColumnReference ref = reference_from_mask(mask, cam, 5.0);
    ASSERT_EQ(ref.boundary_row.size(), 8u);
    EXPECT_FLOAT_EQ(ref.boundary_row[0], 29.f);
    // Level camera: the foot at row 29.5 lies x = h * f / (29.5 - cy) = 0.3 * 20 / 19.5 ahead,
    // and column 0 looks (cx - 0) / f to the side; the range is the distance from the robot.
    const double ahead = 0.3 * 20 / 19.5;
    EXPECT_NEAR(ref.floor_range_m[0], std::hypot(ahead, ahead * 3.5 / 20), 1e-4);
    EXPECT_FLOAT_EQ(ref.boundary_row[1], 4.f);
    EXPECT_TRUE(std::isinf(ref.floor_range_m[1]));  // at or above the horizon
    EXPECT_TRUE(std::isnan(ref.boundary_row[2]));
    EXPECT_TRUE(std::isnan(ref.floor_range_m[2]));
    EXPECT_TRUE(std::isnan(ref.floor_range_m[3]));
    EXPECT_TRUE(std::isnan(ref.boundary_row[5]));
    EXPECT_TRUE(std::isinf(ref.floor_range_m[5]));
    EXPECT_THROW(reference_from_mask(Mask(7, 40), cam, 5.0), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::pipeline

#include "pipeline/illumination.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <vector>

#include <opencv2/core.hpp>

#include "../segment/synthetic_scene.hpp"

namespace monoscan::pipeline {
namespace {

// A uniformly textured surface (grey 120 +- 30 noise, a colour cast) lit by `light(c)`, a
// smooth function of the column: the left third in a shadow that fades in over 40 columns.
cv::Mat shaded_surface(int width, int height, double shadow, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> noise(-30, 30);
    cv::Mat bgr(height, width, CV_8UC3);
    for (int r = 0; r < height; ++r)
        for (int c = 0; c < width; ++c) {
            const double t = std::clamp((c - width / 3.0) / 40.0 + 0.5, 0.0, 1.0);
            const double light = shadow + (1.0 - shadow) * t;
            const int n = noise(rng);
            const auto v = [&](int base) {
                return cv::saturate_cast<std::uint8_t>(std::lround((base + n) * light));
            };
            bgr.at<cv::Vec3b>(r, c) = cv::Vec3b(v(100), v(120), v(140));
        }
    return bgr;
}

double mean_grey(const cv::Mat& bgr, int c0, int c1) {
    return cv::mean(bgr.colRange(c0, c1))[1];  // green: the middle channel
}

TEST(Illumination, StrengthZeroIsTheFrameItself) {
    const cv::Mat bgr = shaded_surface(160, 120, 0.4, 1);
    cv::Mat out;
    const cv::Mat& same = normalise_illumination(bgr, 0.0, out);
    EXPECT_EQ(same.data, bgr.data);  // no copy
    EXPECT_TRUE(out.empty());
    const std::vector<LabelledFrame> frames = {{bgr, std::vector<float>(160, 60.0f), 0}};
    EXPECT_EQ(with_illumination(frames, 0.0).front().bgr.data, bgr.data);
    EXPECT_THROW(normalise_illumination(bgr, 1.5, out), std::invalid_argument);
    EXPECT_THROW(normalise_illumination(bgr, -0.1, out), std::invalid_argument);
}

// The property the method rests on: a smooth change of light over one surface is divided out,
// its colour ratios and local contrast are kept.
TEST(Illumination, ASmoothShadowOnOneSurfaceIsDividedOut) {
    const int w = 320, h = 240;
    const cv::Mat bgr = shaded_surface(w, h, 0.4, 2);
    const double before = mean_grey(bgr, 0, w / 4) / mean_grey(bgr, 3 * w / 4, w);
    EXPECT_NEAR(before, 0.4, 0.03);
    cv::Mat out;
    const cv::Mat& lit = normalise_illumination(bgr, 1.0, out);
    ASSERT_EQ(lit.size(), bgr.size());
    ASSERT_EQ(lit.type(), CV_8UC3);
    const double after = mean_grey(lit, 0, w / 4) / mean_grey(lit, 3 * w / 4, w);
    EXPECT_GT(after, 0.9) << "the shadowed third is still " << after << " of the lit one";
    EXPECT_LT(after, 1.1);
    // Half strength removes about half of it in log terms: 0.4^0.5 = 0.63.
    cv::Mat half_out;
    const cv::Mat& half = normalise_illumination(bgr, 0.5, half_out);
    const double halfway = mean_grey(half, 0, w / 4) / mean_grey(half, 3 * w / 4, w);
    EXPECT_NEAR(halfway, std::sqrt(0.4), 0.06);
    // The colour ratios of each region are kept (one factor for all channels of a pixel).
    for (const cv::Mat* m : {&bgr, &lit}) {
        const cv::Scalar shade = cv::mean(m->colRange(0, w / 4));
        EXPECT_NEAR(shade[2] / shade[0], 1.4, 0.05);
    }
    // The texture's contrast in the shadow is raised with its mean.
    cv::Scalar m0, s0, m1, s1;
    cv::meanStdDev(bgr.colRange(0, w / 4), m0, s0);
    cv::meanStdDev(lit.colRange(0, w / 4), m1, s1);
    EXPECT_NEAR(s1[1] / s0[1], m1[1] / m0[1], 0.1 * m1[1] / m0[1]);
}

std::vector<LabelledFrame> lit_test_frames(unsigned first_seed, int count) {
    std::vector<LabelledFrame> out;
    for (int i = 0; i < count; ++i) {
        const auto s = testing::make_scene(160, 120, 45.0 + 4 * i, 8.0 + i, first_seed + i);
        out.push_back({s.bgr, s.boundary, 0});
    }
    return out;
}

// Training and scanning see the same normalised frame: a model trained with lightmap_strength
// on raw frames is the model trained without it on the normalised frames, and it scans a raw
// frame as that one scans the normalised frame.
TEST(Illumination, TrainerAndScannerNormaliseTheSameWay) {
    PixelLaserConfig on;
    on.lightmap_strength = 1.0;
    on.search.columns = 0;
    PixelLaserConfig off = on;
    off.lightmap_strength = 0.0;
    const auto raw = lit_test_frames(10, 3);
    const PixelLaserModel a = train_pixellaser(raw, on, 1);
    const PixelLaserModel b = train_pixellaser(with_illumination(raw, 1.0), off, 1);
    EXPECT_EQ(a.traversable, b.traversable);
    EXPECT_EQ(a.untraversable, b.untraversable);
    EXPECT_EQ(a.config.search.raw_offset_px, b.config.search.raw_offset_px);
    EXPECT_EQ(a.config.lightmap_strength, 1.0);
    // ... and differs from the model of the raw frames (the normalisation does something).
    const PixelLaserModel c = train_pixellaser(raw, off, 1);
    EXPECT_NE(a.traversable, c.traversable);

    const auto test = testing::make_scene(160, 120, 52.0, 12.0, 99);
    cv::Mat lit;
    normalise_illumination(test.bgr, 1.0, lit);
    PixelLaserScanner sa(a, testing::scene_camera()), sb(b, testing::scene_camera());
    const auto ra = sa.scan(test.bgr, 1.0);
    const auto rb = sb.scan(lit, 1.0);
    ASSERT_EQ(ra.boundary.rows.size(), 160u);
    double err = 0.0;
    for (std::size_t i = 0; i < ra.boundary.rows.size(); ++i) {
        EXPECT_EQ(ra.boundary.rows[i], rb.boundary.rows[i]) << "column " << i;
        err += std::abs(ra.boundary.rows[i] - test.boundary[ra.boundary.columns[i]]);
    }
    EXPECT_LT(err / 160.0, 2.0);  // and it still finds the boundary
    EXPECT_EQ(sa.patch_score(70, 90), sb.patch_score(70, 90));
    // The search-setting study likewise.
    const auto sa_study = search_setting_study(raw, lit_test_frames(30, 2), on, 1);
    const auto sb_study = search_setting_study(
        with_illumination(raw, 1.0), with_illumination(lit_test_frames(30, 2), 1.0), off, 1);
    ASSERT_EQ(sa_study.size(), sb_study.size());
    EXPECT_EQ(sa_study.front().mean_error_px, sb_study.front().mean_error_px);
    PixelLaserConfig bad;
    bad.lightmap_strength = 1.2;
    EXPECT_THROW(train_pixellaser(raw, bad, 1), std::invalid_argument);
}

TEST(Illumination, TheStudyKeepsTheNormalisationWhoseSearchDoesBetter) {
    const auto train = lit_test_frames(20, 2), test = lit_test_frames(30, 2);
    const std::vector<features::Feature> set = {features::Feature::RMean, features::Feature::GVar};
    PixelLaserConfig off, on;
    on.lightmap_strength = 1.0;
    const FeatureStudy plain = feature_study(train, test, off, 1, set);
    const FeatureStudy lit = feature_study(train, test, on, 1, set);
    EXPECT_EQ(lit.lightmap_strength, 1.0);
    std::size_t ticks = 0;
    const FeatureStudy chosen =
        feature_study_choosing_light(train, test, off, 1.0, 1.0, 1, set, [&ticks] { ++ticks; });
    EXPECT_EQ(ticks, 2 * FeatureStudy::kForwardStarts);
    ASSERT_EQ(chosen.lightmap_scores.size(), 2u);
    EXPECT_EQ(chosen.lightmap_scores[0].strength, 0.0);
    EXPECT_EQ(chosen.lightmap_scores[0].search_error_px, plain.search.front().mean_error_px);
    EXPECT_EQ(chosen.lightmap_scores[1].strength, 1.0);
    EXPECT_EQ(chosen.lightmap_scores[1].search_error_px, lit.search.front().mean_error_px);
    const FeatureStudy& better =
        lit.search.front().mean_error_px < plain.search.front().mean_error_px ? lit : plain;
    EXPECT_EQ(chosen.lightmap_strength, better.lightmap_strength);
    EXPECT_EQ(chosen.search.front().mean_error_px, better.search.front().mean_error_px);
    // Strength 0: the augmentation choice alone, with the config's own normalisation.
    const FeatureStudy given = feature_study_choosing_light(train, test, on, 1.0, 0.0, 1, set);
    EXPECT_TRUE(given.lightmap_scores.empty());
    EXPECT_EQ(given.lightmap_strength, 1.0);
    EXPECT_EQ(given.search.front().mean_error_px, lit.search.front().mean_error_px);
}

}  // namespace
}  // namespace monoscan::pipeline

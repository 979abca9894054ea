#include "sim/texture.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace monoscan::sim {
namespace {

struct Stats {
    double mean = 0, stddev = 0;
};

Stats luminance_stats(const Material& m, double footprint, double u0 = 0.0) {
    std::vector<double> values;
    for (int i = 0; i < 60; ++i)
        for (int j = 0; j < 60; ++j) {
            const Rgb c = texture_albedo(m, u0 + 0.0173 * i, 0.0191 * j, footprint, 3u);
            values.push_back(0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]);
        }
    Stats s;
    for (double v : values) s.mean += v;
    s.mean /= static_cast<double>(values.size());
    for (double v : values) s.stddev += (v - s.mean) * (v - s.mean);
    s.stddev = std::sqrt(s.stddev / static_cast<double>(values.size()));
    return s;
}

TEST(Texture, ValueNoiseIsBoundedAndDeterministic) {
    for (int i = 0; i < 1000; ++i) {
        const float x = 0.37f * static_cast<float>(i), y = 0.11f * static_cast<float>(i);
        const float n = value_noise(x, y, 5u);
        EXPECT_GE(n, -1.0f);
        EXPECT_LE(n, 1.0f);
        EXPECT_EQ(n, value_noise(x, y, 5u));
    }
    EXPECT_NE(value_noise(0.5f, 0.5f, 1u), value_noise(0.5f, 0.5f, 2u));
}

TEST(Texture, EveryKindHasItsColourOnAverageAndSomeTexture) {
    for (int k = 0; k <= static_cast<int>(MaterialKind::kMetal); ++k) {
        Material m;
        m.kind = static_cast<MaterialKind>(k);
        m.color = {0.4f, 0.4f, 0.4f};
        m.color2 = {0.3f, 0.3f, 0.3f};
        m.scale_m = 0.2;
        m.contrast = 0.4;
        const Stats s = luminance_stats(m, 0.0005);
        EXPECT_NEAR(s.mean, 0.4, 0.08) << material_kind_name(m.kind);
        EXPECT_GT(s.stddev, 0.004) << material_kind_name(m.kind);
    }
}

TEST(Texture, FarFloorAveragesInsteadOfShimmering) {
    Material carpet{
        "c", MaterialKind::kCarpet, {0.35f, 0.3f, 0.25f}, {0.6f, 0.55f, 0.5f}, 0.15, 0.35, 1.0};
    const Stats near = luminance_stats(carpet, 0.0005);
    const Stats far = luminance_stats(carpet, 0.03);
    EXPECT_LT(far.stddev, 0.7 * near.stddev);
    EXPECT_NEAR(far.mean, near.mean, 0.03);  // same average brightness
}

TEST(Texture, SimilarCarpetsOverlapButDiffer) {
    // The lab's floor and its carpet-covered boxes: distinguishable means, overlapping spread.
    Material floor{
        "f", MaterialKind::kCarpet, {0.33f, 0.30f, 0.27f}, {0.62f, 0.58f, 0.50f}, 0.15, 0.35, 1.0};
    Material box{
        "b", MaterialKind::kCarpet, {0.35f, 0.30f, 0.25f}, {0.60f, 0.56f, 0.47f}, 0.12, 0.35, 1.0};
    const Stats a = luminance_stats(floor, 0.001), b = luminance_stats(box, 0.001, 5.0);
    EXPECT_LT(std::abs(a.mean - b.mean), a.stddev + b.stddev);
}

}  // namespace
}  // namespace monoscan::sim

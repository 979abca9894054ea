// The feature study with features beside PixelLaser's (StudyPool): the hue-saturation
// histogram's bins in the pool it chooses from, or appended to every candidate.
#include "pipeline/pixellaser.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "../segment/synthetic_scene.hpp"
#include "features/feature_set.hpp"

namespace monoscan::pipeline {
namespace {

// One synthetic frame of the two textures (as pixellaser_test.cpp's frames).
LabelledFrame pool_frame(unsigned seed) {
    const auto s = testing::make_scene(160, 120, 45.0, 8.0, seed);
    return {s.bgr, s.boundary};
}

bool has(const std::vector<features::Feature>& set, features::Feature f) {
    return std::find(set.begin(), set.end(), f) != set.end();
}

TEST(StudyPool, ChooseAddsTheBinsToThePoolAlwaysToEveryCandidate) {
    const std::vector<LabelledFrame> train = {pool_frame(20)}, test = {pool_frame(30)};
    const auto& bins = features::hs_histogram_features();
    StudyPool choose;
    choose.extra.assign(bins.begin(), bins.end());
    StudyPool always = choose;
    always.always = true;
    const FeatureStudy plain = feature_study(train, test, PixelLaserConfig{}, 1);
    const FeatureStudy chosen = feature_study(train, test, PixelLaserConfig{}, 1, {}, {}, choose);
    const FeatureStudy forced = feature_study(train, test, PixelLaserConfig{}, 1, {}, {}, always);
    // In the pool: 37 singles, 37 * 36 / 2 pairs, and every bin ranked as a single.
    EXPECT_EQ(plain.singles.size(), 30u);
    EXPECT_EQ(chosen.singles.size(), 37u);
    EXPECT_EQ(chosen.pairs.size(), 666u);
    for (const features::Feature f : bins) {
        EXPECT_TRUE(std::any_of(chosen.singles.begin(), chosen.singles.end(),
                                [f](const FeatureScore& s) { return s.features.front() == f; }))
            << features::feature_name(f);
    }
    // Appended: the pool and its tables stay PixelLaser's; each candidate is a plain study's
    // candidate with the seven bins after it.
    EXPECT_EQ(forced.singles.size(), 30u);
    EXPECT_EQ(forced.pairs.front().auc, plain.pairs.front().auc);
    ASSERT_EQ(forced.candidates.size(), plain.candidates.size());
    for (std::size_t c = 0; c < forced.candidates.size(); ++c) {
        const auto& set = forced.candidates[c].features;
        const auto& base = plain.candidates[c].features;
        ASSERT_EQ(set.size(), base.size() + bins.size());
        EXPECT_TRUE(std::equal(base.begin(), base.end(), set.begin()));
        for (const features::Feature f : bins) EXPECT_TRUE(has(set, f));
    }
    EXPECT_EQ(forced.suggested_features().size(),
              plain.candidates[forced.chosen_candidate].features.size() + bins.size());
}

}  // namespace
}  // namespace monoscan::pipeline

#include "classify/texture_classifier.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include "classify/fusion.hpp"
#include "features/dct_texture.hpp"
#include "selfsup_synthetic.hpp"

namespace monoscan::classify {
namespace {

TEST(TextureClassifier, SeparatesTexturesColourCannot) {
    TextureClassifier t;
    const TextureTrainReport r =
        t.train(testing::frame(testing::Difference::kTexture), testing::labels());
    ASSERT_TRUE(r.status.ok) << r.status.reason;
    EXPECT_GT(r.cv_accuracy, 0.9);
    EXPECT_GT(r.support_vectors, 0);
    // 96x64 at stride 8: 11 x 7 patches at y = 0, 8, ..., 48; y = 24 straddles the split.
    EXPECT_EQ(r.obstacle_patches, 3 * 11);
    EXPECT_EQ(r.traversable_patches, 3 * 11);
    cv::Mat p;
    t.classify(testing::frame(testing::Difference::kTexture, 32, 5), p);
    EXPECT_LT(labelled_error(p, testing::labels()), 0.15);
    ColourClassifier c;
    ASSERT_TRUE(c.train(testing::frame(testing::Difference::kTexture), testing::labels()).ok);
    cv::Mat pc;
    c.classify(testing::frame(testing::Difference::kTexture, 32, 5), pc);
    EXPECT_LT(labelled_error(p, testing::labels()), labelled_error(pc, testing::labels()));
}

TEST(TextureClassifier, DenseEvaluationMatchesLibsvm) {
    TextureClassifier t;
    const cv::Mat train = testing::frame(testing::Difference::kTexture);
    ASSERT_TRUE(t.train(train, testing::labels()).status.ok);
    const cv::Mat test = testing::frame(testing::Difference::kTexture, 28, 7);
    cv::Mat hsv, hue;
    cv::cvtColor(test, hsv, cv::COLOR_BGR2HSV);
    cv::extractChannel(hsv, hue, 0);
    const cv::Mat dense = t.patch_probabilities(hue);
    const cv::Mat f = features::dct_feature_grid(hue, 8);
    for (int k = 0; k < f.rows; ++k) {
        features::DctFeatures x{};
        for (int j = 0; j < features::kDctFeatureCount; ++j)
            x[static_cast<std::size_t>(j)] = f.at<float>(k, j);
        EXPECT_NEAR(dense.at<float>(k / t.grid().nx, k % t.grid().nx), t.libsvm_probability(x),
                    1e-4);
    }
}

TEST(TextureClassifier, TooFewPatchesOfAClass) {
    TextureClassifier t;
    const TextureTrainReport r =
        t.train(testing::frame(testing::Difference::kTexture), testing::labels(60));
    EXPECT_FALSE(r.status.ok);
    EXPECT_NE(r.status.reason.find("traversable"), std::string::npos);
    EXPECT_FALSE(t.trained());
    TextureConfig bad;
    bad.cv_folds = 1;
    EXPECT_THROW(TextureClassifier{bad}, std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::classify

#include "classify/fusion.hpp"

#include <gtest/gtest.h>

#include "selfsup_synthetic.hpp"

namespace monoscan::classify {
namespace {

TEST(FusedClassifier, CombinesColourAndTextureAndChecksTheTrainingFrame) {
    FusedClassifier f;
    const FusedTrainReport r =
        f.train(testing::frame(testing::Difference::kColour), testing::labels());
    ASSERT_TRUE(r.status.ok) << r.status.reason;
    EXPECT_TRUE(r.learnable);
    EXPECT_LT(r.training_error, 0.1);
    FusedOutput out;
    f.classify_all(testing::frame(testing::Difference::kColour, 32, 9), out);
    // The mean is the mean; I_p agrees with the labels.
    EXPECT_NEAR(out.mean.at<float>(10, 10),
                0.5f * (out.colour.at<float>(10, 10) + out.texture.at<float>(10, 10)), 1e-6);
    EXPECT_LT(labelled_error(out.relaxed, testing::labels()), 0.1);
    EXPECT_GE(out.relaxation_iterations, 1);
    cv::Mat ip;
    f.classify(testing::frame(testing::Difference::kColour, 32, 9), ip);
    EXPECT_EQ(cv::norm(ip, out.relaxed, cv::NORM_INF), 0.0);
}

TEST(FusedClassifier, AnUnlearnableFloorIsReported) {
    // Maier et al. V-D: obstacle and floor look the same -> large error on the training frame.
    // (The texture cue's error is cross-validated on the 66 patches of this small frame: the
    // best of the 9 (C, gamma) pairs is optimistic there, about 0.2 instead of 0.5, so the
    // threshold here is 0.15.)
    FusedConfig cfg;
    cfg.max_training_error = 0.15;
    FusedClassifier same(cfg), apart(cfg);
    const FusedTrainReport r =
        same.train(testing::frame(testing::Difference::kNone), testing::labels());
    ASSERT_TRUE(r.status.ok) << r.status.reason;
    EXPECT_FALSE(r.learnable) << "colour " << r.colour_training_error << ", texture CV "
                              << r.texture_cv_error;
    EXPECT_GT(r.colour_training_error, 0.4);
    const FusedTrainReport ok =
        apart.train(testing::frame(testing::Difference::kColour), testing::labels());
    EXPECT_TRUE(ok.learnable);
    EXPECT_GT(r.training_error, 3 * ok.training_error + 0.1);
}

TEST(FusedClassifier, LabelsWithOneClassDoNotTrain) {
    FusedClassifier f;
    const FusedTrainReport r =
        f.train(testing::frame(testing::Difference::kColour), testing::labels(64));
    EXPECT_FALSE(r.status.ok);
    EXPECT_FALSE(r.learnable);
    EXPECT_FALSE(f.trained());
    cv::Mat p;
    EXPECT_THROW(f.classify(testing::frame(testing::Difference::kColour), p),
                 std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::classify

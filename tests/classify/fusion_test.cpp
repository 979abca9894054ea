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
    FusedClassifier f;
    const FusedTrainReport r =
        f.train(testing::frame(testing::Difference::kNone), testing::labels());
    ASSERT_TRUE(r.status.ok) << r.status.reason;
    EXPECT_FALSE(r.learnable);
    EXPECT_GT(r.training_error, 0.15);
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

#include "pipeline/scan_confidence.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "../segment/synthetic_scene.hpp"
#include "classify/knn_classifier.hpp"

namespace monoscan::pipeline {
namespace {

struct Trained {
    CameraModel camera = testing::scene_camera();
    std::vector<LabelledFrame> frames;
    PixelLaserModel model;
};

const Trained& trained() {
    static const Trained t = [] {
        Trained out;
        for (int i = 0; i < 4; ++i) {
            const auto s = testing::make_scene(160, 120, 45.0 + 4.0 * i, 8.0, 10u + i);
            out.frames.push_back({s.bgr, s.boundary});
        }
        out.model = train_pixellaser(out.frames, PixelLaserConfig{}, 3);
        return out;
    }();
    return t;
}

ScanConfidence confidence_of(const cv::Mat& bgr) {
    const Trained& t = trained();
    PixelLaserScanner scanner(t.model, t.camera);
    const ScanConfidenceMeter meter(t.model, t.camera);
    const auto& result = scanner.scan(bgr, 0.0);
    return meter.assess(scanner, result);
}

TEST(ScanConfidence, TheCleanTrainingFrameIsConfident) {
    const ScanConfidence c = confidence_of(trained().frames[1].bgr);
    EXPECT_GT(c.confidence, 0.6);
    EXPECT_GT(c.decided, 0.9);
    EXPECT_GT(c.familiar, 0.9);
    EXPECT_GT(c.patches, 16u);
    EXPECT_NEAR(c.confidence, c.decided * c.margin * c.familiar, 1e-12);
}

TEST(ScanConfidence, ABlackFrameIsNotConfident) {
    const cv::Mat black(120, 160, CV_8UC3, cv::Scalar::all(0));
    const ScanConfidence c = confidence_of(black);
    EXPECT_LT(c.confidence, 0.1);
    // Black patches are like nothing the model was trained on.
    EXPECT_LT(c.familiar, 0.5);
}

TEST(ScanConfidence, FallsAsBlurGrows) {
    const cv::Mat& clean = trained().frames[2].bgr;
    double previous = confidence_of(clean).confidence;
    const double first = previous;
    for (const double sigma : {1.0, 2.0, 4.0, 8.0}) {
        cv::Mat blurred;
        cv::GaussianBlur(clean, blurred, cv::Size(), sigma);
        const double c = confidence_of(blurred).confidence;
        EXPECT_LE(c, previous + 0.02) << "sigma " << sigma;
        previous = c;
    }
    EXPECT_LT(previous, 0.5);
    EXPECT_LT(previous, first - 0.3);
}

// The training distance against a slow obvious reference: brute-force leave-one-out means over
// all samples, the novelty quantile taken the same way.
TEST(ScanConfidence, TrainingDistanceIsTheLeaveOneOutQuantile) {
    const Trained& t = trained();
    const PixelLaserModel& m = t.model;
    const classify::Standardization z =
        m.standardization ? *m.standardization
                          : classify::Standardization::fit(m.traversable, m.untraversable, m.dims);
    const auto d = static_cast<std::size_t>(m.dims);
    std::vector<double> loo;
    for (const std::vector<float>* cls : {&m.traversable, &m.untraversable}) {
        const std::size_t n = cls->size() / d;
        std::vector<float> za(d), zb(d);
        for (std::size_t i = 0; i < n; ++i) {
            z.apply(&(*cls)[i * d], za.data());
            std::vector<double> dist;
            for (std::size_t j = 0; j < n; ++j) {
                if (j == i) continue;
                z.apply(&(*cls)[j * d], zb.data());
                double s = 0.0;
                for (std::size_t k = 0; k < d; ++k) s += (za[k] - zb[k]) * (za[k] - zb[k]);
                dist.push_back(std::sqrt(s));
            }
            std::sort(dist.begin(), dist.end());
            const std::size_t k =
                std::min<std::size_t>(static_cast<std::size_t>(m.config.knn.neighbors), n - 1);
            double sum = 0.0;
            for (std::size_t j = 0; j < k; ++j) sum += dist[j];
            loo.push_back(sum / static_cast<double>(k));
        }
    }
    std::sort(loo.begin(), loo.end());
    const ScanConfidenceConfig config;
    const auto at = static_cast<std::size_t>(
                        std::ceil(config.novelty_quantile * static_cast<double>(loo.size()))) -
                    1;
    const ScanConfidenceMeter meter(m, t.camera, config);
    EXPECT_NEAR(meter.training_distance(), loo[at], 1e-4 * loo[at]);
    EXPECT_GT(meter.training_distance(), 0.0);
}

TEST(ScanConfidence, WithholdsFreeSpaceOnlyBelowTheThreshold) {
    RangeScan s;
    s.range_max = 5.0;
    s.ranges = {1.0f, INFINITY, NAN, 4.0f, INFINITY};
    RangeScan kept = s;
    EXPECT_EQ(withhold_unseen_free_space(kept, 0.5, 0.5), 0u);
    EXPECT_EQ(kept.ranges[1], INFINITY);
    EXPECT_EQ(withhold_unseen_free_space(s, 0.49, 0.5), 2u);
    EXPECT_EQ(s.ranges[0], 1.0f);
    EXPECT_TRUE(std::isnan(s.ranges[1]));
    EXPECT_TRUE(std::isnan(s.ranges[2]));
    EXPECT_EQ(s.ranges[3], 4.0f);
    EXPECT_TRUE(std::isnan(s.ranges[4]));
}

TEST(ScanConfidence, ConfigIsValidated) {
    const Trained& t = trained();
    ScanConfidenceConfig bad;
    bad.min_confidence = 1.5;
    EXPECT_THROW(ScanConfidenceMeter(t.model, t.camera, bad), std::invalid_argument);
    bad = {};
    bad.novelty_quantile = 0.0;
    EXPECT_THROW(bad.validate(), std::invalid_argument);
    bad = {};
    bad.sample_columns = 0;
    EXPECT_THROW(bad.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::pipeline

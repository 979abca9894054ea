// The hue-saturation histogram's patch features (features::Feature HsRed .. HsGrey): against a
// slow reference by their definition, in every mode of the extractor, and by their properties.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "features/feature_set.hpp"
#include "features/patch_features.hpp"
#include "features/patch_features_reference.hpp"

namespace monoscan::features {
namespace {

FeatureSet every_feature() {
    FeatureSet set = FeatureSet::all();
    const auto& bins = hs_histogram_features();
    set.features.insert(set.features.end(), bins.begin(), bins.end());
    return set;
}

// Colourful and grey regions with noise, so every bin is used.
cv::Mat colourful_image(int w, int h, unsigned seed) {
    cv::Mat img(h, w, CV_8UC3);
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> noise(-20, 20);
    for (int r = 0; r < h; ++r) {
        for (int c = 0; c < w; ++c) {
            const int region = (r / 12 + c / 15) % 5;
            const cv::Vec3b base[5] = {
                {40, 60, 200}, {200, 90, 30}, {60, 180, 70}, {128, 128, 128}, {180, 60, 190}};
            cv::Vec3b px;
            for (int ch = 0; ch < 3; ++ch)
                px[ch] = cv::saturate_cast<std::uint8_t>(base[region][ch] + noise(rng));
            img.at<cv::Vec3b>(r, c) = px;
        }
    }
    return img;
}

std::vector<float> features_of(PatchFeatureExtractor& ex, int x, int y, int size) {
    std::vector<float> out(static_cast<std::size_t>(ex.dims()));
    ex.compute(x, y, size, out.data());
    return out;
}

TEST(HsHistogramFeatures, NamesParseAndStayOutOfThePaperPool) {
    EXPECT_EQ(all_features().size(), 30u);  // the study's pool is PixelLaser's unless asked
    EXPECT_EQ(FeatureSet::all().dims(), 30);
    const FeatureSet bins = FeatureSet::parse("hs_hist");
    ASSERT_EQ(bins.dims(), kHsHistogramBins);
    EXPECT_EQ(bins.to_string(),
              "hs_hist_red,hs_hist_yellow,hs_hist_green,hs_hist_cyan,hs_hist_blue,"
              "hs_hist_magenta,hs_hist_grey");
    EXPECT_EQ(FeatureSet::parse(bins.to_string()), bins);  // what a model file holds reads back
    const FeatureSet paper_hist = FeatureSet::parse("paper,hs_hist");
    EXPECT_EQ(paper_hist.dims(), 6 + kHsHistogramBins);
    EXPECT_EQ(paper_hist.features.front(), Feature::RMean);
    EXPECT_EQ(paper_hist.features.back(), Feature::HsGrey);
    EXPECT_EQ(FeatureSet::parse("red_mean, hs_hist_grey").features.back(), Feature::HsGrey);
    EXPECT_THROW(FeatureSet::parse("hs_hist,hs_hist_red"), std::invalid_argument);  // twice
    EXPECT_THROW(FeatureSet::parse("red_mean,paper"), std::invalid_argument);
    for (const Feature f : hs_histogram_features()) {
        const FeatureInfo info = feature_info(f);
        EXPECT_GE(info.hs_bin, 0);
        EXPECT_EQ(info.moment, 1);
        EXPECT_FALSE(info.is_laws);
    }
    EXPECT_EQ(feature_info(Feature::S3S3Kurt).hs_bin, -1);
}

TEST(HsHistogramFeatures, MatchSlowReferenceByTheirDefinition) {
    // The reference computes each pixel's share in double without the extractor's integer
    // rounding (at most 0.5 / 255 per pixel); PixelLaser's features keep their own tolerance.
    const FeatureSet set = every_feature();
    for (const int smoothing : {1, 5}) {
        FeatureSet s = set;
        s.hsv_smoothing = smoothing;
        PatchFeatureExtractor ex(s);
        const cv::Mat img = colourful_image(67, 53, 3 + static_cast<unsigned>(smoothing));
        ex.prepare(img);
        std::mt19937 rng(11);
        for (int k = 0; k < 10; ++k) {
            const int size = 4 + static_cast<int>(rng() % 17);
            const int x = static_cast<int>(rng() % (img.cols - size + 1));
            const int y = static_cast<int>(rng() % (img.rows - size + 1));
            const std::vector<float> fast = features_of(ex, x, y, size);
            const std::vector<float> ref = reference_patch_features(img, s, x, y, size);
            for (std::size_t i = 0; i < fast.size(); ++i) {
                const bool bin = feature_info(s.features[i]).hs_bin >= 0;
                const double tol = bin ? 0.5 / 255.0 + 1e-6 : 1e-4 * (1.0 + std::abs(ref[i]));
                EXPECT_NEAR(fast[i], ref[i], tol) << feature_name(s.features[i]) << " size " << size
                                                  << " smoothing " << smoothing;
            }
        }
    }
}

TEST(HsHistogramFeatures, EveryModeOfTheExtractorGivesTheSameBits) {
    // Whole-frame integrals, sparse strips, dense strips and the direct sums.
    const FeatureSet set = FeatureSet::parse("green_mean,hs_hist,laws_e3s3_var");
    const cv::Mat img = colourful_image(90, 60, 5);
    PatchFeatureExtractor full(set), sparse(set), dense(set);
    full.prepare(img);
    const std::vector<int> few = {0, 35, 70};
    std::vector<int> every;
    for (int x = 0; x + 20 <= img.cols; ++x) every.push_back(x);
    sparse.prepare_strips(img, 0, 20, few);
    dense.prepare_strips(img, 0, 20, every);
    std::vector<float> a(static_cast<std::size_t>(set.dims())), b(a.size()), c(a.size()),
        d(a.size());
    for (const int x : few) {
        for (int y = 0; y + 20 <= img.rows; y += 7) {
            full.compute(x, y, 20, a.data());
            sparse.compute(x, y, 20, b.data());
            dense.compute(x, y, 20, c.data());
            full.compute_direct(x, y, 20, d.data());
            for (std::size_t i = 0; i < a.size(); ++i) {
                ASSERT_EQ(a[i], b[i]) << feature_name(set.features[i]) << " x " << x << " y " << y;
                ASSERT_EQ(a[i], c[i]) << feature_name(set.features[i]) << " x " << x << " y " << y;
                ASSERT_EQ(a[i], d[i]) << feature_name(set.features[i]) << " x " << x << " y " << y;
            }
        }
    }
}

TEST(HsHistogramFeatures, BinsSumToOneAndKnownColoursFallInTheirBins) {
    const FeatureSet set = FeatureSet::parse("hs_hist");
    PatchFeatureExtractor ex(set);
    const cv::Mat img = colourful_image(64, 48, 9);
    ex.prepare(img);
    for (int y = 0; y + 10 <= img.rows; y += 9) {
        for (int x = 0; x + 10 <= img.cols; x += 11) {
            const std::vector<float> h = features_of(ex, x, y, 10);
            double sum = 0.0;
            for (const float v : h) {
                EXPECT_GE(v, 0.0f);
                EXPECT_LE(v, 1.0f);
                sum += v;
            }
            EXPECT_NEAR(sum, 1.0, 1e-5) << x << "," << y;
        }
    }
    // Flat patches (BGR): pure red, grey, half-saturated yellow (hue 30), orange between red and
    // yellow (hue 15), pure blue (hue 120).
    struct Case {
        cv::Scalar bgr;
        std::vector<float> expected;  // red yellow green cyan blue magenta grey
    };
    const std::vector<Case> cases = {
        {cv::Scalar(0, 0, 255), {1, 0, 0, 0, 0, 0, 0}},
        {cv::Scalar(90, 90, 90), {0, 0, 0, 0, 0, 0, 1}},
        {cv::Scalar(100, 200, 200), {0, 0.5f, 0, 0, 0, 0, 0.5f}},
        {cv::Scalar(0, 128, 255), {0.5f, 0.5f, 0, 0, 0, 0, 0}},
        {cv::Scalar(255, 0, 0), {0, 0, 0, 0, 1, 0, 0}},
    };
    for (const Case& k : cases) {
        PatchFeatureExtractor one(set);
        one.prepare(cv::Mat(24, 24, CV_8UC3, k.bgr));
        const std::vector<float> h = features_of(one, 2, 2, 20);
        for (std::size_t i = 0; i < h.size(); ++i)
            EXPECT_NEAR(h[i], k.expected[i], 0.01)
                << feature_name(set.features[i]) << " of " << k.bgr;
    }
}

TEST(HsHistogramFeatures, InvariantToBrightnessScaling) {
    // The same surfaces at half the light (every channel halved, as a shadow or a shorter
    // exposure does): the bins barely move, the red mean halves.
    FeatureSet set = FeatureSet::parse("red_mean,hs_hist");
    set.hsv_smoothing = 1;
    cv::Mat bright = colourful_image(80, 60, 13);
    cv::Mat dim;
    bright.convertTo(dim, CV_8UC3, 0.5);
    PatchFeatureExtractor a(set), b(set);
    a.prepare(bright);
    b.prepare(dim);
    double worst = 0.0;
    for (int y = 0; y + 20 <= bright.rows; y += 10) {
        for (int x = 0; x + 20 <= bright.cols; x += 10) {
            const std::vector<float> fa = features_of(a, x, y, 20), fb = features_of(b, x, y, 20);
            EXPECT_NEAR(fb[0], 0.5 * fa[0], 0.6);  // red_mean is not invariant
            for (std::size_t i = 1; i < fa.size(); ++i)
                worst = std::max(worst, static_cast<double>(std::abs(fa[i] - fb[i])));
        }
    }
    EXPECT_LT(worst, 0.03);  // the 8-bit rounding of halved values and of the HSV conversion
    EXPECT_GT(worst, 0.0);   // (not bit-identical: the comparison sees the features)
}

}  // namespace
}  // namespace monoscan::features

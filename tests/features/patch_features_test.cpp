#include "features/patch_features.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>
#include <stdexcept>
#include <string_view>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/cpu_clones.hpp"
#include "features/binomial_rows.hpp"
#include "features/patch_features_reference.hpp"

namespace monoscan::features {
namespace {

cv::Mat random_image(int w, int h, unsigned seed) {
    cv::Mat img(h, w, CV_8UC3);
    cv::RNG rng(seed);
    rng.fill(img, cv::RNG::UNIFORM, 0, 256);
    return img;
}

void expect_close(const std::vector<float>& a, const float* b, const FeatureSet& set) {
    for (std::size_t i = 0; i < a.size(); ++i) {
        const double tol = 1e-4 * (1.0 + std::abs(a[i]));
        EXPECT_NEAR(a[i], b[i], tol) << feature_name(set.features[i]);
    }
}

// Every patch of `size` at the strips' left edges, every y_step rows: it is available in the
// strip extractor and its features equal the fully prepared one's bit for bit.
void expect_strips_equal_full(const PatchFeatureExtractor& full,
                              const PatchFeatureExtractor& strips, const FeatureSet& set, int size,
                              const std::vector<int>& lefts, int y_step) {
    std::vector<float> a(static_cast<std::size_t>(set.dims())), b(a.size());
    for (const int x : lefts) {
        for (int y = 0; y + size <= full.height(); y += y_step) {
            ASSERT_TRUE(strips.patch_fits(x, y, size)) << "size " << size << " x " << x;
            full.compute(x, y, size, a.data());
            strips.compute(x, y, size, b.data());
            for (std::size_t i = 0; i < a.size(); ++i) {
                ASSERT_EQ(a[i], b[i]) << "size " << size << " x " << x << " y " << y << " "
                                      << feature_name(set.features[i]);
            }
        }
    }
}

TEST(PatchFeatures, MatchesSlowReferenceOnRandomImages) {
    const FeatureSet set = FeatureSet::all();
    PatchFeatureExtractor ex(set);
    std::mt19937 rng(7);
    for (unsigned seed = 1; seed <= 2; ++seed) {
        const cv::Mat img = random_image(61, 47, seed);
        ex.prepare(img);
        std::vector<float> fast(static_cast<std::size_t>(set.dims()));
        for (int k = 0; k < 12; ++k) {
            const int size = 3 + static_cast<int>(rng() % 18);
            // Include the borders (reflect-101 Laws responses) and interior patches.
            const int x = k == 0 ? 0 : static_cast<int>(rng() % (img.cols - size + 1));
            const int y =
                k == 1 ? img.rows - size : static_cast<int>(rng() % (img.rows - size + 1));
            ex.compute(x, y, size, fast.data());
            expect_close(reference_patch_features(img, set, x, y, size), fast.data(), set);
        }
    }
}

TEST(PatchFeatures, StructuredImageWithLargeMeansMatchesReference) {
    // Smooth bright gradients stress the cancellation in the raw-moment formulas.
    cv::Mat img(40, 50, CV_8UC3);
    for (int r = 0; r < img.rows; ++r) {
        for (int c = 0; c < img.cols; ++c) {
            img.at<cv::Vec3b>(r, c) = cv::Vec3b(static_cast<std::uint8_t>(200 + (r % 7)),
                                                static_cast<std::uint8_t>(240 + (c % 5)),
                                                static_cast<std::uint8_t>(250 - (r + c) % 3));
        }
    }
    const FeatureSet set = FeatureSet::all();
    PatchFeatureExtractor ex(set);
    ex.prepare(img);
    std::vector<float> fast(static_cast<std::size_t>(set.dims()));
    ex.compute(5, 7, 20, fast.data());
    expect_close(reference_patch_features(img, set, 5, 7, 20), fast.data(), set);
}

TEST(PatchFeatures, FlatPatchHasZeroVarianceAndKurtosis) {
    const cv::Mat img(30, 30, CV_8UC3, cv::Scalar(10, 20, 30));
    const FeatureSet set = FeatureSet::parse("red_mean,red_var,laws_e3s3_var,laws_e3s3_kurtosis");
    PatchFeatureExtractor ex(set);
    ex.prepare(img);
    float f[4];
    ex.compute(4, 4, 20, f);
    EXPECT_FLOAT_EQ(f[0], 30.0f);
    EXPECT_FLOAT_EQ(f[1], 0.0f);
    EXPECT_FLOAT_EQ(f[2], 0.0f);
    EXPECT_FLOAT_EQ(f[3], 0.0f);
}

TEST(PatchFeatures, LazyBottomUpPreparationEqualsFullPreparation) {
    const cv::Mat img = random_image(64, 48, 3);
    // With HSV features, so that the smoothing before the HSV conversion is extended row by
    // row too (it must read the rows above and below the prepared ones).
    const FeatureSet set = FeatureSet::parse(
        "red_mean,green_var,hue_mean,saturation_var,laws_e3s3_var,laws_e3s3_kurtosis");
    PatchFeatureExtractor full(set), lazy(set);
    full.prepare(img);
    lazy.prepare_rows(img, 40);
    EXPECT_EQ(lazy.prepared_top(), 40);
    EXPECT_FALSE(lazy.patch_fits(0, 20, 20));
    for (int top = 39; top >= 36; --top) lazy.extend_up(top);
    lazy.extend_up(25);
    lazy.extend_up(3);
    EXPECT_TRUE(lazy.patch_fits(0, 3, 20));
    float a[6], b[6];
    for (int y = 3; y + 20 <= 48; y += 5) {
        full.compute(10, y, 20, a);
        lazy.compute(10, y, 20, b);
        for (int i = 0; i < 6; ++i) EXPECT_EQ(a[i], b[i]) << "row " << y << " feature " << i;
    }
}

// Strip mode keeps only the strips of given left edges; the sums are the same exact integers,
// so the features must equal the 2-D integral's bit for bit, sparse (few strips, summed
// directly) and dense (running sums of whole rows) alike, also when extended upward.
// Dense strips keep most power sums in 32 bits; extreme images (0/255 stripes and checks,
// the largest Laws responses) and a patch large enough to need 64 bits for some of them must
// still give the 2-D integral's features bit for bit.
TEST(PatchFeatures, DenseStripsAreExactOnExtremeImages) {
    cv::Mat img(60, 90, CV_8UC3);
    for (int r = 0; r < img.rows; ++r) {
        for (int c = 0; c < img.cols; ++c) {
            const bool on = r < 30 ? (r + c) % 2 == 0 : (c / 2) % 2 == 0;
            img.at<cv::Vec3b>(r, c) = on ? cv::Vec3b(255, 255, 255) : cv::Vec3b(0, 0, 0);
        }
    }
    const FeatureSet set = FeatureSet::all();
    PatchFeatureExtractor full(set), strips(set);
    full.prepare(img);
    for (const int size : {12, 40}) {
        std::vector<int> dense;
        for (int x = 0; x + size <= img.cols; ++x) dense.push_back(x);
        strips.prepare_strips(img, 0, size, dense);
        expect_strips_equal_full(full, strips, set, size, dense, 7);
    }
}

// Sparse strips (few left edges) run SIMD kernels with 32-bit lanes; on extreme images (the
// largest Laws responses) and for patch sizes below, inside and above the kernels' exact range
// they must still give the 2-D integral's features bit for bit.
TEST(PatchFeatures, SparseStripsAreExactOnExtremeImages) {
    cv::Mat img(150, 160, CV_8UC3);
    for (int r = 0; r < img.rows; ++r) {
        for (int c = 0; c < img.cols; ++c) {
            const bool on = r < 60 ? (r + c) % 2 == 0 : (c / 2 + r / 3) % 2 == 0;
            img.at<cv::Vec3b>(r, c) = on ? cv::Vec3b(255, 255, 255) : cv::Vec3b(0, 0, 0);
        }
    }
    const FeatureSet set = FeatureSet::all();
    PatchFeatureExtractor full(set), strips(set);
    full.prepare(img);
    for (const int size : {5, 8, 13, 20, 130}) {
        // Together at most about as wide as the image: the sparse layout.
        std::vector<int> sparse = {0, img.cols - size};
        if (3 * size <= img.cols) sparse.push_back((img.cols - size) / 2 + 1);
        strips.prepare_strips(img, img.rows - size, size, sparse);
        strips.extend_up(0);
        expect_strips_equal_full(full, strips, set, size, sparse, 3);
    }
}

TEST(PatchFeatures, StripModeEqualsTwoDimensionalIntegral) {
    const cv::Mat img = random_image(80, 50, 11);
    const FeatureSet set = FeatureSet::parse(
        "red_mean,red_var,hue_mean,saturation_var,laws_e3s3_var,laws_e3s3_kurtosis,"
        "laws_l3l3_kurtosis,laws_s3s3_var");
    const int size = 12;
    PatchFeatureExtractor full(set), strips(set);
    full.prepare(img);
    std::vector<int> dense;
    for (int x = 0; x + size <= img.cols; ++x) dense.push_back(x);
    std::vector<int> sparse = {0, 68, 30, 30, 13};  // any order, duplicates allowed
    for (const std::vector<int>* lefts : {&sparse, &dense}) {
        strips.prepare_strips(img, 30, size, *lefts);
        EXPECT_TRUE(strips.strip_mode());
        EXPECT_EQ(strips.prepared_top(), 30);
        strips.extend_up(7);
        strips.extend_up(0);
        expect_strips_equal_full(full, strips, set, size, *lefts, 3);
    }
    // Only the strips' patches are available.
    strips.prepare_strips(img, 0, size, sparse);
    EXPECT_FALSE(strips.patch_fits(1, 0, size));
    EXPECT_FALSE(strips.patch_fits(0, 0, size + 1));
    EXPECT_TRUE(strips.patch_fits(13, 0, size));
    // Back to the 2-D mode.
    strips.prepare(img);
    EXPECT_FALSE(strips.strip_mode());
    EXPECT_TRUE(strips.patch_fits(1, 0, size + 1));
}

// compute_direct sums any patch's pixels: bit for bit the 2-D integral's features, in every
// mode (2-D, sparse and dense strips, lazily prepared rows), on random and extreme images.
TEST(PatchFeatures, DirectSumsEqualTheIntegrals) {
    cv::Mat extreme(60, 90, CV_8UC3);
    for (int r = 0; r < extreme.rows; ++r) {
        for (int c = 0; c < extreme.cols; ++c) {
            const bool on = (r + c) % 2 == 0;
            extreme.at<cv::Vec3b>(r, c) = on ? cv::Vec3b(255, 255, 255) : cv::Vec3b(0, 0, 0);
        }
    }
    const FeatureSet set = FeatureSet::all();
    std::vector<float> a(static_cast<std::size_t>(set.dims())), b(a.size());
    for (const cv::Mat& img : {random_image(90, 60, 5), extreme}) {
        PatchFeatureExtractor full(set), other(set);
        full.prepare(img);
        std::vector<int> dense;
        for (int x = 0; x + 20 <= img.cols; ++x) dense.push_back(x);
        for (int mode = 0; mode < 4; ++mode) {
            if (mode == 0) other.prepare(img);
            if (mode == 1) other.prepare_rows(img, 25);
            if (mode == 2) other.prepare_strips(img, 25, 20, {0, 35});
            if (mode == 3) other.prepare_strips(img, 25, 20, dense);
            for (int y = 25; y + 20 <= img.rows; y += 7) {
                for (int x = 0; x + 20 <= img.cols; x += 3) {
                    full.compute(x, y, 20, a.data());
                    other.compute_direct(x, y, 20, b.data());
                    for (std::size_t i = 0; i < a.size(); ++i) {
                        ASSERT_EQ(a[i], b[i]) << "mode " << mode << " x " << x << " y " << y << " "
                                              << feature_name(set.features[i]);
                    }
                }
            }
            // Above the prepared rows (all modes but the first) or outside the image: refused.
            if (mode > 0) {
                EXPECT_THROW(other.compute_direct(0, 24, 20, b.data()), std::invalid_argument);
            }
            EXPECT_THROW(other.compute_direct(img.cols - 19, 30, 20, b.data()),
                         std::invalid_argument);
        }
    }
}

// compute_direct makes a row's values in blocks of 64 columns: patches wider than a block (and
// touching the image's borders, where the Laws filters reflect) sum the same integers too.
TEST(PatchFeatures, DirectSumsOfWidePatchesEqualTheIntegrals) {
    const cv::Mat img = random_image(150, 100, 9);
    const FeatureSet set = FeatureSet::all();
    PatchFeatureExtractor full(set);
    full.prepare(img);
    std::vector<float> a(static_cast<std::size_t>(set.dims())), b(a.size());
    for (const int size : {63, 64, 65, 100}) {
        for (const int x : {0, 150 - size, (150 - size) / 2}) {
            for (const int y : {0, 100 - size}) {
                full.compute(x, y, size, a.data());
                full.compute_direct(x, y, size, b.data());
                for (std::size_t i = 0; i < a.size(); ++i)
                    ASSERT_EQ(a[i], b[i]) << "size " << size << " x " << x << " y " << y << " "
                                          << feature_name(set.features[i]);
            }
        }
    }
}

TEST(PatchFeatures, StripModeRejectsBadLayouts) {
    const cv::Mat img = random_image(40, 30, 2);
    PatchFeatureExtractor ex(FeatureSet::paper_default());
    EXPECT_THROW(ex.prepare_strips(img, 0, 20, {21}), std::invalid_argument);
    EXPECT_THROW(ex.prepare_strips(img, 0, 20, {-1}), std::invalid_argument);
    EXPECT_THROW(ex.prepare_strips(img, 0, 31, {0}), std::invalid_argument);
    EXPECT_THROW(ex.prepare_strips(img, 0, 0, {0}), std::invalid_argument);
    EXPECT_FALSE(ex.patch_fits(0, 0, 20));  // nothing prepared after a failed call
}

TEST(PatchFeatures, ReusesBuffersAcrossFramesOfTheSameSize) {
    const FeatureSet set = FeatureSet::paper_default();
    PatchFeatureExtractor ex(set);
    const cv::Mat a = random_image(32, 32, 5), b = random_image(32, 32, 6);
    ex.prepare(a);
    ex.prepare(b);
    float f[6];
    ex.compute(2, 3, 20, f);
    expect_close(reference_patch_features(b, set, 2, 3, 20), f, set);
}

TEST(PatchFeatures, HsvSmoothingIsTheBinomialKernel) {
    // OpenCV's 8-bit Gaussian (sigma 0) of sizes 3 and 5 is the binomial kernel in exact fixed
    // point, which the slow reference computes directly (the extractor's own rows: below).
    const cv::Mat img = random_image(37, 29, 5);
    for (const int k : {3, 5}) {
        cv::Mat fast;
        cv::GaussianBlur(img, fast, cv::Size(k, k), 0.0, 0.0, cv::BORDER_REFLECT_101);
        const cv::Mat slow = binomial_smoothing(img, k);
        EXPECT_EQ(cv::norm(fast, slow, cv::NORM_INF), 0.0) << "size " << k;
    }
    EXPECT_EQ(cv::norm(binomial_smoothing(img, 1), img, cv::NORM_INF), 0.0);
    EXPECT_THROW(binomial_smoothing(img, 7), std::invalid_argument);
}

// The rows of `bgr`'s smoothing, made in bottom-up chunks of `chunk` rows as the extractor asks
// for them; rows never asked for stay 7.
cv::Mat smooth_in_chunks(const cv::Mat& bgr, int size, int top, int chunk) {
    cv::Mat out(bgr.size(), CV_8UC3, cv::Scalar::all(7));
    std::vector<std::uint16_t> scratch;
    for (int end = bgr.rows; end > top; end -= chunk)
        binomial_smooth_rows(bgr, size, std::max(top, end - chunk), end, out, scratch);
    return out;
}

// CTest runs this executable twice, the second time with MONOSCAN_NO_AVX2=1
// (tests/features/CMakeLists.txt): the row kernels' baseline versions must pass the same tests.
TEST(BinomialRows, TheEnvironmentChoosesTheKernelVersion) {
    const char* off = std::getenv("MONOSCAN_NO_AVX2");
    if (off && *off && std::string_view(off) != "0") {
        EXPECT_FALSE(core::use_avx2());
    } else {
#if defined(__x86_64__) && defined(__GNUC__)
        EXPECT_EQ(core::use_avx2(), __builtin_cpu_supports("avx2") != 0);
#else
        EXPECT_FALSE(core::use_avx2());
#endif
    }
}

TEST(BinomialRows, AreTheSlowReferenceAndOpenCvGaussian) {
    // Widths around the SIMD block (16 bytes) and the borders; the narrowest image the
    // extractor takes (3 x 3, where the 5x5 kernel reflects twice); extreme values (all 255:
    // the largest sum, 256 x 255 + 128, must not wrap).
    cv::Mat white(9, 23, CV_8UC3, cv::Scalar::all(255));
    std::vector<cv::Mat> images = {white,
                                   random_image(3, 3, 1),
                                   random_image(5, 4, 2),
                                   random_image(6, 7, 3),
                                   random_image(11, 9, 4),
                                   random_image(640, 21, 5)};
    for (unsigned seed = 10; seed < 16; ++seed)
        images.push_back(random_image(3 + static_cast<int>(seed * 7 % 40), 12, seed));
    for (const cv::Mat& img : images) {
        for (const int k : {3, 5}) {
            const cv::Mat slow = binomial_smoothing(img, k);
            const cv::Mat whole = smooth_in_chunks(img, k, 0, img.rows);
            EXPECT_EQ(cv::norm(whole, slow, cv::NORM_INF), 0.0)
                << img.cols << "x" << img.rows << " size " << k;
            cv::Mat opencv;
            cv::GaussianBlur(img, opencv, cv::Size(k, k), 0.0, 0.0, cv::BORDER_REFLECT_101);
            EXPECT_EQ(cv::norm(whole, opencv, cv::NORM_INF), 0.0)
                << img.cols << "x" << img.rows << " size " << k;
        }
    }
}

TEST(BinomialRows, WriteOnlyTheRowsAskedForWhateverTheChunks) {
    const cv::Mat img = random_image(37, 29, 8);
    for (const int k : {3, 5}) {
        const cv::Mat slow = binomial_smoothing(img, k);
        for (const int chunk : {1, 2, 5, 24}) {
            const int top = 6;
            const cv::Mat rows = smooth_in_chunks(img, k, top, chunk);
            EXPECT_EQ(
                cv::norm(rows.rowRange(top, img.rows), slow.rowRange(top, img.rows), cv::NORM_INF),
                0.0)
                << "size " << k << " chunk " << chunk;
            EXPECT_EQ(cv::countNonZero(rows.rowRange(0, top).reshape(1) != 7), 0)
                << "size " << k << " chunk " << chunk;
        }
    }
}

TEST(BinomialRows, RejectBadInput) {
    const cv::Mat img = random_image(8, 8, 9);
    cv::Mat out(img.size(), CV_8UC3);
    std::vector<std::uint16_t> scratch;
    EXPECT_THROW(binomial_smooth_rows(img, 7, 0, 8, out, scratch), std::invalid_argument);
    EXPECT_THROW(binomial_smooth_rows(img, 5, 0, 9, out, scratch), std::invalid_argument);
    EXPECT_THROW(binomial_smooth_rows(img, 5, 5, 4, out, scratch), std::invalid_argument);
    cv::Mat in_place = img.clone();
    EXPECT_THROW(binomial_smooth_rows(in_place, 5, 0, 8, in_place, scratch), std::invalid_argument);
    cv::Mat small(4, 8, CV_8UC3);
    EXPECT_THROW(binomial_smooth_rows(img, 5, 0, 4, small, scratch), std::invalid_argument);
    const cv::Mat narrow = random_image(2, 8, 1);
    cv::Mat narrow_out(narrow.size(), CV_8UC3);
    EXPECT_THROW(binomial_smooth_rows(narrow, 3, 0, 8, narrow_out, scratch), std::invalid_argument);
    cv::Mat grey(8, 8, CV_8UC1);
    EXPECT_THROW(binomial_smooth_rows(grey, 3, 0, 8, out, scratch), std::invalid_argument);
    binomial_smooth_rows(img, 5, 3, 3, out, scratch);  // an empty range is fine
}

TEST(PatchFeatures, HsvSmoothingTakesTheNoiseBiasOutOfSaturation) {
    // A flat grey-brown surface (the lab carpet's colour, R 84, G 77, B 69: saturation
    // 255 * 15 / 84 = 45.5), lit fully and at half (a vignetted corner, a darker exposure),
    // under the same pixel noise of 6 grey levels. Per pixel, noise widens max - min of the
    // three channels, so the patch's mean saturation comes out too high, the more the darker
    // the surface: the same floor looks different by brightness. Smoothed first, it stays
    // close to the surface's saturation at both brightnesses.
    const auto saturation_mean = [](double gain, int smoothing) {
        cv::Mat img(60, 60, CV_8UC3);
        std::mt19937 rng(7);
        std::normal_distribution<double> noise(0.0, 6.0);
        const double bgr[3] = {69, 77, 84};
        for (int r = 0; r < img.rows; ++r) {
            for (int c = 0; c < img.cols; ++c) {
                for (int ch = 0; ch < 3; ++ch)
                    img.at<cv::Vec3b>(r, c)[ch] =
                        cv::saturate_cast<std::uint8_t>(gain * bgr[ch] + noise(rng));
            }
        }
        FeatureSet set = FeatureSet::parse("saturation_mean");
        set.hsv_smoothing = smoothing;
        PatchFeatureExtractor ex(set);
        ex.prepare(img);
        float f = 0.0f;
        ex.compute(20, 20, 20, &f);
        return static_cast<double>(f);
    };
    const double truth = 255.0 * 15.0 / 84.0;
    // Measured: per pixel 50.2 and 67.3, smoothed 46.3 and 47.3.
    EXPECT_GT(saturation_mean(0.5, 1) - saturation_mean(1.0, 1), 10.0);
    EXPECT_LT(std::abs(saturation_mean(0.5, 5) - saturation_mean(1.0, 5)), 3.0);
    for (const double gain : {1.0, 0.5}) EXPECT_NEAR(saturation_mean(gain, 5), truth, 3.0) << gain;
}

TEST(PatchFeatures, BadInputIsRejected) {
    PatchFeatureExtractor ex(FeatureSet::paper_default());
    EXPECT_THROW(ex.prepare(cv::Mat()), std::invalid_argument);
    EXPECT_THROW(ex.prepare(cv::Mat(10, 10, CV_8UC1)), std::invalid_argument);
    EXPECT_THROW(PatchFeatureExtractor(FeatureSet{}), std::invalid_argument);
    FeatureSet even = FeatureSet::parse("hue_mean");
    even.hsv_smoothing = 4;
    EXPECT_THROW(PatchFeatureExtractor{even}, std::invalid_argument);
    const cv::Mat img = random_image(20, 20, 1);
    EXPECT_THROW(reference_patch_features(img, FeatureSet::paper_default(), 5, 5, 20),
                 std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::features

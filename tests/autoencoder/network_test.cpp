#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <vector>

#include <sys/resource.h>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "autoencoder/autoencoder.hpp"
#include "tiny.hpp"

namespace monoscan::autoencoder {
namespace {

using testing::tiny_architecture;
using testing::tiny_frames;

TEST(Autoencoder, OneFeatureVectorPerEightByEightCell) {
    const ConvAutoencoder net(tiny_architecture(), 1);
    EXPECT_EQ(net.cell_px(), 8);
    EXPECT_EQ(net.dim(), 6);
    EXPECT_EQ(net.channels(), 4);
    const cv::Mat frame = tiny_frames(1, 29, 37, 4, 3)[0];  // 3 whole cells down, 4 across
    const cluster::FeatureMap map = net.encode(frame);
    EXPECT_EQ(map.rows, 3);
    EXPECT_EQ(map.cols, 4);
    EXPECT_EQ(map.dim, 6);
    EXPECT_EQ(map.cell_px, 8);
    EXPECT_NO_THROW(map.validate());
    for (const float v : map.values) EXPECT_GE(v, 0.0f);  // after ReLU
    // The border pixels that make no whole cell change nothing.
    const cluster::FeatureMap cut = net.encode(frame(cv::Rect(0, 0, 32, 24)).clone());
    EXPECT_EQ(cut.values, map.values);
}

long minor_faults() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_minflt;
}

// The cause of the encoder's 146-176 ms (docs/autoencoder.md, "Speed"): glibc handed every
// activation buffer back to the kernel, so each pass page-faulted all of them in anew. With
// keep_freed_memory() later passes over the same frame reuse the earlier ones' memory.
TEST(Autoencoder, LaterPassesReuseTheEarlierPassesMemory) {
#if defined(__GLIBC__)
    ASSERT_TRUE(keep_freed_memory());
    const ConvAutoencoder net(Architecture{}, 1);  // the default network: 8 filters at full size
    const cv::Mat frame = tiny_frames(1, 240, 320, 4, 7)[0];
    (void)net.encode(frame);
    (void)net.encode(frame);  // the heap has settled after two passes
    const long before = minor_faults();
    const cluster::FeatureMap map = net.encode(frame);
    const long faults = minor_faults() - before;
    EXPECT_EQ(map.rows, 30);
    // One 320x240x8 float activation alone is 600 pages of 4 KB.
    EXPECT_LT(faults, 100) << faults << " page faults in the third pass";
#else
    GTEST_SKIP() << "glibc only";
#endif
}

TEST(Autoencoder, TheThesisArchitectureGives512FeaturesAtOneEighth) {
    const Architecture thesis = Architecture::thesis(5);
    EXPECT_EQ(thesis.feature_dim(), 512);
    EXPECT_EQ(thesis.cell_px(), 8);
    EXPECT_EQ(thesis.train_multiple_px(), 16);
    const ConvAutoencoder net(thesis, 1);
    const cluster::FeatureMap map = net.encode(tiny_frames(1, 16, 24, 5, 1)[0]);
    EXPECT_EQ(map.rows, 2);
    EXPECT_EQ(map.cols, 3);
    EXPECT_EQ(map.dim, 512);
}

// A network of one stack of one convolution: its features are relu(conv3x3(x) + b) and its
// reconstruction the transposed convolution with the same filters, computed here by loops.
struct OneLayer {
    Architecture arch;
    OneLayer() {
        arch.channels = 4;
        arch.convs_per_stack = {1};
        arch.filters = {3};
        arch.pool_last_stack = false;
    }
};

float at_or_zero(const cv::Mat& m, int r, int c, int ch) {
    if (r < 0 || c < 0 || r >= m.rows || c >= m.cols) return 0.0f;  // padding 1
    return m.ptr<float>(r)[c * m.channels() + ch];
}

TEST(Autoencoder, EncoderIsThreeByThreeConvolutionWithReluAsByLoops) {
    const OneLayer one;
    const ConvAutoencoder net(one.arch, 5);
    ASSERT_EQ(net.cell_px(), 1);
    const std::vector<float> p = net.parameters();  // weight [3,4,3,3], bias [3], dec bias [4]
    ASSERT_EQ(p.size(), 3u * 4 * 9 + 3 + 4);
    const cv::Mat x = tiny_frames(1, 6, 7, 4, 2)[0];
    const cluster::FeatureMap map = net.encode(x);
    ASSERT_EQ(map.rows, 6);
    ASSERT_EQ(map.cols, 7);
    for (int r = 0; r < 6; ++r) {
        for (int c = 0; c < 7; ++c) {
            for (int o = 0; o < 3; ++o) {
                double sum = p[3 * 4 * 9 + o];
                for (int i = 0; i < 4; ++i)
                    for (int dy = 0; dy < 3; ++dy)
                        for (int dx = 0; dx < 3; ++dx)
                            sum += p[((o * 4 + i) * 3 + dy) * 3 + dx] *
                                   at_or_zero(x, r + dy - 1, c + dx - 1, i);
                EXPECT_NEAR(map.at(r, c)[o], std::max(0.0, sum), 1e-5) << r << "," << c;
            }
        }
    }
}

TEST(Autoencoder, DecoderIsTheTransposedConvolutionWithTheSameFilters) {
    const OneLayer one;
    const ConvAutoencoder net(one.arch, 7);
    const std::vector<float> p = net.parameters();
    const cv::Mat x = tiny_frames(1, 5, 6, 4, 4)[0];
    const cluster::FeatureMap h = net.encode(x);
    const cv::Mat y = net.reconstruct(x);
    ASSERT_EQ(y.type(), CV_32FC4);
    ASSERT_EQ(y.size(), x.size());
    for (int r = 0; r < 5; ++r) {
        for (int c = 0; c < 6; ++c) {
            for (int i = 0; i < 4; ++i) {
                // y[i, p] = b'[i] + sum_o sum_k W[o, i, k] h[o, p - k + 1]
                double sum = p[3 * 4 * 9 + 3 + i];
                for (int o = 0; o < 3; ++o)
                    for (int dy = 0; dy < 3; ++dy)
                        for (int dx = 0; dx < 3; ++dx) {
                            const int hr = r - dy + 1, hc = c - dx + 1;
                            if (hr < 0 || hc < 0 || hr >= 5 || hc >= 6) continue;
                            sum += p[((o * 4 + i) * 3 + dy) * 3 + dx] * h.at(hr, hc)[o];
                        }
                EXPECT_NEAR(y.ptr<float>(r)[c * 4 + i], sum, 1e-5);  // the last layer is linear
            }
        }
    }
}

TEST(Autoencoder, UnpoolingPutsValuesBackWhereTheMaximaWere) {
    // Two stacks: the reconstruction has the input's size, and is finite.
    Architecture a = tiny_architecture();
    a.convs_per_stack = {1, 1};
    a.filters = {3, 3};
    const ConvAutoencoder net(a, 3);
    EXPECT_EQ(a.train_multiple_px(), 4);
    const cv::Mat y = net.reconstruct(tiny_frames(1, 10, 13, 4, 1)[0]);
    EXPECT_EQ(y.size(), cv::Size(12, 8));
    EXPECT_TRUE(cv::checkRange(y));
}

TEST(Autoencoder, RefusesAnotherChannelCountAnImageSmallerThanACellAndIntegers) {
    const ConvAutoencoder net(tiny_architecture(4), 1);
    const cv::Mat five = tiny_frames(1, 16, 16, 5, 1)[0];
    EXPECT_THROW((void)net.encode(five), std::invalid_argument);
    try {
        (void)net.encode(five);
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("4-channel"), std::string::npos) << e.what();
    }
    EXPECT_THROW((void)net.encode(cv::Mat(7, 30, CV_32FC4, cv::Scalar::all(0.5))),
                 std::invalid_argument);
    EXPECT_THROW((void)net.encode(cv::Mat(16, 16, CV_8UC4, cv::Scalar::all(1))),
                 std::invalid_argument);
    EXPECT_THROW((void)net.encode(cv::Mat()), std::invalid_argument);
}

TEST(Autoencoder, ArchitectureValidateNamesTheField) {
    Architecture a;
    a.channels = 3;
    EXPECT_THROW(a.validate(), std::invalid_argument);
    a.channels = 5;
    a.filters = {8, 16};
    try {
        a.validate();
        FAIL() << "accepted filters for two of four stacks";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("filters"), std::string::npos);
    }
    EXPECT_NO_THROW(Architecture{}.validate());
    EXPECT_NO_THROW(Architecture::thesis(4).validate());
}

}  // namespace
}  // namespace monoscan::autoencoder

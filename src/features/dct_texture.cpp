#include "features/dct_texture.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace monoscan::features {

int dct_region(int row, int col) {
    if (row < 0 || col < 0 || row >= kDctPatchSize || col >= kDctPatchSize)
        throw std::invalid_argument("dct_region: coefficient outside the 16x16 patch");
    if (row < 2 && col < 2) return row * 2 + col;  // C0..C3: single coefficients
    // Level of the dyadic block: 2x2 blocks at level 1 (indices < 4), 4x4 at 2, 8x8 at 3.
    int level = 1;
    while (row >= (2 << level) || col >= (2 << level)) ++level;
    const int half = 1 << level;  // the block's size; the level spans [0, 2 * half)
    const bool right = col >= half, below = row >= half;
    const int within = right && below ? 2 : (below ? 1 : 0);  // right, below, diagonal
    return 4 + 3 * (level - 1) + within;
}

namespace {

struct RegionTable {
    std::array<int, kDctPatchSize * kDctPatchSize> region{};
    std::array<int, kDctFeatureCount> size{};
    RegionTable() {
        for (int r = 0; r < kDctPatchSize; ++r)
            for (int c = 0; c < kDctPatchSize; ++c) {
                const int k = dct_region(r, c);
                region[static_cast<std::size_t>(r * kDctPatchSize + c)] = k;
                ++size[static_cast<std::size_t>(k)];
            }
    }
};

const RegionTable& table() {
    static const RegionTable t;
    return t;
}

DctFeatures features_of_dct(const cv::Mat& d) {
    const RegionTable& t = table();
    std::array<double, kDctFeatureCount> sum{}, sum2{};
    for (int r = 0; r < kDctPatchSize; ++r) {
        const float* row = d.ptr<float>(r);
        for (int c = 0; c < kDctPatchSize; ++c) {
            const auto k =
                static_cast<std::size_t>(t.region[static_cast<std::size_t>(r * kDctPatchSize + c)]);
            sum[k] += row[c];
            sum2[k] += static_cast<double>(row[c]) * row[c];
        }
    }
    DctFeatures f{};
    for (std::size_t k = 0; k < kDctFeatureCount; ++k) {
        const double n = t.size[k];
        const double mean = sum[k] / n;
        // Maier et al. eq. (4): means of C0..C3, variances of C4..C12.
        f[k] = static_cast<float>(k < 4 ? mean : sum2[k] / n - mean * mean);
    }
    return f;
}

}  // namespace

DctFeatures dct_features(const cv::Mat& patch) {
    if (patch.type() != CV_32FC1 || patch.rows != kDctPatchSize || patch.cols != kDctPatchSize)
        throw std::invalid_argument("dct_features: the patch must be 16x16 CV_32FC1");
    cv::Mat d;
    cv::dct(patch, d);
    return features_of_dct(d);
}

cv::Mat dct_feature_grid(const cv::Mat& hue, int stride_px) {
    if (hue.type() != CV_8UC1) throw std::invalid_argument("dct_feature_grid: hue must be CV_8UC1");
    if (stride_px < 1) throw std::invalid_argument("dct_feature_grid: stride_px must be >= 1");
    if (hue.cols < kDctPatchSize || hue.rows < kDctPatchSize)
        throw std::invalid_argument("dct_feature_grid: image smaller than one 16x16 patch");
    constexpr int N = kDctPatchSize;
    const int nx = (hue.cols - N) / stride_px + 1;
    const int ny = (hue.rows - N) / stride_px + 1;
    // The 2-D DCT is D = C P C^T with C the orthonormal DCT-II matrix (what cv::dct computes).
    // Overlapping patches share work: C is applied once per strip of 16 rows (all columns), then
    // C^T to each patch of the strip.
    static const cv::Mat C = [] {
        cv::Mat c(N, N, CV_32F);
        for (int k = 0; k < N; ++k)
            for (int n = 0; n < N; ++n)
                c.at<float>(k, n) =
                    static_cast<float>((k == 0 ? std::sqrt(1.0 / N) : std::sqrt(2.0 / N)) *
                                       std::cos(std::numbers::pi * (2 * n + 1) * k / (2.0 * N)));
        return c;
    }();
    static const cv::Mat Ct = C.t();
    cv::Mat hue_f;
    hue.convertTo(hue_f, CV_32F);
    cv::Mat out(nx * ny, kDctFeatureCount, CV_32F);
    const int W = hue.cols;
    std::vector<float> strip(static_cast<std::size_t>(N) * static_cast<std::size_t>(W));
    cv::Mat d(N, N, CV_32F);
    for (int j = 0; j < ny; ++j) {
        // Column transform of the strip: strip[k][x] = sum_n C[k][n] hue[y0 + n][x].
        std::fill(strip.begin(), strip.end(), 0.0f);
        for (int k = 0; k < N; ++k) {
            float* t = strip.data() + static_cast<std::size_t>(k) * W;
            for (int n = 0; n < N; ++n) {
                const float c = C.at<float>(k, n);
                const float* h = hue_f.ptr<float>(j * stride_px + n);
                for (int x = 0; x < W; ++x) t[x] += c * h[x];
            }
        }
        // Row transform of each patch: D[k][l] = sum_m strip[k][x0 + m] C[l][m].
        for (int i = 0; i < nx; ++i) {
            const int x0 = i * stride_px;
            // (As sums of scaled rows of C^T, not dot products: float reductions do not
            // vectorise without -ffast-math, these loops do.)
            for (int k = 0; k < N; ++k) {
                const float* t = strip.data() + static_cast<std::size_t>(k) * W + x0;
                float acc[N] = {};
                for (int m = 0; m < N; ++m) {
                    const float* ct = Ct.ptr<float>(m);
                    for (int l = 0; l < N; ++l) acc[l] += t[m] * ct[l];
                }
                std::copy(acc, acc + N, d.ptr<float>(k));
            }
            const DctFeatures f = features_of_dct(d);
            float* row = out.ptr<float>(j * nx + i);
            for (int k = 0; k < kDctFeatureCount; ++k) row[k] = f[static_cast<std::size_t>(k)];
        }
    }
    return out;
}

}  // namespace monoscan::features

#include "features/patch_features.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <stdexcept>
#include <type_traits>

#include <opencv2/imgproc.hpp>

#include "features/binomial_rows.hpp"
#include "features/hs_histogram.hpp"
#include "features/power_moments.hpp"
#include "features/reflect101.hpp"
#include "features/strip_sums.hpp"

namespace monoscan::features {

using detail::feature_from_sums;

namespace {

constexpr int kLawsBase = 6;  // plane sources 0..5 are colour channels, 6..14 Laws filters
constexpr int kHistBase = kLawsBase + 9;  // 15..21 the hue-saturation histogram bins
constexpr int kSources = kHistBase + kHsHistogramBins;

// PixelLaser 2.2 / Laws: L3 = [1 2 1], E3 = [-1 0 1], S3 = [-1 2 -1], applied as correlation
// (like cv::filter2D). Index = LawsFilter / 3 (vertical factor) and % 3 (horizontal factor).
constexpr int kLaws1d[3][3] = {{1, 2, 1}, {-1, 0, 1}, {-1, 2, -1}};

int source_of(const FeatureInfo& info) {
    if (info.hs_bin >= 0) return kHistBase + info.hs_bin;
    return info.is_laws ? kLawsBase + static_cast<int>(info.laws) : static_cast<int>(info.channel);
}

bool is_laws_source(int src) { return src >= kLawsBase && src < kHistBase; }

void check_image(const cv::Mat& bgr) {
    if (bgr.empty() || bgr.type() != CV_8UC3) {
        throw std::invalid_argument(
            "patch features: the image must be a non-empty 8-bit BGR image");
    }
    if (bgr.cols < 3 || bgr.rows < 3) {
        throw std::invalid_argument("patch features: the image must be at least 3x3 pixels");
    }
}

}  // namespace

PatchFeatureExtractor::PatchFeatureExtractor(FeatureSet set) : set_(std::move(set)) {
    set_.validate();
    // One plane per source channel used, keeping the powers its features need.
    std::vector<int> plane_of_source(kSources, -1);
    for (const Feature f : set_.features) {
        const FeatureInfo info = feature_info(f);
        const int src = source_of(info);
        const int powers = info.moment == 4 ? 4 : 2;
        if (plane_of_source[src] < 0) {
            plane_of_source[src] = static_cast<int>(channel_of_plane_.size());
            channel_of_plane_.push_back(src);
            powers_of_plane_.push_back(powers);
        } else {
            int& p = powers_of_plane_[plane_of_source[src]];
            p = std::max(p, powers);
        }
        feature_plane_.push_back(plane_of_source[src]);
        feature_moment_.push_back(info.moment);
        feature_scale_.push_back(info.hs_bin >= 0 ? 1.0 / 255.0 : 1.0);
        if (info.hs_bin >= 0) need_hist_ = true;
        if (info.is_laws) {
            need_grey_ = true;
            need_vertical_[static_cast<int>(info.laws) / 3] = true;
        }
        if (!info.is_laws && src >= 3) need_hsv_ = true;
        if (!info.is_laws && src < 3) need_rgb_ = true;
    }
    for (const int p : powers_of_plane_) {
        offset_of_plane_.push_back(slots_);
        slots_ += p;
    }
}

void PatchFeatureExtractor::allocate(int width, int height) {
    if (width == width_ && height == height_ && !row_values_.empty()) return;
    width_ = width;
    height_ = height;
    integral_.clear();  // (re)allocated by the 2-D mode on first use
    row_values_.assign(static_cast<std::size_t>(width) * channel_of_plane_.size(), 0);
    vertical_.assign(3 * static_cast<std::size_t>(width), 0);
    if (need_hsv_) hsv_.create(height, width, CV_8UC3);
    if (need_hsv_ && set_.hsv_smoothing > 1) smoothed_.create(height, width, CV_8UC3);
    if (need_grey_) grey_.create(height, width, CV_8UC1);
    if (need_hist_)
        for (cv::Mat& plane : hist8_) plane.create(height, width, CV_8UC1);
}

void PatchFeatureExtractor::begin_frame(const cv::Mat& bgr) {
    check_image(bgr);
    allocate(bgr.cols, bgr.rows);
    bgr_ = bgr;
    top_ = height_;
    grey_top_ = height_;
}

const cv::Mat& PatchFeatureExtractor::grey_rows_from(int row) {
    if (bgr_.empty()) throw std::logic_error("patch features: grey rows before a frame");
    if (grey_.rows != height_ || grey_.cols != width_) grey_.create(height_, width_, CV_8UC1);
    const int lo = std::clamp(row, 0, height_);
    if (lo < grey_top_) {
        const cv::Range rows(lo, grey_top_);
        cv::Mat dst = grey_.rowRange(rows);
        cv::cvtColor(bgr_.rowRange(rows), dst, cv::COLOR_BGR2GRAY);
        grey_top_ = lo;
    }
    return grey_;
}

void PatchFeatureExtractor::prepare(const cv::Mat& bgr) { prepare_rows(bgr, 0); }

void PatchFeatureExtractor::prepare_rows(const cv::Mat& bgr, int top_row) {
    begin_frame(bgr);
    strip_size_ = 0;
    const std::size_t size = static_cast<std::size_t>(height_ + 1) * (width_ + 1) * slots_;
    if (integral_.size() != size) integral_.assign(size, 0);
    extend_up(top_row);
}

void PatchFeatureExtractor::prepare_strips(const cv::Mat& bgr, int top_row, int size,
                                           const std::vector<int>& lefts) {
    begin_frame(bgr);
    strip_size_ = 0;  // 2-D mode (nothing prepared) until the layout is valid
    if (size < 1 || size > width_ || size > height_) {
        throw std::invalid_argument("patch features: strip patch size does not fit the image");
    }
    // Same layout as the last call (the usual case: one search per frame): keep the buffers.
    const std::size_t rows = static_cast<std::size_t>(height_ + 1);
    const std::size_t column_rows = rows * static_cast<std::size_t>(width_);
    const bool sized = strip_sparse_ ? strips_.size() == rows * strip_lefts_.size() * slots_
                                     : columns32_.size() == column_rows * narrow_slots_ &&
                                           columns64_.size() == column_rows * wide_slots_;
    const bool same = size == strip_layout_size_ && lefts == strip_request_ &&
                      strip_of_left_.size() == static_cast<std::size_t>(width_) && sized;
    if (!same) {
        strip_lefts_.clear();
        strip_of_left_.assign(static_cast<std::size_t>(width_), -1);
        for (const int x : lefts) {
            if (x < 0 || x > width_ - size) {
                throw std::invalid_argument("patch features: strip left edge outside the image");
            }
            if (strip_of_left_[x] < 0) {
                strip_of_left_[x] = static_cast<int>(strip_lefts_.size());
                strip_lefts_.push_back(x);
            }
        }
        // Sparse when the strips together are at most about as wide as the image.
        strip_sparse_ = strip_lefts_.size() * static_cast<std::size_t>(size) <=
                        static_cast<std::size_t>(width_) + static_cast<std::size_t>(size);
        strip_request_ = lefts;
        strip_layout_size_ = size;
        // The bottom row (height) stays zero: the sums below the image.
        if (strip_sparse_) {
            strips_.assign(rows * strip_lefts_.size() * slots_, 0);
            columns32_.clear();
            columns64_.clear();
            const auto [lo, hi] = std::minmax_element(strip_lefts_.begin(), strip_lefts_.end());
            strip_begin_ = strip_lefts_.empty() ? 0 : *lo;
            strip_end_ = strip_lefts_.empty() ? 0 : *hi + size;
            for (int ch = 0; ch < 6; ++ch) {
                if (ch < 3 ? need_rgb_ : need_hsv_) channel8_[ch].create(height_, width_, CV_8UC1);
            }
            laws_row_.assign(static_cast<std::size_t>(width_), 0);
            laws_scratch_.assign(static_cast<std::size_t>(width_) + 2, 0);
        } else {
            strips_.clear();
            choose_column_widths(size);
            columns32_.assign(column_rows * narrow_slots_, 0);
            columns64_.assign(column_rows * wide_slots_, 0);
        }
    }
    strip_size_ = size;
    extend_up(top_row);
}

void PatchFeatureExtractor::extend_up(int top_row) {
    top_row = std::clamp(top_row, 0, height_);
    if (top_row >= top_) return;
    process_rows(top_row, top_);
    top_ = top_row;
}

void PatchFeatureExtractor::fill_row_values(int r) {
    const int w = width_;
    const std::size_t planes = channel_of_plane_.size();
    const std::uint8_t* bgr_row = bgr_.ptr<std::uint8_t>(r);
    const std::uint8_t* hsv_row = need_hsv_ ? hsv_.ptr<std::uint8_t>(r) : nullptr;
    int* vertical = vertical_.data();
    bool vertical_done = false;
    for (std::size_t p = 0; p < planes; ++p) {
        std::int32_t* out = row_values_.data() + p * w;
        const int src = channel_of_plane_[p];
        if (src < kLawsBase) {
            // BGR storage: R is byte 2, G 1, B 0; HSV bytes 0, 1, 2.
            const std::uint8_t* base = src < 3 ? bgr_row + (2 - src) : hsv_row + (src - 3);
            for (int c = 0; c < w; ++c) out[c] = base[3 * c];
            continue;
        }
        if (src >= kHistBase) {
            const std::uint8_t* bin = hist8_[src - kHistBase].ptr<std::uint8_t>(r);
            for (int c = 0; c < w; ++c) out[c] = bin[c];
            continue;
        }
        if (!vertical_done) {
            // Vertical L3, E3, S3 combinations of grey rows r-1, r, r+1 (reflect-101).
            const std::uint8_t* up = grey_.ptr<std::uint8_t>(reflect101(r - 1, height_));
            const std::uint8_t* mid = grey_.ptr<std::uint8_t>(r);
            const std::uint8_t* down = grey_.ptr<std::uint8_t>(reflect101(r + 1, height_));
            // Only the vertical factors the feature set uses (L3, E3, S3).
            if (need_vertical_[0]) {
                for (int c = 0; c < w; ++c) vertical[c] = up[c] + 2 * mid[c] + down[c];
            }
            if (need_vertical_[1]) {
                for (int c = 0; c < w; ++c) vertical[w + c] = down[c] - up[c];
            }
            if (need_vertical_[2]) {
                for (int c = 0; c < w; ++c) vertical[2 * w + c] = 2 * mid[c] - up[c] - down[c];
            }
            vertical_done = true;
        }
        const int filter = src - kLawsBase;
        const int* v = vertical + static_cast<std::size_t>(filter / 3) * w;
        const int* h = kLaws1d[filter % 3];
        // Interior without the reflection, then the two border pixels.
        for (int c = 1; c + 1 < w; ++c) out[c] = h[0] * v[c - 1] + h[1] * v[c] + h[2] * v[c + 1];
        for (const int c : {0, w - 1}) {
            const int cl = reflect101(c - 1, w), cr = reflect101(c + 1, w);
            out[c] = h[0] * v[cl] + h[1] * v[c] + h[2] * v[cr];
        }
    }
}

void PatchFeatureExtractor::accumulate_integral_row(int r) {
    const int w = width_;
    const std::size_t planes = channel_of_plane_.size();
    const std::size_t row_stride = static_cast<std::size_t>(w + 1) * slots_;
    // Integral row r = integral row r + 1 + running row sums of the powers.
    std::uint64_t* dst = integral_.data() + static_cast<std::size_t>(r) * row_stride;
    const std::uint64_t* below = dst + row_stride;
    std::uint64_t acc[64] = {};
    assert(slots_ <= 64);
    for (int k = 0; k < slots_; ++k) dst[k] = 0;
    for (int c = 0; c < w; ++c) {
        std::uint64_t* o = dst + static_cast<std::size_t>(c + 1) * slots_;
        const std::uint64_t* b = below + static_cast<std::size_t>(c + 1) * slots_;
        int k = 0;
        for (std::size_t p = 0; p < planes; ++p) {
            const auto v =
                static_cast<std::uint64_t>(static_cast<std::int64_t>(row_values_[p * w + c]));
            std::uint64_t pw = v;
            for (int e = 0; e < powers_of_plane_[p]; ++e, ++k) {
                acc[k] += pw;
                o[k] = b[k] + acc[k];
                pw *= v;
            }
        }
    }
}

namespace {

// Largest |value| of a plane's source: 8-bit channels, or the Laws response bounded by 255 x
// the absolute sums of its two 1-D factors.
int max_abs_value(int source) {
    if (!is_laws_source(source)) return 255;
    const auto abs_sum = [](const int* k) {
        return std::abs(k[0]) + std::abs(k[1]) + std::abs(k[2]);
    };
    const int f = source - kLawsBase;
    return 255 * abs_sum(kLaws1d[f / 3]) * abs_sum(kLaws1d[f % 3]);
}

// dst[c] = below[c] + v[c]^power over [begin, end), in the arithmetic of T (wrapping: unsigned).
// One simple loop per power so the compiler vectorises it.
template <class T>
void add_power(T* __restrict dst, const T* __restrict below, const std::int32_t* __restrict v,
               int begin, int end, int power) {
    using S = std::conditional_t<sizeof(T) == 4, std::int32_t, std::int64_t>;
    const auto x = [&](int c) { return static_cast<T>(static_cast<S>(v[c])); };
    switch (power) {
        case 1:
            for (int c = begin; c < end; ++c) dst[c] = below[c] + x(c);
            break;
        case 2:
            for (int c = begin; c < end; ++c) dst[c] = below[c] + x(c) * x(c);
            break;
        case 3:
            for (int c = begin; c < end; ++c) dst[c] = below[c] + x(c) * x(c) * x(c);
            break;
        default:
            for (int c = begin; c < end; ++c) {
                const T x2 = x(c) * x(c);
                dst[c] = below[c] + x2 * x2;
            }
            break;
    }
}

}  // namespace

void PatchFeatureExtractor::choose_column_widths(int size) {
    slot_column_index_.assign(static_cast<std::size_t>(slots_), 0);
    slot_wide_.assign(static_cast<std::size_t>(slots_), false);
    narrow_slots_ = wide_slots_ = 0;
    const double area = static_cast<double>(size) * size;
    for (std::size_t p = 0; p < channel_of_plane_.size(); ++p) {
        const double a = max_abs_value(channel_of_plane_[p]);
        double bound = area;  // area x a^e: the largest |patch sum| of the e-th power
        for (int e = 0; e < powers_of_plane_[p]; ++e) {
            bound *= a;
            const auto k = static_cast<std::size_t>(offset_of_plane_[p] + e);
            slot_wide_[k] = bound >= 2147483648.0;  // 2^31: the sum must fit an int32
            slot_column_index_[k] = slot_wide_[k] ? wide_slots_++ : narrow_slots_++;
        }
    }
}

void PatchFeatureExtractor::accumulate_column_row(int r) {
    const int w = width_;
    const auto wz = static_cast<std::size_t>(w);
    // Only the pixel columns some strip covers.
    const int begin =
        strip_lefts_.empty() ? 0 : *std::min_element(strip_lefts_.begin(), strip_lefts_.end());
    const int end = strip_lefts_.empty()
                        ? 0
                        : *std::max_element(strip_lefts_.begin(), strip_lefts_.end()) + strip_size_;
    for (std::size_t p = 0; p < channel_of_plane_.size(); ++p) {
        const std::int32_t* v = row_values_.data() + p * wz;
        for (int e = 0; e < powers_of_plane_[p]; ++e) {
            const auto k = static_cast<std::size_t>(offset_of_plane_[p] + e);
            const auto j = static_cast<std::size_t>(slot_column_index_[k]);
            if (slot_wide_[k]) {
                const std::size_t row = static_cast<std::size_t>(wide_slots_) * wz;
                std::uint64_t* dst = columns64_.data() + static_cast<std::size_t>(r) * row + j * wz;
                add_power(dst, dst + row, v, begin, end, e + 1);
            } else {
                const std::size_t row = static_cast<std::size_t>(narrow_slots_) * wz;
                std::uint32_t* dst = columns32_.data() + static_cast<std::size_t>(r) * row + j * wz;
                add_power(dst, dst + row, v, begin, end, e + 1);
            }
        }
    }
}

// Few left edges (their patches cover each pixel about once or less): sum each strip's row
// directly instead of making running sums of the whole row first (strip_sums: SIMD kernels
// giving the same exact integers as one-pixel-at-a-time loops).
void PatchFeatureExtractor::accumulate_sparse_strip_row(int r) {
    const std::size_t slots = static_cast<std::size_t>(slots_);
    const std::size_t n = strip_lefts_.size();
    std::uint64_t* dst = strips_.data() + static_cast<std::size_t>(r) * n * slots;
    const std::uint64_t* below = dst + n * slots;
    const int* lefts = strip_lefts_.data();
    for (std::size_t p = 0; p < channel_of_plane_.size(); ++p) {
        const std::size_t off = static_cast<std::size_t>(offset_of_plane_[p]);
        const int src = channel_of_plane_[p];
        if (src < kLawsBase) {
            assert(powers_of_plane_[p] == 2);  // colour features are means and variances
            strip_sums::accumulate_u8(channel8_[src].ptr<std::uint8_t>(r), lefts, n, strip_size_,
                                      dst + off, below + off, slots);
            continue;
        }
        if (src >= kHistBase) {
            strip_sums::accumulate_u8(hist8_[src - kHistBase].ptr<std::uint8_t>(r), lefts, n,
                                      strip_size_, dst + off, below + off, slots);
            continue;
        }
        const int filter = src - kLawsBase;
        strip_sums::laws_row(grey_.ptr<std::uint8_t>(reflect101(r - 1, height_)),
                             grey_.ptr<std::uint8_t>(r),
                             grey_.ptr<std::uint8_t>(reflect101(r + 1, height_)), width_,
                             kLaws1d[filter / 3], kLaws1d[filter % 3], strip_begin_, strip_end_,
                             laws_scratch_.data(), laws_row_.data() + strip_begin_);
        strip_sums::accumulate_i16(laws_row_.data(), lefts, n, strip_size_, powers_of_plane_[p],
                                   dst + off, below + off, slots);
    }
}

void PatchFeatureExtractor::split_channels(int row_begin, int row_end) {
    const cv::Range rows(row_begin, row_end);
    // cv::split writes into the row ranges of the planes (same size and type: no reallocation).
    if (need_rgb_) {
        cv::Mat bgr_planes[3] = {channel8_[2].rowRange(rows), channel8_[1].rowRange(rows),
                                 channel8_[0].rowRange(rows)};
        cv::split(bgr_.rowRange(rows), bgr_planes);
    }
    if (need_hsv_) {
        cv::Mat hsv_planes[3] = {channel8_[3].rowRange(rows), channel8_[4].rowRange(rows),
                                 channel8_[5].rowRange(rows)};
        cv::split(hsv_.rowRange(rows), hsv_planes);
    }
}

cv::Mat PatchFeatureExtractor::smoothed_rows(int row_begin, int row_end) {
    const int k = set_.hsv_smoothing;
    if (k <= 1) return bgr_.rowRange(row_begin, row_end);
    // Only the rows asked for, each the whole frame's smoothing (reflect-101 at its border):
    // the same bytes as OpenCV's 8-bit Gaussian of size 3 or 5 with sigma 0 (binomial_rows.hpp).
    binomial_smooth_rows(bgr_, k, row_begin, row_end, smoothed_, smoothing_scratch_);
    return smoothed_.rowRange(row_begin, row_end);
}

void PatchFeatureExtractor::process_rows(int row_begin, int row_end) {
    if (need_hsv_) {
        const cv::Range rows(row_begin, row_end);
        cv::Mat dst = hsv_.rowRange(rows);
        cv::cvtColor(smoothed_rows(row_begin, row_end), dst, cv::COLOR_BGR2HSV);
    }
    if (need_hist_) {
        for (int r = row_begin; r < row_end; ++r) {
            std::uint8_t* planes[kHsHistogramBins];
            for (int k = 0; k < kHsHistogramBins; ++k) planes[k] = hist8_[k].ptr<std::uint8_t>(r);
            hs_histogram_weights(hsv_.ptr<std::uint8_t>(r), width_, planes);
        }
    }
    if (need_grey_) grey_rows_from(row_begin - 1);  // the Laws rows read one row above
    if (strip_size_ > 0 && strip_sparse_) {
        split_channels(row_begin, row_end);
        for (int r = row_end - 1; r >= row_begin; --r) accumulate_sparse_strip_row(r);
        return;
    }
    for (int r = row_end - 1; r >= row_begin; --r) {
        fill_row_values(r);
        if (strip_size_ == 0)
            accumulate_integral_row(r);
        else
            accumulate_column_row(r);
    }
}

bool PatchFeatureExtractor::patch_fits(int x, int y, int size) const {
    const bool inside =
        size > 0 && x >= 0 && y >= top_ && x + size <= width_ && y + size <= height_;
    if (!inside || strip_size_ == 0) return inside;
    return size == strip_size_ && strip_of_left_[static_cast<std::size_t>(x)] >= 0;
}

void PatchFeatureExtractor::compute(int x, int y, int size, float* out) const {
    assert(patch_fits(x, y, size));
    const std::uint64_t* a = nullptr;  // sums of the rows from y down to the bottom
    const std::uint64_t* b = nullptr;  // ... from y + size down (subtracted)
    const std::uint64_t* a_right = nullptr;
    const std::uint64_t* b_right = nullptr;
    if (strip_size_ > 0 && !strip_sparse_) {
        compute_from_columns(x, y, size, out);
        return;
    }
    if (strip_size_ > 0) {
        const std::size_t n = strip_lefts_.size() * static_cast<std::size_t>(slots_);
        const std::size_t j = static_cast<std::size_t>(strip_of_left_[x]) * slots_;
        a = strips_.data() + static_cast<std::size_t>(y) * n + j;
        b = a + static_cast<std::size_t>(size) * n;
    } else {
        const std::size_t row_stride = static_cast<std::size_t>(width_ + 1) * slots_;
        // Rows [y, y + size) = integral row y minus row y + size; columns [x, x + size).
        const std::uint64_t* ra = integral_.data() + static_cast<std::size_t>(y) * row_stride;
        const std::uint64_t* rb = ra + static_cast<std::size_t>(size) * row_stride;
        a = ra + static_cast<std::size_t>(x) * slots_;
        b = rb + static_cast<std::size_t>(x) * slots_;
        a_right = ra + static_cast<std::size_t>(x + size) * slots_;
        b_right = rb + static_cast<std::size_t>(x + size) * slots_;
    }
    const int n = size * size;
    std::uint64_t sums[4];
    for (std::size_t i = 0; i < feature_plane_.size(); ++i) {
        const int p = feature_plane_[i];
        const int off = offset_of_plane_[p];
        const int powers = feature_moment_[i] == 4 ? 4 : 2;
        for (int e = 0; e < powers; ++e) {
            const int k = off + e;
            sums[e] = a_right ? a_right[k] - a[k] - b_right[k] + b[k] : a[k] - b[k];
        }
        out[i] = feature_from_sums(sums, n, feature_moment_[i], feature_scale_[i]);
    }
}

void PatchFeatureExtractor::compute_direct(int x, int y, int size, float* out) const {
    if (size <= 0 || x < 0 || y < top_ || x + size > width_ || y + size > height_) {
        throw std::invalid_argument(
            "patch features: compute_direct: the patch is outside the "
            "image or the prepared rows");
    }
    // Per plane, the sums of the powers its features need, in wrapping 64-bit arithmetic as the
    // integrals hold them; a plane's values are made once, as fill_row_values makes them, a
    // block of columns of a row at a time.
    constexpr int kBlock = 64;
    std::array<std::array<std::uint64_t, 4>, kSources> plane_sums{};
    std::array<std::int32_t, kBlock> values{};
    std::array<std::int32_t, kBlock + 2> vertical{};  // a Laws plane's columns c - 1 .. c + n
    for (std::size_t p = 0; p < channel_of_plane_.size(); ++p) {
        const int src = channel_of_plane_[p];
        const bool fourth = powers_of_plane_[p] == 4;
        std::uint64_t s1 = 0, s2 = 0, s3 = 0, s4 = 0;
        for (int r = y; r < y + size; ++r) {
            for (int c0 = x; c0 < x + size; c0 += kBlock) {
                const int n = std::min(kBlock, x + size - c0);
                if (src < kLawsBase) {
                    // BGR storage: R is byte 2, G 1, B 0; HSV bytes 0, 1, 2.
                    const std::uint8_t* base = src < 3 ? bgr_.ptr<std::uint8_t>(r) + (2 - src)
                                                       : hsv_.ptr<std::uint8_t>(r) + (src - 3);
                    for (int i = 0; i < n; ++i) values[i] = base[3 * (c0 + i)];
                } else if (src >= kHistBase) {
                    const std::uint8_t* bin = hist8_[src - kHistBase].ptr<std::uint8_t>(r);
                    for (int i = 0; i < n; ++i) values[i] = bin[c0 + i];
                } else {
                    const int* vk = kLaws1d[(src - kLawsBase) / 3];  // vertical factor
                    const int* hk = kLaws1d[(src - kLawsBase) % 3];  // horizontal
                    const std::uint8_t* up = grey_.ptr<std::uint8_t>(reflect101(r - 1, height_));
                    const std::uint8_t* mid = grey_.ptr<std::uint8_t>(r);
                    const std::uint8_t* down = grey_.ptr<std::uint8_t>(reflect101(r + 1, height_));
                    for (int i = 0; i < n + 2; ++i) {
                        const int cc = reflect101(c0 + i - 1, width_);
                        vertical[i] = vk[0] * up[cc] + vk[1] * mid[cc] + vk[2] * down[cc];
                    }
                    for (int i = 0; i < n; ++i)
                        values[i] =
                            hk[0] * vertical[i] + hk[1] * vertical[i + 1] + hk[2] * vertical[i + 2];
                }
                for (int i = 0; i < n; ++i) {
                    const auto v = static_cast<std::uint64_t>(static_cast<std::int64_t>(values[i]));
                    const std::uint64_t v2 = v * v;
                    s1 += v;
                    s2 += v2;
                    if (fourth) s3 += v2 * v, s4 += v2 * v2;
                }
            }
        }
        plane_sums[p] = {s1, s2, s3, s4};
    }
    for (std::size_t i = 0; i < feature_plane_.size(); ++i) {
        out[i] = feature_from_sums(plane_sums[static_cast<std::size_t>(feature_plane_[i])].data(),
                                   size * size, feature_moment_[i], feature_scale_[i]);
    }
}

void PatchFeatureExtractor::compute_from_columns(int x, int y, int size, float* out) const {
    const auto wz = static_cast<std::size_t>(width_);
    const std::size_t row32 = static_cast<std::size_t>(narrow_slots_) * wz;
    const std::size_t row64 = static_cast<std::size_t>(wide_slots_) * wz;
    const auto top = static_cast<std::size_t>(y), bottom = static_cast<std::size_t>(y + size);
    const auto left = static_cast<std::size_t>(x);
    std::uint64_t sums[4];
    for (std::size_t i = 0; i < feature_plane_.size(); ++i) {
        const int p = feature_plane_[i];
        const int powers = feature_moment_[i] == 4 ? 4 : 2;
        for (int e = 0; e < powers; ++e) {
            const auto k = static_cast<std::size_t>(offset_of_plane_[p] + e);
            const std::size_t j = static_cast<std::size_t>(slot_column_index_[k]) * wz + left;
            if (slot_wide_[k]) {
                const std::uint64_t* a = columns64_.data() + top * row64 + j;
                const std::uint64_t* b = columns64_.data() + bottom * row64 + j;
                std::uint64_t sum = 0;
                for (int c = 0; c < size; ++c) sum += a[c] - b[c];
                sums[e] = sum;
            } else {
                // Exact modulo 2^32 and the true sum fits an int32 (choose_column_widths).
                const std::uint32_t* a = columns32_.data() + top * row32 + j;
                const std::uint32_t* b = columns32_.data() + bottom * row32 + j;
                std::uint32_t sum = 0;
                for (int c = 0; c < size; ++c) sum += a[c] - b[c];
                sums[e] = static_cast<std::uint64_t>(
                    static_cast<std::int64_t>(static_cast<std::int32_t>(sum)));
            }
        }
        out[i] = feature_from_sums(sums, size * size, feature_moment_[i], feature_scale_[i]);
    }
}

}  // namespace monoscan::features

#include "features/binomial_rows.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

#include "core/cpu_clones.hpp"
#include "features/reflect101.hpp"

// The row kernels are plain loops that GCC vectorises in 16-bit lanes (the sums fit), also for
// AVX2 where the CPU has it (core/cpu_clones.hpp): 2.4 instructions per value against 4.9 with
// SSE2, and OpenCV's AVX2 Gaussian takes about 5.5.

namespace monoscan::features {

namespace {

constexpr int kBinomial3[3] = {1, 2, 1}, kBinomial5[5] = {1, 4, 6, 4, 1};

// The interior of a row's horizontal pass, bytes [reach, n - reach) of an interleaved BGR row
// (taps 3 bytes apart): at most 16 x 255, so 16 bits hold it.
MONOSCAN_ALWAYS_INLINE void interior_sums5_body(const std::uint8_t* __restrict row, int n,
                                                std::uint16_t* __restrict out) {
    for (int i = 6; i < n - 6; ++i) {
        out[i] = static_cast<std::uint16_t>(row[i - 6] + row[i + 6] +
                                            4 * (row[i - 3] + row[i + 3]) + 6 * row[i]);
    }
}
MONOSCAN_AVX2_VERSIONS(interior_sums5,
                       (const std::uint8_t* __restrict row, int n, std::uint16_t* __restrict out),
                       (row, n, out))
MONOSCAN_ALWAYS_INLINE void interior_sums3_body(const std::uint8_t* __restrict row, int n,
                                                std::uint16_t* __restrict out) {
    for (int i = 3; i < n - 3; ++i)
        out[i] = static_cast<std::uint16_t>(row[i - 3] + row[i + 3] + 2 * row[i]);
}
MONOSCAN_AVX2_VERSIONS(interior_sums3,
                       (const std::uint8_t* __restrict row, int n, std::uint16_t* __restrict out),
                       (row, n, out))

// The vertical pass and the rounding (half up) of one output row: at most 256 x 255 + 128 before
// the shift, so 16 bits hold it too.
MONOSCAN_ALWAYS_INLINE void vertical_round5_body(const std::uint16_t* __restrict a,
                                                 const std::uint16_t* __restrict b,
                                                 const std::uint16_t* __restrict c,
                                                 const std::uint16_t* __restrict d,
                                                 const std::uint16_t* __restrict e, int n,
                                                 std::uint8_t* __restrict out) {
    for (int i = 0; i < n; ++i) {
        const auto s = static_cast<std::uint16_t>(a[i] + e[i] + 4 * (b[i] + d[i]) + 6 * c[i] + 128);
        out[i] = static_cast<std::uint8_t>(s >> 8);
    }
}
MONOSCAN_AVX2_VERSIONS(vertical_round5,
                       (const std::uint16_t* __restrict a, const std::uint16_t* __restrict b,
                        const std::uint16_t* __restrict c, const std::uint16_t* __restrict d,
                        const std::uint16_t* __restrict e, int n, std::uint8_t* __restrict out),
                       (a, b, c, d, e, n, out))
MONOSCAN_ALWAYS_INLINE void vertical_round3_body(const std::uint16_t* __restrict a,
                                                 const std::uint16_t* __restrict b,
                                                 const std::uint16_t* __restrict c, int n,
                                                 std::uint8_t* __restrict out) {
    for (int i = 0; i < n; ++i) {
        const auto s = static_cast<std::uint16_t>(a[i] + c[i] + 2 * b[i] + 8);
        out[i] = static_cast<std::uint8_t>(s >> 4);
    }
}
MONOSCAN_AVX2_VERSIONS(vertical_round3,
                       (const std::uint16_t* __restrict a, const std::uint16_t* __restrict b,
                        const std::uint16_t* __restrict c, int n, std::uint8_t* __restrict out),
                       (a, b, c, n, out))

// out[3 x + c] = sum over k of w[k] row[3 reflect101(x + k - half) + c]: the horizontal
// pass of one interleaved BGR row (at most 16 x 255, so 16 bits hold it).
void horizontal_sums(const std::uint8_t* row, int width, int size, std::uint16_t* out) {
    const int* w = size == 3 ? kBinomial3 : kBinomial5;
    const int half = size / 2, reach = 3 * half, n = 3 * width;
    // Interior values (every tap inside the row): bytes [reach, n - reach).
    if (n > 2 * reach) {
        if (size == 5)
            interior_sums5(row, n, out);
        else
            interior_sums3(row, n, out);
    }
    // The border pixels, reflect-101 (for a row narrower than 2 x half + 1 these overlap the
    // interior, which is then empty).
    const auto border_pixel = [&](int x) {
        std::array<int, 5> at{};  // byte offsets of the taps' pixels
        for (int k = 0; k < size; ++k)
            at[static_cast<std::size_t>(k)] = 3 * reflect101(x + k - half, width);
        for (int ch = 0; ch < 3; ++ch) {
            int s = 0;
            for (int k = 0; k < size; ++k) s += w[k] * row[at[static_cast<std::size_t>(k)] + ch];
            out[3 * x + ch] = static_cast<std::uint16_t>(s);
        }
    };
    for (int x = 0; x < half && x < width; ++x) border_pixel(x);
    for (int x = std::max(half, width - half); x < width; ++x) border_pixel(x);
}

// out[i] = (sum over k of w[k] rows[k][i] + total / 2) / total: the vertical pass and the
// rounding (half up). The sum before the shift is at most 256 x 255 + 128 < 2^16.
void vertical_round(const std::array<const std::uint16_t*, 5>& h, int size, int n,
                    std::uint8_t* out) {
    if (size == 5)
        vertical_round5(h[0], h[1], h[2], h[3], h[4], n, out);
    else
        vertical_round3(h[0], h[1], h[2], n, out);
}

}  // namespace

void binomial_smooth_rows(const cv::Mat& bgr, int size, int row_begin, int row_end, cv::Mat& dst,
                          std::vector<std::uint16_t>& scratch) {
    if (size != 3 && size != 5)
        throw std::invalid_argument("binomial smoothing: size must be 3 or 5");
    if (bgr.type() != CV_8UC3 || bgr.cols < 3 || bgr.rows < 3)
        throw std::invalid_argument("binomial smoothing: the image must be 8-bit BGR, >= 3 x 3");
    if (dst.size() != bgr.size() || dst.type() != CV_8UC3 || dst.data == bgr.data)
        throw std::invalid_argument(
            "binomial smoothing: the output must be another 8-bit BGR image of the same size");
    if (row_begin < 0 || row_end > bgr.rows || row_begin > row_end)
        throw std::invalid_argument("binomial smoothing: rows outside the image");
    const int n = 3 * bgr.cols, half = size / 2;
    scratch.resize(static_cast<std::size_t>(size) * static_cast<std::size_t>(n));
    // A ring of the horizontal sums of the last `size` source rows, slot = row % size: the rows
    // of one output row's window are distinct and within `size` consecutive rows (reflect-101
    // keeps them inside [r - half, r + half]), so they never share a slot.
    std::array<int, 5> slot_row;
    slot_row.fill(-1);
    std::array<const std::uint16_t*, 5> h{};
    for (int r = row_begin; r < row_end; ++r) {
        for (int k = 0; k < size; ++k) {
            const int src = reflect101(r + k - half, bgr.rows);
            const auto slot = static_cast<std::size_t>(src % size);
            std::uint16_t* sums = scratch.data() + slot * static_cast<std::size_t>(n);
            if (slot_row[slot] != src) {
                horizontal_sums(bgr.ptr<std::uint8_t>(src), bgr.cols, size, sums);
                slot_row[slot] = src;
            }
            h[static_cast<std::size_t>(k)] = sums;
        }
        vertical_round(h, size, n, dst.ptr<std::uint8_t>(r));
    }
}

}  // namespace monoscan::features

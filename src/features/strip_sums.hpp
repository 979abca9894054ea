#pragma once
// Row kernels of PatchFeatureExtractor's sparse strip mode (PixelLaser 2.2 features): the exact
// integer power sums of one image row over a few strips (fixed-width runs of pixels), added to
// the running sums of the row below, and the 3x3 Laws response of one row.
//
// The SIMD versions (SSE2 where the compiler targets it) keep per-lane partial sums in 32 bits
// and split squares into 12-bit halves so every product fits 16 x 16 -> 32-bit multiplies;
// strip_exact_size() says for which strip widths that is exact. Every function has a plain
// scalar reference (64-bit sums, one pixel at a time) that it must equal bit for bit (tests).

#include <cstddef>
#include <cstdint>

namespace monoscan::features::strip_sums {

/// The widest strip for which accumulate_u8 (max_abs = 255) or accumulate_i16 (values with
/// |v| <= max_abs < 4096) are exact with `powers` (2 or 4) sums. 0 when max_abs >= 4096.
int strip_exact_size(int max_abs, int powers);

/// For each strip j (values row[lefts[j]] .. row[lefts[j] + size - 1]) and power e < powers
/// (2 or 4): dst[j * stride + e] = below[j * stride + e] + sum of v^(e+1), modulo 2^64 (the
/// true sum as a two's complement int64). Reads only inside the strips. accumulate_i16 takes
/// |v| <= 16 * 255. The SIMD path needs size in [8, strip_exact_size(...)]; other sizes run
/// the reference. (AVX2 was measured slower for 20-pixel strips: 2 blocks of 16 values cover
/// 32, against 3 blocks of 8 covering 24.)
void accumulate_u8(const std::uint8_t* row, const int* lefts, std::size_t n, int size,
                   std::uint64_t* dst, const std::uint64_t* below, std::size_t stride);
void accumulate_i16(const std::int16_t* row, const int* lefts, std::size_t n, int size, int powers,
                    std::uint64_t* dst, const std::uint64_t* below, std::size_t stride);
/// The scalar references of the two.
void accumulate_u8_reference(const std::uint8_t* row, const int* lefts, std::size_t n, int size,
                             std::uint64_t* dst, const std::uint64_t* below, std::size_t stride);
void accumulate_i16_reference(const std::int16_t* row, const int* lefts, std::size_t n, int size,
                              int powers, std::uint64_t* dst, const std::uint64_t* below,
                              std::size_t stride);

/// 3x3 Laws response (correlation with the outer product vk^T hk, as cv::filter2D) of the grey
/// row `mid` between rows `up` and `down` (the caller reflects at the top and bottom), for
/// columns [begin, end) of a row `width` >= 3 pixels wide, reflect-101 at the left and right
/// ends: out[c - begin] for c in [begin, end). `scratch` holds width + 2 values. Kernel
/// coefficients in [-2, 2], so |response| <= 16 * 255 fits int16.
void laws_row(const std::uint8_t* up, const std::uint8_t* mid, const std::uint8_t* down, int width,
              const int* vk, const int* hk, int begin, int end, std::int16_t* scratch,
              std::int16_t* out);
void laws_row_reference(const std::uint8_t* up, const std::uint8_t* mid, const std::uint8_t* down,
                        int width, const int* vk, const int* hk, int begin, int end,
                        std::int16_t* out);

}  // namespace monoscan::features::strip_sums

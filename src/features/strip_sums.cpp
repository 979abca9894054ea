#include "features/strip_sums.hpp"

#include <algorithm>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#define MONOSCAN_STRIP_SSE2 1
#else
#define MONOSCAN_STRIP_SSE2 0
#endif

#include "features/reflect101.hpp"

namespace monoscan::features::strip_sums {

namespace {

// Squares split at 12 bits: v^2 = q * 2^12 + r with q, r < 2^12 (needs |v| < 2^12), so v^3 and
// v^4 come from 16 x 16-bit products: v^3 = v q 2^12 + v r, v^4 = q^2 2^24 + q r 2^13 + r^2.
constexpr int kSplitBits = 12;
constexpr int kSplitMax = (1 << kSplitBits) - 1;

// Writes the running sums of one strip: dst[e] = below[e] + sums[e] (wrapping like the 2-D
// integral: the int64 sum as two's complement).
inline void add_sums(std::uint64_t* dst, const std::uint64_t* below, const std::int64_t* sums,
                     int powers) {
    for (int e = 0; e < powers; ++e) dst[e] = below[e] + static_cast<std::uint64_t>(sums[e]);
}

template <class T>
void accumulate_reference(const T* row, const int* lefts, std::size_t n, int size, int powers,
                          std::uint64_t* dst, const std::uint64_t* below, std::size_t stride) {
    for (std::size_t j = 0; j < n; ++j) {
        const T* v = row + lefts[j];
        std::int64_t s[4] = {0, 0, 0, 0};
        for (int c = 0; c < size; ++c) {
            const std::int64_t x = v[c], x2 = x * x;
            s[0] += x;
            s[1] += x2;
            s[2] += x2 * x;
            s[3] += x2 * x2;
        }
        add_sums(dst + j * stride, below + j * stride, s, powers);
    }
}

#if MONOSCAN_STRIP_SSE2
// [sum of a's lanes, b's, c's, d's].
inline __m128i hsum4(__m128i a, __m128i b, __m128i c, __m128i d) {
    const __m128i ab = _mm_add_epi32(_mm_unpacklo_epi32(a, b), _mm_unpackhi_epi32(a, b));
    const __m128i cd = _mm_add_epi32(_mm_unpacklo_epi32(c, d), _mm_unpackhi_epi32(c, d));
    return _mm_add_epi32(_mm_unpacklo_epi64(ab, cd), _mm_unpackhi_epi64(ab, cd));
}

// All ones in the top `keep` of the 8 16-bit lanes (keep in 1..7): the last, overlapping
// block of a strip keeps only the values not yet counted.
inline __m128i top_lanes(int keep) {
    alignas(16) static const std::int16_t ramp[16] = {0,  0,  0,  0,  0,  0,  0,  0,
                                                      -1, -1, -1, -1, -1, -1, -1, -1};
    return _mm_loadu_si128(reinterpret_cast<const __m128i*>(ramp + keep));
}

inline __m128i load8_u8(const std::uint8_t* p) {
    return _mm_unpacklo_epi8(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(p)),
                             _mm_setzero_si128());
}
inline __m128i load8_i16(const std::int16_t* p) {
    return _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
}

#endif

}  // namespace

int strip_exact_size(int max_abs, int powers) {
    if (max_abs < 0) return 0;
    const double a = max_abs;
    double product = 0.0;  // largest |16 x 16-bit product| a lane adds per value
    if (powers == 2) {
        product = std::max(a, a * a);
    } else {
        if (max_abs > kSplitMax) return 0;
        product = std::max({a, a * a, a * kSplitMax, double{kSplitMax} * kSplitMax});
    }
    const double limit = static_cast<double>(std::numeric_limits<std::int32_t>::max());
    if (product < 1.0) return std::numeric_limits<int>::max();
    return static_cast<int>(std::min(limit / product, limit));
}

void accumulate_u8_reference(const std::uint8_t* row, const int* lefts, std::size_t n, int size,
                             std::uint64_t* dst, const std::uint64_t* below, std::size_t stride) {
    accumulate_reference(row, lefts, n, size, 2, dst, below, stride);
}

void accumulate_i16_reference(const std::int16_t* row, const int* lefts, std::size_t n, int size,
                              int powers, std::uint64_t* dst, const std::uint64_t* below,
                              std::size_t stride) {
    accumulate_reference(row, lefts, n, size, powers, dst, below, stride);
}

namespace {

// The exact int64 power sums of a strip from the kernels' 32-bit lane totals
// [v, v^2, v r, v q, r r, q r, q q] (see kSplitBits).
inline void add_split_sums(std::uint64_t* dst, const std::uint64_t* below, const std::int32_t* s,
                           int powers) {
    const std::int64_t sums[4] = {
        s[0], s[1], (std::int64_t{s[3]} << kSplitBits) + s[2],
        (std::int64_t{s[6]} << (2 * kSplitBits)) + (std::int64_t{s[5]} << (kSplitBits + 1)) + s[4]};
    add_sums(dst, below, sums, powers);
}

#if MONOSCAN_STRIP_SSE2
// One strip's lane totals: blocks of 8 values, the last one overlapping and masked.
template <class Load>
inline void strip_totals_sse2(const Load& load, int size, int powers, __m128i tail,
                              std::int32_t* s) {
    const __m128i ones = _mm_set1_epi16(1);
    const __m128i low = _mm_set1_epi16(kSplitMax);
    const __m128i z = _mm_setzero_si128();
    __m128i a1 = z, a2 = z, a3r = z, a3q = z, a4rr = z, a4qr = z, a4qq = z;
    const auto block = [&](__m128i x) {
        a1 = _mm_add_epi32(a1, _mm_madd_epi16(x, ones));
        a2 = _mm_add_epi32(a2, _mm_madd_epi16(x, x));
        if (powers == 2) return;
        // x^2 < 2^24 as 32 bits (hi:lo), split into q = x^2 >> 12 and r = x^2 & 4095.
        const __m128i lo = _mm_mullo_epi16(x, x), hi = _mm_mulhi_epi16(x, x);
        const __m128i r = _mm_and_si128(lo, low);
        const __m128i q =
            _mm_or_si128(_mm_srli_epi16(lo, kSplitBits), _mm_slli_epi16(hi, 16 - kSplitBits));
        a3r = _mm_add_epi32(a3r, _mm_madd_epi16(x, r));
        a3q = _mm_add_epi32(a3q, _mm_madd_epi16(x, q));
        a4rr = _mm_add_epi32(a4rr, _mm_madd_epi16(r, r));
        a4qr = _mm_add_epi32(a4qr, _mm_madd_epi16(q, r));
        a4qq = _mm_add_epi32(a4qq, _mm_madd_epi16(q, q));
    };
    int c = 0;
    for (; c + 8 <= size; c += 8) block(load(c));
    if (c < size) block(_mm_and_si128(load(size - 8), tail));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(s), hsum4(a1, a2, a3r, a3q));
    if (powers == 4)
        _mm_storeu_si128(reinterpret_cast<__m128i*>(s + 4), hsum4(a4rr, a4qr, a4qq, z));
}

template <class T>
void accumulate_sse2(const T* row, const int* lefts, std::size_t n, int size, int powers,
                     std::uint64_t* dst, const std::uint64_t* below, std::size_t stride) {
    const __m128i tail = size % 8 ? top_lanes(size % 8) : _mm_setzero_si128();
    std::int32_t s[8];
    for (std::size_t j = 0; j < n; ++j) {
        const T* v = row + lefts[j];
        if constexpr (sizeof(T) == 1) {
            strip_totals_sse2([v](int c) { return load8_u8(v + c); }, size, powers, tail, s);
        } else {
            strip_totals_sse2([v](int c) { return load8_i16(v + c); }, size, powers, tail, s);
        }
        add_split_sums(dst + j * stride, below + j * stride, s, powers);
    }
}
#endif

// SSE2 where the build has it and the 32-bit lanes are exact for the size, else the reference.
template <class T>
void accumulate(const T* row, const int* lefts, std::size_t n, int size, int powers, int max_abs,
                std::uint64_t* dst, const std::uint64_t* below, std::size_t stride) {
#if MONOSCAN_STRIP_SSE2
    if (size >= 8 && size <= strip_exact_size(max_abs, powers)) {
        accumulate_sse2(row, lefts, n, size, powers, dst, below, stride);
        return;
    }
#endif
    (void)max_abs;
    accumulate_reference(row, lefts, n, size, powers, dst, below, stride);
}

}  // namespace

void accumulate_u8(const std::uint8_t* row, const int* lefts, std::size_t n, int size,
                   std::uint64_t* dst, const std::uint64_t* below, std::size_t stride) {
    accumulate(row, lefts, n, size, 2, 255, dst, below, stride);
}

void accumulate_i16(const std::int16_t* row, const int* lefts, std::size_t n, int size, int powers,
                    std::uint64_t* dst, const std::uint64_t* below, std::size_t stride) {
    // The caller's values: |v| <= 16 * 255 (a Laws response) or narrower.
    accumulate(row, lefts, n, size, powers, 16 * 255, dst, below, stride);
}

void laws_row_reference(const std::uint8_t* up, const std::uint8_t* mid, const std::uint8_t* down,
                        int width, const int* vk, const int* hk, int begin, int end,
                        std::int16_t* out) {
    const std::uint8_t* rows[3] = {up, mid, down};
    for (int c = begin; c < end; ++c) {
        int v = 0;
        for (int i = 0; i < 3; ++i) {
            for (int j = 0; j < 3; ++j) v += vk[i] * hk[j] * rows[i][reflect101(c + j - 1, width)];
        }
        out[c - begin] = static_cast<std::int16_t>(v);
    }
}

void laws_row(const std::uint8_t* up, const std::uint8_t* mid, const std::uint8_t* down, int width,
              const int* vk, const int* hk, int begin, int end, std::int16_t* scratch,
              std::int16_t* out) {
    if (begin >= end) return;
    // scratch[c + 1] = vertical response of column c over [lo, hi), then the reflected ends.
    const int lo = std::max(0, begin - 1), hi = std::min(width, end + 1);
    const auto vertical = [&](int c) {
        return static_cast<std::int16_t>(vk[0] * up[c] + vk[1] * mid[c] + vk[2] * down[c]);
    };
    const auto horizontal = [&](int c) {
        return static_cast<std::int16_t>(hk[0] * scratch[c] + hk[1] * scratch[c + 1] +
                                         hk[2] * scratch[c + 2]);
    };
    int c = lo;
#if MONOSCAN_STRIP_SSE2
    {
        const __m128i k0 = _mm_set1_epi16(static_cast<short>(vk[0]));
        const __m128i k1 = _mm_set1_epi16(static_cast<short>(vk[1]));
        const __m128i k2 = _mm_set1_epi16(static_cast<short>(vk[2]));
        for (; c + 8 <= hi; c += 8) {
            const __m128i v = _mm_add_epi16(_mm_add_epi16(_mm_mullo_epi16(load8_u8(up + c), k0),
                                                          _mm_mullo_epi16(load8_u8(mid + c), k1)),
                                            _mm_mullo_epi16(load8_u8(down + c), k2));
            _mm_storeu_si128(reinterpret_cast<__m128i*>(scratch + c + 1), v);
        }
    }
#endif
    for (; c < hi; ++c) scratch[c + 1] = vertical(c);
    if (begin == 0) scratch[0] = scratch[2];                    // column -1 = column 1
    if (end == width) scratch[width + 1] = scratch[width - 1];  // column width = width - 2
    c = begin;
#if MONOSCAN_STRIP_SSE2
    {
        const __m128i k0 = _mm_set1_epi16(static_cast<short>(hk[0]));
        const __m128i k1 = _mm_set1_epi16(static_cast<short>(hk[1]));
        const __m128i k2 = _mm_set1_epi16(static_cast<short>(hk[2]));
        for (; c + 8 <= end; c += 8) {
            const __m128i v =
                _mm_add_epi16(_mm_add_epi16(_mm_mullo_epi16(load8_i16(scratch + c), k0),
                                            _mm_mullo_epi16(load8_i16(scratch + c + 1), k1)),
                              _mm_mullo_epi16(load8_i16(scratch + c + 2), k2));
            _mm_storeu_si128(reinterpret_cast<__m128i*>(out + (c - begin)), v);
        }
    }
#endif
    for (; c < end; ++c) out[c - begin] = horizontal(c);
}

}  // namespace monoscan::features::strip_sums

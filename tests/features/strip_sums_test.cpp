#include "features/strip_sums.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace monoscan::features::strip_sums {
namespace {

constexpr int kLaws1d[3][3] = {{1, 2, 1}, {-1, 0, 1}, {-1, 2, -1}};

// Random lefts of `size`-wide strips in a row of `width` values (duplicates allowed).
std::vector<int> random_lefts(int width, int size, std::mt19937& rng) {
    std::uniform_int_distribution<int> left(0, width - size);
    std::vector<int> lefts(7);
    for (int& l : lefts) l = left(rng);
    lefts.push_back(0);
    lefts.push_back(width - size);
    return lefts;
}

// Random running sums below (wrapping arithmetic must agree too).
std::vector<std::uint64_t> random_below(std::size_t n, std::mt19937& rng) {
    std::vector<std::uint64_t> below(n);
    for (auto& b : below) b = (std::uint64_t{rng()} << 32) | rng();
    return below;
}

TEST(StripSums, ExactSizeBounds) {
    EXPECT_EQ(strip_exact_size(255, 2), 2147483647 / (255 * 255));
    EXPECT_EQ(strip_exact_size(4080, 4), 2147483647 / (4095 * 4095));
    EXPECT_EQ(strip_exact_size(4096, 4), 0);   // the 12-bit split needs |v| < 4096
    EXPECT_GE(strip_exact_size(4080, 4), 20);  // the paper's 20-pixel patches run the SIMD path
}

TEST(StripSums, U8KernelEqualsReference) {
    std::mt19937 rng(3);
    const int width = 97;
    for (const bool extreme : {false, true}) {
        std::vector<std::uint8_t> row(static_cast<std::size_t>(width));
        for (int c = 0; c < width; ++c) {
            row[c] = extreme ? 255 : static_cast<std::uint8_t>(rng() & 255);
        }
        for (int size = 1; size <= 41; ++size) {
            const std::vector<int> lefts = random_lefts(width, size, rng);
            const std::size_t stride = 5;  // sums of other planes in between
            const std::vector<std::uint64_t> below = random_below(lefts.size() * stride, rng);
            std::vector<std::uint64_t> b(below.size(), 7);
            accumulate_u8_reference(row.data(), lefts.data(), lefts.size(), size, b.data(),
                                    below.data(), stride);
            std::vector<std::uint64_t> a(below.size(), 7);
            accumulate_u8(row.data(), lefts.data(), lefts.size(), size, a.data(), below.data(),
                          stride);
            ASSERT_EQ(a, b) << "size " << size;
            // Only the 2 sums of each strip are written.
            for (std::size_t j = 0; j < lefts.size(); ++j) EXPECT_EQ(a[j * stride + 2], 7u);
        }
    }
}

TEST(StripSums, I16KernelEqualsReferenceUpToTheLargestLawsResponses) {
    std::mt19937 rng(5);
    const int width = 150;
    for (const int max_abs : {1, 1020, 4080}) {
        std::uniform_int_distribution<int> value(-max_abs, max_abs);
        for (const int mode : {0, 1, 2}) {  // random, all +max, alternating -max / +max
            std::vector<std::int16_t> row(static_cast<std::size_t>(width));
            for (int c = 0; c < width; ++c) {
                const int v = mode == 0   ? value(rng)
                              : mode == 1 ? max_abs
                                          : (c % 2 ? max_abs : -max_abs);
                row[c] = static_cast<std::int16_t>(v);
            }
            // Past the SIMD bound (128 values for the fourth power) the reference runs.
            for (const int size :
                 {1, 3, 7, 8, 9, 12, 15, 16, 17, 19, 20, 21, 32, 33, 64, 127, 128, 129, 140}) {
                for (const int powers : {2, 4}) {
                    const std::vector<int> lefts = random_lefts(width, size, rng);
                    const std::size_t stride = 9;
                    const std::vector<std::uint64_t> below =
                        random_below(lefts.size() * stride, rng);
                    std::vector<std::uint64_t> b(below.size(), 7);
                    accumulate_i16_reference(row.data(), lefts.data(), lefts.size(), size, powers,
                                             b.data(), below.data(), stride);
                    std::vector<std::uint64_t> a(below.size(), 7);
                    accumulate_i16(row.data(), lefts.data(), lefts.size(), size, powers, a.data(),
                                   below.data(), stride);
                    ASSERT_EQ(a, b) << "max " << max_abs << " mode " << mode << " size " << size
                                    << " powers " << powers;
                }
            }
        }
    }
}

TEST(StripSums, LawsRowEqualsReferenceForEveryFilterAndRange) {
    std::mt19937 rng(9);
    for (const int width : {3, 8, 9, 31, 64}) {
        std::vector<std::uint8_t> rows[3];
        for (auto& r : rows) {
            r.resize(static_cast<std::size_t>(width));
            for (auto& v : r) v = static_cast<std::uint8_t>(rng() % 2 ? 255 : rng() & 255);
        }
        std::vector<std::int16_t> scratch(static_cast<std::size_t>(width) + 2);
        std::vector<std::int16_t> a(static_cast<std::size_t>(width)), b(a.size());
        for (int f = 0; f < 9; ++f) {
            for (int begin = 0; begin < width; begin += 1 + width / 5) {
                for (const int end : {begin + 1, (begin + width) / 2 + 1, width}) {
                    if (end > width || end <= begin) continue;
                    std::fill(a.begin(), a.end(), std::int16_t{-1});
                    std::fill(b.begin(), b.end(), std::int16_t{-1});
                    laws_row(rows[0].data(), rows[1].data(), rows[2].data(), width, kLaws1d[f / 3],
                             kLaws1d[f % 3], begin, end, scratch.data(), a.data());
                    laws_row_reference(rows[0].data(), rows[1].data(), rows[2].data(), width,
                                       kLaws1d[f / 3], kLaws1d[f % 3], begin, end, b.data());
                    ASSERT_EQ(a, b) << "width " << width << " filter " << f << " [" << begin << ", "
                                    << end << ")";
                }
            }
        }
    }
}

}  // namespace
}  // namespace monoscan::features::strip_sums

#include "segment/column_sums.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <stdexcept>

#include <opencv2/core.hpp>

#include "core/cpu_clones.hpp"

namespace monoscan::segment {

namespace detail {

// The body, compiled twice (for AVX2 and as the build targets it); add_bytes picks one.
MONOSCAN_ALWAYS_INLINE void add_bytes_body(const std::uint8_t* bytes, const std::int32_t* sums,
                                           std::int32_t* out, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) out[i] = sums[i] + bytes[i];
}
MONOSCAN_AVX2_VERSIONS(add_bytes,
                       (const std::uint8_t* bytes, const std::int32_t* sums, std::int32_t* out,
                        std::size_t n),
                       (bytes, sums, out, n))

}  // namespace detail

void RunningColumnSums::prepare(const cv::Mat& rows) {
    if (rows.type() != CV_8UC1 && rows.type() != CV_8UC3)
        throw std::invalid_argument("running column sums: the image must be 8-bit grey or BGR");
    rows_ = rows;
    values_ = static_cast<std::size_t>(rows.cols) * static_cast<std::size_t>(rows.channels());
    height_ = rows.rows;
    top_ = height_;
    sums_.resize((static_cast<std::size_t>(height_) + 1) * values_);
    std::fill_n(
        sums_.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(height_) * values_),
        values_, 0);
}

const std::int32_t* RunningColumnSums::sums_from(int row) {
    return sums_from(row, [](int, int) {});
}

}  // namespace monoscan::segment

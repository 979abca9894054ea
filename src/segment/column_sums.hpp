#pragma once
// Running sums of an image's values down each column (the thin bars' and the beam edges' column
// means), and the small helpers the column search's files share.

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

namespace monoscan::segment {

namespace detail {

// RunningColumnSums sums this many more rows than a query needs when it reaches above the summed
// ones.
constexpr int kSumChunkRows = 32;

// out[i] = sums[i] + bytes[i] for n values (out may be sums; reads no byte past the n): a row of
// RunningColumnSums (the sums of the rows beneath plus this row), and the side edges' column
// sums. A plain loop, vectorised (this module's cost model, CMakeLists.txt), with AVX2 where the
// CPU has it: 0.7 instructions per value against 1.2 for the SSE2 code it replaces.
void add_bytes(const std::uint8_t* bytes, const std::int32_t* sums, std::int32_t* out,
               std::size_t n);

// Colour contrast of a step whose B, G and R differ by d[0], d[1], d[2]: their root mean
// square, so that a grey step of d levels scores d (the snap's colour edges, the side edges).
inline double channel_rms(const std::array<double, 3>& d) {
    return std::sqrt((d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) / 3.0);
}

}  // namespace detail

/// Running sums of an 8-bit image's values down each column (every channel of every pixel:
/// cols x channels values per row), from the bottom row up, so that the sum of a column over
/// any rows is one difference. Rows are summed lazily, 32 at a time, as queries
/// reach higher rows: a search that stays low in the frame pays only for the rows it reaches.
class RunningColumnSums {
  public:
    /// The rows to be summed come from `rows` (CV_8UC1 or CV_8UC3, kept as a header: it must
    /// stay alive and unchanged while the sums are used; std::invalid_argument otherwise).
    void prepare(const cv::Mat& rows);
    /// Sums of rows [row, height) of each value; `before_summing(first, top)` is called before
    /// rows [first, top) are summed (to fill them in `rows`), when a query needs them.
    template <typename BeforeSumming>
    const std::int32_t* sums_from(int row, BeforeSumming&& before_summing);
    const std::int32_t* sums_from(int row);  ///< when `rows` holds every row already

  private:
    cv::Mat rows_;
    std::size_t values_ = 0;          // per row
    int height_ = 0, top_ = 0;        // rows [top_, height_) are summed
    std::vector<std::int32_t> sums_;  // (height + 1) x values_: rows [r, height) of each value
};

template <typename BeforeSumming>
const std::int32_t* RunningColumnSums::sums_from(int row, BeforeSumming&& before_summing) {
    assert(row >= 0 && row <= height_);
    if (row < top_) {
        const int first = std::max(0, std::min(row, top_ - detail::kSumChunkRows));
        before_summing(first, top_);
        for (int r = top_ - 1; r >= first; --r) {
            const auto at = static_cast<std::size_t>(r) * values_;
            detail::add_bytes(rows_.ptr<std::uint8_t>(r), sums_.data() + at + values_,
                              sums_.data() + at, values_);
        }
        top_ = first;
    }
    return sums_.data() + static_cast<std::size_t>(row) * values_;
}

}  // namespace monoscan::segment

#include "segment/thin_bars.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <utility>

#include <opencv2/imgproc.hpp>

#include "segment/column_search.hpp"

namespace monoscan::segment {

namespace {

constexpr int kBarSide = 3;  // columns on each side of a thin bar that it is compared with
// Columns a thin bar or its sides may touch around column x: [x - max_width - 2, x + max_width
// + 3), clipped to the image; at most kBarColumns of them.
constexpr int kBarColumns = 2 * ColumnSearchConfig::kMaxThinWidthPx + 2 * kBarSide - 1;
std::pair<int, int> bar_columns(int x, int max_width, int width) {
    return {std::max(0, x - max_width - kBarSide + 1), std::min(width, x + max_width + kBarSide)};
}

// bar_search: thin_bar_contrast from the column means m[c - c0] of the columns [c0, c1) of
// bar_columns: over the bars [a, a + w) (1 <= w <= max_width) that contain column x and have
// kBarSide side columns inside [c0, c1) on each side, the largest amount by which every column of
// the bar lies above (or below) every side column. By left edge a, the bar's extremes are running
// ones as w grows, so a bar costs a few comparisons (bar_contrast_reference in the tests is the
// plain loop over all bars; the same extremes, so the same double).
//
// bar_search with threshold 0 returns that contrast. With a threshold > 0 it only answers
// whether the contrast reaches it: a value >= threshold if so, else one below it. A bound comes
// first: every bar holds column x, so a brighter bar exceeds its sides by at most m[x] minus
// the larger of the smallest run maximum on the left and on the right, and likewise for a
// darker bar; when neither bound reaches the threshold no bar does (most floor patches), else
// the bars are searched until one does.
double bar_search(const double* m, int c0, int c1, int x, int max_width, double threshold) {
    // The extremes of every kBarSide consecutive columns [c, c + kBarSide), by c - c0: a bar's
    // side columns are two such runs.
    constexpr int kRuns = kBarColumns - kBarSide + 1;
    std::array<double, kRuns> run_lo{}, run_hi{};
    const int runs = c1 - c0 - kBarSide + 1;
    for (int i = 0; i < runs; ++i) {
        double& lo = run_lo[static_cast<std::size_t>(i)];
        double& hi = run_hi[static_cast<std::size_t>(i)];
        lo = hi = m[i];
        for (int k = 1; k < kBarSide; ++k) lo = std::min(lo, m[i + k]), hi = std::max(hi, m[i + k]);
    }
    const int first_a = std::max(x - max_width + 1, c0 + kBarSide);
    if (threshold > 0.0) {
        // Left runs start at a - kBarSide for a in [first_a, x], right runs at end in
        // [x + 1, min(x + max_width, c1 - kBarSide)].
        const int last_end = std::min(x + max_width, c1 - kBarSide);
        if (first_a > x || last_end <= x) return 0.0;  // no bar fits
        constexpr double kHuge = std::numeric_limits<double>::max();
        double left_hi = kHuge, left_lo = -kHuge, right_hi = kHuge, right_lo = -kHuge;
        for (int a = first_a; a <= x; ++a) {
            const auto r = static_cast<std::size_t>(a - kBarSide - c0);
            left_hi = std::min(left_hi, run_hi[r]);
            left_lo = std::max(left_lo, run_lo[r]);
        }
        for (int end = x + 1; end <= last_end; ++end) {
            const auto r = static_cast<std::size_t>(end - c0);
            right_hi = std::min(right_hi, run_hi[r]);
            right_lo = std::max(right_lo, run_lo[r]);
        }
        const double mx = m[x - c0];
        if (mx - std::max(left_hi, right_hi) < threshold &&
            std::min(left_lo, right_lo) - mx < threshold)
            return 0.0;
    }
    double best = 0.0;
    for (int a = first_a; a <= x; ++a) {
        const auto left = static_cast<std::size_t>(a - kBarSide - c0);
        double bar_lo = m[a - c0], bar_hi = bar_lo;
        for (int end = a + 1; end <= a + max_width && end + kBarSide <= c1; ++end) {
            // The bar is [a, end).
            bar_lo = std::min(bar_lo, m[end - 1 - c0]);
            bar_hi = std::max(bar_hi, m[end - 1 - c0]);
            if (end <= x) continue;  // does not reach column x yet
            const auto right = static_cast<std::size_t>(end - c0);
            const double side_lo = std::min(run_lo[left], run_lo[right]);
            const double side_hi = std::max(run_hi[left], run_hi[right]);
            best = std::max(best, std::max(bar_lo - side_hi, side_lo - bar_hi));
            if (threshold > 0.0 && best >= threshold) return best;
        }
    }
    return best;
}

// The image itself when grey, else its cv::COLOR_BGR2GRAY conversion into `buffer` (reused).
const cv::Mat& grey_into(const cv::Mat& image, cv::Mat& buffer) {
    if (image.type() == CV_8UC1) return image;
    if (image.type() != CV_8UC3)
        throw std::invalid_argument("thin bars: the image must be 8-bit grey or BGR");
    cv::cvtColor(image, buffer, cv::COLOR_BGR2GRAY);
    return buffer;
}

}  // namespace

double thin_bar_contrast(const cv::Mat& image, int x, int top, int height, int max_width) {
    max_width = std::clamp(max_width, 1, ColumnSearchConfig::kMaxThinWidthPx);
    top = std::max(top, 0);
    const int bottom = std::min(top + height, image.rows);  // rows [top, bottom)
    if (bottom <= top) return 0.0;
    const auto [c0, c1] = bar_columns(x, max_width, image.cols);
    const cv::Mat window = image(cv::Range(top, bottom), cv::Range(c0, c1));
    cv::Mat buffer;
    const cv::Mat& grey = grey_into(window, buffer);
    std::array<double, kBarColumns> m{};
    for (int c = c0; c < c1; ++c) {
        double sum = 0.0;
        for (int r = 0; r < bottom - top; ++r) sum += grey.at<std::uint8_t>(r, c - c0);
        m[static_cast<std::size_t>(c - c0)] = sum / (bottom - top);
    }
    return bar_search(m.data(), c0, c1, x, max_width, 0.0);
}

void ColumnGreySums::prepare(features::PatchFeatureExtractor& extractor) {
    // Allocates the extractor's grey image (converting no row yet) and sums it.
    prepare(extractor.grey_rows_from(extractor.height()));
    extractor_ = &extractor;
}

void ColumnGreySums::prepare(const cv::Mat& image) {
    if (image.type() != CV_8UC1 && image.type() != CV_8UC3)
        throw std::invalid_argument("thin bars: the image must be 8-bit grey or BGR");
    extractor_ = nullptr;
    image_ = image;
    width_ = image.cols;
    height_ = image.rows;
    if (image.channels() == 3) {
        grey_.create(image.size(), CV_8UC1);
        sums_.prepare(grey_);
    } else {
        sums_.prepare(image_);
    }
}

const std::int32_t* ColumnGreySums::sums_from(int row) {
    return sums_.sums_from(row, [this](int first, int top) {
        if (extractor_) {
            extractor_->grey_rows_from(first);
            return;
        }
        if (image_.channels() != 3) return;
        const cv::Range rows(first, top);
        cv::Mat dst = grey_.rowRange(rows);
        cv::cvtColor(image_.rowRange(rows), dst, cv::COLOR_BGR2GRAY);
    });
}

double ColumnGreySums::bar_search(int x, int top, int height, int max_width, double threshold) {
    max_width = std::clamp(max_width, 1, ColumnSearchConfig::kMaxThinWidthPx);
    top = std::max(top, 0);
    const int bottom = std::min(top + height, height_);
    if (bottom <= top) return 0.0;
    const auto [c0, c1] = bar_columns(x, max_width, width_);
    const std::int32_t* from_top = sums_from(top);
    const std::int32_t* from_bottom = sums_from(bottom);
    std::array<double, kBarColumns> m{};
    for (int c = c0; c < c1; ++c)
        m[static_cast<std::size_t>(c - c0)] =
            static_cast<double>(from_top[c] - from_bottom[c]) / (bottom - top);
    return segment::bar_search(m.data(), c0, c1, x, max_width, threshold);
}

double ColumnGreySums::thin_bar_contrast(int x, int top, int height, int max_width) {
    return bar_search(x, top, height, max_width, 0.0);
}

bool ColumnGreySums::thin_bar_reaches(int x, int top, int height, int max_width,
                                      double min_contrast) {
    if (!(min_contrast > 0.0)) return true;  // every contrast is >= 0
    return bar_search(x, top, height, max_width, min_contrast) >= min_contrast;
}

}  // namespace monoscan::segment

#include "segment/column_search.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include <opencv2/imgproc.hpp>

#include "core/cpu_clones.hpp"

namespace monoscan::segment {

namespace {

constexpr float kNone = std::numeric_limits<float>::quiet_NaN();
// The extractor is extended upward in chunks of this many rows, to amortise the per-call work.
constexpr int kExtendChunkRows = 24;
// Side edges: the moved patch counts as floor when its score is at least this many times the
// threshold (1.5, 2 and 3 tried on the simulated worlds; at 1 the corridors' textured walls
// let searches run past; docs/results.md).
constexpr double kSideFloorMargin = 2.0;

// ColumnGreySums sums this many more rows than a query needs when it reaches above the summed ones.
constexpr int kSumChunkRows = 32;

// out[i] = sums[i] + bytes[i] for n values (out may be sums; reads no byte past the n): a row of
// ColumnGreySums (the sums of the rows beneath plus this row), and the side edges' column sums.
// A plain loop, vectorised (this module's cost model, CMakeLists.txt), with AVX2 where the CPU
// has it: 0.7 instructions per value against 1.2 for the SSE2 code it replaces.
MONOSCAN_ALWAYS_INLINE void add_bytes_body(const std::uint8_t* bytes, const std::int32_t* sums,
                                           std::int32_t* out, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) out[i] = sums[i] + bytes[i];
}
MONOSCAN_AVX2_VERSIONS(add_bytes,
                       (const std::uint8_t* bytes, const std::int32_t* sums, std::int32_t* out,
                        std::size_t n),
                       (bytes, sums, out, n))

// Colour contrast of a step whose B, G and R differ by d[0], d[1], d[2]: their root mean
// square, so that a grey step of d levels scores d (the snap's colour edges, the side edges).
inline double channel_rms(const std::array<double, 3>& d) {
    return std::sqrt((d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) / 3.0);
}

void require(bool ok, const char* field, const std::string& what) {
    if (!ok) throw std::invalid_argument(std::string("search.") + field + " " + what);
}

}  // namespace

void ColumnSearchConfig::validate() const {
    require(patch_size >= 3, "patch_size", "must be >= 3");
    require(columns >= 0, "columns", "must be >= 0 (0 = every column)");
    require(row_step_px >= 1, "row_step_px", "must be >= 1");
    require(coarse_step_px >= row_step_px && coarse_step_px <= patch_size, "coarse_step_px",
            "must be in [row_step_px, patch_size]");
    require(snap_radius_px >= 0, "snap_radius_px", "must be >= 0");
    require(snap_min_gradient >= 0.0, "snap_min_gradient", "must be >= 0");
    require(coarse_grid_px >= 1, "coarse_grid_px", "must be >= 1");
    require(fine_margin_px >= 0, "fine_margin_px", "must be >= 0");
    require(top_row >= 0, "top_row", "must be >= 0");
    require(confirm_patches >= 1, "confirm_patches", "must be >= 1");
    require(interpolate_within_px >= 0.0, "interpolate_within_px", "must be >= 0 (0 = off)");
    require(thin_min_contrast >= 0.0, "thin_min_contrast", "must be >= 0 (0 = off)");
    require(side_min_contrast >= 0.0, "side_min_contrast", "must be >= 0 (0 = off)");
    require(thin_max_width_px >= 1 && thin_max_width_px <= kMaxThinWidthPx, "thin_max_width_px",
            "must be in [1, " + std::to_string(kMaxThinWidthPx) + "]");
    require(floor_reference_rows >= 0 && floor_reference_rows <= kMaxReferenceRows,
            "floor_reference_rows",
            "must be in [0, " + std::to_string(kMaxReferenceRows) + "] (0 = off)");
}

std::vector<int> evenly_spaced_columns(int width, int count) {
    if (width <= 0) throw std::invalid_argument("evenly_spaced_columns: width must be > 0");
    if (count <= 0 || count > width) count = width;
    std::vector<int> cols(static_cast<std::size_t>(count));
    for (int i = 0; i < count; ++i) {
        cols[i] = static_cast<int>(std::floor((i + 0.5) * width / count));
    }
    return cols;
}

const char* snap_edge_name(SnapEdge edge) { return edge == SnapEdge::grey ? "grey" : "colour"; }

SnapEdge parse_snap_edge(const std::string& name) {
    if (name == "grey") return SnapEdge::grey;
    if (name == "colour") return SnapEdge::colour;
    throw std::invalid_argument("expected grey or colour, got '" + name + "'");
}

namespace {

using ChannelSums = std::array<int, 3>;  // B, G, R (a grey image: the first only)

// snap_to_edge with a buffer for the window's row sums that a whole boundary reuses. Each row's
// channels are summed over the window's columns once; an edge strength is then a difference of
// four row sums (the sums are integers, so the order they are added in does not matter).
float snap_column(const cv::Mat& image, int x, float row, int radius_px, double min_gradient,
                  SnapEdge edge, std::vector<ChannelSums>& sums, float& edge_row) {
    edge_row = row;
    if (!std::isfinite(row) || image.empty()) return row;
    const int h = image.rows;
    const int c0 = std::max(0, x - 2), c1 = std::min(image.cols - 1, x + 2);
    const int center = static_cast<int>(std::lround(row));
    // Edge between rows r and r + 1 uses rows r - 1 .. r + 2.
    const int r_lo = std::max(1, center - radius_px);
    const int r_hi = std::min(h - 3, center + radius_px);
    if (r_lo > r_hi) return row;
    // Rows of the edges r_lo - 1 .. r_hi + 1 (the sub-pixel step reads the peak's neighbours).
    const int first = std::max(0, r_lo - 2), last = std::min(h - 1, r_hi + 3);
    const bool grey_image = image.type() == CV_8UC1;
    const int channels = grey_image ? 1 : 3;
    const auto step = static_cast<std::ptrdiff_t>(image.elemSize());
    sums.resize(static_cast<std::size_t>(last - first + 1));
    for (int r = first; r <= last; ++r) {
        ChannelSums sum{};
        const std::uint8_t* p = image.ptr<std::uint8_t>(r) + c0 * step;
        for (int c = c0; c <= c1; ++c, p += step)
            for (int k = 0; k < channels; ++k) sum[static_cast<std::size_t>(k)] += p[k];
        sums[static_cast<std::size_t>(r - first)] = sum;
    }
    const double pixels = 2.0 * (c1 - c0 + 1);
    const bool colour = edge == SnapEdge::colour && !grey_image;
    // Edge strength between rows r and r + 1: per channel, (rows r - 1, r) minus (rows r + 1,
    // r + 2) over columns c0 .. c1, per pixel; the grey level's, or the channels' root mean
    // square.
    const auto gradient = [&](int r) {
        const auto at = [&](int rr) -> const ChannelSums& {
            return sums[static_cast<std::size_t>(rr - first)];
        };
        const ChannelSums &a = at(r - 1), &b = at(r), &d = at(r + 1), &e = at(r + 2);
        std::array<double, 3> diff{};
        for (std::size_t k = 0; k < 3; ++k) diff[k] = a[k] + b[k] - d[k] - e[k];
        if (grey_image) return std::abs(diff[0]) / pixels;
        if (!colour)  // BT.601 weights, as cv::COLOR_BGR2GRAY
            return std::abs(0.114 * diff[0] + 0.587 * diff[1] + 0.299 * diff[2]) / pixels;
        return channel_rms(diff) / pixels;
    };
    // Beyond the paper's "strongest": each edge (a peak of the strength inside the window) is
    // weighted by a Gaussian of its distance from the classifier's row, sigma = the radius, so
    // an edge at the window's end must be 1.65x as strong as one at the row to win. The
    // strongest alone snapped a row lying at a weak true edge to a stronger one further down
    // the floor (flecks, contact shadows) as readily as to the boundary. The weight picks the
    // edge, not the row within it: a blurred edge's peak stays where it is (docs/pixellaser.md,
    // 3.2).
    const double sigma = std::max(1, radius_px);
    const double inv_two_sigma2 = 1.0 / (2.0 * sigma * sigma);
    double best = -1.0, best_weighted = -1.0;
    int best_r = center;
    double g = gradient(r_lo);
    double g_above = -1.0;  // the strength at r - 1 (none before the window)
    for (int r = r_lo; r <= r_hi; ++r) {
        const double g_below = r < r_hi ? gradient(r + 1) : -1.0;
        if (g >= min_gradient && g >= g_above && g >= g_below) {
            const double d = r - double(row);
            const double weighted = g * std::exp(-d * d * inv_two_sigma2);
            // Ties go to the row nearer the classifier's estimate.
            if (weighted > best_weighted ||
                (weighted == best_weighted && std::abs(d) < std::abs(best_r - double(row)))) {
                best_weighted = weighted;
                best = g;
                best_r = r;
            }
        }
        g_above = g;
        g = g_below;
    }
    if (best < 0.0) return row;
    edge_row = static_cast<float>(best_r);
    // Sub-pixel: the vertex of the parabola through the peak and its neighbours (the edge of
    // an anti-aliased or blurred boundary lies inside a pixel; at 5 m one row is ~6 cm).
    if (best_r - 1 >= 1 && best_r + 1 <= h - 3) {
        const double gm = gradient(best_r - 1), gp = gradient(best_r + 1);
        const double curvature = gm - 2.0 * best + gp;
        const double offset =
            curvature < 0.0 ? std::clamp(0.5 * (gm - gp) / curvature, -0.5, 0.5) : 0.0;
        edge_row = static_cast<float>(best_r + offset);
    }
    // The boundary row is the edge's pixel row, as the truth counts rows.
    return static_cast<float>(best_r);
}

}  // namespace

float snap_to_edge(const cv::Mat& image, int x, float row, int radius_px, double min_gradient,
                   SnapEdge edge, float* edge_row) {
    std::vector<ChannelSums> sums;
    float edge_at = row;
    const float snapped = snap_column(image, x, row, radius_px, min_gradient, edge, sums, edge_at);
    if (edge_row) *edge_row = edge_at;
    return snapped;
}

void snap_boundary(const cv::Mat& image, int radius_px, double min_gradient, SnapEdge edge,
                   Boundary& b) {
    b.rows.resize(b.raw_rows.size());
    b.edge_rows.resize(b.raw_rows.size());
    std::vector<ChannelSums> sums;
    for (std::size_t i = 0; i < b.raw_rows.size(); ++i)
        b.rows[i] = snap_column(image, b.columns[i], b.raw_rows[i], radius_px, min_gradient, edge,
                                sums, b.edge_rows[i]);
}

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

template <typename BeforeSumming>
const std::int32_t* RunningColumnSums::sums_from(int row, BeforeSumming&& before_summing) {
    assert(row >= 0 && row <= height_);
    if (row < top_) {
        const int first = std::max(0, std::min(row, top_ - kSumChunkRows));
        before_summing(first, top_);
        for (int r = top_ - 1; r >= first; --r) {
            const auto at = static_cast<std::size_t>(r) * values_;
            add_bytes(rows_.ptr<std::uint8_t>(r), sums_.data() + at + values_, sums_.data() + at,
                      values_);
        }
        top_ = first;
    }
    return sums_.data() + static_cast<std::size_t>(row) * values_;
}

const std::int32_t* RunningColumnSums::sums_from(int row) {
    return sums_from(row, [](int, int) {});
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

int patch_left(int column, int width, int patch_size) {
    return std::clamp(column - patch_size / 2, 0, width - patch_size);
}

std::vector<int> patch_lefts(const std::vector<int>& columns, int width, int patch_size) {
    std::vector<int> lefts;
    lefts.reserve(columns.size());
    for (const int c : columns) lefts.push_back(patch_left(c, width, patch_size));
    return lefts;
}

ColumnSearcher::ColumnSearcher(ColumnSearchConfig config) : config_(config) { config_.validate(); }

void ColumnSearcher::collect_floor_references(const std::vector<int>& columns) {
    reference_rows_.clear();
    const int s = config_.patch_size;
    const int rows = std::min(config_.floor_reference_rows, (height_ - top_) / s);
    const std::size_t n = columns.size();
    const std::size_t per_row =
        std::min(n, static_cast<std::size_t>(ColumnSearchConfig::kReferenceColumns));
    if (rows > 0 && per_row > 0) {
        const int lowest = height_ - rows * s;
        if (lowest < extractor_->prepared_top()) extractor_->extend_up(lowest);
        const double min_score =
            ColumnSearchConfig::kReferenceMinScore * classifier_->config().threshold;
        for (int k = 1; k <= rows; ++k) {
            for (std::size_t j = 0; j < per_row; ++j) {
                const int x = columns[j * n / per_row];  // evenly spread over the columns
                extractor_->compute(patch_left(x, width_, s), height_ - k * s, s, feature_.data());
                // Not a confident obstacle (a box at the robot's feet is no floor reference).
                if (!classifier_->score_at_least(feature_.data(), min_score)) continue;
                reference_rows_.insert(reference_rows_.end(), feature_.begin(), feature_.end());
            }
        }
    }
    set_floor_references(ColumnSearchConfig::kReferenceShare);
}

void ColumnSearcher::set_floor_references(double share) {
    // At most `share` of the training floor samples, evenly spread over those found (a copy:
    // grown references join all of those found).
    const std::size_t dims = feature_.size();
    const std::size_t found = reference_rows_.size() / dims;
    const auto cap =
        static_cast<std::size_t>(share * static_cast<double>(classifier_->traversable_count()));
    if (found <= cap) {
        classifier_->set_floor_references(reference_rows_.data(), found, references_);
        return;
    }
    kept_rows_.resize(cap * dims);
    for (std::size_t i = 0; i < cap; ++i) {
        const std::size_t from = i * found / cap;
        std::copy_n(reference_rows_.begin() + static_cast<std::ptrdiff_t>(from * dims), dims,
                    kept_rows_.begin() + static_cast<std::ptrdiff_t>(i * dims));
    }
    classifier_->set_floor_references(kept_rows_.data(), cap, references_);
}

void ColumnSearcher::grow_floor_references(const std::vector<int>& columns,
                                           const std::vector<std::size_t>& searched,
                                           Boundary& out) {
    const int s = config_.patch_size;
    const int step = config_.coarse_step_px;
    // The bottom rows' references already hold the patches below this row.
    const int highest_bottom_reference = height_ - config_.floor_reference_rows * s;
    const std::size_t before = reference_rows_.size();
    for (const std::size_t i : searched) {
        // A column whose floor reached the top of the search region may have run up a wall.
        if (!std::isfinite(out.raw_rows[i])) continue;
        const int left = patch_left(columns[i], width_, s);
        // The search's coarse steps from the bottom that the classifier called floor (not a
        // lone obstacle patch the confirm rule passed, nor one that counts as floor for a
        // side edge: the patch itself looks like an obstacle), the last kGrowMarginSteps below
        // the stop left out: such a patch may reach into the obstacle.
        const int last = stop_rows_[i] + ColumnSearchConfig::kGrowMarginSteps * step;
        for (int y = height_ - s; y >= last; y -= step) {
            if (y + s > highest_bottom_reference) continue;
            const std::size_t key = memo_key(left, y);
            if (memo_stamp_[key] != generation_ || memo_value_[key] != kFloor) continue;
            extractor_->compute(left, y, s, feature_.data());
            reference_rows_.insert(reference_rows_.end(), feature_.begin(), feature_.end());
        }
    }
    if (reference_rows_.size() == before) return;
    set_floor_references(ColumnSearchConfig::kGrownReferenceShare);
    // The answers so far were given without these references: forget them.
    if (++generation_ == 0) {
        std::fill(memo_stamp_.begin(), memo_stamp_.end(), 0u);
        generation_ = 1;
    }
    // With more floor samples a decision can only turn to floor, so the patches below a stop
    // stay floor and each search goes on from where it stopped.
    for (const std::size_t i : searched) {
        if (!std::isfinite(out.raw_rows[i])) continue;
        out.raw_rows[i] = search_from(columns[i], stop_rows_[i], step);
    }
}

bool ColumnSearcher::traversable_at(int x, int y) {
    const int s = config_.patch_size;
    const int left = patch_left(x, width_, s);
    // Columns that share a patch left edge (the clamped ones near the image sides, repeated
    // beam columns) share their patches: same rectangle, same answer.
    const std::size_t key = memo_key(left, y);
    if (memo_stamp_[key] == generation_) return memo_value_[key] != kObstacle;
    // Beyond the paper: a thin bar through the patch's middle column ends it as an obstacle
    // does, and saves the classification (and the features' preparation for its rows).
    const bool thin_bar = config_.thin_min_contrast > 0.0 &&
                          grey_sums_.thin_bar_reaches(left + s / 2, y, s, config_.thin_max_width_px,
                                                      config_.thin_min_contrast);
    std::uint8_t answer = kObstacle;
    if (!thin_bar) {
        if (y < extractor_->prepared_top()) extractor_->extend_up(y - kExtendChunkRows);
        extractor_->compute(left, y, s, feature_.data());
        ++classified_;
        const bool floor = classifier_->traversable(feature_.data(), references_);
        if (!floor && config_.side_min_contrast > 0.0)
            answer = floor_beside_side_edge(left, y) ? kFloorBesideSideEdge : kObstacle;
        else if (floor && config_.beam_edges)
            answer = obstacle_at_beam_edge(left, y) ? kObstacle : kFloor;
        else
            answer = floor ? kFloor : kObstacle;
    }
    memo_stamp_[key] = generation_;
    memo_value_[key] = answer;
    return answer != kObstacle;
}

int ColumnSearcher::measure_vertical_edges(int left, int y, int first, int last) {
    const int s = config_.patch_size;
    const int bottom = std::min(y + s, height_);
    // Sums of B, G and R down each column of the patch, columns first - 1 .. last + 2: from the
    // frame's running sums when beam edges ask for them at every floor patch, else (side edges
    // alone, a few obstacle patches per column) from the patch's rows. The same integers.
    const std::int32_t* from_top = nullptr;
    const std::int32_t* from_bottom = nullptr;
    if (config_.beam_edges) {
        from_top = colour_sums_.sums_from(y) + 3 * left;
        from_bottom = colour_sums_.sums_from(bottom) + 3 * left;
    } else {
        const auto values = static_cast<std::size_t>(3 * s);
        side_sums_.assign(2 * values, 0);  // the patch's sums, then zeros
        for (int r = y; r < bottom; ++r)
            add_bytes(bgr_->ptr<std::uint8_t>(r) + 3 * (left + first - 1),
                      side_sums_.data() + 3 * (first - 1), side_sums_.data() + 3 * (first - 1),
                      static_cast<std::size_t>(3 * (last - first + 4)));
        from_top = side_sums_.data();
        from_bottom = side_sums_.data() + values;
    }
    // The edge between columns e and e + 1: the difference of 2-column sums per channel (as
    // the snap's rows), root mean square over B, G and R, in levels per pixel.
    const auto sum = [&](int c, int k) {
        const auto i = static_cast<std::size_t>(3 * c + k);
        return static_cast<double>(from_top[i] - from_bottom[i]);
    };
    const double per_pixel = 1.0 / (2.0 * (bottom - y));
    side_strength_.assign(static_cast<std::size_t>(s), 0.0);
    int strongest_edge = -1;
    double strongest = 0.0;
    for (int e = first; e <= last; ++e) {
        std::array<double, 3> diff{};
        for (int k = 0; k < 3; ++k)
            diff[static_cast<std::size_t>(k)] =
                sum(e - 1, k) + sum(e, k) - sum(e + 1, k) - sum(e + 2, k);
        const double strength = channel_rms(diff) * per_pixel;
        side_strength_[static_cast<std::size_t>(e)] = strength;
        if (strength > strongest) strongest = strength, strongest_edge = e;
    }
    return strongest_edge;
}

void ColumnSearcher::compute_beside_edge(int left, int y, int edge) {
    const int s = config_.patch_size;
    const int mid = left + s / 2;
    // Ending at the edge when the beam lies on its left, else starting just after it: the
    // patch holds the beam's column and none of the columns past the edge.
    const int moved = std::clamp(edge >= mid ? edge - s + 1 : edge + 1, 0, width_ - s);
    // The scanner's strips hold only the columns' own patches: sum this one directly.
    if (extractor_->patch_fits(moved, y, s))
        extractor_->compute(moved, y, s, feature_.data());
    else
        extractor_->compute_direct(moved, y, s, feature_.data());
    ++classified_;
}

bool ColumnSearcher::floor_beside_side_edge(int left, int y) {
    const int s = config_.patch_size;
    const int mid = left + s / 2;  // the beam's column (as the thin bars' middle column)
    const int strongest = measure_vertical_edges(left, y, 1, s - 3);
    const auto strength = [&](int e) { return side_strength_[static_cast<std::size_t>(e - left)]; };
    // An edge at the beam (within 2 px) is the beam's own obstacle: no side to move to.
    const auto at_beam = [&](int e) { return e >= mid - 2 && e <= mid + 1; };
    if (strongest < 0) return false;
    int edge = left + strongest;
    if (strength(edge) < config_.side_min_contrast || at_beam(edge)) return false;
    // The strongest edge tells the obstacle's side; the patch moves to the edge on that side
    // nearest to the beam that is strong enough too. A leg has two edges and the far one can be
    // the stronger (a darker wall behind it): a patch ending there would still hold the leg.
    const int step = edge > mid ? -1 : 1;  // from the strongest edge towards the beam
    for (int e = edge + step; !at_beam(e); e += step)
        if (strength(e) >= config_.side_min_contrast) edge = e;
    compute_beside_edge(left, y, edge);
    // Clearly floor: a second chance at another patch must not let the classifier's noise on a
    // textured wall (a score near the threshold) through.
    return classifier_->score_at_least(feature_.data(), references_,
                                       kSideFloorMargin * classifier_->config().threshold);
}

bool ColumnSearcher::obstacle_at_beam_edge(int left, int y) {
    const int s = config_.patch_size;
    const int beam = s / 2;  // the beam's column in the patch
    const int reach = s / ColumnSearchConfig::kBeamEdgeReachDivisor;
    // Edges at most `reach` columns from the beam on either side: one between columns e and
    // e + 1 is beam - 1 - e columns left of the beam for e < beam, e - beam right of it else.
    const int strongest = measure_vertical_edges(left, y, std::max(1, beam - 1 - reach),
                                                 std::min(s - 3, beam + reach));
    if (strongest < 0 ||
        side_strength_[static_cast<std::size_t>(strongest)] < config_.snap_min_gradient)
        return false;
    // A patch half floor and half obstacle reads as floor; the beam's own column sees one of
    // the two, and the patch on its side of the edge tells which.
    compute_beside_edge(left, y, left + strongest);
    return !classifier_->traversable(feature_.data(), references_);
}

bool ColumnSearcher::obstacle_confirmed(int x, int y, int coarse) {
    for (int k = 1; k < config_.confirm_patches; ++k) {
        const int above = y - k * coarse;
        if (above < top_) return true;
        if (traversable_at(x, above)) return false;
    }
    return true;
}

float ColumnSearcher::search_from(int x, int y0, int coarse, int* stop_row) {
    const int s = config_.patch_size;
    const int bottom = height_ - s;  // lowest patch row
    y0 = std::clamp(y0, top_, bottom);
    // PixelLaser 2.4: classify upward until the first untraversable patch. y_trav is the patch
    // row known traversable (bottom + coarse: "below the image"), y_untrav the one known not.
    int y_trav = bottom + coarse, y_untrav = 0;
    // The confirm rule holds for the first patch too: a lone obstacle patch at the start (a
    // fleck at the bottom of the image) does not end the search.
    if (traversable_at(x, y0) || !obstacle_confirmed(x, y0, coarse)) {
        y_trav = y0;
        int y = y0;
        for (;;) {
            if (y == top_) return kNone;  // floor up to the top of the search region
            y = std::max(top_, y - coarse);
            if (!traversable_at(x, y) && obstacle_confirmed(x, y, coarse)) break;
            y_trav = y;
        }
        y_untrav = y;
    } else {
        // Started inside an obstacle (coarse-to-fine start above the boundary): go down.
        y_untrav = y0;
        int y = y0;
        while (y < bottom) {
            y = std::min(bottom, y + coarse);
            if (traversable_at(x, y)) {
                y_trav = y;
                break;
            }
            y_untrav = y;
        }
    }
    if (stop_row) *stop_row = y_untrav;
    // Refine inside (y_untrav, y_trav) by bisection to row_step resolution.
    while (y_trav - y_untrav > config_.row_step_px && y_trav <= bottom) {
        const int mid = (y_trav + y_untrav) / 2;
        if (traversable_at(x, mid))
            y_trav = mid;
        else
            y_untrav = mid;
    }
    // A patch is called untraversable when about half of it shows obstacle, so the first
    // non-floor row sits near the middle of the patch at the change.
    const double change = 0.5 * (y_trav + y_untrav);
    const double row = change + 0.5 * s - 1.0 + config_.raw_offset_px;
    return static_cast<float>(std::clamp(row, static_cast<double>(top_), height_ - 1.0));
}

void ColumnSearcher::search(const cv::Mat& bgr, features::PatchFeatureExtractor& extractor,
                            const classify::KnnRatioClassifier& classifier,
                            const std::vector<int>& columns, Boundary& out) {
    if (classifier.dims() != extractor.dims()) {
        throw std::invalid_argument(
            "column search: the classifier's feature count (" + std::to_string(classifier.dims()) +
            ") differs from the extractor's (" + std::to_string(extractor.dims()) + ")");
    }
    if (bgr.cols != extractor.width() || bgr.rows != extractor.height()) {
        throw std::invalid_argument("column search: the image is not the prepared frame's size");
    }
    if (extractor.height() < config_.patch_size || extractor.width() < config_.patch_size) {
        throw std::invalid_argument("column search: the image is smaller than one patch");
    }
    extractor_ = &extractor;
    classifier_ = &classifier;
    bgr_ = &bgr;
    if (config_.thin_min_contrast > 0.0) grey_sums_.prepare(extractor);
    if ((config_.side_min_contrast > 0.0 || config_.beam_edges) && bgr.type() != CV_8UC3)
        throw std::invalid_argument("column search: side and beam edges need a BGR frame");
    if (config_.beam_edges) colour_sums_.prepare(bgr);
    width_ = extractor.width();
    height_ = extractor.height();
    top_ = std::min(config_.top_row, height_ - config_.patch_size);
    feature_.resize(static_cast<std::size_t>(extractor.dims()));
    classified_ = 0;
    // A new generation forgets the last frame's answers without clearing the table.
    const std::size_t cells = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
    if (memo_stamp_.size() != cells || ++generation_ == 0) {
        memo_stamp_.assign(cells, 0);
        memo_value_.assign(cells, 0);
        generation_ = 1;
    }

    const std::size_t n = columns.size();
    out.columns = columns;
    out.rows.assign(n, kNone);
    out.raw_rows.assign(n, kNone);
    for (const int c : columns) {
        if (c < 0 || c >= width_)
            throw std::invalid_argument("column search: column outside image");
    }
    // Coarse-to-fine (DESIGN.md "Where the time goes"): columns whose spacing is below the
    // coarse grid are searched only near the boundary interpolated from the coarse columns.
    std::vector<std::size_t> coarse;
    std::size_t stride = 1;
    if (n > 1) {
        const double spacing = static_cast<double>(std::abs(columns.back() - columns.front())) /
                               static_cast<double>(n - 1);
        stride = std::max<std::size_t>(
            1, static_cast<std::size_t>(config_.coarse_grid_px / std::max(spacing, 1e-9)));
    }
    for (std::size_t i = 0; i < n; i += stride) coarse.push_back(i);
    if (!coarse.empty() && coarse.back() != n - 1 && n > 0) coarse.push_back(n - 1);

    collect_floor_references(columns);
    const int bottom = height_ - config_.patch_size;
    stop_rows_.assign(n, 0);
    for (const std::size_t i : coarse) {
        out.raw_rows[i] = search_from(columns[i], bottom, config_.coarse_step_px, &stop_rows_[i]);
    }
    if (config_.grow_floor_references) grow_floor_references(columns, coarse, out);
    // Columns in between start just below the predicted boundary and step by twice that margin,
    // so a good prediction costs 3 classifications (floor, obstacle, one bisection).
    const int fine_step =
        std::clamp(2 * config_.fine_margin_px, config_.row_step_px, config_.coarse_step_px);
    for (std::size_t k = 0; k + 1 < coarse.size(); ++k) {
        const std::size_t a = coarse[k], b = coarse[k + 1];
        const float ra = out.raw_rows[a], rb = out.raw_rows[b];
        // Approximation (off by default): neighbours that agree give the row without a search.
        const bool agree = config_.interpolate_within_px > 0.0 && std::isfinite(ra) &&
                           std::isfinite(rb) && std::abs(ra - rb) <= config_.interpolate_within_px;
        for (std::size_t i = a + 1; i < b; ++i) {
            if (agree) {
                const double t = static_cast<double>(i - a) / static_cast<double>(b - a);
                out.raw_rows[i] = static_cast<float>(ra + t * (rb - ra));
                continue;
            }
            // Start near the boundary interpolated from the two neighbours; across a jump
            // (a nearer obstacle on one side) start below the lower of the two, so the search
            // from below still meets the nearer obstacle first.
            double predicted;
            if (std::isnan(ra) && std::isnan(rb)) {
                predicted = static_cast<double>(top_);
            } else if (std::isnan(ra) || std::isnan(rb)) {
                predicted = std::isnan(ra) ? rb : ra;
            } else if (std::abs(ra - rb) > static_cast<float>(config_.patch_size)) {
                predicted = std::max(ra, rb);
            } else {
                const double t = static_cast<double>(i - a) / static_cast<double>(b - a);
                predicted = ra + t * (rb - ra);
            }
            // Invert search_from's row formula: the patch row whose middle is the boundary.
            const double patch_row =
                predicted - config_.raw_offset_px + 1.0 - 0.5 * config_.patch_size;
            const int y0 = static_cast<int>(std::lround(patch_row)) + config_.fine_margin_px;
            out.raw_rows[i] = search_from(columns[i], y0, fine_step);
        }
    }
    // PixelLaser 3.2: snap to the strongest nearby intensity (or colour) edge.
    if (config_.snap_to_edge)
        snap_boundary(bgr, config_.snap_radius_px, config_.snap_min_gradient, config_.snap_edge,
                      out);
    else
        out.rows = out.edge_rows = out.raw_rows;
    extractor_ = nullptr;
    classifier_ = nullptr;
    bgr_ = nullptr;
}

RawRays collect_raw_rays(const cv::Mat& bgr, const std::vector<float>& truth,
                         features::PatchFeatureExtractor& extractor,
                         const classify::KnnRatioClassifier& classifier, ColumnSearchConfig config,
                         int columns) {
    if (truth.size() != static_cast<std::size_t>(bgr.cols)) {
        throw std::invalid_argument("collect_raw_rays: truth needs one row per image column");
    }
    config.snap_to_edge = false;
    config.raw_offset_px = 0.0;
    ColumnSearcher searcher(config);
    Boundary b;
    searcher.search(bgr, extractor, classifier, evenly_spaced_columns(bgr.cols, columns), b);
    RawRays rays;
    for (std::size_t i = 0; i < b.size(); ++i) {
        const float t = truth[b.columns[i]];
        if (std::isfinite(t) && std::isfinite(b.raw_rows[i])) {
            rays.columns.push_back(b.columns[i]);
            rays.raw.push_back(b.raw_rows[i]);
            rays.truth.push_back(t);
        }
    }
    return rays;
}

void collect_raw_offsets(const cv::Mat& bgr, const std::vector<float>& truth,
                         features::PatchFeatureExtractor& extractor,
                         const classify::KnnRatioClassifier& classifier, ColumnSearchConfig config,
                         int columns, std::vector<double>& offsets) {
    const RawRays rays = collect_raw_rays(bgr, truth, extractor, classifier, config, columns);
    for (std::size_t i = 0; i < rays.raw.size(); ++i)
        offsets.push_back(static_cast<double>(rays.truth[i]) - rays.raw[i]);
}

double median_offset(std::vector<double> offsets) {
    if (offsets.empty()) return 0.0;
    const auto mid = offsets.begin() + static_cast<std::ptrdiff_t>(offsets.size() / 2);
    std::nth_element(offsets.begin(), mid, offsets.end());
    return *mid;
}

}  // namespace monoscan::segment

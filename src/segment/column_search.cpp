#include "segment/column_search.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace monoscan::segment {

namespace {

constexpr float kNone = std::numeric_limits<float>::quiet_NaN();
// The extractor is extended upward in chunks of this many rows, to amortise the per-call work.
constexpr int kExtendChunkRows = 24;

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

}  // namespace monoscan::segment

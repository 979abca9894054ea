// Beyond the paper: the frame's own floor references (ColumnSearchConfig::floor_reference_rows,
// grow_floor_references), members of ColumnSearcher.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "segment/column_search.hpp"

namespace monoscan::segment {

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

}  // namespace monoscan::segment

// Beyond the paper: side edges and beam edges (ColumnSearchConfig::side_min_contrast,
// beam_edges), members of ColumnSearcher.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>

#include "segment/column_search.hpp"

namespace monoscan::segment {

namespace {

// Side edges: the moved patch counts as floor when its score is at least this many times the
// threshold (1.5, 2 and 3 tried on the simulated worlds; at 1 the corridors' textured walls
// let searches run past; docs/results.md).
constexpr double kSideFloorMargin = 2.0;

}  // namespace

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
            detail::add_bytes(bgr_->ptr<std::uint8_t>(r) + 3 * (left + first - 1),
                              side_sums_.data() + 3 * (first - 1),
                              side_sums_.data() + 3 * (first - 1),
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
        const double strength = detail::channel_rms(diff) * per_pixel;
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

}  // namespace monoscan::segment

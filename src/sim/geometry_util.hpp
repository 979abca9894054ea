#pragma once
// Small helpers shared by the simulator's sources (one definition each, so that unity builds,
// which compile several sources in one translation unit, see no duplicates).

#include <cstddef>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <Eigen/Core>

namespace monoscan::sim {

/// The vector `a` turned by +90 degrees.
inline Eigen::Vector2d perp(const Eigen::Vector2d& a) { return {-a.y(), a.x()}; }

/// Runs fn(begin, end) over [0, n) in blocks of at least `grain`, on several cores when
/// `parallel`. Work items must be independent, so that the result does not depend on the split.
template <typename Index, typename Fn>
void for_blocks(Index n, Index grain, bool parallel, const Fn& fn) {
    if (!parallel) {
        fn(Index{0}, n);
        return;
    }
    tbb::parallel_for(tbb::blocked_range<Index>(Index{0}, n, static_cast<std::size_t>(grain)),
                      [&](const tbb::blocked_range<Index>& r) { fn(r.begin(), r.end()); });
}

}  // namespace monoscan::sim

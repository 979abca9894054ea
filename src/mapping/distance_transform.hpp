#pragma once
// Exact Euclidean distance transform (Felzenszwalb & Huttenlocher, "Distance transforms of
// sampled functions", 2012): for every cell, the distance to the nearest "site" cell, in
// cells, in O(width * height). Serves the likelihood field (localization) and costmap
// inflation (planning).

#include <cstdint>
#include <vector>

namespace monoscan::mapping {

/// `sites`: width*height flags, row-major, non-zero = site. Returns width*height distances in
/// cells (centre to centre); +inf everywhere when there is no site. Throws
/// std::invalid_argument when the sizes disagree.
std::vector<float> distance_transform(const std::vector<std::uint8_t>& sites, int width,
                                      int height);

}  // namespace monoscan::mapping

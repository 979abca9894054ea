#include "segment/mask_boundary.hpp"

#include <limits>
#include <stdexcept>

namespace monoscan::segment {

std::vector<float> boundary_from_mask(const Mask& mask) {
    if (mask.width <= 0 || mask.height <= 0 ||
        mask.data.size() != static_cast<std::size_t>(mask.width) * mask.height) {
        throw std::invalid_argument("boundary_from_mask: the mask is empty or its size is wrong");
    }
    const float none = std::numeric_limits<float>::quiet_NaN();
    std::vector<float> rows(static_cast<std::size_t>(mask.width), none);
    for (int c = 0; c < mask.width; ++c) {
        for (int r = mask.height - 1; r >= 0; --r) {
            const std::uint8_t v = mask.at(r, c);
            if (v == Mask::kTraversable) continue;
            // An unknown pixel ends the known floor without a known obstacle: no boundary.
            if (v != Mask::kUnknown) rows[c] = static_cast<float>(r);
            break;
        }
    }
    return rows;
}

}  // namespace monoscan::segment

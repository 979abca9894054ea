#include "localization/likelihood_field.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mapping/distance_transform.hpp"

namespace monoscan::localization {

LikelihoodField::LikelihoodField(const mapping::OccupancyGrid& grid,
                                 const mapping::MappingConfig& thresholds, double max_distance_m)
    : geometry_(grid.geometry()), max_distance_m_(max_distance_m) {
    if (!(max_distance_m > 0.0))
        throw std::invalid_argument("LikelihoodField: max_distance_m must be > 0");
    thresholds.validate();
    max_distance_f_ = static_cast<float>(max_distance_m);
    origin_x_ = geometry_.origin().x();
    origin_y_ = geometry_.origin().y();
    inv_resolution_ = 1.0 / geometry_.resolution();
    width_ = geometry_.width();
    height_ = geometry_.height();
    const std::size_t n = geometry_.cell_count();
    std::vector<std::uint8_t>& occupied = occupied_;
    occupied.assign(n, 0);
    free_.assign(n, 0);
    for (std::size_t k = 0; k < n; ++k) {
        const mapping::CellState state = mapping::cell_state(grid.cells()[k], thresholds);
        occupied[k] = state == mapping::CellState::kOccupied;
        free_[k] = state == mapping::CellState::kFree;
        occupied_count_ += occupied[k];
        if (free_[k]) free_cells_.push_back(k);
    }
    // Only the surface of occupied regions counts: inside a thick wall the distance grows
    // again, so end points are not free to sink into walls (which biases the pose towards
    // them when one wall alone constrains a direction).
    std::vector<std::uint8_t> surface(n, 0);
    auto occupied_at = [&](int x, int y) {
        return x < 0 || y < 0 || x >= width_ || y >= height_ ||
               occupied[static_cast<std::size_t>(y) * width_ + x] != 0;
    };
    for (int y = 0; y < height_; ++y)
        for (int x = 0; x < width_; ++x) {
            const std::size_t k = static_cast<std::size_t>(y) * width_ + x;
            surface[k] = occupied[k] && (!occupied_at(x - 1, y) || !occupied_at(x + 1, y) ||
                                         !occupied_at(x, y - 1) || !occupied_at(x, y + 1));
        }
    distances_ = mapping::distance_transform(surface, width_, height_);
    const float res = static_cast<float>(geometry_.resolution());
    for (float& d : distances_) d = std::min(d * res, max_distance_f_);
}

float LikelihoodField::min_distance_along(double x0_m, double y0_m, double x1_m,
                                          double y1_m) const {
    // The distance at a point, or -1 inside an occupied cell: inside a thick wall the distance
    // to its surface grows again, but the ray is blocked there.
    auto probe = [&](double x, double y) {
        const double fx = (x - origin_x_) * inv_resolution_;
        const double fy = (y - origin_y_) * inv_resolution_;
        if (!(fx >= 0.0 && fy >= 0.0 && fx < width_ && fy < height_)) return max_distance_f_;
        const std::size_t k = static_cast<std::size_t>(static_cast<int>(fy)) * width_ +
                              static_cast<std::size_t>(static_cast<int>(fx));
        return occupied_[k] ? -1.0f : distances_[k];
    };
    float d = probe(x0_m, y0_m);
    if (d < 0.0f) return 0.0f;
    float best = d;
    const double length = std::hypot(x1_m - x0_m, y1_m - y0_m);
    if (!(length > 0.0)) return best;
    const double ux = (x1_m - x0_m) / length, uy = (y1_m - y0_m) / length;
    const double res = geometry_.resolution();
    // A cell's distance is between cell centres; a point of a cell the ray passes through can
    // be up to res / sqrt(2) closer to a surface cell, which can be as wide again.
    const double slack = 1.5 * res, min_step = 0.5 * res;
    double t = 0.0;
    while (best > 0.0f && t < length) {
        t = std::min(length, t + std::max(double(d) - slack, min_step));
        d = probe(x0_m + t * ux, y0_m + t * uy);
        if (d < 0.0f) return 0.0f;
        best = std::min(best, d);
    }
    return best;
}

bool LikelihoodField::is_free(double x_m, double y_m) const {
    const mapping::CellIndex c = geometry_.cell_of({x_m, y_m});
    return geometry_.contains(c) && free_[geometry_.offset(c)] != 0;
}

}  // namespace monoscan::localization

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
    const std::size_t stride = static_cast<std::size_t>(width_) + 2;
    trace_cells_.assign(stride * (static_cast<std::size_t>(height_) + 2),
                        static_cast<float>(max_distance_m_ * inv_resolution_));
    for (int y = 0; y < height_; ++y)
        for (int x = 0; x < width_; ++x) {
            const std::size_t k = static_cast<std::size_t>(y) * width_ + x;
            trace_cells_[(static_cast<std::size_t>(y) + 1) * stride + static_cast<std::size_t>(x) +
                         1] = occupied[k] ? -1.0f : distances_[k] * float(inv_resolution_);
        }
}

template <std::size_t N>
void LikelihoodField::trace(const Segment* segments, std::size_t count, float* out) const {
    // Sphere tracing in cell units: each step advances by the distance read minus the cell
    // quantisation: a cell's distance is between cell centres, and a point of a cell the ray
    // passes through can be up to 1/sqrt(2) cell closer to a surface cell, which can be as
    // wide again. A ray ends at its end point or in an occupied cell (-1: inside a thick wall
    // the distance to its surface grows again, but the ray is blocked there).
    constexpr double kSlack = 1.5, kMinStep = 0.5;
    const float res = static_cast<float>(geometry_.resolution());
    const std::size_t stride = static_cast<std::size_t>(width_) + 2;
    // Positions are in cells plus the one-cell border; clipped to the map they stay within
    // the border, so the truncation needs no check.
    auto probe = [&](double px, double py) {
        return trace_cells_[static_cast<std::size_t>(static_cast<int>(py)) * stride +
                            static_cast<std::size_t>(static_cast<int>(px))];
    };
    double px[N], py[N], ux[N], uy[N], length[N], t[N];
    float d[N], best[N];
    std::size_t index[N];
    std::size_t next = 0;
    // Loads the next unfinished segment into lane l; false when none is left.
    auto start = [&](std::size_t l) {
        while (next < count) {
            const std::size_t k = next++;
            const Segment& s = segments[k];
            const double x0 = (s.x0_m - origin_x_) * inv_resolution_,
                         y0 = (s.y0_m - origin_y_) * inv_resolution_;
            const double dx = (s.x1_m - s.x0_m) * inv_resolution_,
                         dy = (s.y1_m - s.y0_m) * inv_resolution_;
            // Clip to the map (Liang-Barsky): outside, every point reads max_distance, which
            // cannot lower the minimum.
            double s0 = 0.0, s1 = 1.0;
            auto inside = [&](double x, double y) {
                return x >= 0.0 && y >= 0.0 && x <= width_ && y <= height_;
            };
            auto clip = [&](double p, double dp, double hi) {
                if (dp == 0.0) {
                    if (!(p >= 0.0 && p <= hi)) s1 = -1.0;
                    return;
                }
                const double inv = 1.0 / dp, a = -p * inv, b = (hi - p) * inv;
                s0 = std::max(s0, std::min(a, b));
                s1 = std::min(s1, std::max(a, b));
            };
            if (!inside(x0, y0) || !inside(x0 + dx, y0 + dy)) {  // else no clipping needed
                clip(x0, dx, width_);
                clip(y0, dy, height_);
            }
            const double full = std::sqrt(dx * dx + dy * dy);
            if (!(s0 <= s1) || !std::isfinite(x0 + y0 + full)) {  // misses the map, or NaN
                out[k] = max_distance_f_;
                continue;
            }
            const double inv_full = full > 0.0 ? 1.0 / full : 0.0;
            px[l] = x0 + s0 * dx + 1.0;
            py[l] = y0 + s0 * dy + 1.0;
            ux[l] = dx * inv_full;
            uy[l] = dy * inv_full;
            length[l] = (s1 - s0) * full;
            t[l] = 0.0;
            d[l] = probe(px[l], py[l]);
            best[l] = std::max(d[l], 0.0f);
            if (best[l] > 0.0f && t[l] < length[l]) {
                index[l] = k;
                return true;
            }
            out[k] = std::min(best[l] * res, max_distance_f_);
        }
        return false;
    };
    bool live[N];
    std::size_t busy = 0;
    for (std::size_t l = 0; l < N; ++l) busy += live[l] = start(l);
    while (busy > 0) {
        for (std::size_t l = 0; l < N; ++l) {
            if (!live[l]) continue;  // only once the segments run out
            t[l] = std::min(length[l], t[l] + std::max(double(d[l]) - kSlack, kMinStep));
            d[l] = probe(px[l] + t[l] * ux[l], py[l] + t[l] * uy[l]);
            best[l] = std::min(best[l], std::max(d[l], 0.0f));
            if (best[l] > 0.0f && t[l] < length[l]) continue;
            out[index[l]] = std::min(best[l] * res, max_distance_f_);
            live[l] = start(l);
            busy -= !live[l];
        }
    }
}

float LikelihoodField::min_distance_along(double x0_m, double y0_m, double x1_m,
                                          double y1_m) const {
    const Segment s{x0_m, y0_m, x1_m, y1_m};
    float out = 0.0f;
    trace<1>(&s, 1, &out);
    return out;
}

void LikelihoodField::min_distances_along(std::span<const Segment> segments,
                                          std::span<float> out) const {
    if (segments.size() != out.size())
        throw std::invalid_argument("LikelihoodField::min_distances_along: sizes differ");
    trace<kTraceLanes>(segments.data(), segments.size(), out.data());
}

bool LikelihoodField::is_free(double x_m, double y_m) const {
    const mapping::CellIndex c = geometry_.cell_of({x_m, y_m});
    return geometry_.contains(c) && free_[geometry_.offset(c)] != 0;
}

}  // namespace monoscan::localization

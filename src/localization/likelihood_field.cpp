#include "localization/likelihood_field.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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
    static_assert(N >= 1 && N <= 64);  // one bit per lane in a word
    const float res = static_cast<float>(geometry_.resolution());
    const std::size_t stride = static_cast<std::size_t>(width_) + 2;
    const float* cells = trace_cells_.data();

    // The rays are set up (clipped, normalised) in batches ahead of the lanes: that work has
    // no chain of dependent loads, so it pipelines, and a lane takes a new ray by copying it.
    struct Ray {
        double px, py, ux, uy, length;
        std::size_t k;
    };
    constexpr std::size_t kBatch = 64;
    Ray batch[kBatch];
    std::size_t batch_size = 0, batch_next = 0, next = 0;
    auto prepare = [&] {
        batch_size = batch_next = 0;
        while (next < count && batch_size < kBatch) {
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
            // Positions are in cells plus the one-cell border; clipped to the map they stay
            // within the border, so the truncation in the steps needs no check.
            batch[batch_size++] = {x0 + s0 * dx + 1.0, y0 + s0 * dy + 1.0, dx * inv_full,
                                   dy * inv_full,      (s1 - s0) * full,   k};
        }
        return batch_size > 0;
    };

    // Lane state. A new ray starts at t = -kMinStep with d = -inf, so its first step lands on
    // t = 0 (exactly: -0.5 + 0.5) and probes its start point like every later step probes.
    // A lane with no ray left is parked on cell (1, 1) with length 0 and ignored.
    // d (the last value read) and best (the smallest so far) hold float values.
    alignas(16) double px[N], py[N], ux[N], uy[N], length[N], t[N], d[N], best[N];
    std::size_t index[N];
    auto start = [&](std::size_t l) {
        if (batch_next == batch_size && !prepare()) {
            px[l] = py[l] = 1.0;
            ux[l] = uy[l] = length[l] = t[l] = 0.0;
            d[l] = best[l] = 0.0;
            return false;
        }
        const Ray& r = batch[batch_next++];
        px[l] = r.px;
        py[l] = r.py;
        ux[l] = r.ux;
        uy[l] = r.uy;
        length[l] = r.length;
        t[l] = -kMinStep;
        d[l] = -std::numeric_limits<double>::infinity();
        best[l] = std::numeric_limits<double>::infinity();
        index[l] = r.k;
        return true;
    };
    std::uint64_t live = 0;  // bit l: lane l traces a ray
    for (std::size_t l = 0; l < N; ++l) live |= std::uint64_t(start(l)) << l;
    // All lanes step in lock-step without branches (the traces are chains of dependent loads;
    // interleaved, they overlap); a lane whose ray is done takes the next one.
    while (live != 0) {
        std::uint64_t done = 0;
#if defined(__SSE2__) && defined(__x86_64__)
        if constexpr (N % 2 == 0) {
            // Two lanes per SSE2 register; the same IEEE operations as the scalar code below
            // (max_pd(b, a) = std::max(a, b), min_pd(b, a) = std::min(a, b)), so the same
            // values bit for bit.
            const __m128d slack = _mm_set1_pd(kSlack), min_step = _mm_set1_pd(kMinStep),
                          zero = _mm_setzero_pd();
            const __m128i stride_v =
                _mm_set_epi32(0, static_cast<int>(stride), 0, static_cast<int>(stride));
            for (std::size_t l = 0; l < N; l += 2) {
                const __m128d len = _mm_load_pd(length + l);
                const __m128d step = _mm_max_pd(min_step, _mm_sub_pd(_mm_load_pd(d + l), slack));
                const __m128d tl = _mm_min_pd(_mm_add_pd(_mm_load_pd(t + l), step), len);
                _mm_store_pd(t + l, tl);
                const __m128d x =
                    _mm_add_pd(_mm_load_pd(px + l), _mm_mul_pd(tl, _mm_load_pd(ux + l)));
                const __m128d y =
                    _mm_add_pd(_mm_load_pd(py + l), _mm_mul_pd(tl, _mm_load_pd(uy + l)));
                // Truncated to int32 (positions are within the map and its border, >= 0), then
                // y * stride + x in 64 bits.
                const __m128i zi = _mm_setzero_si128();
                const __m128i xi = _mm_unpacklo_epi32(_mm_cvttpd_epi32(x), zi);
                const __m128i yi = _mm_unpacklo_epi32(_mm_cvttpd_epi32(y), zi);
                const __m128i cell = _mm_add_epi64(_mm_mul_epu32(yi, stride_v), xi);
                const auto c0 = static_cast<std::size_t>(_mm_cvtsi128_si64(cell));
                const auto c1 =
                    static_cast<std::size_t>(_mm_cvtsi128_si64(_mm_unpackhi_epi64(cell, cell)));
                const __m128d dl =
                    _mm_cvtps_pd(_mm_unpacklo_ps(_mm_load_ss(cells + c0), _mm_load_ss(cells + c1)));
                _mm_store_pd(d + l, dl);
                const __m128d bl = _mm_min_pd(dl, _mm_load_pd(best + l));
                _mm_store_pd(best + l, bl);
                const int going =
                    _mm_movemask_pd(_mm_and_pd(_mm_cmpgt_pd(bl, zero), _mm_cmplt_pd(tl, len)));
                done |= std::uint64_t(~going & 3) << l;
            }
        } else
#endif
        {
            for (std::size_t l = 0; l < N; ++l) {
                t[l] = std::min(length[l], t[l] + std::max(d[l] - kSlack, kMinStep));
                d[l] = cells[static_cast<std::size_t>(static_cast<int>(py[l] + t[l] * uy[l])) *
                                 stride +
                             static_cast<std::size_t>(static_cast<int>(px[l] + t[l] * ux[l]))];
                // The minimum of the raw values: max(min(...), 0) = min(max(..., 0)), applied
                // once when the ray is done.
                best[l] = std::min(best[l], d[l]);
                done |= std::uint64_t(!(best[l] > 0.0 && t[l] < length[l])) << l;
            }
        }
        done &= live;
        while (done != 0) {
            const auto l = static_cast<std::size_t>(std::countr_zero(done));
            done &= done - 1;
            out[index[l]] =
                std::min(std::max(static_cast<float>(best[l]), 0.0f) * res, max_distance_f_);
            if (!start(l)) live &= ~(std::uint64_t(1) << l);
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

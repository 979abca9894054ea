#include "sim/texture.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace monoscan::sim {

std::uint32_t hash2(std::int32_t x, std::int32_t y, std::uint32_t seed) {
    std::uint32_t h = seed * 0x9e3779b9u ^ static_cast<std::uint32_t>(x) * 0x8da6b343u ^
                      static_cast<std::uint32_t>(y) * 0xd8163841u;
    h ^= h >> 16;
    h *= 0x7feb352du;
    h ^= h >> 15;
    h *= 0x846ca68bu;
    h ^= h >> 16;
    return h;
}

namespace {

float to_unit(std::uint32_t h) { return static_cast<float>(h >> 8) * (1.0f / 16777216.0f); }

/// floor() to an integer by casts, for |x| < 2^31: the same value as std::floor, without the
/// library call that baseline x86-64 (no SSE4.1 round instruction) makes for it.
template <typename Real>
std::int32_t floor_to_int(Real x) {
    const auto i = static_cast<std::int32_t>(x);
    return static_cast<Real>(i) > x ? i - 1 : i;
}

/// The four corner values of the lattice cell one noise seed looked at last, per thread:
/// neighbouring pixels mostly fall into the same cell of the coarse octaves, and the hashes
/// are most of value_noise's cost. A cache hit returns exactly the values it would compute.
struct LatticeCell {
    std::int32_t x = 0, y = 0;
    std::uint32_t seed = 0;
    bool valid = false;
    float a = 0, b = 0, c = 0, d = 0;
};
constinit thread_local std::array<LatticeCell, 64> lattice_cache{};

/// value_noise(), inlined into fbm: the call costs as much as the cached lookup.
[[gnu::always_inline]] inline float lattice_noise(float x, float y, std::uint32_t seed) {
    const std::int32_t xi = floor_to_int(x), yi = floor_to_int(y);
    const float fx = x - static_cast<float>(xi), fy = y - static_cast<float>(yi);
    const float sx = fx * fx * (3.0f - 2.0f * fx), sy = fy * fy * (3.0f - 2.0f * fy);
    LatticeCell& cell = lattice_cache[(seed * 0x9e3779b9u) >> 26];
    if (!cell.valid || cell.x != xi || cell.y != yi || cell.seed != seed) {
        cell.x = xi;
        cell.y = yi;
        cell.seed = seed;
        cell.valid = true;
        cell.a = to_unit(hash2(xi, yi, seed));
        cell.b = to_unit(hash2(xi + 1, yi, seed));
        cell.c = to_unit(hash2(xi, yi + 1, seed));
        cell.d = to_unit(hash2(xi + 1, yi + 1, seed));
    }
    const float a = cell.a, b = cell.b, c = cell.c, d = cell.d;
    const float top = a + (b - a) * sx, bottom = c + (d - c) * sx;
    return 2.0f * (top + (bottom - top) * sy) - 1.0f;
}

/// Sum of octaves of value noise from `frequency` (cycles per metre) upward; octaves whose
/// wavelength is shorter than twice the footprint fade out (their average is zero) and octaves
/// at or below the footprint are not evaluated at all (band-limited by distance).
/// `inv_footprint` is 1 / footprint in 1/metres (computed once per pixel by the caller).
float fbm(double u, double v, double frequency, int octaves, double inv_footprint,
          std::uint32_t seed) {
    // Normalisation: the sum of the octaves' amplitudes (0.55^k), the same whether or not the
    // fine octaves are faded out, so that the mean brightness does not change with distance.
    static constexpr std::array<float, 6> kInvNorm = [] {
        std::array<float, 6> t{};
        float norm = 0.0f, amplitude = 1.0f;
        for (std::size_t k = 0; k < t.size(); ++k) {
            norm += amplitude;
            amplitude *= 0.55f;
            t[k] = 1.0f / norm;
        }
        return t;
    }();
    // Lattice coordinates wrap every 8192 cells (like fmod, keeping the sign) so that floats
    // keep their precision far from the origin; an integer cast is much cheaper than fmod.
    // Most coordinates are within one period: there the wrap subtracts zero.
    auto wrap = [](double x) {
        if (x > -8192.0 && x < 8192.0) return static_cast<float>(x);
        return static_cast<float>(
            x - 8192.0 * static_cast<double>(static_cast<std::int64_t>(x * (1.0 / 8192.0))));
    };
    float sum = 0.0f, amplitude = 1.0f;
    // weight = 1 / (frequency * footprint) - 1, clamped to [0, 1]; `reach` = wavelength /
    // footprint halves with every octave.
    double reach = inv_footprint / frequency;
    for (int k = 0; k < octaves; ++k) {
        const double weight = std::min(reach - 1.0, 1.0);
        if (weight <= 0.0) break;  // every finer octave is below the footprint too
        sum += amplitude * static_cast<float>(weight) *
               lattice_noise(wrap(u * frequency), wrap(v * frequency),
                             seed + static_cast<std::uint32_t>(k) * 101u);
        frequency *= 2.0;
        reach *= 0.5;
        amplitude *= 0.55f;
    }
    return sum * kInvNorm[static_cast<std::size_t>(std::clamp(octaves, 1, 6) - 1)];
}

/// Fraction of the footprint [x - fp/2, x + fp/2] covered by lines of width `w` repeating with
/// period `p` (lines start at multiples of p): exact box filter of the pulse train.
double line_coverage(double x, double p, double w, double fp) {
    auto integral = [&](double s) {
        const double cycles = std::floor(s / p);
        return cycles * w + std::min(s - cycles * p, w);
    };
    fp = std::max(fp, 1e-6);
    return std::clamp((integral(x + 0.5 * fp) - integral(x - 0.5 * fp)) / fp, 0.0, 1.0);
}

float fade(double period, double footprint) {
    return static_cast<float>(std::clamp(period / (2.0 * footprint + 1e-12) - 1.0, 0.0, 1.0));
}

Rgb mix(const Rgb& a, const Rgb& b, float t) {
    return {a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t};
}

Rgb scale(const Rgb& a, float s) { return {a[0] * s, a[1] * s, a[2] * s}; }

// std::min(std::max()) is std::clamp's result (NaN and -0 included), in two instructions.
float clamp_unit(float x) { return std::min(std::max(x, 0.0f), 1.0f); }

Rgb clamp01(const Rgb& a) { return {clamp_unit(a[0]), clamp_unit(a[1]), clamp_unit(a[2])}; }

/// Sparse round spots of radius r (metres) on a jittered grid of cell size `cell`; returns the
/// spot's coverage of the footprint (0..1).
float spots(double u, double v, double cell, double r, double density, double footprint,
            std::uint32_t seed) {
    const double fu = u / cell, fv = v / cell;
    const std::int32_t iu = floor_to_int(fu), iv = floor_to_int(fv);
    const std::uint32_t h = hash2(iu, iv, seed);
    if (to_unit(h) >= density) return 0.0f;
    const double cu = (iu + 0.2 + 0.6 * to_unit(hash2(iu, iv, seed ^ 0x51u))) * cell;
    const double cv = (iv + 0.2 + 0.6 * to_unit(hash2(iu, iv, seed ^ 0xa3u))) * cell;
    const double radius = r * (0.6 + 0.8 * to_unit(hash2(iu, iv, seed ^ 0x77u)));
    const double dist = std::sqrt((u - cu) * (u - cu) + (v - cv) * (v - cv));
    // A spot smaller than the footprint shows as its area fraction over a wider disc.
    const double reach = std::max(radius, 0.5 * footprint);
    if (dist > reach) return 0.0f;
    const double edge = std::clamp((reach - dist) / (0.5 * footprint + 1e-9), 0.0, 1.0);
    return static_cast<float>(edge * std::min(1.0, (radius * radius) / (reach * reach)));
}

}  // namespace

float value_noise(float x, float y, std::uint32_t seed) { return lattice_noise(x, y, seed); }

Rgb texture_albedo(const Material& m, double u, double v, double fp, std::uint32_t salt) {
    const double inv_fp = 1.0 / std::max(fp, 1e-12);
    const float c = static_cast<float>(m.contrast);
    const double s = m.scale_m;
    const std::uint32_t seed = salt * 0x27d4eb2du + static_cast<std::uint32_t>(m.kind) * 977u;
    switch (m.kind) {
        case MaterialKind::kCarpet: {
            const float fibres = fbm(u, v, 1.0 / 0.002, 2, inv_fp, seed);
            const float blotch = fbm(u, v, 1.0 / s, 3, inv_fp, seed + 7u);
            const float hue = fbm(u, v, 0.5 / s, 2, inv_fp, seed + 13u);
            Rgb a = scale(m.color, 1.0f + c * (0.55f * fibres + 0.45f * blotch));
            a[0] *= 1.0f + 0.08f * c * hue;
            a[2] *= 1.0f - 0.08f * c * hue;
            const float fleck = spots(u, v, 0.011, 0.0018, 0.35, fp, seed + 29u);
            return clamp01(mix(a, m.color2, fleck));
        }
        case MaterialKind::kWood: {
            const double plank = std::floor(v / s);
            const auto p = static_cast<std::int32_t>(plank);
            const float tint = to_unit(hash2(p, 0, seed)) - 0.5f;
            const double warp = 0.004 * fbm(u, v, 3.0, 2, inv_fp, seed + 3u);
            const double ring_period = 0.006 + 0.004 * to_unit(hash2(p, 1, seed));
            const float grain = fade(ring_period, fp) *
                                static_cast<float>(0.5 + 0.5 * std::sin(2.0 * std::numbers::pi *
                                                                        (v + warp) / ring_period));
            Rgb a = mix(scale(m.color, 1.0f + 0.5f * c * tint), m.color2, 0.6f * c * grain);
            a = scale(a, 1.0f + 0.25f * c * fbm(u, v, 1.0 / 0.003, 1, inv_fp, seed + 5u));
            // Seams between planks and staggered end joints every 1.2 m.
            const double joint_offset = 1.2 * to_unit(hash2(p, 2, seed));
            const float seam = static_cast<float>(std::max(
                line_coverage(v, s, 0.0015, fp), line_coverage(u + joint_offset, 1.2, 0.0015, fp) *
                                                     (1.0 - line_coverage(v, s, 0.0015, fp))));
            return clamp01(mix(a, scale(m.color2, 0.5f), seam));
        }
        case MaterialKind::kTiles: {
            const std::int32_t tu = floor_to_int(u / s), tv = floor_to_int(v / s);
            const float tint = to_unit(hash2(tu, tv, seed)) - 0.5f;
            const float speckle = fbm(u, v, 1.0 / 0.003, 2, inv_fp, seed + 1u);
            const float cloud = fbm(u, v, 4.0 / s, 2, inv_fp, seed + 2u);
            const Rgb a = scale(m.color, 1.0f + c * (0.35f * tint + 0.3f * speckle + 0.3f * cloud));
            const double grout = 0.004;
            const float g = static_cast<float>(
                std::max(line_coverage(u, s, grout, fp), line_coverage(v, s, grout, fp)));
            return clamp01(mix(a, m.color2, g));
        }
        case MaterialKind::kConcrete: {
            const float blotch = fbm(u, v, 1.0 / s, 4, inv_fp, seed);
            const float grit = fbm(u, v, 1.0 / 0.002, 2, inv_fp, seed + 1u);
            const Rgb a = scale(m.color, 1.0f + c * (0.6f * blotch + 0.35f * grit));
            const float pore = spots(u, v, 0.015, 0.0012, 0.25, fp, seed + 2u);
            return clamp01(mix(a, m.color2, pore));
        }
        case MaterialKind::kPaint: {
            const float roller = fbm(u, v * 0.3, 1.0 / s, 2, inv_fp, seed);
            const float grain = fbm(u, v, 1.0 / 0.003, 1, inv_fp, seed + 1u);
            return clamp01(scale(m.color, 1.0f + c * (0.25f * roller + 0.12f * grain)));
        }
        case MaterialKind::kWallpaper: {
            const float stripe =
                fade(s, fp) *
                static_cast<float>(0.5 + 0.5 * std::cos(2.0 * std::numbers::pi * u / s));
            const double mu = std::fmod(std::abs(u), s) / s - 0.5;
            const double mv = std::fmod(std::abs(v), 1.5 * s) / (1.5 * s) - 0.5;
            const float diamond =
                fade(0.3 * s, fp) * (std::abs(mu) + std::abs(mv) < 0.18 ? 1.0f : 0.0f);
            const float paper = fbm(u, v, 1.0 / 0.002, 2, inv_fp, seed);
            const Rgb a = mix(m.color, m.color2, c * (0.5f * stripe + 0.8f * diamond));
            return clamp01(scale(a, 1.0f + 0.1f * paper));
        }
        case MaterialKind::kGrass: {
            const float blades = fbm(u * 4.0, v, 1.0 / 0.01, 3, 0.5 * inv_fp, seed);
            const float patch = fbm(u, v, 1.0 / s, 3, inv_fp, seed + 1u);
            const float t = std::clamp(0.5f + c * (0.8f * blades + 0.5f * patch), 0.0f, 1.0f);
            return clamp01(mix(m.color, m.color2, t));
        }
        case MaterialKind::kMetal: {
            const float brush = fbm(u * 0.05, v, 1.0 / 0.004, 2, inv_fp, seed);
            return clamp01(scale(m.color, 1.0f + 0.2f * c * brush));
        }
    }
    return m.color;
}

}  // namespace monoscan::sim

#pragma once
// Procedural textures in surface coordinates (metres), so a surface looks the same from any
// pose. Each family mixes noise at several scales the way the real surface does:
//  - carpet: fibre noise (2 mm) + blotches (scale) + sparse flecks of color2;
//  - wood: planks (width = scale) with per-plank tint, warped grain of color2, dark seams;
//  - tiles: square tiles (size = scale) with per-tile tint, speckle and color2 grout;
//  - concrete: blotchy multi-octave noise with dark pores;
//  - paint: almost flat, faint roller marks;
//  - wallpaper: vertical stripes of period `scale` with a diamond motif in color2;
//  - grass: anisotropic blade noise between color and color2, with patches;
//  - metal: faint brushing, glossy.
// Anti-aliasing: octaves finer than the pixel footprint fade out and line patterns (grout,
// seams) are box-filtered over the footprint, so far floor averages instead of shimmering.

#include <cstdint>

#include "sim/world.hpp"

namespace monoscan::sim {

/// Albedo of `material` at surface coordinates (u, v) in metres, seen with a pixel footprint
/// of `footprint_m` metres. `salt` decorrelates different objects made of the same material.
Rgb texture_albedo(const Material& material, double u, double v, double footprint_m,
                   std::uint32_t salt);

/// Value noise in [-1, 1] on the integer lattice scaled by 1 (smooth, C1).
float value_noise(float x, float y, std::uint32_t seed);

/// 32-bit integer hash of a lattice point (well mixed; used for noise and per-tile tints).
std::uint32_t hash2(std::int32_t x, std::int32_t y, std::uint32_t seed);

}  // namespace monoscan::sim

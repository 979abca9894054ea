#pragma once
// Portable random numbers for the simulator. std::normal_distribution differs between standard
// libraries, so the simulator draws from SplitMix64 with its own Gaussian: the same seed gives
// the same dataset with any compiler.

#include <cmath>
#include <cstdint>
#include <numbers>

namespace monoscan::sim {

/// SplitMix64 finaliser: a well-mixed 64-bit hash.
constexpr std::uint64_t mix64(std::uint64_t z) {
    z += 0x9e3779b97f4a7c15ull;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

/// Approximately standard normal value from one 64-bit hash: the sum of four 16-bit uniforms
/// (Irwin-Hall, |x| <= 3.46); cheap enough for per-pixel sensor noise.
inline float fast_normal(std::uint64_t h) {
    const float sum =
        static_cast<float>((h & 0xffff) + ((h >> 16) & 0xffff) + ((h >> 32) & 0xffff) + (h >> 48));
    return (sum * (1.0f / 65536.0f) - 2.0f) * 1.7320508f;
}

class Rng {
  public:
    explicit Rng(std::uint64_t seed) : state_(mix64(seed ^ 0x6a09e667f3bcc909ull)) {}
    std::uint64_t next() {
        state_ += 0x9e3779b97f4a7c15ull;
        return mix64(state_);
    }
    /// Uniform in [0, 1).
    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    /// Standard normal (Box-Muller).
    double normal() {
        const double u1 = 1.0 - uniform(), u2 = uniform();
        return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
    }

  private:
    std::uint64_t state_;
};

}  // namespace monoscan::sim

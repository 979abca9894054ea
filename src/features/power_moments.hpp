#pragma once
// The moments of a patch from the exact integer power sums PatchFeatureExtractor keeps (see
// patch_features.hpp): private to the features module.

#include <algorithm>
#include <cstdint>

namespace monoscan::features::detail {

// Mean, variance and kurtosis from exact integer power sums of n values (see patch_features.hpp).
struct Moments {
    double mean, var, kurt;
};
inline Moments moments_from_sums(std::uint64_t s1u, std::uint64_t s2u, std::uint64_t s3u,
                                 std::uint64_t s4u, int n, bool want_kurtosis) {
    const auto nn = static_cast<std::uint64_t>(n);
    const auto s1 = static_cast<std::int64_t>(s1u);  // true sum fits; two's complement
    // n * S2 - S1^2 >= 0 and < 2^64, so modular arithmetic gives it exactly.
    const std::uint64_t var_num = nn * s2u - s1u * s1u;
    const double dn = static_cast<double>(n);
    Moments m{};
    m.mean = static_cast<double>(s1) / dn;
    m.var = static_cast<double>(var_num) / (dn * dn);
    m.kurt = 0.0;
    if (want_kurtosis && var_num != 0) {
        const double mu = m.mean;
        const double e2 = static_cast<double>(s2u) / dn;
        const double e3 = static_cast<double>(static_cast<std::int64_t>(s3u)) / dn;
        const double e4 = static_cast<double>(s4u) / dn;
        const double m4 = e4 - 4.0 * mu * e3 + 6.0 * mu * mu * e2 - 3.0 * mu * mu * mu * mu;
        m.kurt = std::max(0.0, m4) / (m.var * m.var);
    }
    return m;
}

// The float feature of one moment (1 mean, 2 variance, 4 kurtosis) from its power sums, times
// `scale` (1, or 1 / 255 for a histogram bin's share).
inline float feature_from_sums(const std::uint64_t* sums, int n, int moment, double scale) {
    const bool fourth = moment == 4;
    const Moments m =
        moments_from_sums(sums[0], sums[1], fourth ? sums[2] : 0, fourth ? sums[3] : 0, n, fourth);
    return static_cast<float>(scale * (moment == 1 ? m.mean : moment == 2 ? m.var : m.kurt));
}

}  // namespace monoscan::features::detail

#include "mapping/distance_transform.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace monoscan::mapping {

namespace {

// "No site" squared distance: finite so the parabola arithmetic works, small enough that
// q^2 terms keep their precision next to it, far above any real squared distance.
constexpr double kBig = 1e12;

// 1-D squared distance transform of f (length n) into d, using the lower envelope of
// parabolas. v, z are scratch of size n and n + 1.
void transform_1d(const double* f, int n, double* d, int* v, double* z) {
    int k = 0;
    v[0] = 0;
    z[0] = -std::numeric_limits<double>::infinity();
    z[1] = std::numeric_limits<double>::infinity();
    for (int q = 1; q < n; ++q) {
        double s = 0.0;
        for (;;) {
            const int p = v[k];
            s = ((f[q] + double(q) * q) - (f[p] + double(p) * p)) / (2.0 * (q - p));
            if (s <= z[k]) {  // z[0] = -inf stops this at k = 0
                --k;
                continue;
            }
            break;
        }
        ++k;
        v[k] = q;
        z[k] = s;
        z[k + 1] = std::numeric_limits<double>::infinity();
    }
    k = 0;
    for (int q = 0; q < n; ++q) {
        while (z[k + 1] < q) ++k;
        const double dq = q - v[k];
        d[q] = dq * dq + f[v[k]];
    }
}

}  // namespace

std::vector<float> distance_transform(const std::vector<std::uint8_t>& sites, int width,
                                      int height) {
    if (width < 0 || height < 0 ||
        sites.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height))
        throw std::invalid_argument("distance_transform: sites size != width * height");
    const std::size_t count = sites.size();
    if (count == 0) return {};
    std::vector<double> sq(count);
    for (std::size_t i = 0; i < count; ++i) sq[i] = sites[i] ? 0.0 : kBig;
    const int n = std::max(width, height);
    std::vector<double> f(n), d(n), z(n + 1);
    std::vector<int> v(n);
    // Columns, then rows: the 2-D transform separates.
    for (int x = 0; x < width; ++x) {
        for (int y = 0; y < height; ++y) f[y] = sq[static_cast<std::size_t>(y) * width + x];
        transform_1d(f.data(), height, d.data(), v.data(), z.data());
        for (int y = 0; y < height; ++y) sq[static_cast<std::size_t>(y) * width + x] = d[y];
    }
    std::vector<float> out(count);
    for (int y = 0; y < height; ++y) {
        double* row = sq.data() + static_cast<std::size_t>(y) * width;
        transform_1d(row, width, d.data(), v.data(), z.data());
        for (int x = 0; x < width; ++x)
            out[static_cast<std::size_t>(y) * width + x] =
                d[x] >= kBig * 0.5 ? std::numeric_limits<float>::infinity()
                                   : static_cast<float>(std::sqrt(d[x]));
    }
    return out;
}

}  // namespace monoscan::mapping

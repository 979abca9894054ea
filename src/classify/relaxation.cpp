#include "classify/relaxation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace monoscan::classify {

double yamamoto_coefficient(double p_t, double p_t_given_tprime) {
    // Yamamoto's compatibility (Maier et al. IV-C), in [-1, 1].
    if (p_t < p_t_given_tprime) return (1.0 - p_t / p_t_given_tprime) / (1.0 - p_t);
    return p_t_given_tprime / p_t - 1.0;
}

Compatibility learn_compatibility(const cv::Mat& labels) {
    if (labels.type() != CV_8SC1)
        throw std::invalid_argument("learn_compatibility: labels must be CV_8SC1");
    Compatibility c;
    std::array<double, 2> count{1.0, 1.0};  // add-one smoothing
    for (int y = 0; y < labels.rows; ++y)
        for (int x = 0; x < labels.cols; ++x) {
            const int l = labels.at<std::int8_t>(y, x);
            if (l >= 0) count[static_cast<std::size_t>(l)] += 1;
        }
    c.prior = {count[0] / (count[0] + count[1]), count[1] / (count[0] + count[1])};
    for (std::size_t d = 0; d < kNeighbourOffsets.size(); ++d) {
        // pair[t][t']: node label t, neighbour (in direction d) label t'.
        std::array<std::array<double, 2>, 2> pair{{{1, 1}, {1, 1}}};
        for (int y = 0; y < labels.rows; ++y)
            for (int x = 0; x < labels.cols; ++x) {
                const int xj = x + kNeighbourOffsets[d][0], yj = y + kNeighbourOffsets[d][1];
                if (xj < 0 || yj < 0 || xj >= labels.cols || yj >= labels.rows) continue;
                const int li = labels.at<std::int8_t>(y, x), lj = labels.at<std::int8_t>(yj, xj);
                if (li < 0 || lj < 0) continue;
                pair[static_cast<std::size_t>(li)][static_cast<std::size_t>(lj)] += 1;
            }
        for (std::size_t tp = 0; tp < 2; ++tp) {
            const double given = pair[0][tp] + pair[1][tp];
            for (std::size_t t = 0; t < 2; ++t)
                c.r[d][t][tp] = yamamoto_coefficient(c.prior[t], pair[t][tp] / given);
        }
    }
    return c;
}

void RelaxationConfig::validate() const {
    if (max_iterations < 0) throw std::invalid_argument("max_iterations must be >= 0");
    if (!(tolerance > 0.0)) throw std::invalid_argument("tolerance must be > 0");
    if (!(weight >= 0.0 && weight <= 1.0 / 8.0))
        throw std::invalid_argument("weight must be in [0, 1/8] (so that 1 + q_i stays >= 0)");
}

RelaxationResult relax(const cv::Mat& initial, const Compatibility& compat,
                       const RelaxationConfig& cfg) {
    cfg.validate();
    if (initial.type() != CV_32FC1) throw std::invalid_argument("relax: initial must be CV_32FC1");
    RelaxationResult out;
    cv::Mat p = initial.clone(), next = initial.clone();
    for (int it = 0; it < cfg.max_iterations; ++it) {
        double change = 0.0;
        for (int y = 0; y < p.rows; ++y)
            for (int x = 0; x < p.cols; ++x) {
                const float pi = p.at<float>(y, x);
                if (std::isnan(pi)) continue;
                std::array<double, 2> q{0.0, 0.0};
                for (std::size_t d = 0; d < kNeighbourOffsets.size(); ++d) {
                    const int xj = x + kNeighbourOffsets[d][0], yj = y + kNeighbourOffsets[d][1];
                    if (xj < 0 || yj < 0 || xj >= p.cols || yj >= p.rows) continue;
                    const double pj = p.at<float>(yj, xj);
                    if (std::isnan(pj)) continue;
                    // Eq. (6): sum over the neighbour's labels t' (0 obstacle, 1 traversable).
                    for (std::size_t t = 0; t < 2; ++t)
                        q[t] +=
                            cfg.weight * (compat.r[d][t][0] * (1.0 - pj) + compat.r[d][t][1] * pj);
                }
                // Eq. (5).
                const double trav = pi * (1.0 + q[1]), obst = (1.0 - pi) * (1.0 + q[0]);
                const double v = trav + obst > 0 ? trav / (trav + obst) : pi;
                next.at<float>(y, x) = static_cast<float>(v);
                change = std::max(change, std::abs(v - pi));
            }
        std::swap(p, next);
        out.iterations = it + 1;
        if (change <= cfg.tolerance) {
            out.settled = true;
            break;
        }
    }
    out.probability = p;
    return out;
}

}  // namespace monoscan::classify

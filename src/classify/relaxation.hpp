#pragma once
// Probabilistic relaxation labelling (Maier et al. IV-C, after Rosenfeld et al.) on the
// 8-connected graph of image patches with two labels, traversable and obstacle:
//   p_i^(k+1)(t) = p_i^(k)(t) [1 + q_i^(k)(t)] / sum_t' p_i^(k)(t') [1 + q_i^(k)(t')]   (5)
//   q_i^(k)(t)   = sum_j c_ij sum_t' r_ij(t, t') p_j^(k)(t')                            (6)
// with c_ij = 1/8 and Yamamoto's compatibility coefficients from the training patches' label
// statistics:
//   r_ij(t, t') = (1 - p_i(t) / p_ij(t|t')) / (1 - p_i(t))  if p_i(t) < p_ij(t|t'),
//                 p_ij(t|t') / p_i(t) - 1                   otherwise.
// The paper writes r_ij per neighbour pair; we count p_ij(t|t') separately for each of the 8
// directions (an obstacle above floor is common in an image, floor above an obstacle is not),
// over all pairs of labelled patches of the training frame, with add-one smoothing.

#include <array>

#include <opencv2/core.hpp>

namespace monoscan::classify {

/// The 8 neighbour offsets (dx, dy) in patch-grid units, direction index 0..7.
inline constexpr std::array<std::array<int, 2>, 8> kNeighbourOffsets{
    {{-1, -1}, {0, -1}, {1, -1}, {-1, 0}, {1, 0}, {-1, 1}, {0, 1}, {1, 1}}};

struct Compatibility {
    /// r[direction][t][t'], t and t' 0 = obstacle, 1 = traversable.
    std::array<std::array<std::array<double, 2>, 2>, 8> r{};
    std::array<double, 2> prior{0.5, 0.5};  ///< p_i(t) of the training patches
};

/// Yamamoto's coefficient from p_i(t) and p_ij(t|t') (both in (0, 1)).
double yamamoto_coefficient(double p_t, double p_t_given_tprime);

/// Compatibilities from a patch label grid (CV_8SC1: 1 traversable, 0 obstacle, -1 none).
/// Throws std::invalid_argument on a wrong type.
Compatibility learn_compatibility(const cv::Mat& patch_labels);

struct RelaxationConfig {
    int max_iterations = 100;   ///< stop here if it has not settled
    double tolerance = 1e-3;    ///< settled when no node's P changes by more than this
    double weight = 1.0 / 8.0;  ///< c_ij, the same for all 8 neighbours (paper)
    void validate() const;      ///< throws std::invalid_argument naming the field
};

struct RelaxationResult {
    cv::Mat probability;  ///< P(traversable) per node, CV_32FC1 (NaN nodes stay NaN)
    int iterations = 0;
    bool settled = false;
};

/// Relaxes initial per-node P(traversable) (CV_32FC1 grid; NaN = no node there).
RelaxationResult relax(const cv::Mat& initial, const Compatibility& compat,
                       const RelaxationConfig& cfg = {});

}  // namespace monoscan::classify

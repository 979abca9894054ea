#pragma once
// How well clusters match known classes (the simulator's materials, a floor labelling): purity,
// normalised mutual information, the number of clusters, and how stable ids are when the same
// frame comes again (Zeltner 4.2.6).

#include <span>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

namespace monoscan::cluster {

struct ClusterScores {
    long long cells = 0;  ///< cells with both a cluster and a class
    int clusters = 0;     ///< distinct cluster ids among them
    int classes = 0;      ///< distinct classes among them
    /// Share of cells whose class is their cluster's majority class, 0..1.
    double purity = 0.0;
    /// I(clusters; classes) / ((H(clusters) + H(classes)) / 2), 0..1 (1 when both partitions
    /// are equal; defined as 1 when both have one part).
    double nmi = 0.0;
};

/// Cluster ids and class ids per cell; entries < 0 in either are left out. Throws
/// std::invalid_argument when the lengths differ.
[[nodiscard]] ClusterScores score_clusters(std::span<const int> clusters,
                                           std::span<const int> classes);

/// Share of cells (both >= 0 or both < 0 counted as equal) with the same id in two labellings of
/// the same frame (CV_32SC1, equal sizes), 0..1.
[[nodiscard]] double id_agreement(const cv::Mat& a, const cv::Mat& b);

/// The majority value of each cell_px x cell_px cell of `image` (CV_8UC1 or CV_16UC1) inside
/// `fov` (empty = the whole image), with `ignore` left out: CV_32SC1 of (fov.height / cell_px)
/// x (fov.width / cell_px), -1 where the cell holds only `ignore`. The per-cell truth for a
/// FeatureMap of the same crop.
[[nodiscard]] cv::Mat cell_majority(const cv::Mat& image, int cell_px, const cv::Rect& fov,
                                    int ignore);

}  // namespace monoscan::cluster

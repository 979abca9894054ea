#pragma once
// Area under the ROC curve of a score that should be higher for positives than for negatives:
// the probability that a random positive scores above a random negative, ties counting half
// (the Mann-Whitney U statistic divided by the number of pairs). Unlike accuracy it does not
// depend on a threshold, and it moves with every pair whose order changes, not only with the
// patches that cross one threshold.

#include <vector>

namespace monoscan::classify {

/// O((p + n) log n). Throws std::invalid_argument when either list is empty or holds a NaN.
double roc_auc(const std::vector<double>& positive_scores, std::vector<double> negative_scores);

/// Slow, obvious reference for tests: every pair compared, O(p n).
double roc_auc_by_pairs(const std::vector<double>& positive_scores,
                        const std::vector<double>& negative_scores);

}  // namespace monoscan::classify

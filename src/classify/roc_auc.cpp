#include "classify/roc_auc.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace monoscan::classify {

namespace {

void check_scores(const std::vector<double>& positive, const std::vector<double>& negative) {
    if (positive.empty() || negative.empty())
        throw std::invalid_argument("roc_auc: needs at least one positive and one negative score");
    const auto is_nan = [](double v) { return std::isnan(v); };
    if (std::any_of(positive.begin(), positive.end(), is_nan) ||
        std::any_of(negative.begin(), negative.end(), is_nan))
        throw std::invalid_argument("roc_auc: a score is NaN");
}

}  // namespace

double roc_auc(const std::vector<double>& positive_scores, std::vector<double> negative_scores) {
    check_scores(positive_scores, negative_scores);
    std::sort(negative_scores.begin(), negative_scores.end());
    double wins = 0.0;  // pairs ordered right, ties counting half
    for (const double p : positive_scores) {
        const auto [lo, hi] = std::equal_range(negative_scores.begin(), negative_scores.end(), p);
        wins +=
            static_cast<double>(lo - negative_scores.begin()) + 0.5 * static_cast<double>(hi - lo);
    }
    return wins / (static_cast<double>(positive_scores.size()) *
                   static_cast<double>(negative_scores.size()));
}

double roc_auc_by_pairs(const std::vector<double>& positive_scores,
                        const std::vector<double>& negative_scores) {
    check_scores(positive_scores, negative_scores);
    double wins = 0.0;
    for (const double p : positive_scores) {
        for (const double n : negative_scores) wins += p > n ? 1.0 : p == n ? 0.5 : 0.0;
    }
    return wins / (static_cast<double>(positive_scores.size()) *
                   static_cast<double>(negative_scores.size()));
}

}  // namespace monoscan::classify

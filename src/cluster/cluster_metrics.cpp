#include "cluster/cluster_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <utility>

#include <opencv2/core.hpp>

namespace monoscan::cluster {

namespace {

double entropy(const std::map<int, long long>& counts, double n) {
    double h = 0.0;
    for (const auto& [key, count] : counts) {
        const double p = static_cast<double>(count) / n;
        h -= p * std::log(p);
    }
    return h;
}

}  // namespace

ClusterScores score_clusters(std::span<const int> clusters, std::span<const int> classes) {
    if (clusters.size() != classes.size())
        throw std::invalid_argument("score_clusters: cluster and class lists differ in length");
    std::map<std::pair<int, int>, long long> joint;
    std::map<int, long long> by_cluster, by_class;
    ClusterScores s;
    for (std::size_t i = 0; i < clusters.size(); ++i) {
        if (clusters[i] < 0 || classes[i] < 0) continue;
        ++joint[{clusters[i], classes[i]}];
        ++by_cluster[clusters[i]];
        ++by_class[classes[i]];
        ++s.cells;
    }
    if (s.cells == 0) return s;
    const double n = static_cast<double>(s.cells);
    s.clusters = static_cast<int>(by_cluster.size());
    s.classes = static_cast<int>(by_class.size());
    std::map<int, long long> majority;
    double mutual = 0.0;
    for (const auto& [key, count] : joint) {
        majority[key.first] = std::max(majority[key.first], count);
        const double pxy = static_cast<double>(count) / n;
        const double px = static_cast<double>(by_cluster[key.first]) / n;
        const double py = static_cast<double>(by_class[key.second]) / n;
        mutual += pxy * std::log(pxy / (px * py));
    }
    long long pure = 0;
    for (const auto& [id, count] : majority) pure += count;
    s.purity = static_cast<double>(pure) / n;
    const double h = 0.5 * (entropy(by_cluster, n) + entropy(by_class, n));
    s.nmi = h > 0.0 ? std::clamp(mutual / h, 0.0, 1.0) : 1.0;
    return s;
}

double id_agreement(const cv::Mat& a, const cv::Mat& b) {
    if (a.type() != CV_32SC1 || b.type() != CV_32SC1 || a.size() != b.size())
        throw std::invalid_argument("id_agreement: two CV_32SC1 labellings of one size expected");
    if (a.empty()) return 1.0;
    long long same = 0;
    for (int r = 0; r < a.rows; ++r)
        for (int c = 0; c < a.cols; ++c) {
            const int x = a.at<std::int32_t>(r, c), y = b.at<std::int32_t>(r, c);
            if (x == y || (x < 0 && y < 0)) ++same;
        }
    return static_cast<double>(same) / static_cast<double>(a.total());
}

cv::Mat cell_majority(const cv::Mat& image, int cell_px, const cv::Rect& fov, int ignore) {
    if (image.type() != CV_8UC1 && image.type() != CV_16UC1)
        throw std::invalid_argument("cell_majority: an 8- or 16-bit single-channel image expected");
    if (cell_px < 1) throw std::invalid_argument("cell_majority: cell_px must be >= 1");
    const cv::Rect whole(0, 0, image.cols, image.rows);
    const cv::Rect crop = fov.empty() ? whole : (fov & whole);
    const int rows = crop.height / cell_px, cols = crop.width / cell_px;
    cv::Mat out(std::max(rows, 0), std::max(cols, 0), CV_32SC1, cv::Scalar(-1));
    std::map<int, int> counts;
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            counts.clear();
            for (int y = crop.y + r * cell_px; y < crop.y + (r + 1) * cell_px; ++y)
                for (int x = crop.x + c * cell_px; x < crop.x + (c + 1) * cell_px; ++x) {
                    const int v = image.type() == CV_8UC1 ? image.at<std::uint8_t>(y, x)
                                                          : image.at<std::uint16_t>(y, x);
                    if (v != ignore) ++counts[v];
                }
            int best = -1, best_count = 0;
            for (const auto& [v, count] : counts)
                if (count > best_count) {
                    best = v;
                    best_count = count;
                }
            out.at<std::int32_t>(r, c) = best;
        }
    return out;
}

}  // namespace monoscan::cluster

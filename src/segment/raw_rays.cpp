#include "segment/raw_rays.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace monoscan::segment {

RawRays collect_raw_rays(const cv::Mat& bgr, const std::vector<float>& truth,
                         features::PatchFeatureExtractor& extractor,
                         const classify::KnnRatioClassifier& classifier, ColumnSearchConfig config,
                         int columns) {
    if (truth.size() != static_cast<std::size_t>(bgr.cols)) {
        throw std::invalid_argument("collect_raw_rays: truth needs one row per image column");
    }
    config.snap_to_edge = false;
    config.raw_offset_px = 0.0;
    ColumnSearcher searcher(config);
    Boundary b;
    searcher.search(bgr, extractor, classifier, evenly_spaced_columns(bgr.cols, columns), b);
    RawRays rays;
    for (std::size_t i = 0; i < b.size(); ++i) {
        const float t = truth[b.columns[i]];
        if (std::isfinite(t) && std::isfinite(b.raw_rows[i])) {
            rays.columns.push_back(b.columns[i]);
            rays.raw.push_back(b.raw_rows[i]);
            rays.truth.push_back(t);
        }
    }
    return rays;
}

void collect_raw_offsets(const cv::Mat& bgr, const std::vector<float>& truth,
                         features::PatchFeatureExtractor& extractor,
                         const classify::KnnRatioClassifier& classifier, ColumnSearchConfig config,
                         int columns, std::vector<double>& offsets) {
    const RawRays rays = collect_raw_rays(bgr, truth, extractor, classifier, config, columns);
    for (std::size_t i = 0; i < rays.raw.size(); ++i)
        offsets.push_back(static_cast<double>(rays.truth[i]) - rays.raw[i]);
}

double median_offset(std::vector<double> offsets) {
    if (offsets.empty()) return 0.0;
    const auto mid = offsets.begin() + static_cast<std::ptrdiff_t>(offsets.size() / 2);
    std::nth_element(offsets.begin(), mid, offsets.end());
    return *mid;
}

}  // namespace monoscan::segment

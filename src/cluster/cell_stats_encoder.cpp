#include "cluster/cell_stats_encoder.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <opencv2/core.hpp>

namespace monoscan::cluster {

CellStatsEncoder::CellStatsEncoder(int channels, int cell_px)
    : channels_(channels), cell_px_(cell_px) {
    if (channels != 4 && channels != 5)
        throw std::invalid_argument("CellStatsEncoder: channels must be 4 or 5");
    if (cell_px < 1 || cell_px > 1024)
        throw std::invalid_argument("CellStatsEncoder: cell_px must be in 1..1024");
}

FeatureMap CellStatsEncoder::encode(const cv::Mat& prepared) const {
    if (prepared.depth() != CV_32F || prepared.channels() != channels_)
        throw std::invalid_argument("CellStatsEncoder: expected a CV_32F image of " +
                                    std::to_string(channels_) + " channels, got " +
                                    std::to_string(prepared.channels()));
    const int rows = prepared.rows / cell_px_, cols = prepared.cols / cell_px_;
    if (rows < 1 || cols < 1)
        throw std::invalid_argument("CellStatsEncoder: the image (" +
                                    std::to_string(prepared.cols) + "x" +
                                    std::to_string(prepared.rows) + ") is smaller than one cell");
    FeatureMap map(rows, cols, dim(), cell_px_);
    const double n = static_cast<double>(cell_px_) * cell_px_;
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c) {
            auto out = map.at(r, c);
            for (int ch = 0; ch < channels_; ++ch) {
                double sum = 0.0, sq = 0.0;
                for (int y = r * cell_px_; y < (r + 1) * cell_px_; ++y) {
                    const auto* p = prepared.ptr<float>(y);
                    for (int x = c * cell_px_; x < (c + 1) * cell_px_; ++x) {
                        const double v = p[x * channels_ + ch];
                        sum += v;
                        sq += v * v;
                    }
                }
                const double mean = sum / n;
                out[static_cast<std::size_t>(ch)] = static_cast<float>(mean);
                out[static_cast<std::size_t>(channels_ + ch)] =
                    static_cast<float>(std::sqrt(std::max(0.0, sq / n - mean * mean)));
            }
        }
    return map;
}

}  // namespace monoscan::cluster

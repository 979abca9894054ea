#include "segment/superpixel_vote.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc/slic.hpp>

namespace monoscan::segment {

void SuperpixelVoteConfig::validate() const {
    if (region_size_px < 0 || region_size_px > 200)
        throw std::invalid_argument("superpixel region_size_px must be in [0, 200] (0 = off)");
    if (iterations < 1 || iterations > 50)
        throw std::invalid_argument("superpixel iterations must be in [1, 50]");
    if (min_columns < 1) throw std::invalid_argument("superpixel min_columns must be >= 1");
    if (!(agreement > 0.5 && agreement <= 1.0))
        throw std::invalid_argument("superpixel agreement must be in (0.5, 1]");
    if (min_move_px < 0) throw std::invalid_argument("superpixel min_move_px must be >= 0");
}

cv::Mat superpixel_labels(const cv::Mat& bgr, int top_row, const SuperpixelVoteConfig& config) {
    config.validate();
    if (config.region_size_px == 0)
        throw std::invalid_argument("superpixel_labels: region_size_px is 0 (off)");
    if (bgr.empty() || bgr.type() != CV_8UC3)
        throw std::invalid_argument("superpixel_labels: the frame must be 8-bit BGR");
    if (top_row < 0 || top_row >= bgr.rows)
        throw std::invalid_argument("superpixel_labels: top_row " + std::to_string(top_row) +
                                    " is outside the frame's " + std::to_string(bgr.rows) +
                                    " rows");
    // Only the search region: no floor above it, and SLICO's time is linear in the pixels.
    cv::Mat lab;
    cv::cvtColor(bgr.rowRange(top_row, bgr.rows), lab, cv::COLOR_BGR2Lab);
    // Achanta et al.'s SLICO (the zero-parameter variant: the compactness adapts per region,
    // so textured and flat surfaces both get regions of about the seed size).
    cv::Ptr<cv::ximgproc::SuperpixelSLIC> slic =
        cv::ximgproc::createSuperpixelSLIC(lab, cv::ximgproc::SLICO, config.region_size_px, 10.0f);
    slic->iterate(config.iterations);
    slic->enforceLabelConnectivity();  // OpenCV's default: fragments below 25 % are absorbed
    cv::Mat region;
    slic->getLabels(region);
    cv::Mat labels(bgr.rows, bgr.cols, CV_32SC1, cv::Scalar(-1));
    region.copyTo(labels.rowRange(top_row, bgr.rows));
    return labels;
}

std::size_t superpixel_vote(const cv::Mat& labels, int top_row, const SuperpixelVoteConfig& config,
                            Boundary& b, std::vector<std::size_t>* moved) {
    config.validate();
    if (labels.empty() || labels.type() != CV_32SC1)
        throw std::invalid_argument("superpixel_vote: labels must be CV_32SC1");
    if (b.rows.size() != b.columns.size() ||
        (!b.edge_rows.empty() && b.edge_rows.size() != b.columns.size()))
        throw std::invalid_argument("superpixel_vote: the boundary's vectors differ in size");
    const int height = labels.rows;
    const int top = std::max(0, top_row);
    int max_label = -1;
    for (const int x : b.columns) {
        if (x < 0 || x >= labels.cols)
            throw std::invalid_argument("superpixel_vote: column " + std::to_string(x) +
                                        " is outside the labels' " + std::to_string(labels.cols) +
                                        " columns");
    }
    for (int y = top; y < height; ++y) {
        const int* row = labels.ptr<int>(y);
        for (int x = 0; x < labels.cols; ++x) max_label = std::max(max_label, row[x]);
    }
    if (max_label < 0) return 0;
    const std::size_t regions = static_cast<std::size_t>(max_label) + 1;
    // Per region: pixels in the searched columns, those below their column's row, and how many
    // columns pass through it (a column counts once: the stamp is its index + 1).
    std::vector<std::uint32_t> pixels(regions, 0), floor(regions, 0), columns(regions, 0);
    std::vector<std::size_t> stamp(regions, 0);
    auto is_floor = [](int y, float row) { return std::isnan(row) || static_cast<float>(y) > row; };
    for (std::size_t i = 0; i < b.columns.size(); ++i) {
        const int x = b.columns[i];
        for (int y = top; y < height; ++y) {
            const int l = labels.at<int>(y, x);
            if (l < 0) continue;
            const auto r = static_cast<std::size_t>(l);
            ++pixels[r];
            if (is_floor(y, b.rows[i])) ++floor[r];
            if (stamp[r] != i + 1) {
                stamp[r] = i + 1;
                ++columns[r];
            }
        }
    }
    // 1 = floor, 0 = obstacle, 2 = no vote (too few columns, or no clear majority: each pixel
    // keeps its column's decision).
    std::vector<std::uint8_t> decision(regions, 2);
    for (std::size_t r = 0; r < regions; ++r) {
        if (columns[r] < static_cast<std::uint32_t>(config.min_columns)) continue;
        const double n = static_cast<double>(pixels[r]), f = static_cast<double>(floor[r]);
        if (f >= config.agreement * n)
            decision[r] = 1;
        else if (f <= (1.0 - config.agreement) * n)
            decision[r] = 0;
    }
    std::size_t changed = 0;
    const float none = std::numeric_limits<float>::quiet_NaN();
    for (std::size_t i = 0; i < b.columns.size(); ++i) {
        const int x = b.columns[i];
        const float old_row = b.rows[i];
        float new_row = none;
        for (int y = height - 1; y >= top; --y) {  // from the bottom up, as the search walks
            const int l = labels.at<int>(y, x);
            const std::uint8_t d = l < 0 ? 2 : decision[static_cast<std::size_t>(l)];
            const bool floor_here = d == 2 ? is_floor(y, old_row) : d == 1;
            if (!floor_here) {
                new_row = static_cast<float>(y);
                break;
            }
        }
        const bool both_none = std::isnan(new_row) && std::isnan(old_row);
        const bool one_none = std::isnan(new_row) != std::isnan(old_row);
        if (both_none ||
            (!one_none && std::abs(new_row - old_row) < static_cast<float>(config.min_move_px)))
            continue;
        b.rows[i] = new_row;
        if (!b.edge_rows.empty()) b.edge_rows[i] = new_row;
        if (moved) moved->push_back(i);
        ++changed;
    }
    return changed;
}

std::size_t superpixel_vote_frame(const cv::Mat& bgr, const ColumnSearchConfig& search,
                                  const SuperpixelVoteConfig& config, Boundary& b) {
    std::vector<std::size_t> moved;
    const std::size_t n = superpixel_vote(superpixel_labels(bgr, search.top_row, config),
                                          search.top_row, config, b, &moved);
    // PixelLaser 3.2 for the moved rows: a region's border lies within a few pixels of the edge.
    if (search.snap_to_edge) {
        for (const std::size_t i : moved) {
            if (std::isnan(b.rows[i])) continue;
            float edge = b.rows[i];
            b.rows[i] = snap_to_edge(bgr, b.columns[i], b.rows[i], search.snap_radius_px,
                                     search.snap_min_gradient, search.snap_edge, &edge);
            if (!b.edge_rows.empty()) b.edge_rows[i] = edge;
        }
    }
    return n;
}

}  // namespace monoscan::segment

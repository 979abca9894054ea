#include "features/column_features.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>

#include <Eigen/Eigenvalues>
#include <opencv2/imgproc.hpp>

namespace monoscan::features {

namespace {

void check_grey(const cv::Mat& grey, int skip_rows) {
    if (grey.empty() || grey.type() != CV_8UC1)
        throw std::invalid_argument("column features: the grey image must be CV_8UC1");
    if (skip_rows < 0 || skip_rows >= grey.rows)
        throw std::invalid_argument("column features: skip_rows must be in [0, rows), got " +
                                    std::to_string(skip_rows));
}

// The first row going up from the start row where `hit(row, column)` holds, per column.
template <typename Hit>
std::vector<float> first_rows(int rows, int cols, int skip_rows, Hit hit) {
    std::vector<float> out(static_cast<std::size_t>(cols), kNoEdgeRow);
    for (int c = 0; c < cols; ++c) {
        for (int r = rows - 1 - skip_rows; r >= 0; --r) {
            if (hit(r, c)) {
                out[static_cast<std::size_t>(c)] = static_cast<float>(r);
                break;
            }
        }
    }
    return out;
}

}  // namespace

std::vector<float> first_edge_rows_laws5(const cv::Mat& grey, double threshold, int skip_rows) {
    check_grey(grey, skip_rows);
    // Plagemann IV-2: E5 = E3 * L3 = [-1 -2 0 2 1], L5 = L3 * L3 = [1 4 6 4 1]; the directed
    // edge mask E5L5 is their outer product, E5 along the column (horizontal edges).
    const cv::Mat e5 = (cv::Mat_<float>(5, 1) << -1, -2, 0, 2, 1);
    const cv::Mat l5 = (cv::Mat_<float>(1, 5) << 1, 4, 6, 4, 1);
    cv::Mat response;
    cv::sepFilter2D(grey, response, CV_32F, l5, e5, cv::Point(-1, -1), 0.0, cv::BORDER_REPLICATE);
    const auto t = static_cast<float>(threshold);
    return first_rows(grey.rows, grey.cols, skip_rows,
                      [&](int r, int c) { return std::abs(response.at<float>(r, c)) >= t; });
}

std::vector<float> first_edge_rows_canny(const cv::Mat& grey, double low, double high,
                                         int skip_rows) {
    check_grey(grey, skip_rows);
    if (!(low > 0.0) || !(high >= low))
        throw std::invalid_argument("column features: Canny needs 0 < low <= high");
    cv::Mat edges;
    // Plagemann IV-2 "Laws3+Canny": E3L3 is the Sobel operator; Canny's 3x3 aperture is it.
    cv::Canny(grey, edges, low, high, 3, false);
    return first_rows(grey.rows, grey.cols, skip_rows,
                      [&](int r, int c) { return edges.at<std::uint8_t>(r, c) != 0; });
}

Eigen::VectorXf hsv_column_strip(const cv::Mat& hsv, int column, int row_step) {
    if (hsv.type() != CV_8UC3) throw std::invalid_argument("hsv_column_strip: need CV_8UC3");
    if (column < 0 || column >= hsv.cols)
        throw std::invalid_argument("hsv_column_strip: column outside the image");
    if (row_step < 1) throw std::invalid_argument("hsv_column_strip: row_step must be >= 1");
    const int n = (hsv.rows + row_step - 1) / row_step;
    Eigen::VectorXf strip(3 * n);
    for (int i = 0; i < n; ++i) {
        const cv::Vec3b& p = hsv.at<cv::Vec3b>(i * row_step, column);
        for (int k = 0; k < 3; ++k) strip(3 * i + k) = static_cast<float>(p[k]);
    }
    return strip;
}

ColumnPca ColumnPca::fit(const std::vector<Eigen::VectorXf>& strips, int components) {
    if (components < 1) throw std::invalid_argument("ColumnPca: components must be >= 1");
    if (static_cast<int>(strips.size()) < components + 1)
        throw std::invalid_argument("ColumnPca: need more strips than components");
    const Eigen::Index d = strips.front().size();
    if (d < components) throw std::invalid_argument("ColumnPca: strips shorter than components");
    Eigen::MatrixXd data(d, static_cast<Eigen::Index>(strips.size()));
    for (std::size_t i = 0; i < strips.size(); ++i) {
        if (strips[i].size() != d) throw std::invalid_argument("ColumnPca: strip lengths differ");
        data.col(static_cast<Eigen::Index>(i)) = strips[i].cast<double>();
    }
    ColumnPca pca;
    pca.mean_ = data.rowwise().mean();
    data.colwise() -= pca.mean_;
    // Plagemann IV-1: "eigenvalue decomposition of the covariance matrix of the training
    // vectors".
    const Eigen::MatrixXd cov =
        (data * data.transpose()) / static_cast<double>(std::max<Eigen::Index>(1, data.cols() - 1));
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(cov);
    // Eigen sorts eigenvalues ascending: the leading components are the last columns.
    const Eigen::Index k = components;
    pca.basis_ = eig.eigenvectors().rightCols(k).rowwise().reverse();
    pca.eigenvalues_ = eig.eigenvalues().tail(k).reverse();
    const double total = eig.eigenvalues().cwiseMax(0.0).sum();
    pca.explained_ = total > 0.0 ? pca.eigenvalues_.sum() / total : 0.0;
    return pca;
}

ColumnPca::ColumnPca(Eigen::VectorXd mean, Eigen::MatrixXd basis, Eigen::VectorXd eigenvalues)
    : mean_(std::move(mean)), basis_(std::move(basis)), eigenvalues_(std::move(eigenvalues)) {
    if (basis_.rows() != mean_.size() || eigenvalues_.size() != basis_.cols())
        throw std::invalid_argument("ColumnPca: mean, basis and eigenvalues sizes disagree");
}

Eigen::VectorXd ColumnPca::project(const Eigen::VectorXf& strip) const {
    if (strip.size() != mean_.size())
        throw std::invalid_argument("ColumnPca: strip length " + std::to_string(strip.size()) +
                                    " differs from the fitted " + std::to_string(mean_.size()));
    return basis_.transpose() * (strip.cast<double>() - mean_);
}

}  // namespace monoscan::features

#include "features/column_features.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

namespace monoscan::features {
namespace {

// Dark above row `edge[c]`, bright from it down, per column, plus mild noise.
cv::Mat step_image(const std::vector<int>& edge, int rows, std::uint64_t seed) {
    cv::Mat g(rows, static_cast<int>(edge.size()), CV_8UC1);
    std::mt19937_64 rng(seed);
    for (int c = 0; c < g.cols; ++c)
        for (int r = 0; r < rows; ++r)
            g.at<std::uint8_t>(r, c) = static_cast<std::uint8_t>(
                (r >= edge[static_cast<std::size_t>(c)] ? 180 : 60) + static_cast<int>(rng() % 7));
    return g;
}

// Slow reference: E5L5 at (r, c) by explicit sums, borders replicated.
float slow_e5l5(const cv::Mat& g, int r, int c) {
    const int e5[5] = {-1, -2, 0, 2, 1}, l5[5] = {1, 4, 6, 4, 1};
    float s = 0;
    for (int i = -2; i <= 2; ++i)
        for (int j = -2; j <= 2; ++j) {
            const int rr = std::clamp(r + i, 0, g.rows - 1), cc = std::clamp(c + j, 0, g.cols - 1);
            s += static_cast<float>(e5[i + 2] * l5[j + 2] * g.at<std::uint8_t>(rr, cc));
        }
    return s;
}

TEST(ColumnFeatures, Laws5FirstEdgeMatchesASlowReference) {
    std::vector<int> edge(40);
    for (int c = 0; c < 40; ++c) edge[static_cast<std::size_t>(c)] = 10 + c;
    const cv::Mat g = step_image(edge, 80, 1);
    const double t = 4000.0;
    const std::vector<float> rows = first_edge_rows_laws5(g, t, 2);
    for (int c = 0; c < 40; ++c) {
        float expect = kNoEdgeRow;
        for (int r = g.rows - 3; r >= 0; --r)
            if (std::abs(slow_e5l5(g, r, c)) >= t) {
                expect = static_cast<float>(r);
                break;
            }
        EXPECT_EQ(rows[static_cast<std::size_t>(c)], expect) << "column " << c;
        // Searching up from the bottom, the response first passes the threshold within 2 rows
        // of the step.
        EXPECT_NEAR(rows[static_cast<std::size_t>(c)], edge[static_cast<std::size_t>(c)], 2.0);
    }
    const std::vector<float> none = first_edge_rows_laws5(g, 1e7, 2);
    for (float r : none) EXPECT_EQ(r, kNoEdgeRow);
}

TEST(ColumnFeatures, CannyFindsTheStepNearestTheStart) {
    std::vector<int> edge(30, 25);
    cv::Mat g = step_image(edge, 60, 2);
    // A second, farther step (row 8) must not be the one reported: the search goes up from the
    // bottom and stops at the first edge.
    for (int c = 0; c < g.cols; ++c)
        for (int r = 0; r < 8; ++r) g.at<std::uint8_t>(r, c) = 250;
    const std::vector<float> rows = first_edge_rows_canny(g, 40, 100, 2);
    for (int c = 2; c < 28; ++c) EXPECT_NEAR(rows[static_cast<std::size_t>(c)], 24.5, 1.0);
    EXPECT_THROW(first_edge_rows_canny(g, 0, 10, 2), std::invalid_argument);
    EXPECT_THROW(first_edge_rows_canny(g, 10, 20, 60), std::invalid_argument);
}

TEST(ColumnFeatures, PcaOfStripsOnATwoDimensionalSubspace) {
    std::mt19937_64 rng(3);
    std::normal_distribution<float> n(0.0f, 1.0f);
    Eigen::VectorXf a = Eigen::VectorXf::Random(12), b = Eigen::VectorXf::Random(12);
    std::vector<Eigen::VectorXf> strips;
    for (int i = 0; i < 200; ++i)
        strips.push_back(3.0f * n(rng) * a + n(rng) * b + Eigen::VectorXf::Constant(12, 50));
    const ColumnPca pca = ColumnPca::fit(strips, 3);
    EXPECT_NEAR(pca.explained_variance(), 1.0, 1e-6);
    EXPECT_GE(pca.eigenvalues()(0), pca.eigenvalues()(1));
    EXPECT_NEAR(pca.eigenvalues()(2), 0.0, 1e-6);
    EXPECT_LT((pca.basis().transpose() * pca.basis() - Eigen::MatrixXd::Identity(3, 3)).norm(),
              1e-9);
    // Reconstruction from the leading two components is exact on the subspace.
    const Eigen::VectorXd p = pca.project(strips[5]);
    const Eigen::VectorXd back = pca.mean() + pca.basis().leftCols(2) * p.head(2);
    EXPECT_LT((back - strips[5].cast<double>()).norm(), 1e-3);
    EXPECT_THROW(ColumnPca::fit({strips[0], strips[1]}, 3), std::invalid_argument);
    EXPECT_THROW(pca.project(Eigen::VectorXf::Zero(5)), std::invalid_argument);
}

TEST(ColumnFeatures, HsvStripTakesEveryKthRow) {
    cv::Mat hsv(9, 4, CV_8UC3, cv::Scalar(1, 2, 3));
    hsv.at<cv::Vec3b>(3, 2) = cv::Vec3b(7, 8, 9);
    const Eigen::VectorXf s = hsv_column_strip(hsv, 2, 3);
    ASSERT_EQ(s.size(), 9);
    EXPECT_EQ(s(3), 7.0f);
    EXPECT_EQ(s(5), 9.0f);
    EXPECT_EQ(s(0), 1.0f);
}

}  // namespace
}  // namespace monoscan::features

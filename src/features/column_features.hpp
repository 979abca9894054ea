#pragma once
// Column features of Plagemann et al. IV, computed on a "column image": a panorama unwarped
// from an omnidirectional frame (row 0 at the mirror's outer radius, the last row at the inner
// one, so going up a column goes away from the robot) or a perspective frame (row 0 at the
// top). In both, the column search starts at the last row and goes up: from the image centre
// for a panorama, from the bottom for a perspective image, as the paper prescribes.
//
// - PCA-GP (IV-1): the raw HSV values of a column strip, reduced by a PCA fitted on the
//   training images (eigen-decomposition of the covariance of the training strips).
// - Edge features (IV-2): the row of the first edge found going up the column, with the
//   Laws E5L5 directed edge filter and a threshold (Laws5), or with Canny on Sobel gradients
//   (Laws3+Canny). Lightmap damping (+LMD) is the caller's preprocessing of the grey image.

#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace monoscan::features {

/// The value of an edge feature when the column has no edge: one row above the image's top,
/// i.e. "the edge is beyond the far end of the column".
inline constexpr float kNoEdgeRow = -1.0f;

/// Row (0-based) of the first pixel going up from row `rows - 1 - skip_rows` whose |E5L5|
/// response is >= threshold, per column of `grey` (CV_8UC1); kNoEdgeRow where none.
/// E5L5 = E5^T L5 with E5 = [-1 -2 0 2 1] (vertical: responds to horizontal edges) and
/// L5 = [1 4 6 4 1]; a black-to-white step of 255 gives |response| = 48 * 255 = 12240.
/// Plagemann IV-2: "after filtering with this mask, we apply an optimized threshold".
std::vector<float> first_edge_rows_laws5(const cv::Mat& grey, double threshold, int skip_rows);

/// Row of the first Canny edge pixel going up each column (Sobel 3x3 gradients, hysteresis
/// thresholds low < high on the L1 gradient magnitude), as first_edge_rows_laws5.
std::vector<float> first_edge_rows_canny(const cv::Mat& grey, double low, double high,
                                         int skip_rows);

/// The HSV strip of column `column` of a BGR image (CV_8UC3): rows 0, row_step, 2 row_step, ...
/// each as (H, S, V) in OpenCV's 8-bit HSV, as floats. `hsv` is the frame already converted
/// with cv::COLOR_BGR2HSV (convert once per frame).
Eigen::VectorXf hsv_column_strip(const cv::Mat& hsv, int column, int row_step);

/// PCA of column strips (Plagemann IV-1). Fitted once on training strips; projects a strip on
/// the leading `components` eigenvectors of their covariance.
class ColumnPca {
  public:
    ColumnPca() = default;
    /// strips: one strip per column (all of one length). Throws std::invalid_argument when
    /// there are fewer strips than components + 1, the lengths differ or components < 1.
    static ColumnPca fit(const std::vector<Eigen::VectorXf>& strips, int components);
    /// From stored parts (model files): mean (D), basis (D x components), eigenvalues.
    ColumnPca(Eigen::VectorXd mean, Eigen::MatrixXd basis, Eigen::VectorXd eigenvalues);

    Eigen::VectorXd project(const Eigen::VectorXf& strip) const;
    int components() const { return static_cast<int>(basis_.cols()); }
    int dimension() const { return static_cast<int>(mean_.size()); }
    const Eigen::VectorXd& mean() const { return mean_; }
    const Eigen::MatrixXd& basis() const { return basis_; }
    /// Eigenvalues of the kept components, largest first.
    const Eigen::VectorXd& eigenvalues() const { return eigenvalues_; }
    /// Share of the training strips' variance the kept components explain (Fig. 3).
    double explained_variance() const { return explained_; }

  private:
    Eigen::VectorXd mean_;
    Eigen::MatrixXd basis_;
    Eigen::VectorXd eigenvalues_;
    double explained_ = 0.0;
};

}  // namespace monoscan::features

#pragma once
// Range functions learned from image columns (Plagemann et al. III-IV): per viewing direction,
// a feature vector from the image column, and a map from it to the range along that bearing:
// - C1-C4: one edge feature alone, through a fitted parametric function of its row
//   (D = m / (row - horizon) + b, camera/range_model.hpp; the paper's Fig. 4);
// - C5 Feature-GP: the four edge features into a Gaussian process (classify/gaussian_process);
// - C7 PCA-GP: the leading principal components of the column's raw HSV strip into a GP;
// - C6 / C8: C5 / C7 followed by angular smoothing over the scan (scan/angular_smoothing).
// Each beam's sigma is the GP's predictive standard deviation.
//
// Column images (features/column_features.hpp): a panorama for an omnidirectional camera, the
// frame itself for a perspective one; the search goes up from the last row in both. A model
// remembers which kind and size it was trained on, and refuses the other.
//
// Targets: the laser's (or the simulator's, or depth's) range per column. A return beyond
// range_max (+inf) is trained as range_max, as a laser reports its maximum reading; columns
// without a range (NaN) are left out. Predictions at or beyond range_max are +inf (free up to
// range_max), below range_min NaN, as core/range_scan.hpp's ROS semantics.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "camera/brightness.hpp"
#include "camera/omni.hpp"
#include "camera/range_model.hpp"
#include "classify/gaussian_process.hpp"
#include "core/range_scan.hpp"
#include "features/column_features.hpp"
#include "scan/angular_smoothing.hpp"

namespace monoscan::scan {

/// The feature a model maps to range. The single edge features are C1-C4 (parametric).
enum class ColumnFeatureKind { Edges, Pca, Laws5, Laws5Lmd, Canny, CannyLmd };
const char* to_string(ColumnFeatureKind kind);
/// "edges", "pca", "laws5", "laws5-lmd", "canny", "canny-lmd"; nullopt for anything else.
std::optional<ColumnFeatureKind> column_feature_kind_from_string(const std::string& text);

enum class ColumnImageKind { Panorama, Perspective };
const char* to_string(ColumnImageKind kind);

/// The four edge detectors in feature order: Laws5, Laws5+LMD, Laws3+Canny, Laws3+Canny+LMD.
inline constexpr int kEdgeFeatures = 4;

struct EdgeParams {
    /// |E5L5| threshold of Laws5 and Laws5+LMD (E5L5 units: a 255 step gives 12240).
    std::array<double, 2> laws5_threshold{3000.0, 3000.0};
    /// Canny's high threshold of Laws3+Canny and +LMD; low = canny_low_ratio * high.
    std::array<double, 2> canny_high{100.0, 100.0};
    std::array<double, 2> canny_low_ratio{0.4, 0.4};
    int skip_rows = 2;  ///< rows at the start of the search left out (image border)
    /// Lightmap damping of the +LMD features; the lightmap is blurred at a quarter of the
    /// resolution (measured: the same lightmap within 2 grey levels, a tenth of the time).
    camera::BrightnessConfig lmd = [] {
        camera::BrightnessConfig c;
        c.lightmap_downsample = 4;
        return c;
    }();
    void validate() const;  ///< throws std::invalid_argument naming the field
};

/// A frame prepared for column features: the column image in colour, grey, and grey after
/// lightmap damping; `hsv` may be left empty (only the PCA needs it; hsv_of converts).
struct ColumnImage {
    ColumnImageKind kind = ColumnImageKind::Perspective;
    cv::Mat bgr, grey, grey_lmd, hsv;
};
/// image.hsv, or the BGR image converted to OpenCV's 8-bit HSV when it is empty.
cv::Mat hsv_of(const ColumnImage& image);
/// `unwarp` set: the frame is omnidirectional and is unwarped first. Lightmap damping runs on
/// the column image (Plagemann IV-2 damps "the raw images"; on the panorama it costs a
/// fraction, and the ring's black surround would darken the lightmap near the rim).
ColumnImage make_column_image(const cv::Mat& frame_bgr,
                              const std::optional<camera::OmniUnwarper>& unwarp,
                              const camera::BrightnessConfig& lmd);

/// The four edge features' rows per column of the column image (feature order above).
std::array<std::vector<float>, kEdgeFeatures> edge_feature_rows(const ColumnImage& image,
                                                                const EdgeParams& params);

struct EdgeSearchConfig {
    std::vector<double> laws5_thresholds{500,  1000, 1500,  2000,  3000,  4000, 5000,
                                         6500, 8000, 10000, 13000, 16000, 20000};
    std::vector<double> canny_highs{20, 40, 60, 80, 100, 130, 160, 200, 250, 300, 400, 500, 650};
    std::vector<double> canny_low_ratios{0.2, 0.4, 0.7, 1.0};
    double cap_px = 30.0;  ///< a column's error is capped (an edge missed is a bounded loss)
    void validate() const;
};
struct EdgeSearchResult {
    EdgeParams params;
    std::array<double, kEdgeFeatures> mean_error_px{};  ///< capped mean |row - truth row|
};
/// Plagemann IV-2: "all parameters involved in the edge detection procedures were optimized
/// to yield features that lie as close as possible to the laser end points projected onto the
/// image": a grid search per detector over its threshold, minimising the capped mean distance
/// between the first edge and the truth boundary row (the laser end point's row) over the
/// columns of the images that have one. truth_rows[i] has one row per column of images[i].
EdgeSearchResult optimise_edge_params(const std::vector<ColumnImage>& images,
                                      const std::vector<std::vector<float>>& truth_rows,
                                      const EdgeParams& start, const EdgeSearchConfig& cfg = {});

/// PCA of the raw HSV column strips (Plagemann IV-1) over `columns_per_image` evenly spaced
/// columns of each image.
features::ColumnPca fit_column_pca(const std::vector<ColumnImage>& images, int row_step,
                                   int components, int columns_per_image);

struct GpRangeConfig {
    ColumnFeatureKind features = ColumnFeatureKind::Edges;
    int pca_components = 6;  ///< Plagemann IV-1: "retained the first six principal components"
    int pca_row_step = 1;    ///< every k-th row of the strip (perspective frames: 4)
    int inducing = 256;      ///< sparse GP size (measured: docs/gp.md)
    int hyper_subset = 600;  ///< training points the NLML is minimised on (exact GP)
    std::uint64_t seed = 1;
    classify::HyperFitConfig hyper;
    bool gbp = false;  ///< C6 / C8: angular smoothing after the GP
    AngularSmoothingConfig smoothing;
    double range_min_m = 0.0;
    double range_max_m = 5.0;
    void validate() const;
};

/// A trained range function. Everything needed to predict a scan from a frame.
struct GpRangeModel {
    ColumnImageKind image_kind = ColumnImageKind::Perspective;
    int image_width = 0, image_height = 0;  ///< of the frames (not the panorama)
    ColumnFeatureKind features = ColumnFeatureKind::Edges;
    EdgeParams edges;
    int pca_row_step = 1;
    std::optional<features::ColumnPca> pca;
    camera::RowRangeFit parametric;        ///< C1-C4
    std::optional<classify::SparseGp> gp;  ///< C5-C8
    bool gbp = false;
    AngularSmoothingConfig smoothing;
    double range_min_m = 0.0, range_max_m = 5.0;
    /// Training report.
    int training_columns = 0;
    double nlml = 0.0;
};

/// Feature vectors (one row per column in `columns`) of the model's kind. Needs model.pca for
/// Pca and model.edges for the edge kinds.
Eigen::MatrixXd column_features(const GpRangeModel& model, const ColumnImage& image,
                                const std::vector<int>& columns);

/// Training pairs gathered over frames: features and target ranges (see the header comment).
struct TrainingSet {
    Eigen::MatrixXd X;
    Eigen::VectorXd y;
    int columns_seen = 0;      ///< columns offered
    int columns_no_range = 0;  ///< of them left out: no laser/true range (NaN)
};
/// Adds the columns of one frame. truth_range_m has one entry per column of the column image.
void add_training_frame(TrainingSet& set, const GpRangeModel& model, const ColumnImage& image,
                        const std::vector<int>& columns, const std::vector<float>& truth_range_m,
                        double range_max_m);

/// Fits the mapping (parametric for C1-C4, sparse GP for Edges / Pca) on the set. `model`
/// comes with image kind, size, features, edges and pca already set. Throws
/// std::invalid_argument with a plain message on no training columns, NaN features or a
/// degenerate kernel (every feature equal).
void fit_range_function(GpRangeModel& model, const TrainingSet& set, const GpRangeConfig& cfg);

/// Beams of a scan: the column image's column per beam and the uniform bearings.
struct BeamColumns {
    double angle_min = 0.0, angle_increment = 0.0;
    std::vector<int> columns;
};
/// Omnidirectional: every `step`-th panorama column from column 0, bearings from the unwarper.
BeamColumns panorama_beams(const camera::OmniUnwarper& unwarp, int step);

/// Predicts the scan of one frame's column image. Throws std::invalid_argument when the image
/// is of the other kind or size than the model's.
RangeScan predict_scan(const GpRangeModel& model, const ColumnImage& image,
                       const BeamColumns& beams, int frame_width, int frame_height,
                       double stamp = 0.0);

/// Range errors against true ranges per beam: +inf on either side counts as range_max, NaN
/// truth or prediction is left out.
struct RangeErrorStats {
    long count = 0;
    double sum_sq = 0.0, sum_abs = 0.0;
    long within_1sigma = 0, within_2sigma = 0, with_sigma = 0;
    void add(const RangeScan& scan, const std::vector<float>& truth_per_beam, double range_max);
    double rmse() const;
    double within1() const;
    double within2() const;
};

}  // namespace monoscan::scan

// Column images, edge features and their parameter search, PCA fitting, feature vectors
// (Plagemann et al. IV). The range functions themselves are in gp_range_model.cpp.
#include "scan/gp_range.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

namespace monoscan::scan {

namespace {

constexpr std::array<const char*, 6> kFeatureNames{"edges",     "pca",   "laws5",
                                                   "laws5-lmd", "canny", "canny-lmd"};

// Capped mean distance between feature rows and truth rows over the columns with a truth row.
double capped_error(const std::vector<float>& rows, const std::vector<float>& truth, double cap,
                    double& count) {
    double sum = 0.0;
    for (std::size_t c = 0; c < rows.size() && c < truth.size(); ++c) {
        if (!std::isfinite(truth[c])) continue;
        const double e = rows[c] == features::kNoEdgeRow ? cap : std::abs(rows[c] - truth[c]);
        sum += std::min(e, cap);
        count += 1.0;
    }
    return sum;
}

}  // namespace

cv::Mat hsv_of(const ColumnImage& image) {
    if (!image.hsv.empty()) return image.hsv;
    cv::Mat hsv;
    cv::cvtColor(image.bgr, hsv, cv::COLOR_BGR2HSV);
    return hsv;
}

const char* to_string(ColumnFeatureKind kind) {
    return kFeatureNames[static_cast<std::size_t>(kind)];
}

std::optional<ColumnFeatureKind> column_feature_kind_from_string(const std::string& text) {
    for (std::size_t i = 0; i < kFeatureNames.size(); ++i)
        if (text == kFeatureNames[i]) return static_cast<ColumnFeatureKind>(i);
    return std::nullopt;
}

const char* to_string(ColumnImageKind kind) {
    return kind == ColumnImageKind::Panorama ? "panorama" : "perspective";
}

void EdgeParams::validate() const {
    for (double t : laws5_threshold)
        if (!(t > 0.0)) throw std::invalid_argument("EdgeParams.laws5_threshold: must be > 0");
    for (double t : canny_high)
        if (!(t > 0.0)) throw std::invalid_argument("EdgeParams.canny_high: must be > 0");
    for (double r : canny_low_ratio)
        if (!(r > 0.0 && r <= 1.0))
            throw std::invalid_argument("EdgeParams.canny_low_ratio: must be in (0, 1]");
    if (skip_rows < 0) throw std::invalid_argument("EdgeParams.skip_rows: must be >= 0");
    lmd.validate();
}

void EdgeSearchConfig::validate() const {
    if (laws5_thresholds.empty() || canny_highs.empty() || canny_low_ratios.empty())
        throw std::invalid_argument("EdgeSearchConfig: empty threshold grid");
    if (!(cap_px > 0.0)) throw std::invalid_argument("EdgeSearchConfig.cap_px: must be > 0");
}

ColumnImage make_column_image(const cv::Mat& frame_bgr,
                              const std::optional<camera::OmniUnwarper>& unwarp,
                              const camera::BrightnessConfig& lmd) {
    if (frame_bgr.empty() || frame_bgr.type() != CV_8UC3)
        throw std::invalid_argument("make_column_image: the frame must be 8-bit BGR");
    ColumnImage out;
    if (unwarp) {
        out.kind = ColumnImageKind::Panorama;
        unwarp->apply(frame_bgr, out.bgr);  // Plagemann IV: polar strips -> panorama columns
    } else {
        out.kind = ColumnImageKind::Perspective;
        out.bgr = frame_bgr;
    }
    cv::cvtColor(out.bgr, out.grey, cv::COLOR_BGR2GRAY);
    // Plagemann IV-2: lightmap damping as optional preprocessing of the edge detectors.
    camera::lightmap_damping(out.grey, out.grey_lmd, lmd);
    return out;
}

std::array<std::vector<float>, kEdgeFeatures> edge_feature_rows(const ColumnImage& image,
                                                                const EdgeParams& p) {
    const auto canny = [&](const cv::Mat& g, int k) {
        const auto i = static_cast<std::size_t>(k);
        return features::first_edge_rows_canny(g, p.canny_low_ratio[i] * p.canny_high[i],
                                               p.canny_high[i], p.skip_rows);
    };
    return {features::first_edge_rows_laws5(image.grey, p.laws5_threshold[0], p.skip_rows),
            features::first_edge_rows_laws5(image.grey_lmd, p.laws5_threshold[1], p.skip_rows),
            canny(image.grey, 0), canny(image.grey_lmd, 1)};
}

EdgeSearchResult optimise_edge_params(const std::vector<ColumnImage>& images,
                                      const std::vector<std::vector<float>>& truth_rows,
                                      const EdgeParams& start, const EdgeSearchConfig& cfg) {
    start.validate();
    cfg.validate();
    if (images.size() != truth_rows.size() || images.empty())
        throw std::invalid_argument("optimise_edge_params: need one truth row list per image");
    EdgeSearchResult best;
    best.params = start;
    for (int f = 0; f < kEdgeFeatures; ++f) {
        const bool laws = f < 2, damped = f % 2 == 1;
        const auto slot = static_cast<std::size_t>(damped ? 1 : 0);
        // Laws5 has one parameter (the threshold); Canny two (high threshold, low / high).
        const std::vector<double>& grid = laws ? cfg.laws5_thresholds : cfg.canny_highs;
        const std::vector<double> ratios = laws ? std::vector<double>{1.0} : cfg.canny_low_ratios;
        double best_err = HUGE_VAL, best_value = grid.front(), best_ratio = ratios.front();
        for (double value : grid) {
            for (double ratio : ratios) {
                double sum = 0.0, count = 0.0;
                for (std::size_t i = 0; i < images.size(); ++i) {
                    const cv::Mat& g = damped ? images[i].grey_lmd : images[i].grey;
                    const std::vector<float> rows =
                        laws ? features::first_edge_rows_laws5(g, value, start.skip_rows)
                             : features::first_edge_rows_canny(g, ratio * value, value,
                                                               start.skip_rows);
                    sum += capped_error(rows, truth_rows[i], cfg.cap_px, count);
                }
                const double err = count > 0 ? sum / count : HUGE_VAL;
                if (err < best_err) best_err = err, best_value = value, best_ratio = ratio;
            }
        }
        if (!std::isfinite(best_err))
            throw std::invalid_argument(
                "optimise_edge_params: no training column has a laser end point in the image");
        if (laws) {
            best.params.laws5_threshold[slot] = best_value;
        } else {
            best.params.canny_high[slot] = best_value;
            best.params.canny_low_ratio[slot] = best_ratio;
        }
        best.mean_error_px[static_cast<std::size_t>(f)] = best_err;
    }
    return best;
}

features::ColumnPca fit_column_pca(const std::vector<ColumnImage>& images, int row_step,
                                   int components, int columns_per_image) {
    if (columns_per_image < 1)
        throw std::invalid_argument("fit_column_pca: columns_per_image must be >= 1");
    std::vector<Eigen::VectorXf> strips;
    for (const ColumnImage& im : images) {
        const cv::Mat hsv = hsv_of(im);
        const int n = std::min(columns_per_image, hsv.cols);
        for (int k = 0; k < n; ++k)
            strips.push_back(features::hsv_column_strip(hsv, (k * hsv.cols) / n, row_step));
    }
    return features::ColumnPca::fit(strips, components);
}

Eigen::MatrixXd column_features(const GpRangeModel& model, const ColumnImage& image,
                                const std::vector<int>& columns) {
    for (int c : columns)
        if (c < 0 || c >= image.bgr.cols)
            throw std::invalid_argument("column_features: column " + std::to_string(c) +
                                        " outside the column image");
    const auto n = static_cast<Eigen::Index>(columns.size());
    if (model.features == ColumnFeatureKind::Pca) {
        if (!model.pca) throw std::invalid_argument("column_features: the model has no PCA");
        const cv::Mat hsv = hsv_of(image);
        Eigen::MatrixXd x(n, model.pca->components());
        for (Eigen::Index i = 0; i < n; ++i)
            x.row(i) = model.pca
                           ->project(features::hsv_column_strip(
                               hsv, columns[static_cast<std::size_t>(i)], model.pca_row_step))
                           .transpose();
        return x;
    }
    const auto rows = edge_feature_rows(image, model.edges);
    const bool all = model.features == ColumnFeatureKind::Edges;
    const int single =
        static_cast<int>(model.features) - static_cast<int>(ColumnFeatureKind::Laws5);
    Eigen::MatrixXd x(n, all ? kEdgeFeatures : 1);
    for (Eigen::Index i = 0; i < n; ++i) {
        const auto c = static_cast<std::size_t>(columns[static_cast<std::size_t>(i)]);
        if (all) {
            for (int f = 0; f < kEdgeFeatures; ++f) x(i, f) = rows[static_cast<std::size_t>(f)][c];
        } else {
            x(i, 0) = rows[static_cast<std::size_t>(single)][c];
        }
    }
    return x;
}

}  // namespace monoscan::scan

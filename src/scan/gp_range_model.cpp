// Training and prediction of the range functions C1-C8 (Plagemann et al. III-A, V-A).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "scan/gp_range.hpp"

namespace monoscan::scan {

namespace {

constexpr float kGpInf = std::numeric_limits<float>::infinity();
constexpr float kGpNaN = std::numeric_limits<float>::quiet_NaN();

bool is_parametric(ColumnFeatureKind k) {
    return k != ColumnFeatureKind::Edges && k != ColumnFeatureKind::Pca;
}

}  // namespace

void GpRangeConfig::validate() const {
    if (pca_components < 1) throw std::invalid_argument("GpRangeConfig.pca_components: >= 1");
    if (pca_row_step < 1) throw std::invalid_argument("GpRangeConfig.pca_row_step: >= 1");
    if (inducing < 2) throw std::invalid_argument("GpRangeConfig.inducing: >= 2");
    if (hyper_subset < 10) throw std::invalid_argument("GpRangeConfig.hyper_subset: >= 10");
    if (!(range_min_m >= 0.0) || !(range_max_m > range_min_m))
        throw std::invalid_argument("GpRangeConfig.range_max_m: must exceed range_min_m >= 0");
    hyper.validate();
    smoothing.validate();
}

void add_training_frame(TrainingSet& set, const GpRangeModel& model, const ColumnImage& image,
                        const std::vector<int>& columns, const std::vector<float>& truth_range_m,
                        double range_max_m) {
    if (static_cast<int>(truth_range_m.size()) != image.bgr.cols)
        throw std::invalid_argument("add_training_frame: " + std::to_string(truth_range_m.size()) +
                                    " true ranges for a column image " +
                                    std::to_string(image.bgr.cols) + " columns wide");
    const Eigen::MatrixXd x = column_features(model, image, columns);
    std::vector<Eigen::Index> keep;
    std::vector<double> targets;
    for (std::size_t i = 0; i < columns.size(); ++i) {
        const float r = truth_range_m[static_cast<std::size_t>(columns[i])];
        ++set.columns_seen;
        if (std::isnan(r) || r < 0.0f) {
            ++set.columns_no_range;
            continue;
        }
        // A return beyond range_max trains as range_max, the laser's maximum reading.
        keep.push_back(static_cast<Eigen::Index>(i));
        targets.push_back(std::min(static_cast<double>(r), range_max_m));
    }
    const Eigen::Index old = set.X.rows(), add = static_cast<Eigen::Index>(keep.size());
    if (old == 0) set.X.resize(0, x.cols());
    if (set.X.cols() != x.cols()) throw std::invalid_argument("add_training_frame: width differs");
    set.X.conservativeResize(old + add, x.cols());
    set.y.conservativeResize(old + add);
    for (Eigen::Index k = 0; k < add; ++k) {
        set.X.row(old + k) = x.row(keep[static_cast<std::size_t>(k)]);
        set.y(old + k) = targets[static_cast<std::size_t>(k)];
    }
}

void fit_range_function(GpRangeModel& model, const TrainingSet& set, const GpRangeConfig& cfg) {
    cfg.validate();
    model.range_min_m = cfg.range_min_m;
    model.range_max_m = cfg.range_max_m;
    model.gbp = cfg.gbp;
    model.smoothing = cfg.smoothing;
    model.smoothing.full_circle = model.image_kind == ColumnImageKind::Panorama;
    model.training_columns = static_cast<int>(set.X.rows());
    if (set.X.rows() == 0)
        throw std::invalid_argument("no training column has a laser or true range (" +
                                    std::to_string(set.columns_seen) + " columns, " +
                                    std::to_string(set.columns_no_range) + " without a range)");
    if (!set.X.allFinite()) throw std::invalid_argument("a training feature is NaN or infinite");
    if (is_parametric(model.features)) {
        // Plagemann V-A, C1-C4: "we fitted a parametric function to training samples of
        // feature-range pairs" (Fig. 4). The function's form is not given; the range of a
        // floor point seen at image row v is m / (v - horizon) + b for a perspective camera
        // and, to first order near the horizon, for the equiangular mirror too. Pairs with no
        // edge or a max-range target say nothing about that curve and are left out.
        std::vector<std::pair<double, double>> pairs;
        for (Eigen::Index i = 0; i < set.X.rows(); ++i)
            if (set.X(i, 0) != features::kNoEdgeRow && set.y(i) < cfg.range_max_m)
                pairs.emplace_back(set.X(i, 0) + 0.5, set.y(i));
        model.parametric = camera::fit_row_range(pairs);
        if (!model.parametric.ok)
            throw std::invalid_argument(std::string("the parametric range fit failed: ") +
                                        model.parametric.reason);
        return;
    }
    // Plagemann III-A: GP regression; hyperparameters by minimising the NLML on a random
    // subset, then the DTC sparse GP on all columns (a few hundred thousand).
    const classify::InputScaler scaler = classify::InputScaler::fit(set.X);
    Eigen::VectorXd ysub;
    const Eigen::MatrixXd xsub =
        classify::random_rows(set.X, cfg.hyper_subset, cfg.seed, &set.y, &ysub);
    const double ystd = std::max(1e-3, std::sqrt((set.y.array() - set.y.mean()).square().mean()));
    const classify::GpHyper start{std::log(ystd), 0.0, std::log(0.5 * ystd)};
    const classify::HyperFitResult fit = classify::fit_hyperparameters(
        scaler.apply(xsub), (ysub.array() - ysub.mean()).matrix(), start, cfg.hyper);
    model.nlml = fit.nlml;
    const Eigen::MatrixXd z = classify::random_rows(set.X, cfg.inducing, cfg.seed + 1);
    classify::SparseGp gp;
    gp.fit(set.X, set.y, z, fit.hyper, scaler);
    model.gp = std::move(gp);
}

BeamColumns panorama_beams(const camera::OmniUnwarper& unwarp, int step) {
    const int cols = unwarp.size().width;
    if (step < 1 || step > cols) throw std::invalid_argument("panorama_beams: bad column step");
    // Beams from bearing -pi (column cols / 2) round the circle, so that the scan is centred on
    // the robot's x axis as CARMEN's FLASER geometry expects.
    BeamColumns b;
    const int start = cols / 2;
    for (int k = 0; k * step < cols; ++k) b.columns.push_back((start + k * step) % cols);
    b.angle_min = unwarp.bearing_of_column(start) - 2.0 * std::numbers::pi;
    b.angle_increment = 2.0 * std::numbers::pi * step / cols;
    return b;
}

RangeScan predict_scan(const GpRangeModel& model, const ColumnImage& image,
                       const BeamColumns& beams, int frame_width, int frame_height, double stamp) {
    if (image.kind != model.image_kind)
        throw std::invalid_argument(std::string("the model was trained on ") +
                                    to_string(model.image_kind) + " images, this frame gives a " +
                                    to_string(image.kind) + " image");
    if (frame_width != model.image_width || frame_height != model.image_height)
        throw std::invalid_argument(
            "the model was trained on " + std::to_string(model.image_width) + "x" +
            std::to_string(model.image_height) + " frames, this one is " +
            std::to_string(frame_width) + "x" + std::to_string(frame_height));
    const Eigen::MatrixXd x = column_features(model, image, beams.columns);
    const auto n = static_cast<std::size_t>(x.rows());
    std::vector<double> mean(n), var(n);
    if (model.gp) {
        const classify::GpPrediction p = model.gp->predict(x);
        for (std::size_t i = 0; i < n; ++i)
            mean[i] = p.mean(static_cast<Eigen::Index>(i)),
            var[i] = p.variance(static_cast<Eigen::Index>(i));
    } else {
        if (!model.parametric.ok) throw std::invalid_argument("the model has no range function");
        const double rms2 = model.parametric.rms_m * model.parametric.rms_m;
        for (std::size_t i = 0; i < n; ++i) {
            const double row = x(static_cast<Eigen::Index>(i), 0);
            mean[i] = row == features::kNoEdgeRow
                          ? HUGE_VAL
                          : camera::range_from_row(model.parametric, row + 0.5);
            if (!std::isfinite(mean[i]) || mean[i] > model.range_max_m) mean[i] = HUGE_VAL;
            var[i] = rms2;
        }
    }
    if (model.gbp && model.gp) {
        std::vector<double> angles(n);
        for (std::size_t i = 0; i < n; ++i)
            angles[i] = beams.angle_min + static_cast<double>(i) * beams.angle_increment;
        smooth_scan(mean, var, angles, model.smoothing);  // Plagemann V-A: C6, C8
    }
    RangeScan scan;
    scan.stamp = stamp;
    scan.angle_min = beams.angle_min;
    scan.angle_increment = beams.angle_increment;
    scan.range_min = model.range_min_m;
    scan.range_max = model.range_max_m;
    scan.ranges.resize(n);
    scan.sigmas.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double m = mean[i];
        scan.ranges[i] = m >= model.range_max_m                ? kGpInf
                         : (m < model.range_min_m || m <= 0.0) ? kGpNaN
                                                               : static_cast<float>(m);
        scan.sigmas[i] = static_cast<float>(std::sqrt(std::max(0.0, var[i])));
    }
    return scan;
}

void RangeErrorStats::add(const RangeScan& scan, const std::vector<float>& truth,
                          double range_max) {
    if (truth.size() != scan.size())
        throw std::invalid_argument("RangeErrorStats: one true range per beam needed");
    for (std::size_t i = 0; i < truth.size(); ++i) {
        if (std::isnan(truth[i]) || std::isnan(scan.ranges[i])) continue;
        const double t = std::min(static_cast<double>(truth[i]), range_max);
        const double p = std::min(static_cast<double>(scan.ranges[i]), range_max);
        const double e = p - t;
        ++count;
        sum_sq += e * e;
        sum_abs += std::abs(e);
        if (i < scan.sigmas.size() && std::isfinite(scan.sigmas[i]) && scan.sigmas[i] > 0.0f) {
            ++with_sigma;
            within_1sigma += std::abs(e) <= scan.sigmas[i];
            within_2sigma += std::abs(e) <= 2.0 * scan.sigmas[i];
        }
    }
}

double RangeErrorStats::rmse() const {
    return count > 0 ? std::sqrt(sum_sq / static_cast<double>(count)) : HUGE_VAL;
}
double RangeErrorStats::within1() const {
    return with_sigma > 0 ? static_cast<double>(within_1sigma) / static_cast<double>(with_sigma)
                          : 0.0;
}
double RangeErrorStats::within2() const {
    return with_sigma > 0 ? static_cast<double>(within_2sigma) / static_cast<double>(with_sigma)
                          : 0.0;
}

}  // namespace monoscan::scan

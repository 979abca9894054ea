#include "classify/fusion.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace monoscan::classify {

void FusedConfig::validate() const {
    colour.validate();
    texture.validate();
    relaxation.validate();
    if (!(max_training_error > 0.0 && max_training_error <= 1.0))
        throw std::invalid_argument("max_training_error must be in (0, 1]");
}

FusedClassifier::FusedClassifier(FusedConfig cfg)
    : cfg_((cfg.validate(), cfg)), colour_(cfg_.colour), texture_(cfg_.texture) {}

FusedTrainReport FusedClassifier::train(const cv::Mat& bgr, const Mask& labels) {
    FusedTrainReport report;
    ColourClassifier colour(cfg_.colour);
    report.status = colour.train(bgr, labels);
    if (!report.status.ok) return report;
    report.texture = texture_.train(bgr, labels);
    if (!report.texture.status.ok) {
        report.status = report.texture.status;
        return report;
    }
    colour_ = colour;
    // Maier et al. IV-C: p_ij(t|t') counted on the training data's patches.
    compat_ = learn_compatibility(patch_labels(labels, texture_.grid(), cfg_.texture.class_fraction,
                                               cfg_.texture.min_labelled_fraction));
    // V-D: classify the training frame itself. An RBF SVM memorises its own training patches,
    // so for the texture cue its cross-validated error stands in for the training-frame error;
    // the colour histograms cannot memorise positions and are scored on the frame itself. The
    // floor can be learned when at least one cue separates the classes (the mean of a good cue
    // and a flat 0.5 still decides right).
    cv::Mat colour_p;
    colour_.classify(bgr, colour_p);
    report.colour_training_error = labelled_error(colour_p, labels);
    report.texture_cv_error = 1.0 - report.texture.cv_accuracy;
    report.training_error = std::min(report.colour_training_error, report.texture_cv_error);
    report.learnable = report.training_error <= cfg_.max_training_error;
    return report;
}

FusedModelParts FusedClassifier::parts() const {
    if (!trained()) throw std::invalid_argument("fused classifier: not trained");
    return {colour_.table().clone(), texture_.parts(), compat_};
}

void FusedClassifier::restore(const FusedModelParts& parts) {
    for (const auto& dir : parts.compatibility.r)
        for (const auto& row : dir)
            for (const double v : row)
                if (!std::isfinite(v))
                    throw std::invalid_argument("compatibility: a non-finite coefficient");
    for (const double v : parts.compatibility.prior)
        if (!(v >= 0.0 && v <= 1.0))
            throw std::invalid_argument("compatibility: prior must be in [0, 1]");
    if (!parts.colour_table.empty() && parts.colour_table.type() == CV_32FC1)
        for (int r = 0; r < parts.colour_table.rows; ++r)
            for (int c = 0; c < parts.colour_table.cols; ++c) {
                const float v = parts.colour_table.at<float>(r, c);
                if (!(v >= 0.0f && v <= 1.0f))
                    throw std::invalid_argument("colour table: a value outside [0, 1]");
            }
    ColourClassifier colour(cfg_.colour);
    colour.set_table(parts.colour_table);
    texture_.restore(parts.texture);
    colour_ = colour;
    compat_ = parts.compatibility;
}

void FusedClassifier::classify_all(const cv::Mat& bgr, FusedOutput& out) {
    if (!trained()) throw std::invalid_argument("fused classifier: not trained");
    if (bgr.type() != CV_8UC3)
        throw std::invalid_argument("fused classifier: frame must be CV_8UC3");
    cv::Mat hsv, hue;
    cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
    cv::extractChannel(hsv, hue, 0);
    colour_.classify_hsv(hsv, out.colour);
    const PatchGrid& grid = texture_.grid();
    const cv::Mat texture_patches = texture_.patch_probabilities(hue);
    out.texture = patch_mean_per_pixel(texture_patches, grid);
    out.mean = 0.5 * (out.colour + out.texture);
    // Initial node probabilities: the mean of the two classifiers over each patch.
    const cv::Mat initial = 0.5 * (pixel_mean_per_patch(out.colour, grid) + texture_patches);
    const RelaxationResult r = relax(initial, compat_, cfg_.relaxation);
    out.relaxation_iterations = r.iterations;
    // The paper does not say how the relaxed nodes become pixels; interpolating between the
    // patch centres puts the boundary between two nodes where P crosses 0.5, finer than the
    // 8 px blocks the mean of the containing patches gives.
    out.relaxed = patch_bilinear_per_pixel(r.probability, grid);
}

void FusedClassifier::classify(const cv::Mat& bgr, cv::Mat& probability) {
    FusedOutput out;
    classify_all(bgr, out);
    probability = out.relaxed;
}

double labelled_error(const cv::Mat& probability, const Mask& labels) {
    if (probability.type() != CV_32FC1 || probability.cols != labels.width ||
        probability.rows != labels.height)
        throw std::invalid_argument(
            "labelled_error: probability must be CV_32FC1 of the mask's size");
    long wrong = 0, n = 0;
    for (int v = 0; v < labels.height; ++v)
        for (int u = 0; u < labels.width; ++u) {
            const std::uint8_t l = labels.at(v, u);
            if (l == Mask::kUnknown) continue;
            const float p = probability.at<float>(v, u);
            ++n;
            if (std::isnan(p) || (p >= 0.5f) != (l == Mask::kTraversable)) ++wrong;
        }
    return n ? static_cast<double>(wrong) / static_cast<double>(n) : 0.0;
}

}  // namespace monoscan::classify

#pragma once
// The combined classifier of Maier et al. IV-C: colour (IV-B.2) and texture (IV-B.3) trained on
// the same labels, their mean as the initial P of each patch, probabilistic relaxation on the
// 8-connected patch graph with compatibilities from the training patches, and I_p per pixel as
// the mean of the relaxed patches containing it. After training, the training frame itself is
// classified (V-D): a high error there says the floor cannot be learned from these labels (see
// FusedTrainReport for how each cue is scored).

#include <string>

#include <opencv2/core.hpp>

#include "classify/colour_classifier.hpp"
#include "classify/relaxation.hpp"
#include "classify/texture_classifier.hpp"
#include "classify/traversability_classifier.hpp"
#include "core/mask.hpp"

namespace monoscan::classify {

struct FusedConfig {
    ColourConfig colour;
    TextureConfig texture;
    RelaxationConfig relaxation;
    /// Maier et al. V-D: error on the training frame above this = "cannot be learned".
    double max_training_error = 0.25;
    void validate() const;  ///< throws std::invalid_argument naming the field
};

struct FusedTrainReport {
    TrainStatus status;                  ///< not ok: the labels could not train a model
    TextureTrainReport texture;          ///< the SVM's patches, C, gamma, CV accuracy
    double colour_training_error = 0.0;  ///< labelled training pixels colour gets wrong
    double texture_cv_error = 0.0;       ///< 1 - the SVM's cross-validated patch accuracy
    /// V-D: the smaller of the two (the better cue); above max_training_error the floor cannot
    /// be learned from these labels.
    double training_error = 0.0;
    bool learnable = false;  ///< status ok and training_error <= max_training_error
};

/// Every stage's picture of one frame (Table I compares them).
struct FusedOutput {
    cv::Mat colour;   ///< P(traversable) of the colour classifier, per pixel
    cv::Mat texture;  ///< of the texture classifier, per pixel
    cv::Mat mean;     ///< their mean, per pixel (fusion before relaxation)
    cv::Mat relaxed;  ///< I_p: after relaxation, per pixel
    int relaxation_iterations = 0;
};

/// A trained fused model as plain numbers (model files, io/selfsup_model).
struct FusedModelParts {
    cv::Mat colour_table;  ///< ColourClassifier::table()
    TextureModelParts texture;
    Compatibility compatibility;
};

class FusedClassifier : public PixelClassifier {
  public:
    explicit FusedClassifier(FusedConfig cfg = {});
    std::string name() const override { return "fused"; }
    /// Trains all parts from one labelled frame; the previous model is kept when not ok.
    FusedTrainReport train(const cv::Mat& bgr, const Mask& labels);
    bool trained() const { return colour_.trained() && texture_.trained(); }
    void classify(const cv::Mat& bgr, cv::Mat& probability) override;
    void classify_all(const cv::Mat& bgr, FusedOutput& out);
    const Compatibility& compatibility() const { return compat_; }
    const FusedConfig& config() const { return cfg_; }
    /// The trained model's numbers (throws std::invalid_argument when not trained).
    FusedModelParts parts() const;
    /// Replaces the model (throws std::invalid_argument naming what is inconsistent: the
    /// table's size, the texture model, a non-finite compatibility).
    void restore(const FusedModelParts& parts);

  private:
    FusedConfig cfg_;
    ColourClassifier colour_;
    TextureClassifier texture_;
    Compatibility compat_;
};

/// Share of the labelled pixels (255/0) of `labels` a traversability image gets wrong
/// (traversable when P >= 0.5; NaN counts as wrong).
double labelled_error(const cv::Mat& probability, const Mask& labels);

}  // namespace monoscan::classify

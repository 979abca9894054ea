#pragma once
// Texture classifier of Maier et al. IV-B.3: the hue channel in 16x16 patches every 8 pixels,
// f_DCT per patch (features/dct_texture), an RBF SVM with probability outputs (libsvm) trained
// on the patches whose labelled pixels agree by more than 90 %, its C and gamma chosen by
// k-fold cross-validation on the training patches; each pixel gets the mean P(traversable) of
// the patches that contain it.
//
// The features are standardised (zero mean, unit variance on the training patches) before the
// SVM, as libsvm's guide asks for an RBF kernel: the DCT variances span orders of magnitude.

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "classify/colour_classifier.hpp"
#include "classify/patch_grid.hpp"
#include "classify/traversability_classifier.hpp"
#include "core/mask.hpp"
#include "features/dct_texture.hpp"

struct svm_model;

namespace monoscan::classify {

struct TextureConfig {
    int stride_px = 8;                   ///< patch spacing (patches are 16x16)
    double class_fraction = 0.9;         ///< theta_P: share of a patch's labels for a class
    double min_labelled_fraction = 0.5;  ///< patches with fewer labelled pixels are not used
    int min_patches_per_class = 10;      ///< fewer training patches of a class: cannot train
    int max_patches_per_class = 300;     ///< larger classes are subsampled (evenly, fixed seed)
    int cv_folds = 3;                    ///< cross-validation folds for C and gamma
    std::vector<double> c_grid{1.0, 10.0, 100.0};
    std::vector<double> gamma_grid{0.02, 0.08, 0.3};  ///< on standardised features
    unsigned seed = 1;      ///< libsvm's rand() (probability fits, CV folds)
    void validate() const;  ///< throws std::invalid_argument naming the field
};

struct TextureTrainReport {
    TrainStatus status;
    int traversable_patches = 0, obstacle_patches = 0;  ///< used for training
    double c = 0.0, gamma = 0.0;                        ///< chosen by cross-validation
    double cv_accuracy = 0.0;                           ///< of the chosen pair
    int support_vectors = 0;
};

/// A trained texture model as plain numbers (model files, io/selfsup_model): the patch grid,
/// the standardisation and libsvm's binary RBF model (support vectors ordered by class, as
/// libsvm keeps them).
struct TextureModelParts {
    PatchGrid grid;
    std::vector<float> mean, scale;                ///< per feature (kDctFeatureCount)
    double c = 0.0, gamma = 0.0;                   ///< the SVM's C (for the record) and RBF gamma
    double rho = 0.0, prob_a = 0.0, prob_b = 0.0;  ///< decision offset, Platt's sigmoid
    std::array<int, 2> labels{};                   ///< libsvm's class order (1 = traversable)
    std::array<int, 2> class_sv{};                 ///< support vectors per class, in that order
    std::vector<std::vector<double>> support_vectors;  ///< standardised features, each
    std::vector<double> coef;                          ///< one per support vector
};

class TextureClassifier : public PixelClassifier {
  public:
    explicit TextureClassifier(TextureConfig cfg = {});
    ~TextureClassifier() override;
    TextureClassifier(const TextureClassifier&) = delete;
    TextureClassifier& operator=(const TextureClassifier&) = delete;

    std::string name() const override { return "texture"; }
    /// Trains from a CV_8UC3 BGR frame and its labels; the previous model is kept when not ok.
    TextureTrainReport train(const cv::Mat& bgr, const Mask& labels);
    bool trained() const { return model_ != nullptr; }
    void classify(const cv::Mat& bgr, cv::Mat& probability) override;
    /// P(traversable) per patch (ny x nx CV_32FC1) of an 8-bit hue image (HSV channel 0).
    cv::Mat patch_probabilities(const cv::Mat& hue) const;
    /// The same for one feature vector through libsvm's own svm_predict_probability (the slow
    /// reference the dense evaluation is tested against).
    double libsvm_probability(const features::DctFeatures& f) const;
    const PatchGrid& grid() const { return grid_; }
    const TextureConfig& config() const { return cfg_; }
    /// The trained model's numbers (throws std::invalid_argument when not trained).
    TextureModelParts parts() const;
    /// Replaces the model with `parts` (a libsvm model rebuilt in memory). Throws
    /// std::invalid_argument naming what is inconsistent (sizes, labels, a non-finite number).
    void restore(const TextureModelParts& parts);

  private:
    void make_dense();  ///< sv_t_, coef_, ... from model_
    TextureConfig cfg_;
    PatchGrid grid_;
    std::vector<float> mean_, scale_;  ///< standardisation of the features
    svm_model* model_ = nullptr;
    std::shared_ptr<void> nodes_;  ///< svm_node storage the model references
    int trav_index_ = 0;           ///< position of the traversable class in the model
    // The model's binary decision function, dense, for evaluating all patches at once:
    // dec(x) = sum_i coef_i exp(-gamma |x - sv_i|^2) - rho; P(first label) = Platt's sigmoid.
    cv::Mat sv_t_;  ///< support vectors as columns (standardised features x nSV), CV_32F
    cv::Mat coef_;  ///< 1 x nSV
    double gamma_ = 0, rho_ = 0, prob_a_ = 0, prob_b_ = 0;
};

}  // namespace monoscan::classify

#include "classify/texture_classifier.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <new>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <libsvm/svm.h>
#include <opencv2/imgproc.hpp>

#include "features/dct_texture.hpp"

namespace monoscan::classify {

void TextureConfig::validate() const {
    if (stride_px < 1 || stride_px > 16)
        throw std::invalid_argument("stride_px must be in [1, 16]");
    if (!(class_fraction >= 0.5 && class_fraction < 1.0))
        throw std::invalid_argument("class_fraction must be in [0.5, 1)");
    if (!(min_labelled_fraction > 0.0 && min_labelled_fraction <= 1.0))
        throw std::invalid_argument("min_labelled_fraction must be in (0, 1]");
    if (min_patches_per_class < 2)
        throw std::invalid_argument("min_patches_per_class must be >= 2");
    if (max_patches_per_class < min_patches_per_class)
        throw std::invalid_argument("max_patches_per_class must be >= min_patches_per_class");
    if (cv_folds < 2) throw std::invalid_argument("cv_folds must be >= 2");
    if (c_grid.empty() || gamma_grid.empty())
        throw std::invalid_argument("c_grid and gamma_grid must not be empty");
    for (const double v : c_grid)
        if (!(v > 0)) throw std::invalid_argument("c_grid values must be > 0");
    for (const double v : gamma_grid)
        if (!(v > 0)) throw std::invalid_argument("gamma_grid values must be > 0");
}

namespace {
void quiet_print(const char*) {}

void check_texture_frame(const cv::Mat& bgr) {
    if (bgr.type() != CV_8UC3 || bgr.empty())
        throw std::invalid_argument("texture classifier: the frame must be CV_8UC3 BGR");
}

cv::Mat hue_of(const cv::Mat& bgr) {
    cv::Mat hsv, hue;
    cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
    cv::extractChannel(hsv, hue, 0);
    return hue;
}

constexpr int kNodes = features::kDctFeatureCount + 1;  // + the terminator (index -1)
}  // namespace

TextureClassifier::TextureClassifier(TextureConfig cfg) : cfg_(std::move(cfg)) {
    cfg_.validate();
    svm_set_print_string_function(&quiet_print);
}

TextureClassifier::~TextureClassifier() {
    if (model_) svm_free_and_destroy_model(&model_);
}

TextureTrainReport TextureClassifier::train(const cv::Mat& bgr, const Mask& labels) {
    check_texture_frame(bgr);
    if (labels.width != bgr.cols || labels.height != bgr.rows)
        throw std::invalid_argument("texture classifier: labels differ in size from the frame");
    TextureTrainReport report;
    const PatchGrid grid =
        PatchGrid::over(bgr.cols, bgr.rows, features::kDctPatchSize, cfg_.stride_px);
    const cv::Mat patch_class =
        patch_labels(labels, grid, cfg_.class_fraction, cfg_.min_labelled_fraction);
    const cv::Mat f = features::dct_feature_grid(hue_of(bgr), cfg_.stride_px);

    // Training patches per class, subsampled evenly to at most max_patches_per_class.
    std::array<std::vector<int>, 2> members;
    for (int k = 0; k < grid.count(); ++k) {
        const int l = patch_class.at<std::int8_t>(k / grid.nx, k % grid.nx);
        if (l >= 0) members[static_cast<std::size_t>(l)].push_back(k);
    }
    report.obstacle_patches = static_cast<int>(members[0].size());
    report.traversable_patches = static_cast<int>(members[1].size());
    for (int t = 0; t < 2; ++t)
        if (static_cast<int>(members[static_cast<std::size_t>(t)].size()) <
            cfg_.min_patches_per_class) {
            report.status = {false,
                             "texture: only " +
                                 std::to_string(members[static_cast<std::size_t>(t)].size()) +
                                 (t ? " traversable" : " obstacle") + " training patches"};
            return report;
        }
    std::vector<int> rows_used;
    std::vector<double> y;
    for (int t = 0; t < 2; ++t) {
        const auto& m = members[static_cast<std::size_t>(t)];
        const int take = std::min<int>(static_cast<int>(m.size()), cfg_.max_patches_per_class);
        for (int i = 0; i < take; ++i) {
            rows_used.push_back(m[static_cast<std::size_t>(static_cast<long>(i) *
                                                           static_cast<long>(m.size()) / take)]);
            y.push_back(t);
        }
    }
    report.obstacle_patches = std::min(report.obstacle_patches, cfg_.max_patches_per_class);
    report.traversable_patches = std::min(report.traversable_patches, cfg_.max_patches_per_class);

    // Standardise each feature on the training patches.
    const int d = features::kDctFeatureCount;
    std::vector<float> mean(static_cast<std::size_t>(d), 0.0f),
        scale(static_cast<std::size_t>(d), 1.0f);
    for (int k = 0; k < d; ++k) {
        double s = 0, s2 = 0;
        for (const int r : rows_used) {
            const double v = f.at<float>(r, k);
            s += v;
            s2 += v * v;
        }
        const double n = static_cast<double>(rows_used.size());
        const double m = s / n, var = std::max(0.0, s2 / n - m * m);
        mean[static_cast<std::size_t>(k)] = static_cast<float>(m);
        scale[static_cast<std::size_t>(k)] =
            var > 1e-12 ? static_cast<float>(1.0 / std::sqrt(var)) : 1.0f;
    }
    const std::size_t l = rows_used.size();
    auto nodes = std::shared_ptr<svm_node[]>(new svm_node[l * kNodes]);
    std::vector<svm_node*> x(l);
    for (std::size_t i = 0; i < l; ++i) {
        svm_node* row = nodes.get() + i * kNodes;
        for (int k = 0; k < d; ++k) {
            row[k].index = k + 1;
            row[k].value = (f.at<float>(rows_used[i], k) - mean[static_cast<std::size_t>(k)]) *
                           scale[static_cast<std::size_t>(k)];
        }
        row[d].index = -1;
        x[i] = row;
    }
    svm_problem prob{};
    prob.l = static_cast<int>(l);
    prob.y = y.data();
    prob.x = x.data();
    svm_parameter param{};
    param.svm_type = C_SVC;
    param.kernel_type = RBF;
    param.cache_size = 50;
    param.eps = 1e-3;
    param.shrinking = 1;

    // C and gamma by cross-validation on the training patches (libsvm's grid search, small).
    std::vector<double> target(l);
    double best_acc = -1;
    for (const double c : cfg_.c_grid)
        for (const double gamma : cfg_.gamma_grid) {
            param.C = c;
            param.gamma = gamma;
            param.probability = 0;
            if (const char* err = svm_check_parameter(&prob, &param)) {
                report.status = {false, std::string("texture: SVM parameters rejected: ") + err};
                return report;
            }
            std::srand(cfg_.seed);
            svm_cross_validation(&prob, &param, cfg_.cv_folds, target.data());
            int correct = 0;
            for (std::size_t i = 0; i < l; ++i) correct += target[i] == y[i];
            const double acc = static_cast<double>(correct) / static_cast<double>(l);
            if (acc > best_acc) {
                best_acc = acc;
                report.c = c;
                report.gamma = gamma;
            }
        }
    param.C = report.c;
    param.gamma = report.gamma;
    param.probability = 1;
    std::srand(cfg_.seed);
    svm_model* model = svm_train(&prob, &param);
    if (!model || svm_check_probability_model(model) == 0) {
        if (model) svm_free_and_destroy_model(&model);
        report.status = {false, "texture: the SVM failed to train a probability model"};
        return report;
    }
    if (model_) svm_free_and_destroy_model(&model_);
    model_ = model;
    nodes_ = nodes;  // svm_train's model points into these nodes (its support vectors)
    mean_ = mean;
    scale_ = scale;
    grid_ = grid;
    make_dense();
    report.cv_accuracy = best_acc;
    report.support_vectors = model_->l;
    report.status = {true, ""};
    return report;
}

void TextureClassifier::make_dense() {
    const int d = features::kDctFeatureCount;
    int class_labels[2];
    svm_get_labels(model_, class_labels);
    trav_index_ = class_labels[0] == 1 ? 0 : 1;
    // The dense copy of the decision function (libsvm's binary case: one rho, one sigmoid).
    sv_t_.create(d, model_->l, CV_32F);
    sv_t_.setTo(0);
    coef_.create(1, model_->l, CV_32F);
    for (int i = 0; i < model_->l; ++i) {
        for (const svm_node* n = model_->SV[i]; n->index != -1; ++n)
            sv_t_.at<float>(n->index - 1, i) = static_cast<float>(n->value);
        coef_.at<float>(0, i) = static_cast<float>(model_->sv_coef[0][i]);
    }
    gamma_ = model_->param.gamma;
    rho_ = model_->rho[0];
    prob_a_ = model_->probA[0];
    prob_b_ = model_->probB[0];
}

TextureModelParts TextureClassifier::parts() const {
    if (!trained()) throw std::invalid_argument("texture classifier: not trained");
    TextureModelParts p;
    p.grid = grid_;
    p.mean = mean_;
    p.scale = scale_;
    p.c = model_->param.C;
    p.gamma = model_->param.gamma;
    p.rho = model_->rho[0];
    p.prob_a = model_->probA[0];
    p.prob_b = model_->probB[0];
    p.labels = {model_->label[0], model_->label[1]};
    p.class_sv = {model_->nSV[0], model_->nSV[1]};
    const int d = features::kDctFeatureCount;
    for (int i = 0; i < model_->l; ++i) {
        std::vector<double> sv(static_cast<std::size_t>(d), 0.0);
        for (const svm_node* n = model_->SV[i]; n->index != -1; ++n)
            sv[static_cast<std::size_t>(n->index - 1)] = n->value;
        p.support_vectors.push_back(std::move(sv));
        p.coef.push_back(model_->sv_coef[0][i]);
    }
    return p;
}

namespace {
template <class T>
T* c_array(std::size_t n) {  // libsvm frees its model's arrays with free()
    T* a = static_cast<T*>(std::calloc(n, sizeof(T)));
    if (!a) throw std::bad_alloc();
    return a;
}
bool all_finite(const std::vector<float>& v) {
    return std::all_of(v.begin(), v.end(), [](float x) { return std::isfinite(x); });
}
}  // namespace

void TextureClassifier::restore(const TextureModelParts& p) {
    const auto d = static_cast<std::size_t>(features::kDctFeatureCount);
    const std::size_t l = p.support_vectors.size();
    if (p.mean.size() != d || p.scale.size() != d)
        throw std::invalid_argument("texture model: standardisation must have " +
                                    std::to_string(d) + " entries");
    if (!all_finite(p.mean) || !all_finite(p.scale))
        throw std::invalid_argument("texture model: standardisation is not finite");
    if (l == 0 || p.coef.size() != l)
        throw std::invalid_argument("texture model: no support vectors, or coef differs in size");
    if (p.class_sv[0] < 0 || p.class_sv[1] < 0 ||
        static_cast<std::size_t>(p.class_sv[0] + p.class_sv[1]) != l)
        throw std::invalid_argument("texture model: class_sv does not sum to the support vectors");
    if (!((p.labels[0] == 0 && p.labels[1] == 1) || (p.labels[0] == 1 && p.labels[1] == 0)))
        throw std::invalid_argument("texture model: labels must be 0 and 1");
    for (const double v : {p.c, p.gamma, p.rho, p.prob_a, p.prob_b})
        if (!std::isfinite(v)) throw std::invalid_argument("texture model: a non-finite number");
    if (!(p.gamma > 0)) throw std::invalid_argument("texture model: gamma must be > 0");
    if (p.grid.stride_px != cfg_.stride_px || p.grid.patch_px != features::kDctPatchSize)
        throw std::invalid_argument("texture model: the patch grid differs from the settings");
    const PatchGrid grid =
        PatchGrid::over(p.grid.width, p.grid.height, features::kDctPatchSize, cfg_.stride_px);
    if (grid.nx != p.grid.nx || grid.ny != p.grid.ny)
        throw std::invalid_argument("texture model: the patch grid does not fit the image size");
    auto nodes = std::shared_ptr<svm_node[]>(new svm_node[l * kNodes]);
    for (std::size_t i = 0; i < l; ++i) {
        if (p.support_vectors[i].size() != d)
            throw std::invalid_argument("texture model: support vector " + std::to_string(i) +
                                        " does not have " + std::to_string(d) + " values");
        svm_node* row = nodes.get() + i * kNodes;
        for (std::size_t k = 0; k < d; ++k) {
            if (!std::isfinite(p.support_vectors[i][k]) || !std::isfinite(p.coef[i]))
                throw std::invalid_argument("texture model: support vector " + std::to_string(i) +
                                            " is not finite");
            row[k].index = static_cast<int>(k) + 1;
            row[k].value = p.support_vectors[i][k];
        }
        row[d].index = -1;
    }
    // The model libsvm's svm_train would have made (free_sv = 0: the nodes are ours).
    auto* m = c_array<svm_model>(1);
    m->param.svm_type = C_SVC;
    m->param.kernel_type = RBF;
    m->param.gamma = p.gamma;
    m->param.C = p.c;
    m->param.probability = 1;
    m->nr_class = 2;
    m->l = static_cast<int>(l);
    m->SV = c_array<svm_node*>(l);
    for (std::size_t i = 0; i < l; ++i) m->SV[i] = nodes.get() + i * kNodes;
    m->sv_coef = c_array<double*>(1);
    m->sv_coef[0] = c_array<double>(l);
    std::copy(p.coef.begin(), p.coef.end(), m->sv_coef[0]);
    m->rho = c_array<double>(1);
    m->rho[0] = p.rho;
    m->probA = c_array<double>(1);
    m->probA[0] = p.prob_a;
    m->probB = c_array<double>(1);
    m->probB[0] = p.prob_b;
    m->label = c_array<int>(2);
    m->nSV = c_array<int>(2);
    for (int k = 0; k < 2; ++k) {
        m->label[k] = p.labels[static_cast<std::size_t>(k)];
        m->nSV[k] = p.class_sv[static_cast<std::size_t>(k)];
    }
    m->free_sv = 0;
    if (model_) svm_free_and_destroy_model(&model_);
    model_ = m;
    nodes_ = nodes;
    mean_ = p.mean;
    scale_ = p.scale;
    grid_ = p.grid;
    make_dense();
}

cv::Mat TextureClassifier::patch_probabilities(const cv::Mat& hue) const {
    if (!trained()) throw std::invalid_argument("texture classifier: not trained");
    if (hue.cols != grid_.width || hue.rows != grid_.height)
        throw std::invalid_argument(
            "texture classifier: frame size differs from the training frame's");
    cv::Mat f = features::dct_feature_grid(hue, cfg_.stride_px);
    const int d = features::kDctFeatureCount;
    for (int r = 0; r < f.rows; ++r) {
        float* row = f.ptr<float>(r);
        for (int j = 0; j < d; ++j)
            row[j] =
                (row[j] - mean_[static_cast<std::size_t>(j)]) * scale_[static_cast<std::size_t>(j)];
    }
    // RBF kernel of every patch with every support vector, -gamma |x - s|^2 per pair, summed
    // over the features with the support vectors innermost (contiguous in sv_t_: vectorises).
    const int nsv = sv_t_.cols;
    cv::Mat k(f.rows, nsv, CV_32F);
    for (int r = 0; r < f.rows; ++r) {
        const float* x = f.ptr<float>(r);
        float* row = k.ptr<float>(r);
        std::fill(row, row + nsv, 0.0f);
        for (int j = 0; j < d; ++j) {
            const float* s = sv_t_.ptr<float>(j);
            const float xj = x[j];
            for (int c = 0; c < nsv; ++c) {
                const float diff = xj - s[c];
                row[c] += diff * diff;
            }
        }
        const auto g = static_cast<float>(-gamma_);
        for (int c = 0; c < nsv; ++c) row[c] *= g;
    }
    cv::exp(k, k);
    cv::Mat dec(f.rows, 1, CV_32F);
    const float* coef = coef_.ptr<float>(0);
    for (int r = 0; r < f.rows; ++r) {
        const float* row = k.ptr<float>(r);
        double acc = 0;
        for (int c = 0; c < nsv; ++c) acc += static_cast<double>(row[c]) * coef[c];
        dec.at<float>(r, 0) = static_cast<float>(acc);
    }
    cv::Mat out(grid_.ny, grid_.nx, CV_32F);
    for (int i = 0; i < grid_.count(); ++i) {
        // libsvm's sigmoid_predict and its clamp to [1e-7, 1 - 1e-7] (svm.cpp).
        const double fapb = (dec.at<float>(i, 0) - rho_) * prob_a_ + prob_b_;
        double p0 =
            fapb >= 0 ? std::exp(-fapb) / (1.0 + std::exp(-fapb)) : 1.0 / (1.0 + std::exp(fapb));
        p0 = std::clamp(p0, 1e-7, 1.0 - 1e-7);
        out.at<float>(i / grid_.nx, i % grid_.nx) =
            static_cast<float>(trav_index_ == 0 ? p0 : 1.0 - p0);
    }
    return out;
}

double TextureClassifier::libsvm_probability(const features::DctFeatures& f) const {
    if (!trained()) throw std::invalid_argument("texture classifier: not trained");
    svm_node row[kNodes];
    const int d = features::kDctFeatureCount;
    for (int j = 0; j < d; ++j) {
        row[j].index = j + 1;
        row[j].value = (f[static_cast<std::size_t>(j)] - mean_[static_cast<std::size_t>(j)]) *
                       scale_[static_cast<std::size_t>(j)];
    }
    row[d].index = -1;
    double p[2];
    svm_predict_probability(model_, row, p);
    return p[trav_index_];
}

void TextureClassifier::classify(const cv::Mat& bgr, cv::Mat& probability) {
    check_texture_frame(bgr);
    // Maier et al. IV-B.3: each pixel gets the mean of the patches containing it.
    probability = patch_mean_per_pixel(patch_probabilities(hue_of(bgr)), grid_);
}

}  // namespace monoscan::classify

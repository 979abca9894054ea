#pragma once
// The thesis's convolutional autoencoder (Zeltner 3.2.2, libtorch on the CPU): 3x3 convolutions
// with ReLU in four stacks, each ending in 2x2 max pooling; a decoder with the encoder's filters
// transposed (tied weights) and max-unpooling; trained unsupervised on a scene's own frames.
// Its encoder is a cluster::FeatureEncoder: one feature vector per 8x8 pixel cell, the last
// convolution's activation after ReLU (Zeltner 4.1.3, "conv4_3").
//
// No torch header here: the network lives behind a pointer (network_impl.hpp), so that only
// this module's sources pay libtorch's compile time.

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "cluster/feature_encoder.hpp"
#include "cluster/feature_map.hpp"

namespace monoscan::autoencoder {

/// The network's shape. Zeltner 3.2.2: "stacked in sets of threes followed by a 2x2 max
/// pooling layer. The first stack has only two convolution operations" and "the input and
/// second stage convolution layers have 64 filters each, the third stack has 256 and the
/// innermost stage has 512" (Architecture::thesis). The default is smaller (8, 16, 32, 64
/// filters): the thesis's takes seconds per 640x480 frame on one core (docs/autoencoder.md).
struct Architecture {
    int channels = 4;                              ///< input: 4 (B, G, R, depth) or 5 (+ infrared)
    std::vector<int> convs_per_stack{2, 3, 3, 3};  ///< 3x3 convolutions per stack
    std::vector<int> filters{8, 16, 32, 64};       ///< filters of every convolution of a stack
    /// The thesis's text has four stacks each followed by pooling, yet takes its features at
    /// 1/8 of the input ("64 by 44" from conv4_3): the features are the last stack's output
    /// before its pooling, and that pooling (with its unpooling) only shapes training. false
    /// drops it, so the decoder starts from the features themselves.
    bool pool_last_stack = true;

    /// The thesis's 64, 64, 256, 512 filters in stacks of 2, 3, 3, 3.
    [[nodiscard]] static Architecture thesis(int channels);
    /// Edge in input pixels of the cell one feature vector stands for: 2^(stacks - 1).
    [[nodiscard]] int cell_px() const;
    /// Training inputs are cropped to multiples of this: 2^(number of poolings).
    [[nodiscard]] int train_multiple_px() const;
    [[nodiscard]] int feature_dim() const { return filters.empty() ? 0 : filters.back(); }
    /// Throws std::invalid_argument naming the field.
    void validate() const;
};

struct TrainingConfig {
    int max_epochs = 40;
    /// Zeltner 3.2.2: the test set is "periodically evaluated ... to detect when the solver
    /// starts to overfit"; we evaluate it after every epoch and stop after this many epochs
    /// without a lower held-out loss, keeping the best epoch's weights.
    int patience = 5;
    double test_fraction = 0.22;  ///< held-out share of the frames (thesis: 104 of 470)
    /// Training inputs are random crops of this edge (pixels, a multiple of train_multiple_px;
    /// 0 = whole frames). The network is fully convolutional, so crops keep the scale the
    /// encoder sees; they are our choice for training time, the thesis trained on frames.
    int crop_px = 96;
    int crops_per_frame = 4;  ///< crops of every training frame per epoch
    int batch_size = 4;       ///< crops per optimisation step
    /// Zeltner 3.2.2: "for each pixel in the input, there is a 50% chance that it will be set
    /// to 0". Per value (each channel separately, as the loss counts them), scaled by
    /// 1/(1 - p) in training as caffe's dropout layer does; never at test time.
    double input_dropout = 0.5;
    double depth_weight = 10.0;  ///< Zeltner 4.1.1: the depth error weighted 10x
    /// AdaDelta (Zeltner 3.2.2, Zeiler 2012): decay of the running averages, their epsilon,
    /// and caffe's base learning rate that scales each step.
    double adadelta_rho = 0.95;
    double adadelta_eps = 1e-6;
    double learning_rate = 1.0;
    /// The scale of the loss whose gradient AdaDelta sees. Zeltner (3.1) writes 1/(2N) with N
    /// the pixels, but its numbers (8810 per image, 4.1.1) are caffe's EuclideanLoss, which
    /// divides the sum of squares by 2 and the batch size only: true (the default) does the
    /// same, so a gradient is about a whole crop's worth of values. false averages over every
    /// value as well, which makes the gradients ~1e4 times smaller; AdaDelta is scale-free only
    /// while its epsilon is small against the squared gradient, and with such gradients
    /// epsilon dominates and each step is about the raw gradient: the network then learns
    /// nothing but each channel's mean in a few hundred steps (docs/autoencoder.md).
    /// The reported losses are per value either way.
    bool per_image_loss = true;
    /// Starts the last (linear) decoder layer's bias at each channel's mean over the training
    /// frames, so the untrained network outputs about the best constant and the filters learn
    /// the rest. Our choice (the thesis names no initialisation): AdaDelta's first steps are
    /// about sqrt(eps / (1 - rho)) = 4.5e-3 per parameter, so a bias that starts at 0 needs
    /// a hundred steps or more just to reach a channel mean of 0.5.
    bool output_bias_at_mean = true;
    std::uint64_t seed = 1;  ///< weights, split, crop positions, dropout
    /// Intra-op threads while training (1: the same seed gives the same weights).
    int threads = 1;
    void validate() const;
};

/// Sets libtorch's intra-op thread count for every network in the process (>= 1).
void set_threads(int threads);

/// Makes glibc's malloc keep freed memory for reuse (mmap threshold 32 MB, trim threshold
/// 512 MB) instead of handing each activation buffer back to the kernel: otherwise every pass
/// over a 640x480 frame maps ~40 MB afresh, ~9600 page faults that cost the default encoder
/// 155 ms CPU instead of 41 ms on this machine (docs/autoencoder.md, "Speed"). Process-wide,
/// so the program calls it (the CLI's autoencoder module on loading, the benchmark), not the
/// network. Returns false where it is not glibc or malloc refused.
bool keep_freed_memory();

class ConvAutoencoder final : public cluster::FeatureEncoder {
  public:
    /// A network with He-initialised filters (from `seed`) and zero biases.
    ConvAutoencoder(const Architecture& architecture, std::uint64_t seed);
    ~ConvAutoencoder() override;
    ConvAutoencoder(ConvAutoencoder&&) noexcept;
    ConvAutoencoder& operator=(ConvAutoencoder&&) noexcept;
    ConvAutoencoder(const ConvAutoencoder&) = delete;
    ConvAutoencoder& operator=(const ConvAutoencoder&) = delete;

    /// Features of the prepared frame's top-left floor(rows/8) x floor(cols/8) cells (the
    /// remaining border pixels are dropped). Throws std::invalid_argument on a type other than
    /// CV_32FC(channels()) or a frame smaller than one cell.
    [[nodiscard]] cluster::FeatureMap encode(const cv::Mat& prepared) const override;
    [[nodiscard]] int channels() const override;
    [[nodiscard]] int dim() const override;
    [[nodiscard]] int cell_px() const override;
    [[nodiscard]] const Architecture& architecture() const;

    /// The full encoder-decoder pass without dropout: the reconstruction of the prepared
    /// frame's top-left part whose sides are multiples of train_multiple_px(), CV_32FC(channels).
    [[nodiscard]] cv::Mat reconstruct(const cv::Mat& prepared) const;
    /// Every weight and bias, in a fixed order (to compare two networks).
    [[nodiscard]] std::vector<float> parameters() const;

    struct Impl;
    Impl& impl() { return *impl_; }
    const Impl& impl() const { return *impl_; }

  private:
    std::unique_ptr<Impl> impl_;
};

/// One of the first optimisation steps, per convolution layer (to see where learning stalls):
/// root mean squares of the filter bank, of its gradient, and of the update AdaDelta applied.
struct StepStats {
    int step = 0;   ///< 1-based
    int stack = 0;  ///< 0-based
    int conv = 0;   ///< 0-based within the stack
    double weight_rms = 0.0, grad_rms = 0.0, update_rms = 0.0;
};

struct EpochReport {
    int epoch = 0;            ///< 1-based
    double train_loss = 0.0;  ///< mean weighted loss of the epoch's batches (with dropout)
    double test_loss = 0.0;   ///< weighted loss on the held-out frames (no dropout)
    bool best = false;        ///< the lowest test loss so far
};

/// Reconstruction error of one frame per channel (Zeltner Fig. 4.4).
struct ChannelErrors {
    std::vector<double> rmse;      ///< root mean square error per channel, values in [0, 1]
    std::vector<double> half_sse;  ///< caffe's Euclidean loss per channel: 1/2 sum of squares
    /// Standard deviation of each input channel: the RMSE of the best constant output, the
    /// baseline a network that learned nothing but the mean reaches.
    std::vector<double> stddev;
};
[[nodiscard]] ChannelErrors reconstruction_errors(const ConvAutoencoder& network,
                                                  const cv::Mat& prepared);

struct TrainResult {
    ConvAutoencoder network;  ///< with the weights of the epoch of the lowest test loss
    std::vector<EpochReport> epochs;
    int best_epoch = 0;
    double initial_test_loss = 0.0;              ///< the held-out loss of the untrained network
    bool stopped_early = false;                  ///< `patience` epochs without improvement ended it
    std::vector<int> train_frames, test_frames;  ///< indices into the frames given
    double seconds = 0.0;                        ///< wall time of the training
    std::vector<StepStats> first_steps;          ///< the first kDiagnosticSteps steps, every layer
};
inline constexpr int kDiagnosticSteps = 3;

/// Trains a network on prepared frames (cluster::prepare_network_input; all of one size and
/// type, at least 2 so one can be held out). Zeltner 3.2.2: AdaDelta on the Euclidean loss
/// (3.1) with the depth channel's error weighted, training order shuffled every epoch.
/// `on_epoch` is called after every epoch. Throws std::invalid_argument on bad frames or config.
[[nodiscard]] TrainResult train(const std::vector<cv::Mat>& frames,
                                const Architecture& architecture, const TrainingConfig& config,
                                const std::function<void(const EpochReport&)>& on_epoch = {});

}  // namespace monoscan::autoencoder

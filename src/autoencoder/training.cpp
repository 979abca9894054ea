// Unsupervised training of the autoencoder (Zeltner 3.2.2, 4.1.1): AdaDelta on the weighted
// Euclidean loss, 50 % input dropout, a held-out test set and early stopping.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <ATen/Context.h>
#include <ATen/TensorOperators.h>
#include <ATen/core/Tensor.h>
#include <ATen/ops/cat.h>
#include <ATen/ops/dropout.h>
#include <ATen/ops/from_blob.h>
#include <ATen/ops/mean.h>
#include <ATen/ops/ones.h>
#include <ATen/ops/zeros.h>
#include <ATen/ops/zeros_like.h>
#include <c10/core/GradMode.h>
#include <opencv2/core.hpp>

#include "autoencoder/autoencoder.hpp"
#include "autoencoder/network_impl.hpp"

namespace monoscan::autoencoder {

void TrainingConfig::validate() const {
    auto fail = [](const std::string& what) {
        throw std::invalid_argument("TrainingConfig." + what);
    };
    if (max_epochs < 1 || max_epochs > 100000) fail("max_epochs must be in 1..100000");
    if (patience < 1) fail("patience must be >= 1");
    if (!(test_fraction > 0.0 && test_fraction < 1.0)) fail("test_fraction must be in (0, 1)");
    if (crop_px < 0) fail("crop_px must be >= 0");
    if (crops_per_frame < 1) fail("crops_per_frame must be >= 1");
    if (batch_size < 1) fail("batch_size must be >= 1");
    if (!(input_dropout >= 0.0 && input_dropout < 1.0)) fail("input_dropout must be in [0, 1)");
    if (!(depth_weight > 0.0 && std::isfinite(depth_weight))) fail("depth_weight must be > 0");
    if (!(adadelta_rho > 0.0 && adadelta_rho < 1.0)) fail("adadelta_rho must be in (0, 1)");
    if (!(adadelta_eps > 0.0 && adadelta_eps < 1.0)) fail("adadelta_eps must be in (0, 1)");
    if (!(learning_rate > 0.0 && std::isfinite(learning_rate))) fail("learning_rate must be > 0");
    if (threads < 1) fail("threads must be >= 1");
}

namespace {

/// AdaDelta (Zeiler 2012), the solver Zeltner 3.2.2 chose because plain SGD "often did not
/// converge at all"; libtorch's C++ optimisers do not include it.
class AdaDelta {
  public:
    AdaDelta(std::vector<at::Tensor> params, double rho, double eps, double lr)
        : params_(std::move(params)), rho_(rho), eps_(eps), lr_(lr) {
        for (const at::Tensor& p : params_) {
            square_avg_.push_back(at::zeros_like(p).detach());
            delta_avg_.push_back(at::zeros_like(p).detach());
        }
    }
    void zero_grad() {
        for (at::Tensor& p : params_) {
            if (p.grad().defined()) p.mutable_grad().zero_();
        }
    }
    /// One update; with `update_rms`, the root mean square of each parameter's update.
    void step(std::vector<double>* update_rms = nullptr) {
        const c10::NoGradGuard no_grad;
        if (update_rms) update_rms->assign(params_.size(), 0.0);
        for (std::size_t i = 0; i < params_.size(); ++i) {
            const at::Tensor& g = params_[i].grad();
            if (!g.defined()) continue;
            // E[g^2] <- rho E[g^2] + (1 - rho) g^2; dx = RMS[dx] / RMS[g] g; E[dx^2] likewise.
            square_avg_[i].mul_(rho_).addcmul_(g, g, 1.0 - rho_);
            const at::Tensor delta =
                (delta_avg_[i] + eps_).sqrt_().div_((square_avg_[i] + eps_).sqrt_()).mul_(g);
            delta_avg_[i].mul_(rho_).addcmul_(delta, delta, 1.0 - rho_);
            params_[i].sub_(delta, lr_);
            if (update_rms) (*update_rms)[i] = lr_ * rms(delta);
        }
    }
    static double rms(const at::Tensor& t) { return (t * t).mean().sqrt().item<double>(); }

  private:
    std::vector<at::Tensor> params_, square_avg_, delta_avg_;
    double rho_, eps_, lr_;
};

void check_frames(const std::vector<cv::Mat>& frames, const Architecture& arch) {
    const int multiple = arch.train_multiple_px();
    if (frames.size() < 2) {
        throw std::invalid_argument("training needs at least 2 frames (one is held out), got " +
                                    std::to_string(frames.size()));
    }
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const cv::Mat& f = frames[i];
        if (f.type() != CV_32FC(arch.channels)) {
            throw std::invalid_argument("frame " + std::to_string(i) + " has " +
                                        std::to_string(f.channels()) + " channel(s) of depth " +
                                        std::to_string(f.depth()) + "; the network takes " +
                                        std::to_string(arch.channels) + " float channels");
        }
        if (f.rows < multiple || f.cols < multiple) {
            throw std::invalid_argument("frame " + std::to_string(i) + " is " +
                                        std::to_string(f.cols) + "x" + std::to_string(f.rows) +
                                        ", smaller than the network's " + std::to_string(multiple) +
                                        "x" + std::to_string(multiple));
        }
        if (!f.isContinuous()) {
            throw std::invalid_argument("frame " + std::to_string(i) +
                                        " is not continuous in memory (clone the view)");
        }
        if (f.size() != frames[0].size()) {
            throw std::invalid_argument("frame " + std::to_string(i) + " is " +
                                        std::to_string(f.cols) + "x" + std::to_string(f.rows) +
                                        ", frame 0 " + std::to_string(frames[0].cols) + "x" +
                                        std::to_string(frames[0].rows));
        }
    }
}

/// The frame's top-left part with sides a multiple of `multiple`, as a [1, C, H, W] view of the
/// frame's own memory (no copy: 400 frames of 640x480x4 floats are 2 GB already). Crops and
/// batches made from it are copies; the frames outlive training.
at::Tensor view_of(const cv::Mat& frame, int multiple) {
    CV_Assert(frame.isContinuous() && frame.depth() == CV_32F);  // checked by check_frames
    const at::Tensor hwc = at::from_blob(const_cast<float*>(frame.ptr<float>()),
                                         {frame.rows, frame.cols, frame.channels()}, at::kFloat);
    return hwc.narrow(0, 0, frame.rows / multiple * multiple)
        .narrow(1, 0, frame.cols / multiple * multiple)
        .permute({2, 0, 1})
        .unsqueeze(0);
}

/// Appends one StepStats per convolution layer; `update` is AdaDelta's per parameter, in the
/// order of Impl::parameters() (weight, bias, decoder bias of every layer).
void record_step(const ConvAutoencoder::Impl& net, const std::vector<double>& update, int step,
                 std::vector<StepStats>& out) {
    const c10::NoGradGuard no_grad;
    auto rms = [](const at::Tensor& t) { return (t * t).mean().sqrt().item<double>(); };
    std::size_t i = 0;
    for (std::size_t s = 0; s < net.stacks.size(); ++s) {
        for (std::size_t k = 0; k < net.stacks[s].size(); ++k, i += 3) {
            const at::Tensor& w = net.stacks[s][k].weight;
            StepStats st;
            st.step = step;
            st.stack = static_cast<int>(s);
            st.conv = static_cast<int>(k);
            st.weight_rms = rms(w);
            st.grad_rms = w.grad().defined() ? rms(w.grad()) : 0.0;
            st.update_rms = i < update.size() ? update[i] : 0.0;
            out.push_back(st);
        }
    }
}

double test_loss(const ConvAutoencoder::Impl& net, const std::vector<at::Tensor>& inputs,
                 const at::Tensor& weights) {
    const c10::NoGradGuard no_grad;
    double sum = 0.0;
    for (const at::Tensor& view : inputs) {
        const at::Tensor x = view.contiguous();  // one frame at a time, in the usual layout
        sum += weighted_loss(net.forward(x), x, weights).item<double>();
    }
    return sum / static_cast<double>(inputs.size());
}

}  // namespace

TrainResult train(const std::vector<cv::Mat>& frames, const Architecture& architecture,
                  const TrainingConfig& config,
                  const std::function<void(const EpochReport&)>& on_epoch) {
    architecture.validate();
    config.validate();
    check_frames(frames, architecture);
    const int multiple = architecture.train_multiple_px();
    if (config.crop_px % multiple != 0) {
        throw std::invalid_argument("TrainingConfig.crop_px must be a multiple of " +
                                    std::to_string(multiple) + " (the network's poolings)");
    }
    const auto start = std::chrono::steady_clock::now();
    set_threads(config.threads);  // one thread: the same seed gives the same weights

    TrainResult result{
        ConvAutoencoder(architecture, config.seed), {}, 0, 0.0, false, {}, {}, 0.0, {}};
    ConvAutoencoder::Impl& net = result.network.impl();
    std::mt19937_64 rng(config.seed);

    // Zeltner 3.2.2: "split up into two separate sets: A training set and a test set".
    std::vector<int> order(frames.size());
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng);
    const auto n_test = std::clamp<std::size_t>(
        static_cast<std::size_t>(
            std::lround(config.test_fraction * static_cast<double>(frames.size()))),
        1, frames.size() - 1);
    result.test_frames.assign(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(n_test));
    result.train_frames.assign(order.begin() + static_cast<std::ptrdiff_t>(n_test), order.end());
    std::sort(result.test_frames.begin(), result.test_frames.end());
    std::sort(result.train_frames.begin(), result.train_frames.end());

    std::vector<at::Tensor> train_inputs, test_inputs;
    for (const int i : result.train_frames) train_inputs.push_back(view_of(frames[i], multiple));
    for (const int i : result.test_frames) test_inputs.push_back(view_of(frames[i], multiple));
    const auto rows = static_cast<int>(train_inputs[0].size(2));
    const auto cols = static_cast<int>(train_inputs[0].size(3));
    const int crop_h = config.crop_px == 0 ? rows : std::min(config.crop_px, rows);
    const int crop_w = config.crop_px == 0 ? cols : std::min(config.crop_px, cols);
    const int crops = config.crop_px == 0 ? 1 : config.crops_per_frame;

    // Zeltner 4.1.1: the depth error weighted 10x (channel 3: B, G, R, depth, IR).
    at::Tensor weights = at::ones({1, architecture.channels, 1, 1}, at::kFloat);
    weights.select(1, 3).fill_(config.depth_weight);

    if (config.output_bias_at_mean) {
        // The channel means of the training frames (output_bias_at_mean, our choice).
        const c10::NoGradGuard no_grad;
        at::Tensor sum = at::zeros({architecture.channels}, at::kFloat);
        for (const at::Tensor& v : train_inputs) sum += v.mean(at::IntArrayRef{0, 2, 3});
        net.stacks[0][0].decoder_bias.copy_(sum / static_cast<double>(train_inputs.size()));
    }
    result.initial_test_loss = test_loss(net, test_inputs, weights);
    AdaDelta solver(net.parameters(), config.adadelta_rho, config.adadelta_eps,
                    config.learning_rate);
    std::vector<at::Tensor> best;
    int layers = 0, steps = 0;
    for (const int n : architecture.convs_per_stack) layers += n;
    double best_loss = HUGE_VAL;
    int since_best = 0;
    for (int epoch = 1; epoch <= config.max_epochs; ++epoch) {
        // Zeltner 3.2.2: "The order of the training data is randomized each epoch".
        struct Crop {
            std::size_t frame;
            int y, x;
        };
        std::vector<Crop> plan;
        for (std::size_t f = 0; f < train_inputs.size(); ++f) {
            for (int k = 0; k < crops; ++k) {
                // Crop corners on the pooling grid, so that max pooling sees the same blocks.
                const int y = static_cast<int>(rng() % static_cast<std::uint64_t>(
                                                           (rows - crop_h) / multiple + 1)) *
                              multiple;
                const int x = static_cast<int>(rng() % static_cast<std::uint64_t>(
                                                           (cols - crop_w) / multiple + 1)) *
                              multiple;
                plan.push_back({f, y, x});
            }
        }
        std::shuffle(plan.begin(), plan.end(), rng);
        double loss_sum = 0.0;
        int batches = 0;
        for (std::size_t b = 0; b < plan.size(); b += static_cast<std::size_t>(config.batch_size)) {
            std::vector<at::Tensor> parts;
            for (std::size_t k = b;
                 k < std::min(plan.size(), b + static_cast<std::size_t>(config.batch_size)); ++k) {
                parts.push_back(train_inputs[plan[k].frame]
                                    .narrow(2, plan[k].y, crop_h)
                                    .narrow(3, plan[k].x, crop_w));
            }
            const at::Tensor batch = at::cat(parts, 0);
            // Zeltner 3.2.2: dropout noise before the first convolution; the target is the
            // clean input, so the network learns to fill in what is missing.
            const at::Tensor noisy =
                config.input_dropout > 0.0 ? at::dropout(batch, config.input_dropout, true) : batch;
            solver.zero_grad();
            const at::Tensor loss = weighted_loss(net.forward(noisy), batch, weights);
            // caffe's EuclideanLoss scale (per_image_loss): the per-value mean times the values
            // of one crop, i.e. 1/(2 batch) of the sum; the reported loss stays per value.
            const double scale =
                config.per_image_loss ? static_cast<double>(batch[0].numel()) : 1.0;
            (scale == 1.0 ? loss : loss * scale).backward();
            if (static_cast<int>(result.first_steps.size()) < kDiagnosticSteps * layers) {
                std::vector<double> update;
                solver.step(&update);
                record_step(net, update, steps + 1, result.first_steps);
            } else {
                solver.step();
            }
            ++steps;
            loss_sum += loss.item<double>();
            ++batches;
        }
        EpochReport report;
        report.epoch = epoch;
        report.train_loss = loss_sum / std::max(1, batches);
        report.test_loss = test_loss(net, test_inputs, weights);
        if (!std::isfinite(report.train_loss) || !std::isfinite(report.test_loss)) {
            throw std::invalid_argument("training diverged (a loss is not finite) in epoch " +
                                        std::to_string(epoch) + "; lower the learning rate");
        }
        report.best = report.test_loss < best_loss;
        if (report.best) {
            best_loss = report.test_loss;
            result.best_epoch = epoch;
            since_best = 0;
            best.clear();
            for (const at::Tensor& p : net.parameters()) best.push_back(p.detach().clone());
        } else {
            ++since_best;
        }
        result.epochs.push_back(report);
        if (on_epoch) on_epoch(report);
        if (since_best >= config.patience) {
            result.stopped_early = epoch < config.max_epochs;
            break;
        }
    }
    {
        // Zeltner 4.1.2: "the weights which produced the lowest test scores".
        const c10::NoGradGuard no_grad;
        const std::vector<at::Tensor> params = net.parameters();
        for (std::size_t i = 0; i < params.size(); ++i) params[i].copy_(best[i]);
    }
    result.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

}  // namespace monoscan::autoencoder

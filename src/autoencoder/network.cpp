// The network of autoencoder.hpp: its tensors, the encoder and the tied decoder (Zeltner 3.2.2).

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <ATen/Context.h>
#include <ATen/Parallel.h>
#include <ATen/TensorOperators.h>
#include <ATen/core/Tensor.h>
#include <ATen/ops/conv2d.h>
#include <ATen/ops/empty.h>
#include <ATen/ops/flip.h>
#include <ATen/ops/max_pool2d_with_indices.h>
#include <ATen/ops/max_unpool2d.h>
#include <ATen/ops/randn.h>
#include <ATen/ops/zeros.h>
#include <c10/core/GradMode.h>
#include <opencv2/core.hpp>

#include "autoencoder/autoencoder.hpp"
#include "autoencoder/network_impl.hpp"

namespace monoscan::autoencoder {

Architecture Architecture::thesis(int channels) {
    Architecture a;
    a.channels = channels;
    a.convs_per_stack = {2, 3, 3, 3};  // Zeltner 3.2.2: "The first stack has only two"
    a.filters = {64, 64, 256, 512};    // Zeltner 3.2.2
    return a;
}

int Architecture::cell_px() const { return 1 << (static_cast<int>(convs_per_stack.size()) - 1); }

int Architecture::train_multiple_px() const {
    const int poolings = static_cast<int>(convs_per_stack.size()) - (pool_last_stack ? 0 : 1);
    return 1 << poolings;
}

void Architecture::validate() const {
    if (channels != 4 && channels != 5) {
        throw std::invalid_argument(
            "Architecture.channels must be 4 (colour, depth) or 5 (+IR), got " +
            std::to_string(channels));
    }
    if (convs_per_stack.empty() || convs_per_stack.size() > 6) {
        throw std::invalid_argument("Architecture.convs_per_stack must list 1 to 6 stacks");
    }
    if (filters.size() != convs_per_stack.size()) {
        throw std::invalid_argument("Architecture.filters must list one count per stack");
    }
    for (const int n : convs_per_stack) {
        if (n < 1 || n > 8)
            throw std::invalid_argument("Architecture.convs_per_stack: 1 to 8 each");
    }
    for (const int f : filters) {
        if (f < 1 || f > 4096) throw std::invalid_argument("Architecture.filters: 1 to 4096 each");
    }
}

bool keep_freed_memory() {
#if defined(__GLIBC__)
    // 32 MB is the largest mmap threshold mallopt takes on 64-bit glibc; the default network's
    // largest activation (8 x 640 x 480 floats, 9.8 MB) and its pooling indices lie below it.
    const bool mmap_ok = mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024) == 1;
    const bool trim_ok = mallopt(M_TRIM_THRESHOLD, 512 * 1024 * 1024) == 1;
    return mmap_ok && trim_ok;
#else
    return false;
#endif
}

void set_threads(int threads) {
    if (threads < 1) throw std::invalid_argument("set_threads: threads must be >= 1");
    at::set_num_threads(threads);
}

// ---- the tensors ---------------------------------------------------------------------------

std::vector<at::Tensor> ConvAutoencoder::Impl::parameters() const {
    std::vector<at::Tensor> all;
    for (const auto& stack : stacks) {
        for (const Layer& l : stack) {
            all.push_back(l.weight);
            all.push_back(l.bias);
            all.push_back(l.decoder_bias);
        }
    }
    return all;
}

at::Tensor ConvAutoencoder::Impl::to_tensor(const cv::Mat& prepared, int multiple) const {
    if (prepared.depth() != CV_32F || prepared.channels() != arch.channels) {
        throw std::invalid_argument("the network takes " + std::to_string(arch.channels) +
                                    "-channel float input, got " +
                                    std::to_string(prepared.channels()) + " channel(s) of depth " +
                                    std::to_string(prepared.depth()));
    }
    const int rows = prepared.rows / multiple * multiple;
    const int cols = prepared.cols / multiple * multiple;
    if (rows == 0 || cols == 0) {
        throw std::invalid_argument("a " + std::to_string(prepared.cols) + "x" +
                                    std::to_string(prepared.rows) +
                                    " input is smaller than the network's " +
                                    std::to_string(multiple) + "x" + std::to_string(multiple));
    }
    const cv::Mat part = prepared(cv::Rect(0, 0, cols, rows));
    at::Tensor t = at::empty({1, arch.channels, rows, cols}, at::kFloat);
    float* base = t.data_ptr<float>();
    for (int c = 0; c < arch.channels; ++c) {
        // Each channel plane of the tensor as a cv::Mat, filled in place.
        cv::Mat plane(
            rows, cols, CV_32F,
            base + static_cast<std::ptrdiff_t>(c) * rows * static_cast<std::ptrdiff_t>(cols));
        cv::extractChannel(part, plane, c);
    }
    return t;
}

at::Tensor ConvAutoencoder::Impl::encode(const at::Tensor& input) const {
    at::Tensor x = input;
    for (std::size_t s = 0; s < stacks.size(); ++s) {
        // Zeltner 3.2.2: "3x3 input window, a stride 1 and padding of 1", each conv + ReLU.
        // ReLU in place on the convolution's fresh output: one activation buffer per layer
        // instead of two (the pass is bound by fresh memory, docs/autoencoder.md "Speed").
        for (const Layer& l : stacks[s]) {
            x = at::conv2d(x, l.weight, l.bias, {1, 1}, {1, 1});
            x.relu_();
        }
        // Zeltner 4.1.3: the features are conv4_3 after ReLU, before the last pooling.
        // The same pooling as training's forward pass (its indices unused here).
        if (s + 1 < stacks.size()) x = std::get<0>(at::max_pool2d_with_indices(x, {2, 2}, {2, 2}));
    }
    return x;
}

at::Tensor ConvAutoencoder::Impl::forward(const at::Tensor& input) const {
    const std::size_t n = stacks.size();
    std::vector<at::Tensor> indices(n);
    std::vector<std::vector<std::int64_t>> sizes(n);
    at::Tensor x = input;
    for (std::size_t s = 0; s < n; ++s) {
        // In place is safe for autograd: the convolution's backward needs its input, not
        // its output, and relu_ keeps its result for its own backward.
        for (const Layer& l : stacks[s]) {
            x = at::conv2d(x, l.weight, l.bias, {1, 1}, {1, 1});
            x.relu_();
        }
        if (s + 1 < n || arch.pool_last_stack) {
            sizes[s] = {x.size(2), x.size(3)};
            auto [pooled, where] = at::max_pool2d_with_indices(x, {2, 2}, {2, 2});
            x = pooled;
            indices[s] = where;
        }
    }
    // Zeltner 3.2.2: "the convolutions are replaced by deconvolutions and the pooling layers
    // by upsampling layers. The corresponding convolution and deconvolution layers share their
    // filter banks": each stack backwards, unpooling to where the maxima were (SegNet [1]).
    for (std::size_t s = n; s-- > 0;) {
        if (indices[s].defined()) x = at::max_unpool2d(x, indices[s], sizes[s]);
        const auto& stack = stacks[s];
        for (std::size_t k = stack.size(); k-- > 0;) {
            // The transposed 3x3 convolution (stride 1, padding 1) is the convolution with the
            // same filters flipped and their in/out roles swapped; written so, because
            // libtorch's CPU conv_transpose2d made the full pass about 10x slower
            // (docs/autoencoder.md).
            const at::Tensor& w = stack[k].weight;
            x = at::conv2d(x, w.flip({2, 3}).transpose(0, 1), stack[k].decoder_bias, {1, 1},
                           {1, 1});
            // The last layer is linear: our choice (the thesis does not say), so the output
            // can reach 0 exactly and is not clipped below it by a dead ReLU.
            if (s != 0 || k != 0) x.relu_();
        }
    }
    return x;
}

at::Tensor weighted_loss(const at::Tensor& output, const at::Tensor& target,
                         const at::Tensor& channel_weights) {
    const at::Tensor d = output - target;
    return (d * d * channel_weights).mean() * 0.5;
}

cv::Mat to_mat(const at::Tensor& image) {
    const at::Tensor t = image.detach().contiguous();
    const int c = static_cast<int>(t.size(1)), rows = static_cast<int>(t.size(2)),
              cols = static_cast<int>(t.size(3));
    std::vector<cv::Mat> planes;
    const float* base = t.data_ptr<float>();
    for (int k = 0; k < c; ++k) {
        planes.emplace_back(rows, cols, CV_32F,
                            const_cast<float*>(base) + static_cast<std::ptrdiff_t>(k) * rows *
                                                           static_cast<std::ptrdiff_t>(cols));
    }
    cv::Mat out;
    cv::merge(planes, out);  // copies
    return out;
}

// ---- ConvAutoencoder -----------------------------------------------------------------------

ConvAutoencoder::ConvAutoencoder(const Architecture& architecture, std::uint64_t seed)
    : impl_(std::make_unique<Impl>()) {
    architecture.validate();
    impl_->arch = architecture;
    at::manual_seed(seed);
    int in = architecture.channels;
    for (std::size_t s = 0; s < architecture.convs_per_stack.size(); ++s) {
        std::vector<Impl::Layer> stack;
        const int out = architecture.filters[s];
        for (int k = 0; k < architecture.convs_per_stack[s]; ++k) {
            Impl::Layer l;
            // He initialisation for ReLU layers (our choice: the thesis does not name one).
            l.weight = at::randn({out, in, 3, 3}, at::kFloat) * std::sqrt(2.0 / (in * 9.0));
            l.bias = at::zeros({out}, at::kFloat);
            l.decoder_bias = at::zeros({in}, at::kFloat);
            for (at::Tensor* t : {&l.weight, &l.bias, &l.decoder_bias}) t->requires_grad_(true);
            stack.push_back(std::move(l));
            in = out;
        }
        impl_->stacks.push_back(std::move(stack));
    }
}

ConvAutoencoder::~ConvAutoencoder() = default;
ConvAutoencoder::ConvAutoencoder(ConvAutoencoder&&) noexcept = default;
ConvAutoencoder& ConvAutoencoder::operator=(ConvAutoencoder&&) noexcept = default;

int ConvAutoencoder::channels() const { return impl_->arch.channels; }
int ConvAutoencoder::dim() const { return impl_->arch.feature_dim(); }
int ConvAutoencoder::cell_px() const { return impl_->arch.cell_px(); }
const Architecture& ConvAutoencoder::architecture() const { return impl_->arch; }

cluster::FeatureMap ConvAutoencoder::encode(const cv::Mat& prepared) const {
    const c10::NoGradGuard no_grad;
    const int cell = cell_px();
    const at::Tensor features =
        impl_->encode(impl_->to_tensor(prepared, cell)).permute({0, 2, 3, 1}).contiguous();
    cluster::FeatureMap map(static_cast<int>(features.size(1)), static_cast<int>(features.size(2)),
                            dim(), cell);
    // [1, rows, cols, dim] is the FeatureMap's cell-major order.
    std::memcpy(map.values.data(), features.data_ptr<float>(), map.values.size() * sizeof(float));
    return map;
}

cv::Mat ConvAutoencoder::reconstruct(const cv::Mat& prepared) const {
    const c10::NoGradGuard no_grad;
    return to_mat(impl_->forward(impl_->to_tensor(prepared, impl_->arch.train_multiple_px())));
}

std::vector<float> ConvAutoencoder::parameters() const {
    std::vector<float> all;
    for (const at::Tensor& p : impl_->parameters()) {
        const at::Tensor c = p.detach().contiguous();
        const float* v = c.data_ptr<float>();
        all.insert(all.end(), v, v + c.numel());
    }
    return all;
}

ChannelErrors reconstruction_errors(const ConvAutoencoder& network, const cv::Mat& prepared) {
    const cv::Mat out = network.reconstruct(prepared);
    const cv::Mat in = prepared(cv::Rect(0, 0, out.cols, out.rows));
    std::vector<cv::Mat> a, b;
    cv::split(in, a);
    cv::split(out, b);
    ChannelErrors e;
    const double n = static_cast<double>(out.rows) * out.cols;
    for (std::size_t c = 0; c < a.size(); ++c) {
        const double norm = cv::norm(a[c], b[c], cv::NORM_L2);
        e.rmse.push_back(norm / std::sqrt(n));
        e.half_sse.push_back(0.5 * norm * norm);  // caffe's EuclideanLoss of one image
        cv::Scalar mean, sd;
        cv::meanStdDev(a[c], mean, sd);
        e.stddev.push_back(sd[0]);
    }
    return e;
}

}  // namespace monoscan::autoencoder

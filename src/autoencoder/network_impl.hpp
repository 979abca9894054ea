#pragma once
// The autoencoder's tensors (private to the module: the only header with libtorch in it). The
// narrow ATen headers, not <torch/torch.h>: each translation unit with the latter costs 20 s.

#include <vector>

#include <ATen/core/Tensor.h>
#include <opencv2/core/mat.hpp>

#include "autoencoder/autoencoder.hpp"

namespace monoscan::autoencoder {

struct ConvAutoencoder::Impl {
    /// One 3x3 convolution and, tied to it, the decoder's transposed convolution: the same
    /// filter bank, its own bias (the transposed pass has the layer's input channels).
    struct Layer {
        at::Tensor weight;        ///< [out, in, 3, 3]
        at::Tensor bias;          ///< [out]
        at::Tensor decoder_bias;  ///< [in]
    };
    Architecture arch;
    std::vector<std::vector<Layer>> stacks;

    /// Every trainable tensor (handles sharing storage with the layers), in a fixed order.
    [[nodiscard]] std::vector<at::Tensor> parameters() const;
    /// The frame's top-left part with sides a multiple of `multiple`, as [1, C, H, W]. Throws
    /// std::invalid_argument on the wrong type or a frame smaller than `multiple`.
    [[nodiscard]] at::Tensor to_tensor(const cv::Mat& prepared, int multiple) const;
    /// Encoder: [B, C, H, W] -> [B, D, H / cell, W / cell], the last convolution after ReLU.
    [[nodiscard]] at::Tensor encode(const at::Tensor& input) const;
    /// Encoder and decoder: the reconstruction of `input`, whose sides are multiples of
    /// train_multiple_px().
    [[nodiscard]] at::Tensor forward(const at::Tensor& input) const;
};

/// Zeltner (3.1) with the per-channel weights: 1/2 of the weighted squared error, averaged
/// over the values (so the loss does not grow with the crop size).
[[nodiscard]] at::Tensor weighted_loss(const at::Tensor& output, const at::Tensor& target,
                                       const at::Tensor& channel_weights);

/// [1, C, H, W] -> CV_32FC(C).
[[nodiscard]] cv::Mat to_mat(const at::Tensor& image);

}  // namespace monoscan::autoencoder

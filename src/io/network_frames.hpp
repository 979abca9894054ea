#pragma once
// A dataset's frames as the terrain network's input (Zeltner 3.2.2), one way for training the
// autoencoder and for clustering: colour, depth in millimetres and, where the dataset has it,
// infrared; the common field of view from dataset.yaml's colour_fov.

#include <opencv2/core.hpp>

#include "cluster/network_input.hpp"
#include "io/dataset.hpp"

namespace monoscan::io {

/// 5 when every frame of [first, last) has an infrared image, 4 when none has (real RGB-D).
/// Throws monoscan::Error naming frames.csv and the line of a frame without depth, or when only
/// some frames have infrared.
int network_channels(const Dataset& dataset, int first, int last);

/// The crop to the colour camera's field of view (the whole image without colour_fov).
/// Throws monoscan::Error naming dataset.yaml when colour_fov lies outside the image.
cluster::NetworkInputConfig network_input_config(const Dataset& dataset);

/// The frame's colour, depth converted to millimetres, and infrared (empty when the frame has
/// none). Throws monoscan::Error naming frames.csv and the line when it has no depth.
cluster::RgbdIrImages load_network_images(const Dataset& dataset, const FrameRecord& frame);

}  // namespace monoscan::io

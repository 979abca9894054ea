#pragma once
// Input preparation for the terrain network (Zeltner 3.2.2): crop colour, depth and infrared to
// their lowest common field of view, then turn the integer images into one floating-point blob
// with every channel in [0, 1].

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

namespace monoscan::cluster {

struct RgbdIrImages {
    cv::Mat colour;    ///< CV_8UC3, BGR
    cv::Mat depth_mm;  ///< CV_16UC1, millimetres, 0 = no reading; same size as colour
    cv::Mat infrared;  ///< CV_16UC1, same size as colour, or empty (real RGB-D without IR)
};

struct NetworkInputConfig {
    /// Zeltner 3.2.2: "we only expect raw values of 0 mm to 4000 mm"; farther (or misread) depth
    /// is set to 0 and the rest scaled by 1/4000 instead of 1/65536.
    int max_depth_mm = 4000;
    /// The common field of view in the images' pixels; empty = the whole image (the images
    /// were registered to one grid before, as the simulator writes them).
    cv::Rect common_fov;
    void validate() const;
};

/// CV_32FC5 (B, G, R, depth, IR) or CV_32FC4 when there is no infrared, every value in [0, 1].
/// Throws std::invalid_argument naming the image whose type or size is wrong.
[[nodiscard]] cv::Mat prepare_network_input(const RgbdIrImages& images,
                                            const NetworkInputConfig& config = {});

}  // namespace monoscan::cluster

#pragma once
// Image files of a dataset: colour frames, traversability masks and depth images, read with
// checks of size and pixel type so that a wrong file fails with one line naming it.
//
// Every reader throws monoscan::Error(path, 0, "...") when the file is missing, cannot be
// decoded, has the wrong pixel type or is not `expected_width` x `expected_height` pixels
// (pass 0 for either to accept any size).

#include <cstdint>
#include <filesystem>

#include <opencv2/core/mat.hpp>

#include "core/mask.hpp"

namespace monoscan::io {

/// The image limit: no side above this many pixels (a 16384 x 16384 colour frame is 800 MB).
inline constexpr std::uint32_t kMaxImageSide = 16384;

/// Any image as stored in the file (cv::IMREAD_UNCHANGED), for callers that check the type
/// themselves. The file's signature (PNG, JPEG, BMP, TIFF, PNM) and a PNG's size are checked
/// before the decoder runs, so files that are not images fail with one line; a PNG cut short
/// after its header can still make libpng print its own line first.
cv::Mat read_image_unchanged(const std::filesystem::path& path);

/// A colour image as 8-bit BGR (CV_8UC3). Greyscale files are expanded to three channels,
/// 16-bit files are rejected (they are depth images, not photographs).
cv::Mat read_color_image(const std::filesystem::path& path, int expected_width = 0,
                         int expected_height = 0);

/// A traversability mask (255 traversable, 0 obstacle, 128 unknown). The file must be 8-bit,
/// single-channel or colour with equal channels. Values are snapped to the three labels so that
/// JPEG noise or anti-aliased edges survive: >= 192 -> 255, <= 64 -> 0, anything else -> 128.
Mask read_mask(const std::filesystem::path& path, int expected_width = 0, int expected_height = 0);
/// Writes the mask as an 8-bit greyscale PNG (or the format the extension names), atomically.
void write_mask(const std::filesystem::path& path, const Mask& mask);

/// A depth image as 16-bit single-channel (CV_16UC1), units as the dataset's depth_scale_m;
/// 0 means no reading. 8-bit or multi-channel files are rejected.
cv::Mat read_depth(const std::filesystem::path& path, int expected_width = 0,
                   int expected_height = 0);
/// Writes a CV_16UC1 image as 16-bit PNG, atomically. Throws std::invalid_argument for any
/// other pixel type.
void write_depth(const std::filesystem::path& path, const cv::Mat& depth);

/// The label a raw mask value stands for (the snapping rule of read_mask).
std::uint8_t snap_mask_value(std::uint8_t value);

/// Copies a Mask into a CV_8UC1 image of the same size.
cv::Mat mask_to_mat(const Mask& mask);
/// Copies a CV_8UC1 image into a Mask, snapping values as read_mask does. Throws
/// std::invalid_argument for any other pixel type.
Mask mat_to_mask(const cv::Mat& image);

}  // namespace monoscan::io

#pragma once
// The RGB-D + infrared sensor of the terrain-classification robot (Zeltner 3.1.2, 3.2.4) on top
// of a rendered frame: the colour camera's smaller field of view, per-pixel traversability
// truth from the materials, and the depth image with the robot's fan blowing on vegetation.

#include <cstdint>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include "sim/world.hpp"

namespace monoscan::sim {

/// The colour camera's field of view inside an image of `size` (RgbdIrSensor's margins): the
/// `common_fov` of cluster::NetworkInputConfig.
[[nodiscard]] cv::Rect colour_fov(const RgbdIrSensor& sensor, cv::Size size);

/// Sets the pixels of a CV_8UC3 image outside `fov` to black (no colour data there).
void black_outside(cv::Mat& image, const cv::Rect& fov);

/// Per-pixel traversability truth from a material image (RenderedFrame::material): 255 where
/// the surface is the floor or vegetation (grass is traversable), 0 on any other material,
/// 128 where nothing is seen. CV_8UC1.
[[nodiscard]] cv::Mat traversable_truth(const cv::Mat& material, const World& world);

/// The depth image taken a moment later with the fan on: vegetation pixels move along the view
/// by up to RgbdIrSensor::fan_sway_m, falling off as exp(-distance / fan_falloff_m) with the
/// distance from the fan (mounted at the camera, blowing along its axis), in patches of
/// fan_patch_px that move independently (leaves and stalks); every reading gets fresh sensor
/// noise (the Kinect model of the renderer). Rigid materials move only by that noise. Holes
/// stay holes. Deterministic for equal arguments.
[[nodiscard]] cv::Mat fan_depth(const cv::Mat& depth_mm, const cv::Mat& material,
                                const World& world, const RgbdIrSensor& sensor, std::uint64_t seed);

}  // namespace monoscan::sim

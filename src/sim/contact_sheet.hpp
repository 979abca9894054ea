#pragma once
// Pictures of what the simulator renders: a frame with its ground truth overlaid (obstacle
// pixels tinted red, the boundary row drawn green) and a grid of such frames.

#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "sim/renderer.hpp"

namespace monoscan::sim {

/// The frame's image with obstacle pixels tinted red and the boundary row marked green. For an
/// omnidirectional frame pass its ring (Renderer::omni_ring()): the boundary of each panorama
/// column is marked where it lies on the ring.
cv::Mat overlay_truth(const RenderedFrame& frame,
                      const std::optional<camera::OmniConfig>& ring = std::nullopt);

/// A grid of overlay_truth() images, `columns` wide, each scaled by `scale`; above each, the
/// plain image and the overlay side by side when `pairs` is true. captions[i] (when given),
/// e.g. "frame 12, stamp 6.000 s", is written on a dark strip at the bottom left of tile i.
cv::Mat contact_sheet(const std::vector<RenderedFrame>& frames, int columns, double scale,
                      bool pairs = true,
                      const std::optional<camera::OmniConfig>& ring = std::nullopt,
                      const std::vector<std::string>& captions = {});

}  // namespace monoscan::sim

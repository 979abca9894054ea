#pragma once
// The first mask `monoscan label` offers for correction: the flood-fill floor segmentation
// (Taylor et al. 5), or with a model the model's own boundary (every column below it floor,
// above it obstacle). Both need the camera: the flood fill for its horizon, the model for its
// geometry and image size.

#include <filesystem>
#include <memory>
#include <mutex>
#include <string>

#include <opencv2/core.hpp>

#include "core/camera_model.hpp"
#include "core/mask.hpp"

namespace monoscan::pipeline {
class PixelLaserScanner;
}

namespace monoscan::cli {

class LabelSuggester {
  public:
    /// Reads the camera YAML and, when `model` is not empty, the model file, and checks that
    /// they fit together. Throws monoscan::Error naming the file that is wrong.
    LabelSuggester(const std::filesystem::path& camera, const std::filesystem::path& model);
    ~LabelSuggester();

    /// "flood" or "model"
    const std::string& method() const { return method_; }
    /// The suggestion for one BGR image. Throws std::invalid_argument when the image is not of
    /// the camera's size. Safe to call from several threads (one at a time inside).
    Mask suggest(const cv::Mat& bgr);

  private:
    CameraModel camera_;
    std::string method_;
    std::unique_ptr<pipeline::PixelLaserScanner> scanner_;
    std::mutex busy_;
};

}  // namespace monoscan::cli

#include "label_suggestion.hpp"

#include <stdexcept>
#include <string>

#include "core/error.hpp"
#include "io/camera_yaml.hpp"
#include "io/pixellaser_model.hpp"
#include "pipeline/pixellaser.hpp"
#include "segment/flood_fill_floor.hpp"
#include "segment/mask_boundary.hpp"

namespace monoscan::cli {

LabelSuggester::LabelSuggester(const std::filesystem::path& camera,
                               const std::filesystem::path& model)
    : camera_(io::read_camera_yaml(camera)), method_(model.empty() ? "flood" : "model") {
    try {
        camera_.validate();
        if (model.empty()) {
            (void)segment::FloodFillFloor({}, camera_);  // checks the camera sees floor
            return;
        }
    } catch (const std::invalid_argument& e) {
        throw Error(camera.string(), 0, e.what());
    }
    pipeline::PixelLaserModel m = io::load_pixellaser_model(model);
    if (m.image_width != 0 && (m.image_width != camera_.width || m.image_height != camera_.height))
        throw Error(model.string(), 0,
                    "model was trained on " + std::to_string(m.image_width) + "x" +
                        std::to_string(m.image_height) + " images, the camera is " +
                        std::to_string(camera_.width) + "x" + std::to_string(camera_.height));
    m.config.search.columns = 0;  // a boundary in every column: a whole mask
    try {
        scanner_ = std::make_unique<pipeline::PixelLaserScanner>(m, camera_);
    } catch (const std::invalid_argument& e) {
        throw Error(camera.string(), 0, e.what());
    }
}

LabelSuggester::~LabelSuggester() = default;

Mask LabelSuggester::suggest(const cv::Mat& bgr) {
    if (bgr.cols != camera_.width || bgr.rows != camera_.height)
        throw std::invalid_argument(
            "the image is " + std::to_string(bgr.cols) + "x" + std::to_string(bgr.rows) +
            ", the camera " + std::to_string(camera_.width) + "x" + std::to_string(camera_.height));
    const std::lock_guard lock(busy_);
    if (!scanner_) {
        // A fresh segmenter per image: its seed colour is learned from this image's own floor
        // patch, not carried over from images that may show another floor.
        segment::FloodFillFloor flood({}, camera_);
        return flood.segment(bgr).floor;
    }
    const auto& result = scanner_->scan(bgr, 0.0);
    return segment::mask_from_boundary(result.boundary.columns, result.boundary.rows, camera_.width,
                                       camera_.height);
}

}  // namespace monoscan::cli

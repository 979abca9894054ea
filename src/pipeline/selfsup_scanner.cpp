#include "pipeline/selfsup_scanner.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "segment/mask_boundary.hpp"

namespace monoscan::pipeline {

const char* to_string(SelfSupOutput output) {
    switch (output) {
        case SelfSupOutput::kColour:
            return "colour";
        case SelfSupOutput::kTexture:
            return "texture";
        case SelfSupOutput::kFused:
            break;
    }
    return "fused";
}

SelfSupOutput parse_selfsup_output(const std::string& text) {
    if (text == "colour") return SelfSupOutput::kColour;
    if (text == "texture") return SelfSupOutput::kTexture;
    if (text == "fused") return SelfSupOutput::kFused;
    throw std::invalid_argument("classifier must be colour, texture or fused, not '" + text + "'");
}

SelfSupScan scan_from_probability(const cv::Mat& probability, const scan::BeamLayout& layout,
                                  const CameraModel& camera, const scan::ScanConfig& config,
                                  double stamp) {
    if (probability.type() != CV_32FC1 || probability.cols != camera.width ||
        probability.rows != camera.height)
        throw std::invalid_argument("I_p must be CV_32FC1 of the camera's size");
    const std::vector<float> rows = segment::boundary_from_probability(probability, 0.5f);
    segment::Boundary b;
    b.columns = layout.columns;
    for (const int c : b.columns) b.rows.push_back(rows[static_cast<std::size_t>(c)]);
    b.raw_rows = b.rows;
    SelfSupScan out;
    out.scan = scan::boundary_to_scan(b, layout, camera, config, stamp);
    for (std::size_t i = 0; i < b.columns.size(); ++i) {
        if (!std::isnan(b.rows[i])) continue;
        const int c = b.columns[i];
        for (int v = probability.rows - 1; v >= 0; --v) {
            const float p = probability.at<float>(v, c);
            if (std::isnan(p)) {
                out.scan.ranges[i] = std::numeric_limits<float>::quiet_NaN();
                if (!out.scan.sigmas.empty())
                    out.scan.sigmas[i] = std::numeric_limits<float>::quiet_NaN();
                break;
            }
            if (p < 0.5f) break;
        }
    }
    out.columns = std::move(b.columns);
    out.rows = std::move(b.rows);
    return out;
}

SelfSupScanner::SelfSupScanner(const classify::FusedModelParts& model,
                               const classify::FusedConfig& config, SelfSupOutput output,
                               const CameraModel& camera, const scan::ScanConfig& scan_config,
                               int beams)
    : model_(config), output_(output), camera_(camera), scan_config_(scan_config) {
    scan_config_.validate();
    model_.restore(model);
    if (model.texture.grid.width != camera.width || model.texture.grid.height != camera.height)
        throw std::invalid_argument(
            "the model was trained on " + std::to_string(model.texture.grid.width) + "x" +
            std::to_string(model.texture.grid.height) + " images, the camera's are " +
            std::to_string(camera.width) + "x" + std::to_string(camera.height));
    layout_ = scan::beam_columns(camera, beams, 16);
}

SelfSupScanner::Result SelfSupScanner::scan(const cv::Mat& bgr, double stamp) {
    if (bgr.type() != CV_8UC3 || bgr.cols != camera_.width || bgr.rows != camera_.height)
        throw std::invalid_argument("selfsup: the frame must be CV_8UC3 of the camera's size");
    Result r;
    model_.classify_all(bgr, r.images);
    r.probability = output_ == SelfSupOutput::kColour    ? r.images.colour
                    : output_ == SelfSupOutput::kTexture ? r.images.texture
                                                         : r.images.relaxed;
    r.scan = scan_from_probability(r.probability, layout_, camera_, scan_config_, stamp);
    return r;
}

void SelfSupPixelScores::add_stages(const classify::FusedOutput& images, const Mask& truth) {
    colour.add(images.colour, truth);
    texture.add(images.texture, truth);
    mean.add(images.mean, truth);
    combined.add(images.relaxed, truth);
}

void SelfSupPixelScores::add(const SelfSupScanner::Result& r, const Mask& truth) {
    add_stages(r.images, truth);
    output.add(r.probability, truth);
}

}  // namespace monoscan::pipeline

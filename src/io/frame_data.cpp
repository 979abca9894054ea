#include "io/frame_data.hpp"

#include <string>

#include "core/error.hpp"
#include "io/images.hpp"

namespace monoscan::io {

cv::Mat load_frame_image(const Dataset& dataset, const FrameRecord& frame) {
    const CameraModel& c = dataset.info.camera;
    return read_color_image(dataset.resolve(frame.image), c.width, c.height);
}

std::optional<Mask> load_frame_mask(const Dataset& dataset, const FrameRecord& frame) {
    if (frame.mask.empty()) return std::nullopt;
    const CameraModel& c = dataset.info.camera;
    return read_mask(dataset.resolve(frame.mask), c.width, c.height);
}

std::optional<cv::Mat> load_frame_depth(const Dataset& dataset, const FrameRecord& frame) {
    if (frame.depth.empty()) return std::nullopt;
    const CameraModel& c = dataset.info.camera;
    return read_depth(dataset.resolve(frame.depth), c.width, c.height);
}

std::optional<cv::Mat> load_frame_infrared(const Dataset& dataset, const FrameRecord& frame) {
    if (frame.infrared.empty()) return std::nullopt;
    const CameraModel& c = dataset.info.camera;
    return read_depth(dataset.resolve(frame.infrared), c.width, c.height);  // 16-bit, one channel
}

std::optional<cv::Mat> load_frame_material(const Dataset& dataset, const FrameRecord& frame) {
    if (frame.material.empty()) return std::nullopt;
    const auto path = dataset.resolve(frame.material);
    cv::Mat m = read_image_unchanged(path);
    const CameraModel& c = dataset.info.camera;
    if (m.type() != CV_8UC1)
        throw Error(path.string(), 0, "material image must be 8-bit single-channel");
    if (m.cols != c.width || m.rows != c.height)
        throw Error(path.string(), 0,
                    "material image is " + std::to_string(m.cols) + "x" + std::to_string(m.rows) +
                        ", the camera's " + std::to_string(c.width) + "x" +
                        std::to_string(c.height));
    return m;
}

std::optional<cv::Mat> load_frame_depth_fan(const Dataset& dataset, const FrameRecord& frame) {
    if (frame.depth_fan.empty()) return std::nullopt;
    const CameraModel& c = dataset.info.camera;
    return read_depth(dataset.resolve(frame.depth_fan), c.width, c.height);
}

std::optional<ColumnTruth> load_frame_truth(const Dataset& dataset, const FrameRecord& frame) {
    if (frame.truth.empty()) return std::nullopt;
    return read_column_truth(dataset.resolve(frame.truth), dataset.info.camera.width);
}

}  // namespace monoscan::io

#include "io/frame_data.hpp"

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

std::optional<ColumnTruth> load_frame_truth(const Dataset& dataset, const FrameRecord& frame) {
    if (frame.truth.empty()) return std::nullopt;
    return read_column_truth(dataset.resolve(frame.truth), dataset.info.camera.width);
}

}  // namespace monoscan::io

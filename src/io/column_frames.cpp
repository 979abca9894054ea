#include "io/column_frames.hpp"

#include <string>

#include "core/error.hpp"
#include "io/images.hpp"
#include "scan/boundary_to_scan.hpp"

namespace monoscan::io {

ColumnFrameSource::ColumnFrameSource(const Dataset& dataset) : dataset_(dataset) {
    if (dataset.info.omni) unwarp_.emplace(*dataset.info.omni);
}

scan::ColumnImageKind ColumnFrameSource::kind() const {
    return unwarp_ ? scan::ColumnImageKind::Panorama : scan::ColumnImageKind::Perspective;
}

ColumnFrame ColumnFrameSource::load(int i, const camera::BrightnessConfig& lmd,
                                    bool need_truth) const {
    const FrameRecord& rec = dataset_.frames.at(static_cast<std::size_t>(i));
    const cv::Mat bgr = read_color_image(dataset_.resolve(rec.image));
    ColumnFrame f;
    f.frame_width = bgr.cols;
    f.frame_height = bgr.rows;
    f.image = scan::make_column_image(bgr, unwarp_, lmd);
    if (!rec.truth.empty())
        f.truth = read_column_truth(dataset_.resolve(rec.truth), f.image.bgr.cols);
    else if (need_truth)
        throw Error(
            (dataset_.root / "frames.csv").string(), 0,
            "frame " + std::to_string(i) + " has no truth CSV (true ranges per column are needed)");
    return f;
}

scan::BeamColumns ColumnFrameSource::beams(int step) const {
    if (unwarp_) return scan::panorama_beams(*unwarp_, step);
    const int width = dataset_.info.camera.width;
    const scan::BeamLayout layout = scan::beam_columns(dataset_.info.camera, width / step, 1);
    return {layout.angle_min, layout.angle_increment, layout.columns};
}

}  // namespace monoscan::io

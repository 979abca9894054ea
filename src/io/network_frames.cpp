#include "io/network_frames.hpp"

#include <optional>
#include <string>

#include "core/error.hpp"
#include "io/frame_data.hpp"

namespace monoscan::io {

namespace {
std::string frames_csv(const Dataset& d) { return (d.root / "frames.csv").string(); }
}  // namespace

int network_channels(const Dataset& dataset, int first, int last) {
    int with_ir = 0;
    for (int i = first; i < last; ++i) {
        const FrameRecord& f = dataset.frames[static_cast<std::size_t>(i)];
        if (f.depth.empty())
            throw Error(frames_csv(dataset), i + 2,
                        "frame " + std::to_string(i) +
                            " has no depth image (the terrain network needs colour and depth)");
        with_ir += f.infrared.empty() ? 0 : 1;
    }
    if (with_ir != 0 && with_ir != last - first)
        throw Error(frames_csv(dataset), 0,
                    "some frames have an infrared image and some do not (all or none)");
    return with_ir != 0 ? 5 : 4;  // Zeltner 3.2.2; real RGB-D without infrared: four channels
}

cluster::NetworkInputConfig network_input_config(const Dataset& dataset) {
    const CameraModel& cam = dataset.info.camera;
    const cv::Rect whole(0, 0, cam.width, cam.height);
    cluster::NetworkInputConfig config;
    config.common_fov = whole;
    if (const auto& r = dataset.info.colour_fov)
        config.common_fov = cv::Rect((*r)[0], (*r)[1], (*r)[2], (*r)[3]);
    if ((config.common_fov & whole) != config.common_fov || config.common_fov.empty())
        throw Error((dataset.root / "dataset.yaml").string(), 0,
                    "colour_fov lies outside the image");
    return config;
}

cluster::RgbdIrImages load_network_images(const Dataset& dataset, const FrameRecord& frame) {
    cluster::RgbdIrImages images;
    images.colour = load_frame_image(dataset, frame);
    const std::optional<cv::Mat> depth = load_frame_depth(dataset, frame);
    if (!depth)
        throw Error(frames_csv(dataset), frame.index + 2,
                    "frame " + std::to_string(frame.index) +
                        " has no depth image (the terrain network needs colour and depth)");
    // The thesis's preparation expects millimetres.
    depth->convertTo(images.depth_mm, CV_16UC1, dataset.info.depth_scale_m / 0.001);
    if (auto ir = load_frame_infrared(dataset, frame)) images.infrared = *ir;
    return images;
}

}  // namespace monoscan::io

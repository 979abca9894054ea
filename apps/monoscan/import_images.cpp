// `monoscan import images` and `import video`: photos (with hand-made masks or none) and the
// frames of a video file.
#include "importers.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numeric>
#include <optional>
#include <sstream>

#include "core/error.hpp"
#include "import_common.hpp"
#include "io/camera_yaml.hpp"
#include "io/images.hpp"
#include "io/plots.hpp"
#include "io/progress.hpp"
#include "io/text.hpp"
#include "video_reader.hpp"

namespace monoscan::cli {
namespace fs = std::filesystem;
using namespace import_detail;

ImportReport import_images(const ImagesImportOptions& o, bool quiet) {
    // Hand-made masks pair with the images in name order, as the other importers pair files.
    const auto [images, masks] = paired_if_given(o.images, o.masks);
    // Names that are all times (a TUM sequence's rgb/ folder) order the frames by time.
    const auto timed = named_times(images);
    std::vector<std::size_t> order(images.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    if (timed) order = timed->order;
    const CameraModel cam = io::read_camera_yaml(o.camera);
    io::StagedDataset staged(o.out);
    io::Dataset d =
        new_dataset(staged, o.masks.empty() ? "images" : "images + masks", cam, o.range_max_m);
    ImportReport report;
    io::Progress progress("import", images.size(), quiet);
    for (const std::size_t k : order) {
        const int i = static_cast<int>(d.frames.size());
        io::FrameRecord rec =
            write_frame_image(d, io::read_color_image(images[k], cam.width, cam.height), i);
        if (timed) rec.stamp = timed->times[k];
        if (!masks.empty()) {
            const Mask mask = io::read_mask(masks[k], cam.width, cam.height);
            write_labels(d, rec, mask, cam, i);
            report.notes.push_back(images[k].filename().string() + " + " +
                                   masks[k].filename().string() + ": " + mask_shares(mask));
        }
        d.frames.push_back(rec);
        progress.tick();
    }
    progress.finish();
    io::write_dataset(d);
    staged.commit();
    report.frames = static_cast<int>(d.frames.size());
    report.camera = cam;
    return report;
}

ImportReport import_video(const VideoImportOptions& o, bool quiet) {
    if (o.every < 1) throw Error("--every must be >= 1");
    if (o.max_frames < 0) throw Error("--max-frames must be >= 0");
    if (!(o.start_s >= 0)) throw Error("--start must be >= 0");
    if (!fs::is_regular_file(o.video)) throw Error(o.video.string(), 0, "no such file");
    const CameraModel cam = io::read_camera_yaml(o.camera);
    VideoReader video(o.video);
    // The stamps come from the frame rate: a robot's camera records at a constant rate, and
    // the backends' per-frame times are not reliable for every container.
    const double fps = video.fps();
    const auto stamp_of_index = [fps](long long index) {
        return fps > 0 ? static_cast<double>(index) / fps : static_cast<double>(index);
    };
    const double count = video.frame_count();  // an estimate, may be 0
    std::size_t expected = count > 0 ? static_cast<std::size_t>(count) / o.every : 0;
    if (o.max_frames > 0) expected = std::min<std::size_t>(expected, o.max_frames);
    io::StagedDataset staged(o.out);
    io::Dataset d = new_dataset(staged, "video " + o.video.filename().string(), cam, o.range_max_m);
    io::Progress progress("import", expected, quiet);
    cv::Mat frame;
    long long index = 0, since_start = 0;  // frames read; of them, at or after --start
    for (; video.grab(); ++index) {
        const double stamp = stamp_of_index(index);
        if (stamp < o.start_s || since_start++ % o.every != 0) continue;
        if (!video.retrieve(frame) || frame.empty())
            throw Error(o.video.string(), 0,
                        "frame " + std::to_string(index) + " cannot be decoded");
        if (frame.cols != cam.width || frame.rows != cam.height)
            throw Error(o.video.string(), 0,
                        "frames are " + std::to_string(frame.cols) + "x" +
                            std::to_string(frame.rows) + " but " + o.camera.string() + " is for " +
                            std::to_string(cam.width) + "x" + std::to_string(cam.height));
        if (frame.type() != CV_8UC3) frame = io::to_bgr(frame);  // grey or BGRA video
        io::FrameRecord rec = write_frame_image(d, frame, static_cast<int>(d.frames.size()));
        rec.stamp = stamp;
        d.frames.push_back(rec);
        progress.tick();
        if (o.max_frames > 0 && static_cast<int>(d.frames.size()) >= o.max_frames) break;
    }
    progress.finish();
    if (d.frames.empty())
        throw Error(o.video.string(), 0,
                    index == 0 ? "no frame can be read"
                               : "no frame at or after " + io::format_number(o.start_s) +
                                     " s (the video has " + std::to_string(index) + " frames)");
    io::write_dataset(d);
    staged.commit();
    ImportReport report;
    report.frames = static_cast<int>(d.frames.size());
    report.camera = cam;
    std::ostringstream note;
    note << o.video.filename().string() << ": " << index << " frames read at "
         << io::format_number(fps) << " frames/s, kept " << d.frames.size() << " (one in "
         << o.every << ")";
    report.notes.push_back(note.str());
    return report;
}

}  // namespace monoscan::cli

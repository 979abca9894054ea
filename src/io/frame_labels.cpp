#include "io/frame_labels.hpp"

#include <string>
#include <utility>

#include "core/error.hpp"
#include "io/frame_data.hpp"
#include "io/progress.hpp"

namespace monoscan::io {

pipeline::FrameTruth load_frame_labels(const Dataset& dataset, const FrameRecord& frame) {
    std::optional<pipeline::ColumnReference> columns;
    if (auto truth = load_frame_truth(dataset, frame)) {
        columns.emplace();
        columns->boundary_row = std::move(truth->boundary_row);
        columns->floor_range_m = std::move(truth->floor_range_m);
        columns->thin = std::move(truth->thin);
    }
    return pipeline::assemble_frame_truth(load_frame_mask(dataset, frame), std::move(columns),
                                          dataset.info.camera, dataset.info.range_max_m);
}

std::vector<pipeline::LabelledFrame> load_labelled_frames(const Dataset& dataset, int first,
                                                          int last, bool quiet) {
    std::vector<pipeline::LabelledFrame> frames;
    Progress progress("load", static_cast<std::size_t>(last - first), quiet);
    const int search_top_row = pipeline::search_region_top(dataset.info.camera);
    for (int i = first; i < last; ++i) {
        const auto& rec = dataset.frames[static_cast<std::size_t>(i)];
        pipeline::FrameTruth truth = load_frame_labels(dataset, rec);
        if (!truth.known)
            throw Error((dataset.root / "frames.csv").string(), i + 2,
                        "frame " + std::to_string(i) + " has no mask or truth to train on");
        pipeline::LabelledFrame f;
        f.bgr = load_frame_image(dataset, rec);
        f.boundary_row = std::move(truth.columns.boundary_row);
        f.search_top_row = search_top_row;
        frames.push_back(std::move(f));
        progress.tick();
    }
    return frames;
}

}  // namespace monoscan::io

#pragma once
// What the importers share (apps/monoscan/import_*.cpp): pairing files, the dataset being
// written, its frames and labels, and the report's wording.

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "core/camera_model.hpp"
#include "core/mask.hpp"
#include "core/statistics.hpp"
#include "io/dataset.hpp"
#include "io/staged_dataset.hpp"

namespace monoscan::cli::import_detail {

/// The per-field median of the frames' height, pitch and roll; the other fields from `base`.
CameraMounting median_mounting(const std::vector<CameraMounting>& mountings,
                               CameraMounting base = {});
/// Two globs' matches paired in sorted order; their counts must agree (else monoscan::Error).
std::pair<std::vector<std::filesystem::path>, std::vector<std::filesystem::path>> paired(
    const std::string& a, const std::string& b);
/// As paired(), or the first glob's matches and no second list when `b` is empty.
std::pair<std::vector<std::filesystem::path>, std::vector<std::filesystem::path>> paired_if_given(
    const std::string& a, const std::string& b);
/// When every file's name is a time (the whole stem a number, as TUM's
/// "1305031102.175304.png"): the times, and the order that sorts the files by them
/// (stable; names of different widths, such as 9.5 and 10.0, do not sort by time).
struct NamedTimes {
    std::vector<double> times;       ///< per file, in the order given
    std::vector<std::size_t> order;  ///< indices into the files, earliest first
};
std::optional<NamedTimes> named_times(const std::vector<std::filesystem::path>& files);

/// A new dataset, written into `staged` (which the caller commits when every file is
/// written), with the frame table filled in by the caller.
io::Dataset new_dataset(const io::StagedDataset& staged, const std::string& source,
                        const CameraModel& cam, double range_max_m);
/// Depth images and label images often have an invalid rim at the bottom of the frame. Going
/// up each column, unknown pixels below the first known one take its label when it is floor,
/// so a column that starts on floor has a known floor-to-obstacle transition (the truth
/// convention).
void fill_unknown_bottom_rim(Mask& m);
/// A new frame record numbered i, with its colour image written into the dataset.
io::FrameRecord write_frame_image(io::Dataset& d, const cv::Mat& bgr, int i);
/// Writes the frame's labels: the mask and the truth derived from it with `cam`.
void write_labels(io::Dataset& d, io::FrameRecord& rec, const Mask& mask, const CameraModel& cam,
                  int i);

/// "floor 61.2%, obstacle 24.0%, unknown 14.9%": the shares of the mask's pixels with each
/// label, under the given names.
std::string mask_shares(const Mask& m, const char* floor = "floor",
                        const char* obstacle = "obstacle", const char* unknown = "unknown");
/// "height 1.585 m, pitch 30.69 deg, roll 3.35 deg".
std::string mounting_text(const CameraMounting& m);

}  // namespace monoscan::cli::import_detail

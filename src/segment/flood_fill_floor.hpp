#pragma once
// Floor segmentation without training (Taylor et al., "Visual SLAM with cheap cameras", 5 and
// 5.1): the frame's most significant edges (Canny) are the mask of a flood fill with a floating
// range that starts from the floor patch in front of the robot. The result is a floor mask; the
// boundary per column comes from segment::boundary_from_mask and the scan from
// scan::boundary_to_scan, as for every other traversability method.
//
// What the paper leaves open, and what is chosen here (docs/flood.md):
// - Canny's thresholds: from the frame's gradient statistics (a quantile of the L1 Sobel
//   magnitude, at least a multiple of its median over the floor patch: the floor's own texture
//   level), not fixed numbers. The fill's floating range likewise scales with the patch's
//   median difference between neighbouring pixels.
// - The seed: a grid of points in the floor patch at the bottom centre of the image. The seed
//   colour is the patch's mean colour learned over the first frames, then adapted slowly, and
//   only while the patch still matches it (the paper's "patch of floor the robot saw in front
//   of it when it first started up").
// - The leak guard ("a threshold on the flood fill prevents the fill from spreading across the
//   entire image"): the floor never shows above the horizon, so a fill that reaches above it
//   has leaked there: the fill is retried with a narrower range, and the columns where it still
//   reaches above the horizon are flagged unknown. A fill over more than a share of the image
//   below the horizon counts as a leak as well.
// - Dark frames: a gain brings a dark frame's mean up before the edges and the fill; a frame so
//   dark that the gain cannot match the seed ("the seed will not be matched if the image is
//   almost black") is reported blind: every column unknown, never free.
//
// Not thread-safe: segment() adapts the seed colour.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "classify/traversability_classifier.hpp"
#include "core/camera_model.hpp"
#include "core/mask.hpp"

namespace monoscan::segment {

struct FloodFillConfig {
    /// Frames wider than this are segmented at 1/k of their size (the smallest integer k that
    /// fits; the paper's camera gave 176x144) and the mask is scaled back up; 0 = never.
    int work_width_px = 320;
    // --- Canny from gradient statistics (L1 magnitude |dx| + |dy| of a 3x3 Sobel, 8-bit grey)
    double canny_high_quantile = 0.92;  ///< high threshold = this quantile of the magnitude ...
    /// ... but at least this times its median over the floor patch (the floor's texture level)
    double canny_noise_factor = 4.0;
    double canny_min_high = 20.0;  ///< ... and at least this (a flat frame has no edges)
    double canny_low_ratio = 0.4;  ///< low threshold = ratio * high (Canny's 2:1 - 3:1)
    int edge_dilate_px = 1;        ///< closes 1-px gaps in the edges (0 = off)
    int blur_px = 3;               ///< box blur before edges and fill (1 = none)
    // --- flood fill with a floating range (per channel, 8-bit levels between neighbours): this
    // many times the floor patch's median neighbour difference, at least fill_range
    double fill_range = 2.0;
    double fill_range_factor = 4.0;
    int leak_retries = 2;  ///< a leaking fill is redone with half the range, this many times
    // --- the floor patch in front of the robot (bottom centre of the image)
    double seed_width_fraction = 0.25;   ///< of the image width
    double seed_height_fraction = 0.08;  ///< of the image height
    int seed_margin_px = 3;              ///< above the bottom row (vignetting, bumper)
    int seed_grid = 5;                   ///< seed points per patch row (2 rows)
    int learn_frames = 5;                ///< frames whose patch mean is the initial seed colour
    double adapt_rate = 0.05;            ///< then seed = (1 - rate) seed + rate patch, per frame
    /// The patch matches the seed when its brightness ratio is within [1/x, x] ...
    double seed_brightness_ratio = 2.0;
    double seed_chroma_tolerance = 0.06;  ///< ... and its chromaticity (b,g,r)/sum within this
    // --- the leak guard
    /// Rows above horizon - margin are closed to the fill; fill above the horizon is a leak.
    int horizon_margin_px = 2;
    double max_area_fraction = 0.98;  ///< of the pixels below the horizon
    // --- brightness adaptation
    double dark_mean = 60.0;     ///< frames with a grey mean below are brightened ...
    double target_mean = 100.0;  ///< ... to this mean ...
    double max_gain = 6.0;       ///< ... with at most this gain
    double blind_mean = 6.0;     ///< grey mean of the seed patch (after the gain) below: blind
    void validate() const;       ///< throws std::invalid_argument naming the field
};

enum class FloodStatus {
    kOk,
    kLeak,            ///< some columns leaked above the horizon: they are flagged unknown
    kNoEdges,         ///< no edge in the frame: the fill is bounded by the guard only
    kNoFloorInFront,  ///< the patch in front does not match the seed colour: all unknown
    kBlind,           ///< nearly black frame: all unknown
};
const char* flood_status_name(FloodStatus status);

struct FloodFillResult {
    FloodStatus status = FloodStatus::kOk;
    /// 255 floor, 0 not floor, 128 unknown (every pixel of a flagged column; the whole frame
    /// when blind or without floor in front). Same size as the frame.
    Mask floor;
    std::vector<std::uint8_t> column_unknown;  ///< 1 = this column's boundary is not known
    int unknown_columns = 0;
    double gain = 1.0;  ///< brightness gain applied
    double canny_low = 0, canny_high = 0;
    int edge_pixels = 0;
    int fill_area = 0;      ///< floor pixels
    int retries = 0;        ///< leak retries taken
    double fill_range = 0;  ///< the floating range finally used
    /// The outer contour of the floor region (image pixels), for wall segments; empty when no
    /// floor was found.
    std::vector<cv::Point> contour;
};

class FloodFillFloor final : public classify::PixelClassifier {
  public:
    /// Throws std::invalid_argument for a bad config or camera.
    FloodFillFloor(const FloodFillConfig& config, const CameraModel& camera);

    /// Segments one CV_8UC3 BGR frame of the camera's size (std::invalid_argument otherwise).
    const FloodFillResult& segment(const cv::Mat& frame);
    const FloodFillResult& last() const { return result_; }

    std::string name() const override { return "flood"; }
    /// PixelClassifier: 1 floor, 0 not, NaN unknown (flagged columns, blind frames).
    void classify(const cv::Mat& bgr, cv::Mat& probability) override;

    /// The learned seed colour (BGR, 0..255); nullopt before the first frame.
    std::optional<cv::Vec3d> seed_colour() const;
    /// First row that sees the floor, per column of the work resolution (frame / scale()).
    const std::vector<int>& horizon_rows() const { return horizon_; }
    int scale() const { return scale_; }

  private:
    bool patch_matches(const cv::Vec3d& patch) const;
    void flag_all_unknown(FloodStatus status);

    void to_full_resolution();
    /// Whether column c of a work-size region holds `value` in a row above the horizon.
    bool above_horizon(const cv::Mat& region, int c, std::uint8_t value) const;

    FloodFillConfig config_;
    int full_width_ = 0, full_height_ = 0;  ///< the camera's frame
    int scale_ = 1;                         ///< work resolution = frame / scale_
    int width_ = 0, height_ = 0;            ///< work resolution
    std::vector<int> horizon_;
    int below_horizon_pixels_ = 0;
    cv::Rect patch_;
    cv::Vec3d seed_{0, 0, 0};
    int learned_ = 0;
    FloodFillResult result_;
    // Per-frame buffers, kept to avoid allocations.
    cv::Mat small_, work_, grey_, dx_, dy_, edges_, fill_mask_, padded_, full_;
};

}  // namespace monoscan::segment

#pragma once
// Scan accuracy metrics of PixelLaser 3.1-3.3: patch classification accuracy with its confusion
// matrix, absolute boundary error in pixels per ray ("ray" = one image column used by the scan)
// and absolute range error in metres, each summarised by mean and median (the paper reports
// both because the errors are heavy-tailed: 4.24 px / 91.2 cm mean against a 4.1 cm median).
//
// The evaluator is fed frame by frame and keeps the signed per-ray errors, so a caller can draw
// the two histograms of PixelLaser Fig. 5. It does no I/O.
//
// Conventions (documented in docs/cli.md, `monoscan eval`):
//  - boundary error: over rays whose true boundary row is finite; a ray that found no boundary
//    there counts in `boundary_missed`, not in the error statistics (the paper's measure);
//    `boundary_px_with_missed` scores it at EvaluationConfig::missed_row_px instead, so that
//    a setting that misses more cannot look better;
//  - range error: over rays whose true range is finite and within range_max; a found +inf (or a
//    finite range beyond range_max) is clamped to range_max, since the scan only claims "nothing
//    before range_max"; a found NaN counts in `range_invalid`;
//  - confusion matrix: rows = true class, columns = predicted class, index 0 = traversable,
//    1 = obstacle.

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "core/camera_model.hpp"
#include "core/mask.hpp"

namespace monoscan::pipeline {

struct EvaluationConfig {
    double range_max_m = 5.0;        ///< rays whose true range is beyond this are not scored
    double thin_tolerance_m = 0.10;  ///< a thin-leg ray is "found" within this range error
    double near_px = 3.0;            ///< RayGroup::kWithin: |boundary error| up to this
    double far_px = 20.0;            ///< short stop / run past: off by more (one patch)
    /// The row a ray that found no boundary claims floor up to, for boundary_px_with_missed:
    /// the top of the scanner's search, the horizon row (0 when it is above the image).
    double missed_row_px = 0.0;
    void validate() const;  ///< throws std::invalid_argument naming the field
};

/// Ground truth per image column (index = column), as in the dataset's truth CSV.
struct ColumnReference {
    std::vector<float> boundary_row;   ///< first non-floor row from the bottom; NaN = none
    std::vector<float> floor_range_m;  ///< range to the boundary's foot; +inf / NaN as in io
    std::vector<std::uint8_t> thin{};  ///< 1 = the foot is a thin leg's; empty when unknown
};

/// Derives the per-column truth from a traversability mask (used when a dataset has no truth
/// CSV, and by the importers to write one): the boundary from segment::boundary_from_mask, the
/// range of its foot through the camera (scan::boundary_range, the same conversion the scanner
/// uses); +inf when beyond range_max_m, at or above the horizon, or when the column has no
/// boundary but its bottom pixel is floor (the floor runs to the top); NaN when nothing is
/// known. Throws std::invalid_argument when mask and camera sizes differ.
ColumnReference reference_from_mask(const Mask& mask, const CameraModel& camera,
                                    double range_max_m);

/// One frame's scan and truth. Per-beam spans have one entry per scan beam; per-column spans
/// one entry per image column.
struct FrameScanEval {
    std::span<const int> columns;          ///< image column of each beam
    std::span<const float> found_row;      ///< per beam, NaN = no boundary found
    std::span<const float> found_row_raw;  ///< per beam before edge snapping; may be empty
    std::span<const float> found_range_m;  ///< per beam, +inf / NaN (RangeScan semantics)
    std::span<const float> true_row;       ///< per image column
    std::span<const float> true_range_m;   ///< per image column
    std::span<const std::uint8_t> thin;    ///< per image column, 1 = thin obstacle; may be empty
};

/// One classified patch: its true label and the classifier's decision.
struct PatchOutcome {
    bool truly_traversable = false;
    bool predicted_traversable = false;
};

/// Mean, median, 90th percentile and maximum of absolute values (NaN when count = 0).
struct ErrorSummary {
    std::size_t count = 0;
    double mean = std::numeric_limits<double>::quiet_NaN();
    double median = std::numeric_limits<double>::quiet_NaN();
    double p90 = std::numeric_limits<double>::quiet_NaN();
    double max = std::numeric_limits<double>::quiet_NaN();
};
ErrorSummary summarize_abs(std::span<const float> errors);

/// Where the error comes from (beyond the paper's metrics): each ray with a true boundary falls
/// in one group, by the truth's thin flag and its signed boundary error found - true (rows grow
/// downward, so > 0 is a search that stopped short of the boundary, on the floor).
enum class RayGroup : std::uint8_t {
    kWithin,     ///< |error| <= near_px
    kNear,       ///< near_px < |error| <= far_px
    kShortStop,  ///< error > far_px: a floor patch called obstacle ended the search
    kRunPast,    ///< error < -far_px: an obstacle patch called floor
    kThin,       ///< the truth's boundary is a thin leg (whatever the error, missed included)
    kMissed,     ///< no boundary found (not a thin leg)
};
inline constexpr std::size_t kRayGroups = static_cast<std::size_t>(RayGroup::kMissed) + 1;
/// Short stable name of a group for files ("within", "near", "short_stop", ...).
const char* ray_group_name(RayGroup group);
/// Totals of one group: its rays, the sum of their absolute boundary errors (missed rays add
/// none: they have no error in pixels), and the sum of absolute range errors of the group's
/// beams that are scored for range (EvaluationResult::range_m).
struct RayGroupTotals {
    std::size_t rays = 0;
    double boundary_px_sum = 0.0;
    std::size_t range_beams = 0;
    double range_m_sum = 0.0;
};

struct EvaluationResult {
    int frames = 0;                ///< frames with a scan
    std::size_t rays = 0;          ///< beams seen, all frames
    ErrorSummary boundary_px;      ///< |found - true| row, PixelLaser 3.2
    ErrorSummary boundary_px_raw;  ///< the same before edge snapping (count 0 if unknown)
    /// |found - true| row over every ray with a true boundary, a missed one scored at
    /// EvaluationConfig::missed_row_px.
    ErrorSummary boundary_px_with_missed;
    ErrorSummary range_m;                   ///< |found - true| range, PixelLaser 3.3
    std::vector<float> boundary_errors_px;  ///< signed found - true, for Fig. 5 (left)
    std::vector<float> range_errors_m;      ///< signed found - true, for Fig. 5 (right)
    std::size_t boundary_missed = 0;        ///< true boundary, none found
    std::size_t boundary_spurious = 0;      ///< no true boundary, one found
    std::size_t range_invalid = 0;          ///< true range scored, found range NaN
    std::array<std::array<std::size_t, 2>, 2> confusion{};  ///< [true][predicted], 0 = trav.
    double patch_accuracy = std::numeric_limits<double>::quiet_NaN();  ///< NaN: no patches
    std::size_t patches = 0;
    std::size_t thin_rays = 0;             ///< rays on thin obstacles with a scored range
    std::size_t thin_rays_within_tol = 0;  ///< ... whose range error <= thin_tolerance_m
    std::array<RayGroupTotals, kRayGroups> groups{};  ///< indexed by RayGroup
};

/// Accumulates metrics over frames. Not thread-safe.
class ScanEvaluator {
  public:
    explicit ScanEvaluator(EvaluationConfig config = {});

    /// Throws std::invalid_argument when the spans' sizes disagree or a column is outside the
    /// truth.
    void add_frame(const FrameScanEval& frame);
    void add_patches(std::span<const PatchOutcome> patches);
    EvaluationResult result() const;

  private:
    EvaluationConfig config_;
    EvaluationResult acc_;
    std::vector<float> raw_errors_px_;
    std::vector<float> with_missed_errors_px_;
};

}  // namespace monoscan::pipeline

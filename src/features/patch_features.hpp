#pragma once
// Patch features in O(1) per patch (PixelLaser 2.2). prepare() runs once per frame: it makes the
// channel images the feature set needs (R, G, B, H, S, V, grey and the Laws responses) and
// integral images of each channel's powers (up to the 2nd for mean/variance, the 4th for
// kurtosis). compute() then gives any patch's feature vector from 4 corners per power.
//
// Integral images hold exact integer sums (8-bit channels and integer Laws responses) in
// unsigned 64-bit with wrap-around: a patch sum is a difference of corners, exact modulo 2^64,
// and every true patch sum fits, so the moments are exact before the final double arithmetic.
// The integrals run from the image's bottom row upward, so a caller searching bottom-up can
// prepare only the rows it needs (prepare_rows) and extend them upward later (extend_up).
//
// Strip mode (prepare_strips) serves a search that only ever asks for patches of one size at a
// few known left edges, e.g. the columns of a bottom-up search: instead of a 2-D integral image
// it keeps, per left edge, the bottom-up running sums of the patch-wide row sums, so memory
// traffic scales with the number of left edges rather than the image width (32 columns
// touch 20 times less memory than the whole-width integral). With many overlapping left edges
// (every column) it keeps the bottom-up running sums of each pixel column instead, in 32 bits
// where that is exact, and compute() adds the patch's columns. The sums are the same exact
// integers, so all modes give identical feature vectors.
//
// Not thread-safe while preparing; compute() is const and may run concurrently.

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "features/feature_set.hpp"

namespace monoscan::features {

class PatchFeatureExtractor {
  public:
    explicit PatchFeatureExtractor(FeatureSet set);

    /// Prepares the whole frame (CV_8UC3, BGR). Reuses buffers: no allocation after the first
    /// frame of a given size. Throws std::invalid_argument on an empty or non-8UC3 image.
    void prepare(const cv::Mat& bgr);
    /// Prepares only rows [top_row, height) (integrals from the bottom). top_row is clamped.
    void prepare_rows(const cv::Mat& bgr, int top_row);
    /// Extends the prepared rows upward to [top_row, height) for the frame given to the last
    /// prepare call (which must still be alive and unchanged). No-op when already prepared.
    void extend_up(int top_row);
    /// Strip mode: prepares rows [top_row, height) for size x size patches whose left edge is
    /// one of `lefts` only (any order, duplicates allowed; each in [0, width - size]).
    /// compute() then accepts exactly those patches. Throws std::invalid_argument on a bad
    /// image, size or left edge.
    void prepare_strips(const cv::Mat& bgr, int top_row, int size, const std::vector<int>& lefts);
    /// First prepared row (0 after prepare()).
    int prepared_top() const { return top_; }
    /// The current frame's cv::COLOR_BGR2GRAY, of which rows [row, height) are now converted
    /// (each row once per frame, whoever asks: the Laws features and the search's thin bars read
    /// the same rows). The buffer stays the same while the frame size does.
    const cv::Mat& grey_rows_from(int row);

    /// Feature vector (dims() floats, in FeatureSet order) of the size x size patch with
    /// top-left (x, y). The patch must lie inside the image and in the prepared rows (checked
    /// by assert only: this is the hot path; use patch_fits() first). In strip mode the patch
    /// must have the strips' size and one of their left edges.
    void compute(int x, int y, int size, float* out) const;
    bool patch_fits(int x, int y, int size) const;
    /// compute() for any patch inside the image and the prepared rows, whatever the mode, by
    /// summing its pixels' values directly (size^2 per plane; the same exact integer sums, so
    /// the same vector): for the occasional patch that the strips do not hold. Throws
    /// std::invalid_argument when the patch is outside the image or the prepared rows.
    void compute_direct(int x, int y, int size, float* out) const;

    int dims() const { return set_.dims(); }
    int width() const { return width_; }
    int height() const { return height_; }
    const FeatureSet& feature_set() const { return set_; }

    /// True after prepare_strips() (until the next prepare / prepare_rows).
    bool strip_mode() const { return strip_size_ > 0; }

  private:
    void allocate(int width, int height);
    void begin_frame(const cv::Mat& bgr);
    void process_rows(int row_begin, int row_end);      // rows [row_begin, row_end), bottom-up
    cv::Mat smoothed_rows(int row_begin, int row_end);  // the frame's rows for HSV (smoothed)
    void fill_row_values(int r);                        // channel values of row r, per plane
    void accumulate_integral_row(int r);                // 2-D integral row r from row r + 1
    void accumulate_column_row(int r);                  // dense strips: column sums row r
    void accumulate_sparse_strip_row(int r);            // few strips: strip sums row r, directly
    void split_channels(int row_begin, int row_end);    // sparse strips: 8-bit channel planes
    void choose_column_widths(int size);                // 32- or 64-bit column sums per slot
    void compute_from_columns(int x, int y, int size, float* out) const;  // dense strips

    FeatureSet set_;
    int width_ = 0, height_ = 0;
    int top_ = 0;  // first prepared row; height_ when nothing is prepared
    cv::Mat bgr_;  // header of the current frame (shares its data)
    bool need_hsv_ = false, need_grey_ = false;
    bool need_vertical_[3] = {false, false, false};  // vertical Laws factors L3, E3, S3 used
    cv::Mat smoothed_;  // full-size: the frame after FeatureSet::hsv_smoothing, for HSV only
    std::vector<std::uint16_t> smoothing_scratch_;  // binomial_smooth_rows' horizontal sums
    cv::Mat hsv_, grey_;  // full-size buffers, filled for prepared rows (+1 row margin for grey)
    int grey_top_ = 0;
    std::vector<int> channel_of_plane_;    // source per plane: 0..5 = R G B H S V, 6..14 = Laws
    std::vector<int> powers_of_plane_;     // highest power kept per plane (2 or 4)
    std::vector<int> offset_of_plane_;     // first integral slot of the plane
    int slots_ = 0;                        // integral values per pixel (sum of powers)
    std::vector<std::uint64_t> integral_;  // (height+1) x (width+1) x slots_, bottom-up
    // Where each output feature reads: plane index and moment.
    std::vector<int> feature_plane_, feature_moment_;
    std::vector<double> feature_scale_;  // 1, or 1 / 255 for a histogram bin's share
    // The hue-saturation histogram's weights per bin (features::Feature HsRed..HsGrey, from the
    // HSV frame; filled for the prepared rows), when the set uses a bin.
    bool need_hist_ = false;
    cv::Mat hist8_[kHsHistogramBins];
    std::vector<std::int32_t> row_values_;  // scratch: one row of channel values per plane
    std::vector<int> vertical_;             // scratch: vertical L3, E3, S3 sums of one row
    // Strip mode: strip_size_ > 0; strip_of_left_[x] = strip index or -1; with few lefts
    // (strip_sparse_) strips_ holds (height + 1) x lefts x slots_ bottom-up running sums of the
    // patch-wide row sums, otherwise the column sums below hold the frame.
    int strip_size_ = 0, strip_layout_size_ = 0;  // active strip size (0 = 2-D); layout's
    std::vector<int> strip_request_;  // the lefts of the last prepare_strips call, as given
    std::vector<int> strip_lefts_, strip_of_left_;  // distinct lefts; left -> index or -1
    bool strip_sparse_ = false;  // few lefts: sum each strip directly (no whole-row sums)
    std::vector<std::uint64_t> strips_;
    // Sparse strips read the 8-bit channels as planes (R G B H S V by Channel; the RGB or HSV
    // three only when the set uses one of them; filled for the prepared rows) and make each
    // Laws response row only over the pixel columns the strips cover, [strip_begin_,
    // strip_end_), for the SIMD kernels of strip_sums.hpp.
    bool need_rgb_ = false;
    cv::Mat channel8_[6];
    int strip_begin_ = 0, strip_end_ = 0;
    std::vector<std::int16_t> laws_row_, laws_scratch_;  // width, width + 2
    // Dense strips (many overlapping left edges): per power slot, the bottom-up running sums of
    // each pixel column ((height + 1) x width per slot, row-major, slot-major within a row), so
    // a row costs one vectorisable add per pixel and slot; compute() then adds the size
    // columns of the patch. A slot whose every size x size patch sum fits in 31 bits is kept
    // in 32 bits (the column sums wrap modulo 2^32, the patch sum is still exact), the others
    // in 64.
    std::vector<int> slot_column_index_;  // slot -> index among its width's slots
    std::vector<bool> slot_wide_;         // slot -> kept in 64 bits
    int narrow_slots_ = 0, wide_slots_ = 0;
    std::vector<std::uint32_t> columns32_;
    std::vector<std::uint64_t> columns64_;
};

}  // namespace monoscan::features

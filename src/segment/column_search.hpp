#pragma once
// Bottom-up column search and edge snapping (PixelLaser 2.4, 3.2). For each chosen image column
// x, 20x20 patches centred on the column (left edge x - size/2) are classified upward from the
// bottom of the image until the first untraversable one; the boundary row is placed inside the
// step where the classification changed, then snapped to the strongest vertical intensity edge
// within a few pixels (Fig. 4's red contour), when that edge is strong enough. Beyond the
// paper, a thin vertical bar through a patch's middle column can make it untraversable too
// (ColumnSearchConfig::thin_min_contrast, off by default): the paper's thin-leg failure; a
// patch beside an obstacle's side edge can count as floor when the beam's side of it is floor
// (ColumnSearchConfig::side_min_contrast, off by default); and a floor patch whose beam passes
// just inside an obstacle's side edge can count as obstacle when the beam's side of the edge is
// one (ColumnSearchConfig::beam_edges, off by default).
//
// Row step: the paper steps by whole patches. We classify upward in steps of `row_step_px`
// (default 5 = patch/4): a finer step localises the change to +-2.5 px before snapping instead
// of +-10 px, at 4x the classifications; `coarse_step_px` (default = patch size) first finds the
// change at patch resolution and then refines only inside that interval, which costs about
// log2(patch/row_step) extra classifications rather than 4x. See docs/pixellaser.md.
//
// Full resolution (many columns) uses coarse-to-fine: columns on a coarse grid are searched
// from the bottom, the others only around the boundary interpolated from their coarse
// neighbours (DESIGN.md "Where the time goes").
//
// One concept per file: the searcher (column_search.cpp), edge snapping (edge_snap.*), thin bars
// (thin_bars.*, on column_sums.*), side and beam edges (side_edges.cpp), the frame's floor
// references (floor_references.cpp), and the raw rows that calibrate the raw offset
// (raw_rays.*).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "classify/knn_classifier.hpp"
#include "features/patch_features.hpp"
#include "segment/boundary.hpp"
#include "segment/column_sums.hpp"
#include "segment/edge_snap.hpp"
#include "segment/thin_bars.hpp"

namespace monoscan::segment {

struct ColumnSearchConfig {
    int patch_size = 20;       ///< pixels, square patches (PixelLaser 2.1)
    int columns = 32;          ///< number of image columns searched; 0 = every column
    int row_step_px = 5;       ///< final resolution of the bottom-up search
    int coarse_step_px = 20;   ///< first pass step (<= patch_size so no row is skipped)
    bool snap_to_edge = true;  ///< PixelLaser 3.2 edge snapping
    int snap_radius_px = 10;   ///< snap within +-radius of the raw row (half a patch)
    /// Levels per pixel (for colour, the root mean square over B, G and R, so a grey step
    /// scores the same either way); weaker edges are not snapped.
    double snap_min_gradient = 12.0;
    SnapEdge snap_edge = SnapEdge::colour;  ///< grey = the paper's intensity edge
    int coarse_grid_px = 16;  ///< coarse-to-fine: spacing of the fully searched columns
    int fine_margin_px = 5;   ///< coarse-to-fine: start this far below the interpolated row
    int top_row = 0;          ///< search region: rows >= top_row (e.g. below the horizon)
    /// Consecutive untraversable patches (one coarse step apart) that stop the upward search.
    /// 1 is the paper's rule (stop at the first); 2 ignores a lone floor patch called obstacle
    /// (a shadow, a fleck) at the price of missing obstacles shorter than two coarse steps.
    int confirm_patches = 1;
    /// Added to the classifier's boundary row before snapping. A patch that straddles the
    /// boundary is often called floor (its mixed colours give it a high, floor-like variance),
    /// so the raw row sits above the true one by a texture-dependent amount;
    /// train_pixellaser measures it on the training frames (median of true - raw, or with
    /// enough frames the offset whose snapped rows fit them better: docs/pixellaser.md).
    double raw_offset_px = 0.0;
    /// Coarse-to-fine approximation, 0 = off (default, exact search of every column): an
    /// in-between column whose two coarse neighbours' raw rows differ by at most this many
    /// pixels takes the row interpolated between them without classifying (it is still
    /// snapped to the nearest edge). Saves most in-between classifications on smooth
    /// boundaries; misses an obstacle narrower than the coarse grid standing in front of
    /// agreeing neighbours.
    double interpolate_within_px = 0.0;
    /// Beyond the paper (its thin-leg failure, 3.4): a patch is also untraversable when a thin
    /// vertical bar runs through its middle column with at least this contrast (grey levels,
    /// thin_bar_contrast); 0 = off (the paper). A chair leg a few pixels wide fills too little of a
    /// 20x20 patch to change its features, but over the patch's 20 rows it is a steady stripe
    /// that floor texture, averaged over the same rows, is not. The confirm rule applies to
    /// it as to the classifier: a leg goes on upward, a stripe on the floor does not.
    double thin_min_contrast = 0.0;
    int thin_max_width_px = 8;  ///< widest bar that counts as thin (pixels, 1..kMaxThinWidthPx)
    /// Beyond the paper (side edges): a patch the classifier calls untraversable still counts
    /// as floor when the strongest vertical edge across it (colour contrast of its column means
    /// over the patch's rows, levels per pixel, at least this) lies more than 2 px to one side
    /// of the beam's column, and the patch moved to the beam's side of the edge on that side
    /// nearest to the beam with this contrast (still holding the beam's column) is clearly
    /// floor (score at least twice the threshold). 0 = off (the paper). The patch is 20 px wide
    /// but its beam is one column: beside a leg or a box, the obstacle's side fills part of the
    /// patch while the beam's own column still sees floor, and the search stops short of the
    /// true boundary (docs/pixellaser.md, 2.4). The moved patch's features come from
    /// compute_direct when the extractor's strips do not hold it.
    double side_min_contrast = 0.0;
    /// Beyond the paper (beam edges, the other half of side edges): a patch the classifier
    /// calls floor is untraversable when a vertical edge that reaches snap_min_gradient (the
    /// side edges' contrast of column means over the patch's rows) crosses it within
    /// patch_size / kBeamEdgeReachDivisor columns of the beam's column, and the patch moved to the
    /// beam's side of the strongest such edge (ending or starting at it, still holding the
    /// beam's column) is untraversable. false = off (the paper). Where the beam passes an
    /// obstacle's side a pixel or two inside it, the centred patch holds as much floor as
    /// obstacle, is called floor, and the ray runs on past the obstacle (docs/pixellaser.md,
    /// 2.4).
    bool beam_edges = false;
    static constexpr int kBeamEdgeReachDivisor = 4;  ///< reach = patch_size / 4 (5 px of 20)
    /// Beyond the paper (floor references, after Ulrich and Nourbakhsh's reference area in
    /// front of the robot): the patches of this many patch rows at the bottom of the frame, at
    /// up to kReferenceColumns of the searched columns, join the floor samples for this frame
    /// only, so that this frame's floor in this frame's light (darkened beside a bright wall,
    /// in a shadow) lies nearer to floor samples than to obstacle ones. 0 = off (the paper).
    /// A patch the classifier calls obstacle with a score below kReferenceMinScore x threshold
    /// (a box at the robot's feet) is left out, and at most kReferenceShare of the training
    /// floor samples' count join, so that a frame cannot outweigh the training frames.
    int floor_reference_rows = 0;
    static constexpr int kReferenceColumns = 32;
    static constexpr double kReferenceMinScore = 0.5;
    static constexpr double kReferenceShare = 0.1;
    static constexpr int kMaxReferenceRows = 8;
    /// Beyond the paper (grown floor references): after the columns of the coarse grid are
    /// searched, the floor patches each of them passed on its way up (its coarse steps at least
    /// kGrowMarginSteps below the step where it stopped, above the bottom rows' references)
    /// join the frame's floor references, in the columns that found a boundary; then those
    /// columns are searched again from where they stopped, and the columns in between are
    /// searched with them. The floor the robot sees far from its feet (in the shadow of a table,
    /// beside a bright wall) is then near floor samples of this frame that the search has
    /// already passed. Floor samples only join, so a ray can only get longer. Together with
    /// the bottom rows' references at most kGrownReferenceShare of the training floor samples'
    /// count join (evenly spread over those found). false = off (the paper).
    bool grow_floor_references = false;
    static constexpr int kGrowMarginSteps = 2;
    static constexpr double kGrownReferenceShare = 0.5;
    static constexpr int kMaxThinWidthPx = 32;
    void validate() const;  ///< throws std::invalid_argument naming the field
};
/// Evenly spaced columns for a column count (0 = every column): column centres of `count`
/// equal slices of the width, so patches centred on them stay inside the image.
std::vector<int> evenly_spaced_columns(int width, int count);

/// Left edge of the patch_size-wide patch centred on `column`, clamped inside the image: the
/// patches the search classifies in that column (for preparing features on those only).
int patch_left(int column, int width, int patch_size);
std::vector<int> patch_lefts(const std::vector<int>& columns, int width, int patch_size);
/// Classifies patches and finds boundaries. Holds scratch buffers (reused between frames).
class ColumnSearcher {
  public:
    explicit ColumnSearcher(ColumnSearchConfig config);

    /// Searches `columns` (any order; values in [0, width)) of the frame the extractor was
    /// prepared on (bgr is needed for edge snapping; the extractor may be prepared lazily:
    /// rows are extended upward as the search needs them). classifier.dims() must equal
    /// extractor.dims() (std::invalid_argument otherwise).
    void search(const cv::Mat& bgr, features::PatchFeatureExtractor& extractor,
                const classify::KnnRatioClassifier& classifier, const std::vector<int>& columns,
                Boundary& out);

    /// Number of patches classified by the last search (for benchmarks and tests).
    std::size_t classified_patches() const { return classified_; }
    const ColumnSearchConfig& config() const { return config_; }

  private:
    // Classifies the patch centred on column x with top row y (extends the extractor upward).
    bool traversable_at(int x, int y);
    // True when the confirm_patches - 1 patches above row y (coarse steps apart) are all
    // untraversable too, or reach the top of the search region.
    bool obstacle_confirmed(int x, int y, int coarse);
    // Brackets and refines the transition in column x starting from patch row y0; returns the
    // raw boundary row or NaN when the floor reaches the top of the search region. stop_row,
    // when given, receives the patch row of the first untraversable step (its bracket's top).
    float search_from(int x, int y0, int step, int* stop_row = nullptr);
    // Side edges (ColumnSearchConfig::side_min_contrast): true when the patch at (left, y),
    // called untraversable, has a strong vertical edge beside its middle column and the patch
    // on the middle column's side of that edge is floor.
    bool floor_beside_side_edge(int left, int y);
    // Beam edges (ColumnSearchConfig::beam_edges): true when the patch at (left, y), called
    // traversable, has a strong vertical edge near its middle column and the patch on the
    // middle column's side of that edge is untraversable.
    bool obstacle_at_beam_edge(int left, int y);
    // Contrast of each vertical edge e in [first, last] (between columns left + e and
    // left + e + 1) across the patch at (left, y), into side_strength_[e] (0 elsewhere);
    // returns the strongest e (-1 when none is above 0).
    int measure_vertical_edges(int left, int y, int first, int last);
    // The patch on the beam's side of the edge between columns edge and edge + 1 (the beam,
    // column left + size / 2, lies on the left of it when edge >= the beam column), ending or
    // starting at it, into feature_; counts it as classified.
    void compute_beside_edge(int left, int y, int edge);
    // Floor references (ColumnSearchConfig::floor_reference_rows) of the frame, from the
    // bottom patch rows at up to kReferenceColumns of `columns`.
    void collect_floor_references(const std::vector<int>& columns);
    // The references from reference_rows_, at most `share` of the training floor samples'
    // count of them (evenly spread), into references_.
    void set_floor_references(double share);
    // Grown floor references (ColumnSearchConfig::grow_floor_references) from the searches of
    // columns[i], i in `searched`, whose results are out.raw_rows[i] and stop_rows_[i]; then
    // those searches again with them.
    void grow_floor_references(const std::vector<int>& columns,
                               const std::vector<std::size_t>& searched, Boundary& out);

    ColumnSearchConfig config_;
    std::size_t classified_ = 0;
    // Answers of this frame per (patch row, left edge): valid where stamp == generation_.
    std::vector<std::uint32_t> memo_stamp_;
    std::vector<std::uint8_t> memo_value_;         // kObstacle, kFloor or kFloorBesideSideEdge
    std::size_t memo_key(int left, int y) const {  // the patch at (left, y) in the two tables
        return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
               static_cast<std::size_t>(left);
    }
    static constexpr std::uint8_t kObstacle = 0, kFloor = 1, kFloorBesideSideEdge = 2;
    std::uint32_t generation_ = 0;
    std::vector<float> feature_;                            // scratch feature vector
    features::PatchFeatureExtractor* extractor_ = nullptr;  // during search()
    const classify::KnnRatioClassifier* classifier_ = nullptr;
    ColumnGreySums grey_sums_;              // of the frame, when thin bars are on
    const cv::Mat* bgr_ = nullptr;          // during search()
    RunningColumnSums colour_sums_;         // of the frame's B, G, R, when beam edges are on
    std::vector<std::int32_t> side_sums_;   // scratch: B, G, R sums of a patch's columns
    std::vector<double> side_strength_;     // scratch: each edge's contrast across the patch
    std::vector<float> reference_rows_;     // scratch: the floor references' raw features
    std::vector<float> kept_rows_;          // scratch: those kept under the cap
    std::vector<int> stop_rows_;            // per searched column: search_from's stop_row
    classify::FloorReferences references_;  // of the frame being searched (empty when off)
    int width_ = 0, height_ = 0, top_ = 0;
};
}  // namespace monoscan::segment

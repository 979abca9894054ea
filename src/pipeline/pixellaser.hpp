#pragma once
// PixelLaser (Wang, Dodds, ...: "PixelLaser: computing range from monocular texture") as one
// pipeline: training-patch sampling (2.1), features (2.2), the kNN ratio classifier (2.3),
// bottom-up column search with edge snapping (2.4, 3.2) and boundary -> range scan (2.5).
//
//   PixelLaserModel model = train_pixellaser(frames, config, seed);
//   PixelLaserScanner scanner(model, camera);
//   const auto& result = scanner.scan(bgr, stamp);  // result.scan, result.boundary
//
// No I/O: model files are written and read by io (model_file.hpp) from PixelLaserModel.

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "classify/knn_classifier.hpp"
#include "core/camera_model.hpp"
#include "core/range_scan.hpp"
#include "features/feature_set.hpp"
#include "features/patch_features.hpp"
#include "scan/boundary_to_scan.hpp"
#include "segment/column_search.hpp"
#include "segment/superpixel_vote.hpp"

namespace monoscan::pipeline {

struct PixelLaserConfig {
    features::FeatureSet features = features::FeatureSet::paper_default();
    classify::KnnConfig knn;
    segment::ColumnSearchConfig search;
    scan::ScanConfig scan;
    int patches_per_group = 32;  ///< PixelLaser 2.1: 32 above, 32 below, 32 + 32 further away
    /// Beyond the paper (1 = off, as the paper): patches are also sampled from four copies of
    /// each training frame with every pixel value scaled by augment_gain^-1, ^-1/2, ^1/2 and ^1
    /// (kAugmentSteps), each copy sampled as a further frame would be, so the classifier has
    /// seen the floor and the obstacles as auto-exposure, a shadow or another lamp makes them:
    /// darker and brighter. Scanning is unchanged (the samples are the model). Helps the
    /// simulated lab and hall, hurts the corridors: docs/results.md.
    double augment_gain = 1.0;
    static constexpr std::array<double, 4> kAugmentSteps = {-1.0, -0.5, 0.5, 1.0};
    /// With augment_gain: the darker copies keep the frame's pixel noise (its estimate,
    /// camera::darken_keeping_noise), as a frame taken darker has about the same noise after the
    /// camera's tone curve; false scales the noise down with the values (models from before this
    /// setting). The brighter copies' noise is scaled up either way: noise cannot be taken out.
    bool augment_keep_noise = true;
    /// Beyond the paper (0 = off, as the paper): illumination normalisation before the
    /// features. Every frame, training and scanned alike, is scaled pixel by pixel against its
    /// lightmap (Plagemann et al. IV's damping, camera::lightmap_damping: the grey frame blurred
    /// with sigma 25 px) to this power, so a shadowed or dimly lit floor keeps about the colour
    /// means and Laws energies of the lit floor (the Laws responses are linear, so dividing the
    /// frame by a smooth light divides them by it too). 1 divides by the local light fully.
    /// The study chooses it per environment (feature_study_choosing_light).
    double lightmap_strength = 0.0;
    /// Beyond the paper (off: region_size_px 0): after the search, each SLICO superpixel votes
    /// by the decisions of the searched columns through it (segment/superpixel_vote.hpp).
    segment::SuperpixelVoteConfig superpixels;
    /// Beyond the paper, training only: with enough training frames the search's raw row offset
    /// may be the one fitted to the snapped rows instead of the median of true - raw
    /// (raw_offset.cpp); false keeps the median. The model keeps the offset, not this switch.
    bool fit_raw_offset = true;
    void validate() const;  ///< throws std::invalid_argument naming the field
};

/// A training frame: the image and the true boundary row per image column (the first non-floor
/// row from the bottom, NaN = none), e.g. from segment::boundary_from_mask.
struct LabelledFrame {
    cv::Mat bgr;                      ///< CV_8UC3
    std::vector<float> boundary_row;  ///< one per image column
    /// The first row a scanner searches in this frame: its camera's horizon (as
    /// PixelLaserScanner's search region); 0 = the top row. Training calibrates the raw row
    /// offset over the same region the scans will search.
    int search_top_row = 0;
};

struct PixelLaserModel {
    PixelLaserConfig config;
    int dims = 0;                    ///< = config.features.dims()
    std::vector<float> traversable;  ///< training samples, row-major, raw feature units
    std::vector<float> untraversable;
    /// The z-score map used by the classifier; empty = fit from the samples when scanning.
    std::optional<classify::Standardization> standardization;
    int image_width = 0, image_height = 0;  ///< size of the training frames (0 = unknown)
    /// Throws std::invalid_argument when dims does not match the feature set or the sample
    /// matrices, or a class is empty.
    void validate() const;
};

/// PixelLaser 2.1 patch sampling: per frame, at patches_per_group random columns with a known
/// boundary, the patch immediately above the boundary (untraversable) and immediately below
/// (traversable); at another patches_per_group columns, one patch further above and one further
/// below (and as many of each brightness-scaled copy, see augment_gain).
/// Deterministic for a seed. Throws std::invalid_argument when there are no frames, a
/// frame is not CV_8UC3, its boundary_row size differs from its width, frames differ in size,
/// or a class ends up empty (e.g. no frame has a boundary).
PixelLaserModel train_pixellaser(const std::vector<LabelledFrame>& frames,
                                 const PixelLaserConfig& config, std::uint64_t seed);

/// Where the training patches of one frame lie (top-left corners), for visualising and for
/// patch-accuracy evaluation around a true boundary.
struct PatchSample {
    int x = 0, y = 0;
    bool traversable = false;
};
std::vector<PatchSample> sample_training_patches(int width, int height,
                                                 const std::vector<float>& boundary_row,
                                                 int patch_size, int patches_per_group,
                                                 std::uint64_t seed);

/// Turns frames into range scans with a trained model. Reuses buffers between frames: no
/// allocation per frame after the first. Not thread-safe (one scanner per thread).
class PixelLaserScanner {
  public:
    /// Throws std::invalid_argument when the model is invalid, the camera is invalid, the
    /// model's training size differs from the camera's, or the camera's horizon leaves no floor
    /// rows in the image (horizon at or below the bottom row).
    PixelLaserScanner(const PixelLaserModel& model, const CameraModel& camera);
    /// Ranges from the fitted row-to-range model instead of the camera's mounting (the camera
    /// still gives the bearings).
    PixelLaserScanner(const PixelLaserModel& model, const CameraModel& camera,
                      const camera::RowRangeFit& fit);
    ~PixelLaserScanner();

    struct Result {
        RangeScan scan;
        segment::Boundary boundary;  ///< per beam: boundary.columns[i] is beam i's column
    };
    /// Throws std::invalid_argument when the image is not CV_8UC3 of the camera's size.
    const Result& scan(const cv::Mat& bgr, double stamp);
    /// After scan(): the traversability score (PixelLaser 2.3) of the patch with top-left (x, y)
    /// of the current frame; prepares the rest of the frame on first use. Throws
    /// std::invalid_argument when the patch does not fit in the image.
    double patch_score(int x, int y) const;
    /// The same patch's d_trav, d_untrav and score (pipeline/scan_confidence.hpp's novelty).
    classify::KnnScore patch_details(int x, int y) const;
    bool patch_traversable(int x, int y) const;

    const PixelLaserConfig& config() const;
    const scan::BeamLayout& layout() const;
    std::size_t classified_patches() const;  ///< by the last scan()

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// PixelLaser 2.2's study: patch classification accuracy of each feature alone and of each
/// pair, training on patches sampled (2.1) from `train` and testing on patches sampled from
/// `test`, with the kNN ratio classifier of `knn`. Beyond the paper, a greedy forward selection
/// grows the best pair one feature at a time (the one that helps most), since the best single
/// features are often redundant with each other (e.g. red and green means).
///
/// Also beyond the paper, the sets are ranked, and forward selection grown, by the ROC AUC of
/// the traversability score rather than by the accuracy at one threshold. The threshold is
/// chosen afterwards with the search settings, so the features should order floor above
/// obstacle patches at any threshold; and the top sets' accuracies differ by a few of the
/// study's test patches, less than their noise, while the AUC counts every pair of patches
/// whose order changes. On two draws of the three simulated worlds, ranking by AUC lowered
/// the whole searches' mean boundary error on four and tied on two (docs/results.md).
struct FeatureScore {
    std::vector<features::Feature> features;  ///< the set scored
    double accuracy = 0.0;  ///< fraction of test patches classified right at knn.threshold
    /// P(a floor test patch scores above an obstacle test patch), ties half: the ranking key.
    double auc = 0.0;
};
/// How well the column search does on the study's test frames with one choice of the settings
/// that decide where a column's search stops (segment::ColumnSearchConfig::confirm_patches,
/// classify::KnnConfig::threshold, segment::ColumnSearchConfig::thin_min_contrast and
/// side_min_contrast) and how
/// far its row may snap to an edge (segment::ColumnSearchConfig::snap_radius_px).
struct SearchSettingScore {
    int confirm_patches = 1;
    double threshold = 0.8;
    double thin_min_contrast = 0.0;  ///< segment::ColumnSearchConfig::thin_min_contrast
    double side_min_contrast = 0.0;  ///< segment::ColumnSearchConfig::side_min_contrast
    int snap_radius_px = 10;
    /// Mean absolute boundary error per ray with a true boundary. Unlike `eval`'s mean, which
    /// leaves missed rays out, a missed boundary counts as if it were at the top of the search
    /// region: the robot would take the floor to reach the horizon, as `eval`'s range error
    /// scores a +inf range as range_max. Rays without a true boundary are not scored (as `eval`
    /// leaves out beams without a true range).
    double mean_error_px = 0.0;
    std::size_t rays = 0;      ///< rays with a true boundary
    std::size_t missed = 0;    ///< of those, no boundary found
    std::size_t spurious = 0;  ///< rays without a true boundary where one was found (unscored)
};
struct FeatureStudy {
    std::vector<FeatureScore> singles;  ///< every feature, best first
    std::vector<FeatureScore> pairs;    ///< every pair, best first
    /// Forward selection from the best pair: entry k has k + 2 features, up to
    /// kMaxForwardFeatures; it stops early when no feature raises the AUC.
    std::vector<FeatureScore> forward;
    /// The sets the study chose between (empty when the caller gave one): where the forward
    /// selection from each of the kForwardStarts best pairs ends (the pair itself when no
    /// feature raised its AUC), each set once, the best pair's first. Each is scored by the
    /// two-fold error of its best search setting (SearchSettingScore::mean_error_px), and the
    /// lowest is suggested (the earlier on ties). The top pairs' AUCs differ by less than their
    /// noise, and a path the AUC prefers can search worse by pixels (docs/results.md).
    struct CandidateScore {
        std::vector<features::Feature> features;
        double search_error_px = 0.0;
    };
    std::vector<CandidateScore> candidates;
    std::size_t chosen_candidate = 0;  ///< index into candidates of the suggested set
    /// The search settings of kConfirmGrid x kThresholdGrid x kThinContrastGrid x
    /// kSideContrastGrid x kSnapRadiusGrid with the suggested features, best first (the
    /// defaults, confirm 1, threshold 0.8, no thin bars, no side edges and snap radius 10, win
    /// ties).
    std::vector<SearchSettingScore> search;
    std::size_t train_patches = 0, test_patches = 0;
    int hsv_smoothing = 5;      ///< features::FeatureSet::hsv_smoothing the study ran with
    double augment_gain = 1.0;  ///< PixelLaserConfig::augment_gain of its training patches
    /// The floor references (segment::ColumnSearchConfig::floor_reference_rows) the suggestion
    /// passes to train; set by the caller. The study's own searches run without them (see
    /// kFloorReferenceRows).
    int floor_reference_rows = 0;
    /// Whether the suggestion turns beam edges on (segment::ColumnSearchConfig::beam_edges);
    /// set by the caller. The study's own searches run without them (see kBeamEdges).
    bool beam_edges = false;
    /// Whether the suggestion grows floor references
    /// (segment::ColumnSearchConfig::grow_floor_references); set by the caller. The study's own
    /// searches run without them (see kGrowFloorReferences).
    bool grow_floor_references = false;
    /// feature_study_choosing_augmentation: each gain it tried, in order, with the two-fold
    /// error of that study's best search setting (empty when the study ran with one gain).
    struct AugmentScore {
        double gain = 1.0;
        double search_error_px = 0.0;
    };
    std::vector<AugmentScore> augment_scores;
    /// PixelLaserConfig::lightmap_strength of its frames (0 = none).
    double lightmap_strength = 0.0;
    /// feature_study_choosing_light: the two-fold error of the best study without
    /// illumination normalisation (augmented or not) and with the strength tried, in that
    /// order (empty when it was not tried).
    struct LightmapScore {
        double strength = 0.0;
        double search_error_px = 0.0;
    };
    std::vector<LightmapScore> lightmap_scores;
    static constexpr int kMaxForwardFeatures = 8;
    /// Forward selections grown, from the best pairs, for the candidates.
    static constexpr std::size_t kForwardStarts = 4;
    /// The brightness augmentation `monoscan features` tries besides none
    /// (feature_study_choosing_augmentation): the best of three ranges tried on the lab
    /// (docs/results.md).
    static constexpr double kAugmentGainTried = 1.4;
    /// The floor references `monoscan features` suggests (5 patch rows, the bottom 100 rows of a
    /// 480-row frame). With the grown references, 5 rows did better than 3 in all three
    /// simulated worlds and 6 a little better still, but at 7 rows the lab's first draw begins
    /// to miss obstacles near the robot's feet, so 5 keeps a margin (docs/results.md, "Five
    /// floor reference rows"). Suggested, not chosen: the two halves of the training trajectory
    /// share their light, so the study's two-fold searches cannot see what the references are
    /// for, and searching with them they chose worse settings for the test frames (less
    /// augmentation, confirm 1; docs/results.md, "Floor references").
    static constexpr int kFloorReferenceRows = 5;
    /// `monoscan features` suggests beam edges. Suggested, not chosen, so that the study's
    /// choices stay those it made without them: with the previous suggestion on each of 24
    /// simulated world-draws they lowered the mean boundary and range errors of all three
    /// worlds (docs/results.md, "Beam edges").
    static constexpr bool kBeamEdges = true;
    /// `monoscan features` suggests grown floor references, suggested and not chosen as the
    /// floor references are (the two halves of the training trajectory share their light; on
    /// the 24 simulated world-draws they lowered the mean boundary error of all three worlds;
    /// docs/results.md, "Grown floor references").
    static constexpr bool kGrowFloorReferences = true;
    static constexpr std::array<int, 3> kConfirmGrid = {1, 2, 3};
    static constexpr std::array<double, 5> kThresholdGrid = {0.8, 0.6, 0.7, 0.9, 1.0};
    /// Snap radii (PixelLaser 3.2 "a few pixels"): the default (half a patch) first, a tighter
    /// one, and most of a patch, since the classifier's row can be off by that much where the
    /// two textures blend at a distance.
    static constexpr std::array<int, 3> kSnapRadiusGrid = {10, 6, 14};
    /// Thin-bar contrast (segment::ColumnSearchConfig::thin_min_contrast): off, as the paper,
    /// or 6 grey levels (tried on the lab's test frames with 6 and 8; docs/results.md).
    static constexpr std::array<double, 2> kThinContrastGrid = {0.0, 6.0};
    /// Side edges (segment::ColumnSearchConfig::side_min_contrast): off, as the paper, or 6
    /// levels (tried on the simulated worlds' test frames with 6, 8, 10 and 15; docs/results.md).
    static constexpr std::array<double, 2> kSideContrastGrid = {0.0, 6.0};
    static constexpr std::size_t kSearchSettings =
        kConfirmGrid.size() * kThresholdGrid.size() * kThinContrastGrid.size() *
        kSideContrastGrid.size() * kSnapRadiusGrid.size();
    static constexpr int kSearchColumns = 64;  ///< columns searched per test frame
    /// The set the caller gave for the search settings (feature_study's `search_set`); empty
    /// when the study chose it.
    std::vector<features::Feature> given;
    /// The set the search settings go with: `given`, else the chosen candidate, else the last
    /// forward-selection set (the largest that still helped), else the best pair; empty when
    /// there are no pairs.
    std::vector<features::Feature> suggested_features() const;
};
/// Beyond PixelLaser 2.2: features besides features::all_features() for the study (the
/// hue-saturation histogram's bins, features::hs_histogram_features()). `always` false: they
/// join the pool the singles, pairs and forward selections choose from; true: every candidate
/// set gets them appended before its search study (the pool stays PixelLaser's). Empty: the
/// study as before.
struct StudyPool {
    std::vector<features::Feature> extra;
    bool always = false;
};

/// Progress of a study: called once per candidate slot (FeatureStudy::kForwardStarts per study
/// run) when its search study ends, or at once for a slot without its own set (a repeated set,
/// a given set's other slots). From any thread, never two calls at a time.
using StudyProgress = std::function<void()>;

/// `search_set` (optional): study the search settings for this set instead of the suggested
/// one (singles, pairs and forward selection are computed all the same). Throws
/// std::invalid_argument as train_pixellaser does, or when the test frames give no patches of
/// one class.
FeatureStudy feature_study(const std::vector<LabelledFrame>& train,
                           const std::vector<LabelledFrame>& test, const PixelLaserConfig& config,
                           std::uint64_t seed,
                           const std::vector<features::Feature>& search_set = {},
                           const StudyProgress& progress = {}, const StudyPool& pool = {});

/// Beyond the paper: brightness augmentation (PixelLaserConfig::augment_gain) chosen per
/// environment, as the thin bars are. Runs feature_study without augmentation and with
/// `gain` (> 1) and returns the study whose best search setting has the lower two-fold error
/// (SearchSettingScore::mean_error_px; no augmentation wins ties and studies without search
/// settings), with both errors in FeatureStudy::augment_scores. Augmentation helps where the
/// classes differ in more than brightness and the light changes; where brightness is what
/// tells the floor from the walls, it hurts (docs/results.md). `gain` 1 runs one study.
FeatureStudy feature_study_choosing_augmentation(
    const std::vector<LabelledFrame>& train, const std::vector<LabelledFrame>& test,
    const PixelLaserConfig& config, double gain, std::uint64_t seed,
    const std::vector<features::Feature>& search_set = {}, const StudyProgress& progress = {},
    const StudyPool& pool = {});

/// Beyond the paper: the stopping rule's three settings and the snap radius chosen per
/// environment, as the features are. A model with `config`'s features is trained on `train`
/// (PixelLaser 2.1-2.3); for each stopping rule of the grid, the raw offset is measured on
/// `train` as train_pixellaser does, kSearchColumns columns of each `test` frame are searched,
/// and their raw rows snapped with each radius are scored (SearchSettingScore);
/// then the same with `train` and `test` swapped (two-fold), and the scores are pooled. Best
/// first. Throws std::invalid_argument as train_pixellaser does, or when `test` is empty.
std::vector<SearchSettingScore> search_setting_study(const std::vector<LabelledFrame>& train,
                                                     const std::vector<LabelledFrame>& test,
                                                     const PixelLaserConfig& config,
                                                     std::uint64_t seed);

}  // namespace monoscan::pipeline

#pragma once
// A confidence in [0, 1] per scan, so that degraded frames (a blacked-out or capped lens, heavy
// blur, overexposure, a wrong mounting) are flagged rather than trusted (docs/robustness.md,
// "Per-scan confidence"). Beyond the papers: PixelLaser has no notion of a frame it cannot
// read. Three terms, each in [0, 1], measured on the patches the scan's column search saw:
//
//  - decided: the share of measured beams whose column search found a boundary, or reached the
//    horizon with the patch just above it (where the camera sees no floor) not called floor. A
//    frame in which no column stops and the floor seems to go on above the horizon claims free
//    space it cannot have seen: a black frame (black patches are nearer the dark floor samples
//    than the walls), or a camera pitched up from what its file says. A column that reached the
//    horizon below a wall is decided: the wall lies beyond the search, farther than range_max.
//  - margin: how clearly the kNN ratio (PixelLaser 2.3) decided each patch: below the boundary
//    ln(score / t) (floor), for the patch above it ln(t / score) (obstacle), each clamped to
//    [0, margin_full_ln] and scaled to [0, 1], then averaged. Blur pulls scores toward t.
//  - familiar: the share of patches within novelty_factor times the training set's own
//    nearest-neighbour distance: for each training sample the leave-one-out mean distance to
//    its N nearest samples of its class (N as the classifier's), the novelty_quantile of those
//    over the training set; a scanned patch's distance is the smaller of d_trav and d_untrav.
//    A margin alone rated an all-black frame confident (its patches are far from both classes
//    but relatively nearer the dark floor); the distance itself says the patch is like nothing
//    the model was trained on.
//
// confidence = decided x margin x familiar: any one failing makes the scan untrustworthy, and
// the product keeps the ordering of each term (a blurrier frame is never more confident).
//
//   const ScanConfidenceMeter meter(model, camera);            // once: training distances
//   const auto& result = scanner.scan(bgr, stamp);
//   const ScanConfidence c = meter.assess(scanner, result);    // per frame
//   withhold_unseen_free_space(scan, c.confidence, config.min_confidence);
//
// No I/O.

#include <cstddef>

#include "core/camera_model.hpp"
#include "core/range_scan.hpp"
#include "pipeline/pixellaser.hpp"

namespace monoscan::pipeline {

struct ScanConfidenceConfig {
    int sample_columns = 16;         ///< beams whose patches are measured (evenly spread; <= beams)
    double margin_full_ln = 0.7;     ///< |ln(score / t)| at which a patch counts fully decided
    double novelty_quantile = 0.95;  ///< of the training set's leave-one-out distances
    double novelty_factor = 2.0;     ///< a patch farther than factor x that quantile is novel
    /// Below this a scan is not trusted: its "free to range_max" beams become NaN
    /// (withhold_unseen_free_space), and `map` / `localize` skip it by default.
    double min_confidence = 0.5;
    std::size_t max_training_samples = 2000;  ///< per class, for the training distances
    void validate() const;                    ///< throws std::invalid_argument naming the field
};

struct ScanConfidence {
    double confidence = 0.0;  ///< decided x margin x familiar, in [0, 1]
    double decided = 0.0;     ///< share of measured beams with a boundary or a wall above
    double margin = 0.0;      ///< mean scaled decision margin of the measured patches
    double familiar = 0.0;    ///< share of measured patches not novel
    std::size_t patches = 0;  ///< patches measured
};

class ScanConfidenceMeter {
  public:
    /// Computes the training set's leave-one-out nearest-neighbour distances (at most
    /// config.max_training_samples per class, evenly strided). Throws std::invalid_argument
    /// when the model, camera or config is invalid.
    ScanConfidenceMeter(const PixelLaserModel& model, const CameraModel& camera,
                        const ScanConfidenceConfig& config = {});
    /// The confidence of the scan `scanner` made last (`result` is what it returned). Uses the
    /// scanner's own classifier and features (PixelLaserScanner::patch_details). Const and
    /// thread-safe given one scanner per thread.
    ScanConfidence assess(const PixelLaserScanner& scanner,
                          const PixelLaserScanner::Result& result) const;
    /// The novelty_quantile of the training set's leave-one-out distances (z-score units).
    double training_distance() const { return training_distance_; }
    const ScanConfidenceConfig& config() const { return config_; }

  private:
    ScanConfidenceConfig config_;
    int width_ = 0, height_ = 0;
    double training_distance_ = 0.0;
};

/// A scan under `min_confidence` has not seen the free space it claims: every +inf beam
/// ("free up to range_max") becomes NaN (no information). Hits are kept: an obstacle claim
/// makes a robot more careful, not less. Returns the beams changed.
std::size_t withhold_unseen_free_space(RangeScan& scan, double confidence, double min_confidence);

}  // namespace monoscan::pipeline

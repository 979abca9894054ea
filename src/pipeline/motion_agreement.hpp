#pragma once
// Whether a run of scans agrees with the robot's motion (docs/robustness.md, "Scans against the
// motion"). A camera whose file gives the wrong pitch or height makes scans that look normal one
// by one: a pitch 10 deg down from the truth shortens every range, yet each frame is read with
// full confidence. Over a run the error shows: moving 0.3 m toward a wall 2 m away must shorten
// its range by 0.3 m, and compressed ranges do not change that much. Beyond the papers.
//
// For each scan i, the first later scan j at least min_move_m away (by the poses; searched from
// scan i-1's partner on, so the cost is linear in the scans): every hit of
// scan i is moved into scan j's frame by the poses, and where scan j's beam in that direction
// hits too, |r_j - d| / d is its disagreement (d: the predicted range). A pair's figure is the
// median over its beams (at least min_beams), the run's the median over its pairs (at least
// min_pairs; fewer, and there is no verdict: a robot that only turned tells nothing). Medians,
// because beams that see past an edge in one scan and not the other disagree by any amount.
//
// Scans are in the robot frame (as io::PosedScan's). No I/O.

#include <cstddef>
#include <limits>
#include <span>

#include "core/pose2.hpp"
#include "core/range_scan.hpp"

namespace monoscan::pipeline {

struct MotionAgreementConfig {
    double min_move_m = 0.3;  ///< pairs of scans at least this far apart
    int min_beams = 5;        ///< hits of scan i that land on hits of scan j, per pair
    int min_pairs = 3;        ///< fewer pairs: no verdict
    /// Above this median relative disagreement the scans do not fit the motion: on simulated
    /// runs with the right camera file 0.01-0.05, with its pitch 10 deg down 0.29.
    double max_disagreement = 0.15;
    void validate() const;  ///< throws std::invalid_argument naming the field
};

struct MotionAgreement {
    int pairs = 0;  ///< pairs of scans measured
    /// Median over the pairs of the median |r_j - d| / d; NaN without pairs.
    double disagreement = std::numeric_limits<double>::quiet_NaN();
    bool has_verdict(const MotionAgreementConfig& c) const { return pairs >= c.min_pairs; }
    bool disagrees(const MotionAgreementConfig& c) const {
        return has_verdict(c) && disagreement > c.max_disagreement;
    }
};

/// `poses[k]` is T_world_robot of `scans[k]`; the two spans have the same size
/// (std::invalid_argument otherwise).
MotionAgreement motion_agreement(std::span<const RangeScan> scans, std::span<const Pose2> poses,
                                 const MotionAgreementConfig& config = {});

}  // namespace monoscan::pipeline

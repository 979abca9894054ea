#pragma once
// The steps of `monoscan localize` (cmd_localize.cpp orchestrates them): the odometry the filter
// runs on, its start, the run over the scans (with the particle pictures) and the summary.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/pose2.hpp"
#include "io/map_picture.hpp"
#include "io/scan_sequence.hpp"
#include "io/trajectory_csv.hpp"
#include "localization/config.hpp"
#include "localization/mcl.hpp"
#include "localization/tracking_score.hpp"
#include "mapping/log_odds_update.hpp"
#include "mapping/scan_cut.hpp"

namespace monoscan::cli {

/// The comma-separated numbers of `option`; with n > 0 exactly n of them. Throws UsageError
/// naming the option when one is not a number, not finite or beyond +-io::kMaxCoordinateM.
std::vector<double> parse_option_numbers(const std::string& text, const char* option,
                                         std::size_t n);

/// The filter's settings: `config` (the knobs given as options) with the particle and beam
/// counts, the seed and `sigma_hit_m` (<= 0: the default). UsageError naming the field when
/// they are not valid.
localization::LocalizationConfig localize_config(localization::LocalizationConfig config,
                                                 int particles, int beams, std::uint64_t seed,
                                                 double sigma_hit_m);

/// The odometry of scans [first, last): the sequence's own, or with `noise` ("fraction,
/// deg_per_m", "" = none) made from the reference poses (localization::noisy_odometry, `seed`).
/// Throws monoscan::Error naming the sequence when a scan lacks what that needs.
std::vector<Pose2> localize_odometry(const io::ScanSequence& seq, int first, int last,
                                     const std::string& noise, std::uint64_t seed);

/// True when every scan of [first, last) has a reference pose.
bool has_reference_poses(const io::ScanSequence& seq, int first, int last);

/// Starts the filter: over all free space (`global`), at `initial` ("x,y,theta_deg"), or else
/// at scan `first`'s reference pose (UsageError when it has none).
void start_filter(localization::MonteCarloLocalizer& mcl, bool global, const std::string& initial,
                  const io::ScanSequence& seq, int first);

/// The particle clouds of chosen steps (-1 = before the first update) over the known part of
/// the map (plus 1 m), with the estimated track so far: <prefix>_step<k>.png.
class StepPictures {
  public:
    /// `prefix` "" = no pictures; `steps` the --png-steps text.
    StepPictures(const std::filesystem::path& prefix, const std::string& steps,
                 const mapping::OccupancyGrid& grid);
    bool wanted(int step) const { return steps_.count(step) > 0; }
    void draw(int step, const localization::MonteCarloLocalizer& mcl,
              const std::vector<Eigen::Vector2d>& track, const std::optional<Pose2>& truth,
              const Pose2& estimate) const;

  private:
    std::filesystem::path prefix_;
    std::set<int> steps_;
    io::MapPicture base_;
};

/// What a run of the filter gives: the trajectory, the error against the reference poses and
/// the counts the summary reports.
struct LocalizeRun {
    std::vector<io::TrajectoryRow> trajectory;
    localization::TrackingScoreResult score;
    int jumps = 0, no_beams = 0, no_returns = 0;
    int unconfident = 0;      ///< scans under min_confidence: odometry only
    int with_confidence = 0;  ///< scans that carry a confidence at all (a laser's do not)
    bool converged = false;
};
/// The filter over scans [first, last), scan i moved by odometry[i - first] and cut to `cut`;
/// the error is scored after the first `skip` steps. A scan whose confidence is under
/// `min_confidence` (pipeline/scan_confidence.hpp) moves the particles by odometry only.
/// Throws monoscan::Error naming the sequence's file and line for a scan the cut refuses.
LocalizeRun run_filter(localization::MonteCarloLocalizer& mcl, const io::ScanSequence& seq,
                       int first, int last, const std::vector<Pose2>& odometry,
                       const mapping::ScanCut& cut, int skip, double min_confidence,
                       const StepPictures& pictures, bool quiet);

/// The summary lines of a run (warnings, the error after `skip` scans, convergence).
void print_localize_summary(std::ostream& out, const LocalizeRun& run, int skip,
                            double min_confidence, bool have_reference, double converged_spread_m);

}  // namespace monoscan::cli

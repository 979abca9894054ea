#pragma once
// Grid-based Rao-Blackwellized particle filter SLAM in the manner of GridSLAM / GMapping
// (Grisetti, Stachniss, Burgard, "Improved techniques for grid mapping with Rao-Blackwellized
// particle filters", IEEE T-RO 2007; the filter Taylor et al. run with 50 particles). Each
// particle holds a pose history and a map (a distance map shared copy-on-write with the other
// particles, slam/distance_map.hpp). Per scan and particle:
//   1. draw a pose from the odometry motion model (eq. 8's prior),
//   2. scan-match it against the particle's own map (IV-A: the proposal's peak),
//   3. evaluate the likelihood times the motion prior at points around the match, fit a
//      Gaussian to them and draw the new pose from it (eqs. 12-17),
//   4. multiply the weight by the normaliser eta of those points (eq. 18: w_t = w_{t-1} eta),
//   5. insert the scan into the particle's map at the new pose.
// Then it resamples (low variance) only when N_eff = 1 / sum w^2 drops below
// resample_neff_fraction * N (IV-B, selective resampling).
// With config.walls enabled (`slam --walls`), Taylor et al.'s Manhattan heading correction
// (slam/manhattan_heading.hpp) is applied per particle between steps 3 and 5: the scan's wall
// segments, taken into the world with the particle's own pose, turn its heading toward the
// shared cardinal axes by at most walls.max_correction_deg, before the scan is mapped.
// Particles are processed in parallel (TBB); each draws from its own generator seeded by
// (seed, scan, particle), so a seed gives the same result with any number of threads.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/pose2.hpp"
#include "core/range_scan.hpp"
#include "localization/config.hpp"
#include "localization/motion_model.hpp"
#include "segment/wall_segments.hpp"
#include "slam/config.hpp"
#include "slam/distance_map.hpp"
#include "slam/manhattan_heading.hpp"
#include "slam/scan_matcher.hpp"

namespace monoscan::slam {

enum class SlamStatus {
    kOk,            ///< matched, weighted and mapped
    kFirstScan,     ///< the first scan: mapped at the first odometry pose
    kFewBeams,      ///< too few returns to match: moved by odometry, weighted, mapped
    kOdometryJump,  ///< the odometry step was implausibly large: the motion was skipped
};

struct SlamUpdate {
    SlamStatus status = SlamStatus::kOk;
    Pose2 best_pose;  ///< pose of the particle with the largest weight
    double neff = 0.0;
    bool resampled = false;
    int beams_used = 0;
    long evaluations = 0;  ///< likelihood evaluations of all particles (scan matching cost)
    /// With config.walls: the scan's wall segments, whether the particles' headings were
    /// corrected (false before the axes are set and settled), and the largest heading change
    /// the correction made to any particle (radians, >= 0, <= walls.max_correction_deg).
    int walls = 0;
    bool walls_applied = false;
    double wall_correction_max_rad = 0.0;
};

class GridSlam {
  public:
    /// Validates the config.
    explicit GridSlam(const RbpfConfig& config);

    /// One filter step. `odom`: the robot's odometry pose at the scan (only its change since
    /// the previous update is used; the first one is the map frame's origin pose). `scan` is
    /// seen from T_robot_sensor. Throws std::invalid_argument for a non-finite or absurd
    /// odometry pose (beyond config.max_extent_m) or an inconsistent scan.
    /// With config.walls, `walls` (robot frame) are the scan's wall segments, e.g. of a camera
    /// frame's floor contour (FloodScanResult::walls); nullptr: extracted from the scan's points.
    SlamUpdate update(const Pose2& odom, const RangeScan& scan,
                      const Pose2& T_robot_sensor = Pose2(),
                      const std::vector<segment::WallSegment>* walls = nullptr);

    std::size_t particle_count() const { return particles_.size(); }
    /// Index of the particle with the largest weight.
    std::size_t best_particle() const;
    /// Pose history of particle i, one pose per update so far (T_map_robot).
    std::vector<Pose2> trajectory(std::size_t i) const;
    const DistanceMap& map(std::size_t i) const { return particles_[i].map; }
    Pose2 pose(std::size_t i) const { return particles_[i].pose; }
    /// Normalised weights.
    std::vector<double> weights() const;
    /// Bytes held by the particles' maps (distinct blocks) and the pose histories.
    std::size_t memory_bytes() const;
    int resample_count() const { return resamples_; }
    const RbpfConfig& config() const { return config_; }
    /// With config.walls: the cardinal axes (radians, modulo a quarter turn), once set.
    std::optional<double> wall_axis() const { return wall_axis_; }

  private:
    struct Particle {
        Pose2 pose;
        double log_weight = 0.0;
        DistanceMap map;
        std::int32_t node = -1;  ///< its latest pose in history_
    };
    struct Node {
        Pose2 pose;
        std::int32_t parent = -1;
    };
    /// The odometry step of one update and its noise (standard deviations).
    struct Motion {
        localization::OdometryDelta delta;
        double sd_rot1 = 0.0, sd_trans = 0.0, sd_rot2 = 0.0;
    };
    /// Moves, matches, weighs and maps particle i for scan number step_; the pose goes to
    /// history_[node]. Returns the likelihood evaluations it made.
    long step_particle(std::size_t i, const Motion& motion, bool match, std::int32_t node,
                       bool correct_heading);
    void resample();
    /// Sets the axes from the first walls, refines them while settling (as ManhattanHeading,
    /// with the best particle's pose); true once the particles' headings are to be corrected.
    bool update_wall_axis(const Pose2& pose);

    RbpfConfig config_;
    localization::LocalizationConfig sampler_;  ///< the motion model in variance form
    ScanLikelihood likelihood_;
    std::vector<Particle> particles_;
    std::vector<Node> history_;  ///< every particle's poses, as a tree (parents by index)
    std::optional<Pose2> last_odom_;
    std::uint64_t step_ = 0;
    int resamples_ = 0;
    std::vector<segment::WallSegment> walls_;  ///< this scan's, robot frame
    std::optional<double> wall_axis_;
    double wall_settle_m_ = 0.0;
    std::vector<double> wall_corrections_;  ///< per particle, this scan's |heading change|
};

}  // namespace monoscan::slam

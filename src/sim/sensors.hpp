#pragma once
// Range sensors and odometry from the same scene as the camera: a planar 2-D laser, a tilting
// 3-D laser sweep and wheel odometry with the usual rotation/translation noise model.

#include <vector>

#include <Eigen/Core>

#include "core/pose2.hpp"
#include "core/range_scan.hpp"
#include "sim/random.hpp"
#include "sim/scene.hpp"

namespace monoscan::sim {

struct LaserConfig {
    double fov_deg = 180.0;  ///< field of view, centred on the robot's x axis
    int beams = 361;         ///< beams over the field of view (first and last included)
    double range_min_m = 0.02;
    double range_max_m = 8.0;     ///< no hit within this range gives +inf
    double noise_sigma_m = 0.01;  ///< Gaussian range noise
    double height_m = 0.20;       ///< scan plane above the floor
    double x_m = 0.0;             ///< forward offset of the laser from the robot origin
    /// Throws std::invalid_argument naming the field.
    void validate() const;
};

/// One planar scan from pose T_world_robot (bearings in the robot frame, ROS conventions).
/// Obstacles that do not reach the scan plane are not seen, as with a real laser.
RangeScan simulate_laser(const Scene& scene, const Pose2& T_world_robot, const LaserConfig& config,
                         Rng& rng);

struct SweepConfig {
    double fov_deg = 180.0;       ///< horizontal field of view of each line
    int beams = 181;              ///< beams per line
    double tilt_min_deg = -35.0;  ///< nodding range of the scan plane (negative looks down)
    double tilt_max_deg = 15.0;
    int lines = 25;  ///< scan lines per sweep
    double range_max_m = 8.0;
    double noise_sigma_m = 0.01;
    double height_m = 0.35;  ///< tilt axis above the floor
    void validate() const;
};

/// The points (robot frame, metres) of one sweep of a laser nodding about its y axis. Beams
/// without a hit within range are left out.
std::vector<Eigen::Vector3f> simulate_sweep(const Scene& scene, const Pose2& T_world_robot,
                                            const SweepConfig& config, Rng& rng);

/// Odometry noise (Probabilistic Robotics 5.4): a motion is a rotation, a translation and a
/// rotation; each part gets Gaussian noise with a standard deviation proportional to the
/// parts' sizes.
struct OdometryNoise {
    double rot_per_rot = 0.03;      ///< rad of rotation error per rad turned
    double rot_per_trans = 0.02;    ///< rad of rotation error per metre driven
    double trans_per_trans = 0.03;  ///< m of translation error per metre driven
    double trans_per_rot = 0.005;   ///< m of translation error per rad turned
    void validate() const;
};

/// Integrates noisy wheel odometry along a true trajectory. Starts at the identity in its own
/// odometry frame.
class Odometry {
  public:
    explicit Odometry(const OdometryNoise& noise = {});
    /// Feeds the next true pose; returns the odometry pose after it. The first call only sets
    /// the reference and returns the identity.
    Pose2 update(const Pose2& T_world_robot, Rng& rng);
    const Pose2& pose() const { return pose_; }

  private:
    OdometryNoise noise_;
    bool started_ = false;
    Pose2 last_truth_;
    Pose2 pose_;
};

}  // namespace monoscan::sim

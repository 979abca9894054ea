#pragma once
// Monte Carlo localization (Thrun, Burgard, Fox, Probabilistic Robotics, table 8.2; the
// algorithm PixelLaser 3.4 runs on camera scans). Each update moves every particle with the
// odometry motion model, weights it with the likelihood field of (a subset of) the scan's
// beams, and resamples with the low-variance sampler when the effective sample size drops
// below a fraction of N. Beams that carry a sigma (camera scans) are weighted with
// sigma_hit^2 + sigma^2, so uncertain far beams count less. +inf beams (nothing within
// range_max) count as free rays (config.free_ray_max_m); NaN beams are not used. The
// likelihood is tempered when it would collapse the particle set (config.min_neff_ratio).
// Deterministic for a given seed. Not thread-safe.

#include <optional>
#include <random>
#include <utility>
#include <vector>

#include "core/pose2.hpp"
#include "core/range_scan.hpp"
#include "localization/config.hpp"
#include "localization/likelihood_field.hpp"
#include "localization/motion_model.hpp"

namespace monoscan::localization {

struct Particle {
    Pose2 pose;           ///< T_map_robot
    double weight = 0.0;  ///< normalised: the weights sum to 1
};

enum class UpdateStatus {
    kOk,            ///< moved and weighted
    kNoBeams,       ///< the scan had no usable beam: motion only
    kOdometryJump,  ///< the odometry step was implausibly large: motion skipped
};

struct UpdateResult {
    UpdateStatus status = UpdateStatus::kOk;
    Pose2 estimate;          ///< mean of the densest particle cluster
    double spread_m = 0.0;   ///< weighted standard deviation of all particle positions
    bool converged = false;  ///< spread_m < config.converged_spread_m
    double neff = 0.0;       ///< effective sample size before resampling
    bool resampled = false;
    int beams_used = 0;
    /// The exponent the scan's log-likelihood was multiplied by: config.log_likelihood_scale,
    /// or less when adaptive tempering (config.min_neff_ratio) flattened it.
    double likelihood_exponent = 0.0;
};

class MonteCarloLocalizer {
  public:
    /// Keeps a reference to `field`, which must outlive the localizer. Validates the config.
    MonteCarloLocalizer(const LocalizationConfig& config, const LikelihoodField& field);

    /// Tracking: particles drawn around `T_map_robot` with the config's init sigmas.
    void initialize_pose(const Pose2& T_map_robot);
    /// Global localization: positions uniform over the map's free cells, headings uniform;
    /// config.global_oversampling times config.particles of them until the first update with
    /// beams resamples them down to config.particles. Throws std::invalid_argument when the
    /// map has no free cell.
    void initialize_global();

    /// Starts from the given particles (weights normalised here; all zero means uniform).
    /// Throws std::invalid_argument when empty or a weight is negative or not finite.
    void initialize_particles(std::vector<Particle> particles);

    /// One filter step: `odom` is the robot's odometry pose at the scan (any frame; only its
    /// change since the previous update is used), `scan` is seen from T_robot_sensor.
    /// Throws std::logic_error before initialisation, std::invalid_argument for a bad scan.
    UpdateResult update(const Pose2& odom, const RangeScan& scan,
                        const Pose2& T_robot_sensor = Pose2());

    const std::vector<Particle>& particles() const { return particles_; }
    const LocalizationConfig& config() const { return config_; }
    /// The estimate of the current particle set (densest cluster's weighted mean).
    Pose2 estimate() const;
    /// Weighted standard deviation of the particle positions, metres.
    double spread() const;

    /// Low-variance resampling (Probabilistic Robotics table 4.4) of `particles` into
    /// `out` (`count` particles, 0 = as many as `particles`), using one uniform draw from
    /// `rng`. Weights become 1/count.
    static void low_variance_resample(const std::vector<Particle>& particles,
                                      std::vector<Particle>& out, std::mt19937_64& rng,
                                      std::size_t count = 0);

  private:
    struct Beam {
        double x, y;     ///< end point in the robot frame, metres
        double inv_var;  ///< 1 / (sigma_hit^2 + sigma_beam^2)
        bool free_ray;   ///< no return: the ray from (sx, sy) to (x, y) should be free
        double sx, sy;   ///< the sensor in the robot frame, metres (free rays)
    };
    /// `spread_m`: the cloud's spread before the update (widens the model, see config).
    void select_beams(const RangeScan& scan, const Pose2& T_robot_sensor, double spread_m);
    /// log_likelihoods_[i] = sum over beams of log p for particle i. Free rays are traced
    /// beam by beam over chunks of particles (LikelihoodField::min_distances_along).
    void compute_log_likelihoods();
    /// Sets the normalised weights prior * likelihood^exponent; returns their N_eff.
    double weigh(double exponent);
    /// The likelihood exponent of adaptive tempering (config.min_neff_ratio) and the N_eff of
    /// the weights, which it leaves set with that exponent.
    std::pair<double, double> tempered_exponent();

    LocalizationConfig config_;
    const LikelihoodField& field_;
    std::mt19937_64 rng_;
    std::vector<Particle> particles_, scratch_;
    std::vector<double> prior_log_weights_, log_likelihoods_;
    std::vector<Beam> beams_;
    std::vector<Beam> hit_beams_, free_beams_;          ///< beams_ split, each in beams_' order
    std::vector<LikelihoodField::Segment> segments_;    ///< free rays of a chunk of particles
    std::vector<float> traced_;                         ///< their closest approaches, metres
    std::vector<std::pair<double, double>> rotations_;  ///< cos, sin of each particle's heading
    std::vector<float> log_p_table_;       ///< log(z_hit exp(-u/2) + z_rand) on a grid of u
    std::vector<float> log_p_free_table_;  ///< log(z_hit (1 - exp(-u/2)) + z_rand), free rays
    double table_step_inv_ = 1.0;
    std::optional<Pose2> last_odom_;
};

}  // namespace monoscan::localization

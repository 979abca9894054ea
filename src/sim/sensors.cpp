#include "sim/sensors.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace monoscan::sim {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

void require(bool ok, const char* config, const char* field, const char* why) {
    if (!ok) throw std::invalid_argument(std::string(config) + ": " + field + " " + why);
}

}  // namespace

void LaserConfig::validate() const {
    require(fov_deg > 0.0 && fov_deg <= 360.0, "laser", "fov_deg", "must be in (0, 360]");
    require(beams >= 2, "laser", "beams", "must be at least 2");
    require(range_min_m >= 0.0 && range_max_m > range_min_m, "laser", "range_min_m/range_max_m",
            "must satisfy 0 <= min < max");
    require(noise_sigma_m >= 0.0, "laser", "noise_sigma_m", "must not be negative");
    require(height_m > 0.0, "laser", "height_m", "must be above the floor");
}

void SweepConfig::validate() const {
    require(fov_deg > 0.0 && fov_deg <= 360.0, "sweep", "fov_deg", "must be in (0, 360]");
    require(beams >= 2 && lines >= 1, "sweep", "beams/lines", "must be at least 2 / 1");
    require(tilt_min_deg <= tilt_max_deg && tilt_min_deg > -90.0 && tilt_max_deg < 90.0, "sweep",
            "tilt_min_deg/tilt_max_deg", "must satisfy -90 < min <= max < 90");
    require(range_max_m > 0.0, "sweep", "range_max_m", "must be positive");
    require(noise_sigma_m >= 0.0, "sweep", "noise_sigma_m", "must not be negative");
    require(height_m > 0.0, "sweep", "height_m", "must be above the floor");
}

void OdometryNoise::validate() const {
    require(rot_per_rot >= 0.0 && rot_per_trans >= 0.0 && trans_per_trans >= 0.0 &&
                trans_per_rot >= 0.0,
            "odometry", "noise", "coefficients must not be negative");
}

RangeScan simulate_laser(const Scene& scene, const Pose2& T_world_robot, const LaserConfig& config,
                         Rng& rng) {
    config.validate();
    RangeScan scan;
    const double fov = config.fov_deg * kDeg;
    scan.angle_min = -0.5 * fov;
    scan.angle_increment = fov / (config.beams - 1);
    scan.range_min = config.range_min_m;
    scan.range_max = config.range_max_m;
    scan.ranges.resize(static_cast<std::size_t>(config.beams));
    scan.sigmas.assign(static_cast<std::size_t>(config.beams),
                       static_cast<float>(config.noise_sigma_m));
    const Eigen::Vector2d origin = T_world_robot * Eigen::Vector2d(config.x_m, 0.0);
    for (int i = 0; i < config.beams; ++i) {
        const double bearing = T_world_robot.theta + scan.angle(static_cast<std::size_t>(i));
        const Eigen::Vector3d o(origin.x(), origin.y(), config.height_m);
        const Eigen::Vector3d d(std::cos(bearing), std::sin(bearing), 0.0);
        const Hit hit = scene.cast(o, d, config.range_max_m * 1.05);
        double range = std::numeric_limits<double>::infinity();
        if (hit.surface == Surface::kSide) {
            range = hit.t + config.noise_sigma_m * rng.normal();
            if (range > config.range_max_m) range = std::numeric_limits<double>::infinity();
            if (range < config.range_min_m) range = std::numeric_limits<double>::quiet_NaN();
        }
        scan.ranges[static_cast<std::size_t>(i)] = static_cast<float>(range);
    }
    return scan;
}

std::vector<Eigen::Vector3f> simulate_sweep(const Scene& scene, const Pose2& T_world_robot,
                                            const SweepConfig& config, Rng& rng) {
    config.validate();
    std::vector<Eigen::Vector3f> points;
    const double c = std::cos(T_world_robot.theta), s = std::sin(T_world_robot.theta);
    const Eigen::Vector3d origin(T_world_robot.x, T_world_robot.y, config.height_m);
    for (int line = 0; line < config.lines; ++line) {
        const double f = config.lines == 1 ? 0.5 : static_cast<double>(line) / (config.lines - 1);
        const double tilt =
            (config.tilt_min_deg + f * (config.tilt_max_deg - config.tilt_min_deg)) * kDeg;
        for (int b = 0; b < config.beams; ++b) {
            const double bearing =
                (-0.5 + static_cast<double>(b) / (config.beams - 1)) * config.fov_deg * kDeg;
            // Robot-frame beam direction: bearing about z, then the plane tilted about the
            // laser's y axis (tilt < 0 looks down).
            const Eigen::Vector3d d_robot(std::cos(tilt) * std::cos(bearing),
                                          std::cos(tilt) * std::sin(bearing), std::sin(tilt));
            const Eigen::Vector3d d(c * d_robot.x() - s * d_robot.y(),
                                    s * d_robot.x() + c * d_robot.y(), d_robot.z());
            const Hit hit = scene.cast(origin, d, config.range_max_m);
            if (!hit.hit() || hit.surface == Surface::kCeiling) continue;
            const double range = hit.t + config.noise_sigma_m * rng.normal();
            const Eigen::Vector3d p(d_robot.x() * range, d_robot.y() * range,
                                    config.height_m + d_robot.z() * range);
            points.push_back(p.cast<float>());
        }
    }
    return points;
}

Odometry::Odometry(const OdometryNoise& noise) : noise_(noise) { noise_.validate(); }

Pose2 Odometry::update(const Pose2& T_world_robot, Rng& rng) {
    if (!started_) {
        started_ = true;
        last_truth_ = T_world_robot;
        return pose_;
    }
    const Pose2 delta = last_truth_.between(T_world_robot);
    last_truth_ = T_world_robot;
    const double trans = std::hypot(delta.x, delta.y);
    const double rot1 = trans > 1e-6 ? std::atan2(delta.y, delta.x) : 0.0;
    const double rot2 = normalize_angle(delta.theta - rot1);
    auto noisy = [&](double value, double sigma) { return value + sigma * rng.normal(); };
    const double n_rot1 =
        noisy(rot1, noise_.rot_per_rot * std::abs(rot1) + noise_.rot_per_trans * trans);
    const double n_trans =
        noisy(trans, noise_.trans_per_trans * trans +
                         noise_.trans_per_rot * (std::abs(rot1) + std::abs(rot2)));
    const double n_rot2 =
        noisy(rot2, noise_.rot_per_rot * std::abs(rot2) + noise_.rot_per_trans * trans);
    const Pose2 measured(n_trans * std::cos(n_rot1), n_trans * std::sin(n_rot1), n_rot1 + n_rot2);
    pose_ = pose_ * measured;
    return pose_;
}

}  // namespace monoscan::sim

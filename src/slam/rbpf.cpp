#include "slam/rbpf.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <numeric>
#include <random>
#include <stdexcept>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <Eigen/Geometry>

namespace monoscan::slam {

namespace {

// SplitMix64: decorrelates the per-particle seeds.
std::uint64_t mix(std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}

double log_sum_exp(const double* v, std::size_t n) {
    const double m = *std::max_element(v, v + n);
    double s = 0.0;
    for (std::size_t k = 0; k < n; ++k) s += std::exp(v[k] - m);
    return m + std::log(s);
}

}  // namespace

GridSlam::GridSlam(const RbpfConfig& config) : config_(config), likelihood_(config.match) {
    config_.validate();
    // localization's sampler takes variances: sd = sqrt(a1^2 r^2 + a2^2 t^2), within a factor
    // sqrt(2) of the sum form a1 |r| + a2 t.
    sampler_.alpha1 = config_.motion.rot_from_rot * config_.motion.rot_from_rot;
    sampler_.alpha2 = config_.motion.rot_from_trans * config_.motion.rot_from_trans;
    sampler_.alpha3 = config_.motion.trans_from_trans * config_.motion.trans_from_trans;
    sampler_.alpha4 = config_.motion.trans_from_rot * config_.motion.trans_from_rot;
    const DistanceMap empty(config_.match.resolution_m, config_.match.max_distance_m,
                            config_.max_extent_m);
    particles_.assign(static_cast<std::size_t>(config_.particles),
                      Particle{Pose2(), 0.0, empty, -1});
}

SlamUpdate GridSlam::update(const Pose2& odom, const RangeScan& scan, const Pose2& T_robot_sensor,
                            const std::vector<segment::WallSegment>* walls) {
    if (!(std::abs(odom.x) <= config_.max_extent_m && std::abs(odom.y) <= config_.max_extent_m &&
          std::isfinite(odom.theta)))
        throw std::invalid_argument("GridSlam: odometry pose is not finite or beyond max_extent_m");
    likelihood_.set_scan(scan, T_robot_sensor);
    SlamUpdate result;
    if (config_.walls.enabled && walls) {
        walls_ = *walls;
        result.walls = static_cast<int>(walls_.size());
    } else if (config_.walls.enabled) {
        // Taylor et al. 5.2 on a scan: lines through its points (segment::walls_from_scan),
        // turned from the sensor's frame into the robot's (only directions and lengths count).
        walls_ = segment::walls_from_scan(scan, config_.walls.lines).segments;
        const Eigen::Rotation2Dd R(T_robot_sensor.theta);
        const Eigen::Vector2d t(T_robot_sensor.x, T_robot_sensor.y);
        for (auto& w : walls_) w.a = R * w.a + t, w.b = R * w.b + t;
        result.walls = static_cast<int>(walls_.size());
    }
    result.beams_used = static_cast<int>(likelihood_.beam_count());
    const bool match =
        likelihood_.beam_count() >= static_cast<std::size_t>(config_.match.min_beams);
    const auto base = static_cast<std::int32_t>(history_.size());
    history_.resize(history_.size() + particles_.size());

    if (!last_odom_) {  // the first scan: one map, shared by every particle
        Particle& p0 = particles_.front();
        p0.pose = odom;
        likelihood_.insert(p0.map, odom);
        for (std::size_t i = 0; i < particles_.size(); ++i) {
            if (i > 0) particles_[i].map = p0.map;
            particles_[i].pose = odom;
            particles_[i].node = base + static_cast<std::int32_t>(i);
            history_[static_cast<std::size_t>(base) + i] = {odom, -1};
        }
        last_odom_ = odom;
        ++step_;
        if (config_.walls.enabled) update_wall_axis(odom);
        result.status = SlamStatus::kFirstScan;
        result.best_pose = odom;
        result.neff = static_cast<double>(particles_.size());
        return result;
    }

    Motion motion;
    motion.delta = localization::odometry_delta(*last_odom_, odom);
    last_odom_ = odom;
    result.status = match ? SlamStatus::kOk : SlamStatus::kFewBeams;
    if (std::abs(motion.delta.trans) > config_.max_odom_jump_m ||
        std::abs(normalize_angle(motion.delta.rot1 + motion.delta.rot2)) >
            config_.max_odom_jump_rad) {
        motion.delta = {};  // a jump: the robot is taken to have stood still
        result.status = SlamStatus::kOdometryJump;
    }
    const MotionNoise& n = config_.motion;
    const double t = std::abs(motion.delta.trans);
    const double r1 = std::abs(motion.delta.rot1), r2 = std::abs(motion.delta.rot2);
    motion.sd_rot1 = n.rot_from_rot * r1 + n.rot_from_trans * t;
    motion.sd_rot2 = n.rot_from_rot * r2 + n.rot_from_trans * t;
    motion.sd_trans = n.trans_from_trans * t + n.trans_from_rot * (r1 + r2);

    // The axes are refined with the best particle's previous pose moved by odometry.
    const bool correct =
        config_.walls.enabled &&
        update_wall_axis(localization::apply_delta(particles_[best_particle()].pose, motion.delta));
    result.walls_applied = correct;
    wall_corrections_.assign(particles_.size(), 0.0);
    std::vector<long> evaluations(particles_.size(), 0);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, particles_.size(), 1),
                      [&](const tbb::blocked_range<std::size_t>& range) {
                          for (std::size_t i = range.begin(); i != range.end(); ++i)
                              evaluations[i] = step_particle(
                                  i, motion, match, base + static_cast<std::int32_t>(i), correct);
                      });
    result.wall_correction_max_rad =
        *std::max_element(wall_corrections_.begin(), wall_corrections_.end());
    result.evaluations = std::accumulate(evaluations.begin(), evaluations.end(), 0L);
    ++step_;

    // Normalise the weights; N_eff = 1 / sum w^2 (Grisetti et al. 2007, eq. 19).
    const double max_lw =
        std::max_element(particles_.begin(), particles_.end(), [](const auto& a, const auto& b) {
            return a.log_weight < b.log_weight;
        })->log_weight;
    double sum = 0.0, sum2 = 0.0;
    for (Particle& p : particles_) {
        p.log_weight -= max_lw;  // keep them bounded
        sum += std::exp(p.log_weight);
    }
    for (const Particle& p : particles_) sum2 += std::pow(std::exp(p.log_weight) / sum, 2);
    result.neff = 1.0 / sum2;
    result.best_pose = particles_[best_particle()].pose;
    if (result.neff < config_.resample_neff_fraction * static_cast<double>(particles_.size())) {
        resample();
        result.resampled = true;
    }
    return result;
}

bool GridSlam::update_wall_axis(const Pose2& pose) {
    const ManhattanConfig& mc = config_.walls.heading;
    if (!wall_axis_) {
        // Taylor et al. 5: the first view's longest wall sets the axes.
        wall_axis_ = axis_from_longest_wall(pose, walls_, mc);
        wall_settle_m_ = 0.0;
        if (wall_axis_)
            for (const auto& w : walls_) wall_settle_m_ = std::max(wall_settle_m_, w.length());
        return false;
    }
    if (wall_settle_m_ >= mc.axis_settle_m) return !walls_.empty();
    // Settling, as ManhattanHeading::update: near the start the filter has hardly drifted, so
    // the walls' deviation is the first wall's own error; the axes take the running
    // length-weighted mean.
    const HeadingCorrection c = manhattan_correction(*wall_axis_, pose, walls_, mc);
    if (c.applied) {
        const double total = wall_settle_m_ + c.support_m;
        wall_axis_ = *wall_axis_ - c.correction_rad / mc.gain * (c.support_m / total);
        wall_settle_m_ = total;
    }
    return false;
}

long GridSlam::step_particle(std::size_t i, const Motion& motion, bool match, std::int32_t node,
                             bool correct_heading) {
    Particle& p = particles_[i];
    std::mt19937_64 rng(mix(config_.seed ^ mix(step_ * 1000003ULL + i)));
    std::normal_distribution<double> normal(0.0, 1.0);
    const Pose2 mean = localization::apply_delta(p.pose, motion.delta);
    // The motion prior around the odometry's mean pose, in that pose's frame: along-track from
    // the translation noise, cross-track from the first rotation's, heading from both; with
    // floors so that a standing robot can still be corrected by the scan.
    const double t = std::abs(motion.delta.trans);
    const double sd_along = std::max(0.02, motion.sd_trans);
    const double sd_cross = std::max(0.02, t * motion.sd_rot1);
    const double sd_theta = std::max(0.01, std::hypot(motion.sd_rot1, motion.sd_rot2));
    auto log_prior = [&](const Pose2& x) {
        const Pose2 e = mean.between(x);
        return -0.5 * (e.x * e.x / (sd_along * sd_along) + e.y * e.y / (sd_cross * sd_cross) +
                       e.theta * e.theta / (sd_theta * sd_theta));
    };
    const double scale = config_.likelihood_scale;
    const Pose2 drawn =
        localization::sample_motion_model_odometry(p.pose, motion.delta, sampler_, rng);
    long evaluations = 0;
    Pose2 centre = drawn;
    if (match) {
        // Grisetti et al. 2007 IV-A: the scan matcher finds the peak of the likelihood near
        // the drawn pose.
        const ScanLikelihood::Match m = likelihood_.hill_climb(p.map, drawn, scale, log_prior);
        centre = m.pose;
        evaluations += m.evaluations;
    }
    // Eqs. 12-17: sample points around the peak, tau_j = p(z | m, x_j) p(x_j | x_{t-1}, u);
    // mean and (diagonal) covariance of the tau-weighted points; eta = sum tau_j. The paper
    // samples K points in an interval around the peak; we take a fixed cross of +-1 and +-2
    // steps on each axis (13 points), which is deterministic and enough for a diagonal fit.
    const double dx = config_.proposal_step_xy_m, dth = config_.proposal_step_theta_rad;
    std::array<std::array<double, 3>, 13> offsets{};
    for (int k = 0; k < 12; ++k) {
        const int axis = k % 3;
        const double size = (k / 3 % 2 ? 2.0 : 1.0) * (k / 6 ? -1.0 : 1.0);
        offsets[static_cast<std::size_t>(k)][static_cast<std::size_t>(axis)] =
            size * (axis == 2 ? dth : dx);
    }
    std::array<double, 13> log_tau{};
    for (std::size_t k = 0; k < offsets.size(); ++k) {
        const Pose2 x(centre.x + offsets[k][0], centre.y + offsets[k][1],
                      centre.theta + offsets[k][2]);
        log_tau[k] = scale * likelihood_.log_likelihood(p.map, x) + log_prior(x);
    }
    evaluations += static_cast<long>(offsets.size());
    const double log_eta = log_sum_exp(log_tau.data(), log_tau.size());
    std::array<double, 3> mu{}, var{};
    for (std::size_t k = 0; k < offsets.size(); ++k) {
        const double w = std::exp(log_tau[k] - log_eta);
        for (std::size_t a = 0; a < 3; ++a) mu[a] += w * offsets[k][a];
    }
    for (std::size_t k = 0; k < offsets.size(); ++k) {
        const double w = std::exp(log_tau[k] - log_eta);
        for (std::size_t a = 0; a < 3; ++a) var[a] += w * std::pow(offsets[k][a] - mu[a], 2);
    }
    // The fitted spread is at most the cross's reach; at least a tenth of a step, so that
    // the particles do not collapse onto one pose.
    const double sx = std::sqrt(std::max(var[0], 0.01 * dx * dx));
    const double sy = std::sqrt(std::max(var[1], 0.01 * dx * dx));
    const double st = std::sqrt(std::max(var[2], 0.01 * dth * dth));
    p.pose = Pose2(centre.x + mu[0] + sx * normal(rng), centre.y + mu[1] + sy * normal(rng),
                   centre.theta + mu[2] + st * normal(rng));
    p.log_weight += log_eta;  // eq. 18
    if (correct_heading) {
        // Taylor et al. 5.2 steps 4-7 with this particle's pose: its walls against the shared
        // axes. Applied after the weight (the paper corrects the pose estimate, not its
        // likelihood) and before the scan goes into the particle's map, so that the map is
        // built square. The paper leaves the per-frame size open; we bound it (see
        // RbpfWallConfig::max_correction_deg).
        const HeadingCorrection c =
            manhattan_correction(*wall_axis_, p.pose, walls_, config_.walls.heading);
        if (c.applied) {
            const double limit = config_.walls.max_correction_deg * std::numbers::pi / 180.0;
            const double before = p.pose.theta;
            p.pose.theta = normalize_angle(before + clamp_correction(c.correction_rad, limit));
            wall_corrections_[i] = std::abs(normalize_angle(p.pose.theta - before));
        }
    }
    history_[static_cast<std::size_t>(node)] = {p.pose, p.node};
    p.node = node;
    likelihood_.insert(p.map, p.pose);
    return evaluations;
}

void GridSlam::resample() {
    // Low-variance sampling (Probabilistic Robotics table 4.4) of particle indices; maps are
    // copied by sharing their blocks.
    const std::size_t n = particles_.size();
    std::vector<double> w(n);
    for (std::size_t i = 0; i < n; ++i) w[i] = std::exp(particles_[i].log_weight);
    const double total = std::accumulate(w.begin(), w.end(), 0.0);
    std::mt19937_64 rng(mix(config_.seed ^ mix(step_ * 7919ULL + 0xabcdefULL)));
    const double r =
        std::uniform_real_distribution<double>(0.0, total / static_cast<double>(n))(rng);
    std::vector<Particle> next;
    next.reserve(n);
    double c = w[0];
    std::size_t i = 0;
    for (std::size_t m = 0; m < n; ++m) {
        const double u = r + static_cast<double>(m) * total / static_cast<double>(n);
        while (u > c && i + 1 < n) c += w[++i];
        next.push_back(particles_[i]);
        next.back().log_weight = 0.0;
    }
    particles_ = std::move(next);
    ++resamples_;
}

std::size_t GridSlam::best_particle() const {
    return static_cast<std::size_t>(
        std::max_element(particles_.begin(), particles_.end(),
                         [](const auto& a, const auto& b) { return a.log_weight < b.log_weight; }) -
        particles_.begin());
}

std::vector<Pose2> GridSlam::trajectory(std::size_t i) const {
    std::vector<Pose2> poses;
    for (std::int32_t k = particles_.at(i).node; k >= 0;
         k = history_[static_cast<std::size_t>(k)].parent)
        poses.push_back(history_[static_cast<std::size_t>(k)].pose);
    std::reverse(poses.begin(), poses.end());
    return poses;
}

std::vector<double> GridSlam::weights() const {
    std::vector<double> w;
    for (const Particle& p : particles_) w.push_back(std::exp(p.log_weight));
    const double total = std::accumulate(w.begin(), w.end(), 0.0);
    for (double& v : w) v /= total;
    return w;
}

std::size_t GridSlam::memory_bytes() const {
    std::vector<const DistanceMap*> maps;
    for (const Particle& p : particles_) maps.push_back(&p.map);
    return DistanceMap::distinct_blocks(maps) * DistanceMap::block_bytes() +
           history_.size() * sizeof(Node);
}

}  // namespace monoscan::slam

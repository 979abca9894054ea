#include "localization/mcl.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <tuple>

namespace monoscan::localization {

namespace {
constexpr double kTableMaxU = 60.0;  // beyond, exp(-u/2) is negligible next to z_rand
constexpr int kTableSize = 4096;
}  // namespace

MonteCarloLocalizer::MonteCarloLocalizer(const LocalizationConfig& config,
                                         const LikelihoodField& field)
    : config_(config), field_(field), rng_(config.seed) {
    config_.validate();
    // Precomputed log p(u), u = d^2 / sigma^2, so a beam costs a lookup instead of exp + log.
    log_p_table_.resize(kTableSize + 1);
    log_p_free_table_.resize(kTableSize + 1);
    table_step_inv_ = kTableSize / kTableMaxU;
    for (int i = 0; i <= kTableSize; ++i) {
        const double g = std::exp(-0.5 * i / table_step_inv_);
        log_p_table_[i] = static_cast<float>(std::log(config_.z_hit * g + config_.z_rand));
        log_p_free_table_[i] =
            static_cast<float>(std::log(config_.z_hit * (1.0 - g) + config_.z_rand));
    }
    beams_.reserve(static_cast<std::size_t>(config_.beams));
}

void MonteCarloLocalizer::initialize_pose(const Pose2& T_map_robot) {
    std::normal_distribution<double> normal(0.0, 1.0);
    const int n = config_.particles;
    particles_.assign(n, {});
    for (Particle& p : particles_) {
        p.pose = Pose2(T_map_robot.x + config_.init_sigma_xy_m * normal(rng_),
                       T_map_robot.y + config_.init_sigma_xy_m * normal(rng_),
                       T_map_robot.theta + config_.init_sigma_theta_rad * normal(rng_));
        p.weight = 1.0 / n;
    }
    last_odom_.reset();
}

void MonteCarloLocalizer::initialize_global() {
    const auto& free = field_.free_cells();
    if (free.empty()) throw std::invalid_argument("MonteCarloLocalizer: the map has no free cell");
    const mapping::GridGeometry& g = field_.geometry();
    std::uniform_int_distribution<std::size_t> pick(0, free.size() - 1);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const int n = config_.particles * config_.global_oversampling;
    particles_.assign(n, {});
    for (Particle& p : particles_) {
        const std::size_t k = free[pick(rng_)];
        const int cx = static_cast<int>(k % static_cast<std::size_t>(g.width()));
        const int cy = static_cast<int>(k / static_cast<std::size_t>(g.width()));
        p.pose = Pose2(g.origin().x() + (cx + unit(rng_)) * g.resolution(),
                       g.origin().y() + (cy + unit(rng_)) * g.resolution(),
                       (2.0 * unit(rng_) - 1.0) * std::numbers::pi);
        p.weight = 1.0 / n;
    }
    last_odom_.reset();
}

void MonteCarloLocalizer::initialize_particles(std::vector<Particle> particles) {
    if (particles.empty())
        throw std::invalid_argument("MonteCarloLocalizer: no particles to start from");
    double total = 0.0;
    for (const Particle& p : particles) {
        if (!(p.weight >= 0.0) || !std::isfinite(p.weight))
            throw std::invalid_argument("MonteCarloLocalizer: particle weights must be >= 0");
        total += p.weight;
    }
    for (Particle& p : particles)
        p.weight = total > 0.0 ? p.weight / total : 1.0 / double(particles.size());
    particles_ = std::move(particles);
    last_odom_.reset();
}

void MonteCarloLocalizer::select_beams(const RangeScan& scan, const Pose2& T_robot_sensor,
                                       double spread_m) {
    beams_.clear();
    const bool use_free = config_.free_ray_max_m > 0.0;
    auto usable = [&](std::size_t i) { return scan.is_hit(i) || (use_free && scan.is_free(i)); };
    std::size_t valid = 0;
    for (std::size_t i = 0; i < scan.size(); ++i) valid += usable(i);
    if (valid == 0) return;
    const std::size_t wanted = std::min<std::size_t>(valid, config_.beams);
    // The particles' spread widens the model while they are spread out (config).
    const double extra = std::min(config_.spread_sigma_gain * spread_m, config_.spread_sigma_max_m);
    const double var_hit = config_.sigma_hit_m * config_.sigma_hit_m + extra * extra;
    // A free ray is checked short of range_max: a wall just beyond the limit is no evidence
    // against the pose.
    const double free_length = std::min(scan.range_max, config_.free_ray_max_m) -
                               3.0 * config_.sigma_hit_m - field_.geometry().resolution();
    const Eigen::Vector2d sensor = T_robot_sensor * Eigen::Vector2d::Zero();
    // The k-th chosen beam is the floor(k * valid / wanted)-th valid one: evenly spread.
    std::size_t seen = 0, next = 0, chosen = 0;
    for (std::size_t i = 0; i < scan.size() && chosen < wanted; ++i) {
        if (!usable(i)) continue;
        if (seen++ != next) continue;
        ++chosen;
        next = chosen * valid / wanted;
        const bool free_ray = !scan.is_hit(i);
        if (free_ray && free_length <= 0.0) continue;
        const double r = free_ray ? free_length : double(scan.ranges[i]), a = scan.angle(i);
        const Eigen::Vector2d p =
            T_robot_sensor * Eigen::Vector2d(r * std::cos(a), r * std::sin(a));
        double var = var_hit;
        if (!free_ray && i < scan.sigmas.size() && std::isfinite(scan.sigmas[i]))
            var += double(scan.sigmas[i]) * scan.sigmas[i];
        beams_.push_back({p.x(), p.y(), 1.0 / var, free_ray, sensor.x(), sensor.y()});
    }
    // Thin the free rays evenly down to the cap: the k-th kept is the floor(k * count / cap)-th.
    std::size_t free_rays = 0;
    for (const Beam& b : beams_) free_rays += b.free_ray;
    const auto cap = static_cast<std::size_t>(config_.max_free_rays);
    if (cap > 0 && free_rays > cap) {
        std::size_t kept = 0, seen_free = 0, next_free = 0, out = 0;
        for (const Beam& b : beams_) {
            if (b.free_ray && seen_free++ != next_free) continue;
            if (b.free_ray) next_free = ++kept * free_rays / cap;
            beams_[out++] = b;
        }
        beams_.resize(out);
    }
}

void MonteCarloLocalizer::compute_log_likelihoods() {
    const std::size_t n = particles_.size();
    log_likelihoods_.assign(n, 0.0);
    hit_beams_.clear();
    free_beams_.clear();
    for (const Beam& b : beams_) (b.free_ray ? free_beams_ : hit_beams_).push_back(b);
    // Likelihood field model (PR 6.4): p = z_hit exp(-d^2 / 2 sigma^2) + z_rand
    // (unnormalised) for the end point's distance d to the nearest surface; a free ray's
    // p = z_hit (1 - exp(-d^2 / 2 sigma^2)) + z_rand for its closest approach d. Looked up in
    // a table of u = d^2 / sigma^2 (exp and log cost far more than the lookup).
    const double step_inv = table_step_inv_;
    auto log_p = [step_inv](const float* table, double inv_var, double d) {
        const double fi = std::min(d * d * inv_var * step_inv, double(kTableSize));
        return double(table[static_cast<std::size_t>(fi + 0.5)]);
    };
    // Hits: one distance lookup each.
    rotations_.resize(n);
    const float* hit_table = log_p_table_.data();
    for (std::size_t i = 0; i < n; ++i) {
        const Pose2& pose = particles_[i].pose;
        const double c = std::cos(pose.theta), s = std::sin(pose.theta);
        rotations_[i] = {c, s};
        double sum = 0.0;
        for (const Beam& b : hit_beams_)
            sum += log_p(hit_table, b.inv_var,
                         field_.distance(pose.x + c * b.x - s * b.y, pose.y + s * b.x + c * b.y));
        log_likelihoods_[i] = sum;
    }
    if (free_beams_.empty()) return;
    // Free rays, beam-major within a chunk of particles: neighbouring segments are the same
    // beam from nearby poses, so the interleaved traces take about as many steps. The chunk
    // bounds the buffer (global localization starts with tens of thousands of particles);
    // each min_distances_along call ends with its lanes running dry, so not too small.
    constexpr std::size_t kChunk = 1024;
    const float* free_table = log_p_free_table_.data();
    for (std::size_t begin = 0; begin < n; begin += kChunk) {
        const std::size_t count = std::min(kChunk, n - begin);
        segments_.resize(free_beams_.size() * count);
        traced_.resize(free_beams_.size() * count);
        std::size_t k = 0;
        for (const Beam& b : free_beams_) {
            for (std::size_t i = begin; i < begin + count; ++i) {
                const Pose2& pose = particles_[i].pose;
                const auto [c, s] = rotations_[i];
                segments_[k++] = {pose.x + c * b.sx - s * b.sy, pose.y + s * b.sx + c * b.sy,
                                  pose.x + c * b.x - s * b.y, pose.y + s * b.x + c * b.y};
            }
        }
        field_.min_distances_along(segments_, traced_);
        k = 0;
        for (const Beam& b : free_beams_)
            for (std::size_t i = begin; i < begin + count; ++i)
                log_likelihoods_[i] += log_p(free_table, b.inv_var, traced_[k++]);
    }
}

UpdateResult MonteCarloLocalizer::update(const Pose2& odom, const RangeScan& scan,
                                         const Pose2& T_robot_sensor) {
    if (particles_.empty()) throw std::logic_error("MonteCarloLocalizer: not initialised");
    scan.validate();
    UpdateResult result;

    // Prediction: odometry motion model.
    if (last_odom_) {
        const OdometryDelta delta = odometry_delta(*last_odom_, odom);
        const double turn = std::abs(normalize_angle(odom.theta - last_odom_->theta));
        if (std::abs(delta.trans) > config_.max_odom_jump_m || turn > config_.max_odom_jump_rad) {
            result.status = UpdateStatus::kOdometryJump;
        } else if (delta.trans != 0.0 || delta.rot1 != 0.0 || delta.rot2 != 0.0) {
            for (Particle& p : particles_)
                p.pose = sample_motion_model_odometry(p.pose, delta, config_, rng_);
        }
    }
    last_odom_ = odom;

    // Correction: likelihood field.
    const double spread_before = spread();
    select_beams(scan, T_robot_sensor, spread_before);
    result.beams_used = static_cast<int>(beams_.size());
    if (beams_.empty()) {
        if (result.status == UpdateStatus::kOk) result.status = UpdateStatus::kNoBeams;
    } else {
        const std::size_t n = particles_.size();
        prior_log_weights_.resize(n);
        log_likelihoods_.resize(n);
        const double log_non_free = std::log(config_.non_free_pose_weight);
        for (std::size_t i = 0; i < n; ++i) {
            const Pose2& pose = particles_[i].pose;
            // The free-space prior (config.non_free_pose_weight) joins the prior weight, so
            // tempering does not weaken it.
            prior_log_weights_[i] = std::log(particles_[i].weight) +
                                    (field_.is_free(pose.x, pose.y) ? 0.0 : log_non_free);
        }
        compute_log_likelihoods();
        std::tie(result.likelihood_exponent, result.neff) = tempered_exponent();
        const auto wanted = static_cast<std::size_t>(config_.particles);
        if (n > wanted) {  // the oversampled global start: keep the likeliest share
            low_variance_resample(particles_, scratch_, rng_, wanted);
            particles_.swap(scratch_);
            result.resampled = true;
        } else if (result.neff < config_.resample_neff_fraction * double(n)) {
            low_variance_resample(particles_, scratch_, rng_);
            particles_.swap(scratch_);
            result.resampled = true;
        }
    }
    if (result.neff == 0.0) {
        double sum_sq = 0.0;
        for (const Particle& p : particles_) sum_sq += p.weight * p.weight;
        result.neff = 1.0 / sum_sq;
    }
    result.estimate = estimate();
    result.spread_m = spread();
    result.converged = result.spread_m < config_.converged_spread_m;
    return result;
}

double MonteCarloLocalizer::weigh(double exponent) {
    const std::size_t n = particles_.size();
    double best = -INFINITY;
    for (std::size_t i = 0; i < n; ++i)
        best = std::max(best, prior_log_weights_[i] + exponent * log_likelihoods_[i]);
    double total = 0.0, total_sq = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const double w = std::exp(prior_log_weights_[i] + exponent * log_likelihoods_[i] - best);
        particles_[i].weight = w;
        total += w;
        total_sq += w * w;
    }
    for (Particle& p : particles_) p.weight /= total;
    return total * total / total_sq;  // N_eff of the normalised weights
}

std::pair<double, double> MonteCarloLocalizer::tempered_exponent() {
    const double full = config_.log_likelihood_scale;
    if (config_.min_neff_ratio <= 0.0) return {full, weigh(full)};
    const double wanted = config_.min_neff_ratio * weigh(0.0);
    const double neff_full = weigh(full);
    if (neff_full >= wanted) return {full, neff_full};  // the weights are set already
    // N_eff falls monotonically with the exponent: bisect for the largest one that keeps it.
    double lo = 0.0, hi = full;
    for (int iteration = 0; iteration < 12; ++iteration) {
        const double mid = 0.5 * (lo + hi);
        (weigh(mid) >= wanted ? lo : hi) = mid;
    }
    return {lo, weigh(lo)};
}

void MonteCarloLocalizer::low_variance_resample(const std::vector<Particle>& particles,
                                                std::vector<Particle>& out, std::mt19937_64& rng,
                                                std::size_t count) {
    const std::size_t n = particles.size();
    const std::size_t m_count = count == 0 ? n : count;
    out.resize(n == 0 ? 0 : m_count);
    if (n == 0) return;
    const double step = 1.0 / double(m_count);
    const double r = std::uniform_real_distribution<double>(0.0, step)(rng);
    double c = particles[0].weight;
    std::size_t i = 0;
    for (std::size_t m = 0; m < m_count; ++m) {
        const double u = r + double(m) * step;
        while (u > c && i + 1 < n) c += particles[++i].weight;
        out[m] = {particles[i].pose, step};
    }
}

Pose2 MonteCarloLocalizer::estimate() const {
    if (particles_.empty()) return {};
    // Densest bin of the position histogram, then the weighted mean over its 3x3 neighbourhood,
    // so a multi-modal cloud yields its main mode rather than the mean between modes.
    const double bin = config_.cluster_bin_m;
    std::map<std::pair<long, long>, double> mass;
    auto key = [bin](const Pose2& p) {
        return std::make_pair(static_cast<long>(std::floor(p.x / bin)),
                              static_cast<long>(std::floor(p.y / bin)));
    };
    for (const Particle& p : particles_) mass[key(p.pose)] += p.weight;
    std::pair<long, long> best_bin{};
    double best = -1.0;
    for (const auto& [k, w] : mass) {
        double around = 0.0;
        for (long dy = -1; dy <= 1; ++dy)
            for (long dx = -1; dx <= 1; ++dx) {
                const auto it = mass.find({k.first + dx, k.second + dy});
                if (it != mass.end()) around += it->second;
            }
        if (around > best) {
            best = around;
            best_bin = k;
        }
    }
    double w_sum = 0.0, x = 0.0, y = 0.0, c = 0.0, s = 0.0;
    for (const Particle& p : particles_) {
        const auto k = key(p.pose);
        if (std::abs(k.first - best_bin.first) > 1 || std::abs(k.second - best_bin.second) > 1)
            continue;
        w_sum += p.weight;
        x += p.weight * p.pose.x;
        y += p.weight * p.pose.y;
        c += p.weight * std::cos(p.pose.theta);
        s += p.weight * std::sin(p.pose.theta);
    }
    return {x / w_sum, y / w_sum, std::atan2(s, c)};
}

double MonteCarloLocalizer::spread() const {
    double w = 0.0, mx = 0.0, my = 0.0;
    for (const Particle& p : particles_) {
        w += p.weight;
        mx += p.weight * p.pose.x;
        my += p.weight * p.pose.y;
    }
    if (w <= 0.0) return 0.0;
    mx /= w;
    my /= w;
    double var = 0.0;
    for (const Particle& p : particles_)
        var += p.weight * ((p.pose.x - mx) * (p.pose.x - mx) + (p.pose.y - my) * (p.pose.y - my));
    return std::sqrt(var / w);
}

}  // namespace monoscan::localization

#include "drive/drive_loop.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "planning/avoidance.hpp"
#include "sim/random.hpp"

namespace monoscan::drive {

ContactCounter::ContactCounter(const sim::Scene& scene, const DriveConfig& config)
    : scene_(scene),
      radius_m_(config.robot_radius_m),
      height_m_(config.robot_height_m),
      release_m_(config.contact_release_m) {
    config.validate();
}

double ContactCounter::obstacle_distance(const Eigen::Vector2d& centre) const {
    return scene_.distance_to_obstacle(centre, height_m_);
}

bool ContactCounter::update(double obstacle_distance_m, bool blocked_by_obstacle) {
    const bool touching_now = blocked_by_obstacle || obstacle_distance_m < radius_m_;
    if (!touching_) {
        if (!touching_now) return false;
        touching_ = true;
        ++contacts_;
        return true;
    }
    // Hysteresis: sliding along a wall at the contact distance is still the same contact.
    if (!touching_now && obstacle_distance_m - radius_m_ > release_m_) touching_ = false;
    return false;
}

PathContacts count_contacts(const sim::Scene& scene, const std::vector<Pose2>& path,
                            const DriveConfig& config) {
    ContactCounter counter(scene, config);
    PathContacts out;
    for (const Pose2& p : path) {
        const double d = counter.obstacle_distance({p.x, p.y});
        counter.update(d);
        out.touching.push_back(counter.touching());
        out.distance_m.push_back(d);
    }
    out.contacts = counter.contacts();
    return out;
}

ObstacleMemory::ObstacleMemory(double memory_s, int beams) : memory_s_(memory_s) {
    if (!(memory_s >= 0.0)) throw std::invalid_argument("memory_s: must be >= 0");
    if (beams < 8) throw std::invalid_argument("memory beams: must be at least 8");
    combined_.angle_min = -std::numbers::pi;
    combined_.angle_increment = 2.0 * std::numbers::pi / beams;
    combined_.ranges.resize(static_cast<std::size_t>(beams));
}

void ObstacleMemory::add(const RangeScan& scan, const Pose2& T_world_robot, double time_s) {
    while (!points_.empty() && points_.front().time_s < time_s - memory_s_) points_.pop_front();
    for (std::size_t i = 0; i < scan.size(); ++i)
        if (scan.is_hit(i)) {
            const double r = scan.ranges[i], a = scan.angle(i);
            points_.push_back(
                {T_world_robot * Eigen::Vector2d(r * std::cos(a), r * std::sin(a)), time_s});
        }
}

const RangeScan& ObstacleMemory::combined(const RangeScan& current, const Pose2& T_world_robot) {
    RangeScan& out = combined_;
    out.stamp = current.stamp;
    out.range_min = 0.0;
    out.range_max = current.range_max;
    std::fill(out.ranges.begin(), out.ranges.end(), std::numeric_limits<float>::quiet_NaN());
    const auto n = static_cast<long>(out.ranges.size());
    const auto bin_of = [&](double bearing) {
        const long b =
            std::lround((normalize_angle(bearing) - out.angle_min) / out.angle_increment);
        return static_cast<std::size_t>(((b % n) + n) % n);
    };
    const auto offer = [&](std::size_t b, float r) {
        float& v = out.ranges[b];
        if (std::isnan(v) || r < v) v = r;  // +inf yields to any hit
    };
    for (std::size_t i = 0; i < current.size(); ++i)
        if (current.is_hit(i) || current.is_free(i))
            offer(bin_of(current.angle(i)),
                  current.is_hit(i) ? current.ranges[i] : std::numeric_limits<float>::infinity());
    const Pose2 T_robot_world = T_world_robot.inverse();
    for (const Point& p : points_) {
        const Eigen::Vector2d q = T_robot_world * p.world;
        const double r = q.norm();
        if (r > out.range_max) continue;
        offer(bin_of(std::atan2(q.y(), q.x())), static_cast<float>(r));
    }
    return out;
}

int drop_lone_near_hits(RangeScan& scan, double near_m, double tolerance_m) {
    const RangeScan original = scan;  // decide on the unfiltered scan
    const std::vector<float>& ranges = original.ranges;
    const auto confirms = [&](std::size_t j, float r) {
        return original.is_hit(j) && std::abs(ranges[j] - r) <= tolerance_m;
    };
    int dropped = 0;
    for (std::size_t i = 0; i < ranges.size(); ++i) {
        if (!original.is_hit(i) || ranges[i] >= near_m) continue;
        const bool left = i + 1 < ranges.size() && confirms(i + 1, ranges[i]);
        const bool right = i > 0 && confirms(i - 1, ranges[i]);
        if (left || right) continue;
        scan.ranges[i] = std::numeric_limits<float>::quiet_NaN();
        ++dropped;
    }
    return dropped;
}

namespace {

enum class Mode { kDrive, kBackOff, kTurn };

/// Unicycle motion over dt (exact arc).
Pose2 integrate(const Pose2& p, double v, double w, double dt) {
    if (std::abs(w) < 1e-9)
        return {p.x + v * dt * std::cos(p.theta), p.y + v * dt * std::sin(p.theta), p.theta};
    const double theta = p.theta + w * dt;
    const double r = v / w;
    return {p.x + r * (std::sin(theta) - std::sin(p.theta)),
            p.y - r * (std::cos(theta) - std::cos(p.theta)), theta};
}

struct MoveResult {
    Pose2 pose;
    double distance_m = 0.0;  ///< centre to nearest obstacle at the new pose
    bool blocked = false;     ///< the move was cut at a contact
};

/// The robot's disc cannot enter an obstacle: when the new centre would be closer than the
/// radius, it stops where the straight segment first reaches that distance (bisection).
MoveResult move(const ContactCounter& contacts, const Pose2& from, const Pose2& to,
                double radius_m) {
    MoveResult r{to, contacts.obstacle_distance({to.x, to.y}), false};
    if (r.distance_m >= radius_m) return r;
    double lo = 0.0, hi = 1.0;  // fraction of the segment: lo is free, hi is inside
    for (int i = 0; i < 12; ++i) {
        const double mid = 0.5 * (lo + hi);
        const Eigen::Vector2d p(from.x + mid * (to.x - from.x), from.y + mid * (to.y - from.y));
        (contacts.obstacle_distance(p) >= radius_m ? lo : hi) = mid;
    }
    r.pose = Pose2(from.x + lo * (to.x - from.x), from.y + lo * (to.y - from.y), to.theta);
    r.distance_m = contacts.obstacle_distance({r.pose.x, r.pose.y});
    r.blocked = true;
    return r;
}

}  // namespace

DriveResult drive(const sim::Scene& scene, const Pose2& start, ScanSource& source,
                  const DriveConfig& config, const std::vector<Eigen::Vector2d>& goals,
                  const DriveProgress& progress) {
    config.validate();
    ContactCounter contacts(scene, config);
    const double start_distance = contacts.obstacle_distance({start.x, start.y});
    if (start_distance < config.robot_radius_m)
        throw std::invalid_argument("start pose (" + std::to_string(start.x) + ", " +
                                    std::to_string(start.y) + ") is in collision");
    const double dt = 1.0 / config.rate_hz;
    const int total = static_cast<int>(std::lround(config.duration_s * config.rate_hz));
    sim::Rng rng(config.seed);

    DriveResult result;
    result.min_obstacle_distance_m = start_distance;
    Pose2 pose = start;
    result.steps.push_back(
        {0.0, pose, false, false, start_distance, 0.0, 0.0, goals.empty() ? -1 : 0});
    Mode mode = Mode::kDrive;
    double mode_left = 0.0;     // seconds of back-off, or radians of turn, still to go
    double turn_sign = 1.0;     // of the recovery turn
    double blocked_sign = 0.0;  // turn direction kept while the way stays blocked (no dithering)
    double wander_bias = 0.0;   // rad, slowly drifting preferred bearing when wandering
    std::size_t goal = 0;
    double scan_ms_sum = 0.0;
    ObstacleMemory memory(config.memory_s, config.memory_beams);
    RangeScan camera_scan;

    for (int k = 1; k <= total; ++k) {
        const double t = (k - 1) * dt;
        camera_scan = source.scan(pose, t);
        scan_ms_sum += source.last_scan_ms();
        if (config.speckle_range_m > 0.0)
            drop_lone_near_hits(camera_scan, config.speckle_range_m, config.speckle_tolerance_m);
        ++result.frames;
        const RangeScan& scan =
            config.memory_s > 0.0 ? memory.combined(camera_scan, pose) : camera_scan;
        memory.add(camera_scan, pose, t);

        // Where to head: the current goal, or a slow random drift (Ornstein-Uhlenbeck, 5 s).
        double bearing = 0.0;
        if (!goals.empty()) {
            const Eigen::Vector2d& g = goals[goal];
            if (std::hypot(g.x() - pose.x, g.y() - pose.y) < config.goal_tolerance_m) {
                ++result.goals_reached;
                if (config.stop_after_goals > 0 && result.goals_reached >= config.stop_after_goals)
                    break;
                goal = (goal + 1) % goals.size();
            }
            bearing = normalize_angle(
                std::atan2(goals[goal].y() - pose.y, goals[goal].x() - pose.x) - pose.theta);
        } else {
            wander_bias +=
                config.wander_drift_rad * std::sqrt(dt) * rng.normal() - wander_bias * dt / 5.0;
            bearing = wander_bias;
        }

        double v = 0.0, w = 0.0;
        if (mode == Mode::kDrive) {
            const planning::VelocityCommand cmd =
                planning::avoid_obstacles(scan, config.avoidance, bearing);
            v = cmd.linear_mps;
            w = cmd.angular_rps;
            if (cmd.blocked) {
                if (blocked_sign == 0.0) blocked_sign = w >= 0.0 ? 1.0 : -1.0;
                w = blocked_sign * std::abs(w);
            } else {
                blocked_sign = 0.0;
                // A goal far to the side: turn towards it before driving on.
                if (!goals.empty()) v *= std::max(0.0, std::cos(bearing));
            }
        } else if (mode == Mode::kBackOff) {
            v = -config.backoff_speed_mps;
            mode_left -= dt;
        } else {
            const double step = std::min(mode_left, config.avoidance.max_turn_rps * dt);
            w = turn_sign * step / dt;
            mode_left -= step;
        }

        const MoveResult m = move(contacts, pose, integrate(pose, v, w, dt), config.robot_radius_m);
        result.distance_m += std::hypot(m.pose.x - pose.x, m.pose.y - pose.y);
        pose = m.pose;
        const bool new_contact = contacts.update(m.distance_m, m.blocked);
        result.min_obstacle_distance_m = std::min(result.min_obstacle_distance_m, m.distance_m);

        // Recovery: after a contact back off, then turn by a random angle; a contact while
        // backing off (something behind) skips straight to the turn.
        const auto start_turn = [&] {
            mode = Mode::kTurn;
            mode_left = rng.uniform(config.recovery_turn_min_rad, config.recovery_turn_max_rad);
            turn_sign = rng.uniform() < 0.5 ? -1.0 : 1.0;
        };
        if (m.blocked && mode == Mode::kDrive) {
            mode = Mode::kBackOff;
            mode_left = config.backoff_s;
        } else if (mode == Mode::kBackOff && (m.blocked || mode_left <= 1e-9)) {
            start_turn();
        } else if (mode == Mode::kTurn && mode_left <= 1e-9) {
            mode = Mode::kDrive;
        }

        result.steps.push_back({k * dt, pose, contacts.touching(), new_contact, m.distance_m, v, w,
                                goals.empty() ? -1 : static_cast<int>(goal)});
        if (progress) progress(k, total);
    }
    result.collisions = contacts.contacts();
    result.min_clearance_m = result.min_obstacle_distance_m - config.robot_radius_m;
    result.mean_scan_ms = result.frames ? scan_ms_sum / result.frames : 0.0;
    return result;
}

}  // namespace monoscan::drive

#include "slam/manhattan_heading.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/config_check.hpp"

namespace monoscan::slam {

namespace {
constexpr const char* kManhattanPrefix = "ManhattanConfig.";
constexpr double kQuarter = std::numbers::pi / 2.0;
}  // namespace

void ManhattanConfig::validate() const {
    using config_check::require;
    require(max_deviation_deg > 0 && max_deviation_deg < 45, kManhattanPrefix, "max_deviation_deg",
            "must be in (0, 45)");
    require(config_check::non_negative(min_length_m), kManhattanPrefix, "min_length_m",
            "must be >= 0");
    require(gain > 0 && gain <= 1, kManhattanPrefix, "gain", "must be in (0, 1]");
    require(config_check::non_negative(min_support_m), kManhattanPrefix, "min_support_m",
            "must be >= 0");
}

void RbpfWallConfig::validate() const {
    heading.validate();
    lines.validate();
    config_check::require(max_correction_deg > 0 && max_correction_deg <= 45, "RbpfWallConfig.",
                          "max_correction_deg", "must be in (0, 45]");
}

double clamp_correction(double correction_rad, double limit_rad) {
    return std::clamp(correction_rad, -limit_rad, limit_rad);
}

double axis_deviation(double wall_angle_rad, double axis_rad) {
    // Walls have no direction and the axes repeat every quarter turn.
    double d = std::fmod(wall_angle_rad - axis_rad, kQuarter);
    if (d < -kQuarter / 2) d += kQuarter;
    if (d >= kQuarter / 2) d -= kQuarter;
    return d;
}

HeadingCorrection manhattan_correction(double axis_rad, const Pose2& T_world_robot,
                                       const std::vector<segment::WallSegment>& segments,
                                       const ManhattanConfig& config) {
    const double max_dev = config.max_deviation_deg * std::numbers::pi / 180.0;
    HeadingCorrection c;
    double weighted = 0.0;
    for (const auto& s : segments) {
        const double length = s.length();
        // Step 4: into the world frame (a rotation adds the heading to the direction).
        const double d = axis_deviation(T_world_robot.theta + s.angle(), axis_rad);
        // Steps 3 and 6: long enough and close enough to a cardinal direction.
        if (length < config.min_length_m || std::abs(d) > max_dev) {
            ++c.rejected;
            continue;
        }
        weighted += d * length;  // 5.2: weighted by length, the longer the more reliable
        c.support_m += length;
        ++c.used;
    }
    if (c.support_m > 0 && c.support_m >= config.min_support_m) {
        // Step 7: a wall seen turned by +d means the heading estimate is d too large.
        c.correction_rad = -config.gain * weighted / c.support_m;
        c.applied = true;
    }
    return c;
}

std::optional<double> axis_from_longest_wall(const Pose2& T_world_robot,
                                             const std::vector<segment::WallSegment>& segments,
                                             const ManhattanConfig& config) {
    const segment::WallSegment* longest = nullptr;
    for (const auto& s : segments)
        if (s.length() >= config.min_length_m && (!longest || s.length() > longest->length()))
            longest = &s;
    if (!longest) return std::nullopt;
    // 5: "it locates the longest wall segment in view and uses this to determine its initial
    // orientation"; the axis is stored modulo a quarter turn.
    return axis_deviation(T_world_robot.theta + longest->angle(), 0.0);
}

ManhattanHeading::ManhattanHeading(const ManhattanConfig& config) : config_(config) {
    config_.validate();
}

HeadingCorrection ManhattanHeading::update(Pose2& T_world_robot,
                                           const std::vector<segment::WallSegment>& segments) {
    if (!axis_) {
        axis_ = axis_from_longest_wall(T_world_robot, segments, config_);
        settle_support_m_ = 0.0;
        for (const auto& s : segments) settle_support_m_ = std::max(settle_support_m_, s.length());
        return {};
    }
    HeadingCorrection c = manhattan_correction(*axis_, T_world_robot, segments, config_);
    if (!c.applied) return c;
    if (settle_support_m_ < config_.axis_settle_m) {
        // Settling: near the start odometry has hardly drifted, so the walls' deviation is the
        // first wall's own error; the axes take the running length-weighted mean.
        const double total = settle_support_m_ + c.support_m;
        axis_ = *axis_ - c.correction_rad / config_.gain * (c.support_m / total);
        settle_support_m_ = total;
        c.applied = false;
        c.correction_rad = 0.0;
        return c;
    }
    T_world_robot.theta = normalize_angle(T_world_robot.theta + c.correction_rad);
    return c;
}

std::vector<Pose2> correct_headings(const std::vector<Pose2>& odometry,
                                    const std::vector<std::vector<segment::WallSegment>>& segments,
                                    const ManhattanConfig& config,
                                    std::vector<HeadingCorrection>* log) {
    if (segments.size() != odometry.size())
        throw std::invalid_argument("correct_headings: one segment list per odometry pose");
    ManhattanHeading heading(config);
    std::vector<Pose2> out;
    out.reserve(odometry.size());
    if (log) log->clear();
    for (std::size_t k = 0; k < odometry.size(); ++k) {
        Pose2 pose = k == 0 ? odometry[0] : out.back() * odometry[k - 1].between(odometry[k]);
        const HeadingCorrection c = heading.update(pose, segments[k]);
        if (log) log->push_back(c);
        out.push_back(pose);
    }
    return out;
}

}  // namespace monoscan::slam

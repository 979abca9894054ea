#pragma once
// CARMEN log files (plain or gzip): PARAM, ODOM, FLASER, RLASER and ROBOTLASER1 lines.
//   PARAM name value [timestamp host logger_timestamp]
//   ODOM x y theta tv rv accel timestamp host logger_timestamp
//   FLASER n r1..rn x y theta odom_x odom_y odom_theta timestamp host logger_timestamp
//   RLASER (same as FLASER, rear laser)
//   ROBOTLASER1 laser_type start_angle fov angular_resolution max_range accuracy remission_mode
//       n r1..rn m rem1..remm laser_x laser_y laser_theta robot_x robot_y robot_theta
//       tv rv forward_safety_dist side_safety_dist turn_axis timestamp host logger_timestamp
// Comments (#) and other messages (SYNC, NEFF, TRUEPOS, RAWLASER*, ...) are skipped, except
// `# monoscan_confidence C` (C in [0, 1]), the confidence of the laser line that follows
// (pipeline/scan_confidence.hpp); the writer writes it before each laser that has one.
//
// Old-style FLASER/RLASER lines carry no beam geometry; it comes from PARAM lines seen before
// the line (laser_front_laser_* for FLASER, laser_rear_laser_* for RLASER):
//  - field of view: `<laser>_fov` (degrees; a value <= 2*pi is taken as radians, since some
//    real logs write 3.14159), else 180 degrees;
//  - beam spacing: `<laser>_resolution` (degrees), else CARMEN's own guess
//    (carmen_laser_guess_angle_increment): fov / n for an even beam count (180 beams over 180
//    degrees -> 1 degree, the last beam left out) and fov / (n - 1) for an odd one (181 -> 1
//    degree, 361 -> 0.5 degree); GMapping's reader makes the same choice;
//  - first beam at -fov / 2 (CARMEN's start_angle = -pi/2 for a 180-degree laser), beams
//    counter-clockwise;
//  - maximum range: `robot_front_laser_max` / `robot_rear_laser_max` (metres), else 80 m
//    (CARMEN's readlog default). Readings >= the maximum range become +inf ("nothing within
//    range"), readings of 0 become NaN (no valid reading). Negative readings are errors.
// When both fov and resolution are given, a beam count that fits neither fov / resolution nor
// fov / resolution + 1 is an error. ROBOTLASER1 lines carry their own start angle, resolution
// and maximum range.
//
// The writer writes ranges in millimetres (%.3f), a no-return beam (+inf) as
// no_return_reading(range_max) (strictly above the maximum range, as real logs do, so that
// GMapping, which ignores robot_front_laser_max and drops only readings above its own 80 m
// limit, drops it too), and an invalid beam (NaN) as 0. It emits, before the messages, PARAM lines
// stating field of view, angular resolution (both in degrees) and maximum range for each old-style
// laser present, so readers such as GMapping need not guess them from the beam count, then every
// message in the log's order (lasers and odometry merged by timestamp, file order among equal
// stamps).

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/pose2.hpp"
#include "core/range_scan.hpp"

namespace monoscan::io {

struct CarmenLaser {
    enum class Kind { kFront, kRear, kRobotLaser1 };  ///< FLASER, RLASER, ROBOTLASER1
    Kind kind = Kind::kFront;
    RangeScan scan;    ///< stamp = timestamp; range_max = the laser's maximum range
    Pose2 laser_pose;  ///< pose of the laser (FLASER x y theta)
    Pose2 robot_pose;  ///< odometry pose of the robot (FLASER odom_x odom_y odom_theta)
    std::string host;
    double logger_timestamp = 0.0;
    int line = 0;  ///< read_carmen: the line of the log it came from (not written)
    std::optional<double> confidence;  ///< `# monoscan_confidence` before the line, if any

    // ROBOTLASER1 only (kept so that such lines survive a read/write round trip).
    int laser_type = 0;
    double accuracy = 0.0;  ///< metres
    int remission_mode = 0;
    std::vector<float> remissions;
    double tv = 0.0, rv = 0.0;  ///< translational (m/s) and rotational (rad/s) velocity
    double forward_safety_dist = 0.0, side_safety_dist = 0.0, turn_axis = 0.0;
};

struct CarmenOdom {
    Pose2 pose;
    double tv = 0.0, rv = 0.0, accel = 0.0;
    double timestamp = 0.0;
    std::string host;
    double logger_timestamp = 0.0;
};

struct CarmenLog {
    std::map<std::string, std::string> params;  ///< PARAM name value (the last one wins)
    std::vector<CarmenLaser> lasers;            ///< in file order
    std::vector<CarmenOdom> odometry;           ///< in file order
    std::size_t skipped_lines = 0;              ///< other message types (not written back)
};

struct CarmenReadOptions {
    /// Maximum range (metres) for old-style lasers when the log has no robot_*_laser_max PARAM.
    /// Some logs clip no-return readings at a smaller value (the aces log at 50 m).
    double default_max_range_m = 80.0;
    /// When > 0, used instead of any PARAM or default for old-style lasers.
    double max_range_override_m = 0.0;
};

/// Throws monoscan::Error(file, line, ...) on a missing or unreadable file, a truncated line,
/// a beam count that does not match the line or the PARAM geometry, or a field that is not a
/// finite number.
CarmenLog read_carmen(const std::filesystem::path& path, const CarmenReadOptions& options = {});
/// Writes (gzip when the name ends in .gz), atomically. FLASER/RLASER scans are written in the
/// form their PARAM lines can state: a negative increment is reversed to a positive one, and a
/// scan that is not centred on the laser's axis is padded on its short side with invalid
/// readings (0) so that the first beam sits at -fov/2 and every real beam keeps its angle
/// (reading the file back gives those padding beams as NaN). Throws std::invalid_argument when
/// old-style lasers of one kind differ in geometry (use Kind::kRobotLaser1 for those), when a
/// field of view would be under 6.3 or over 360 degrees, or on non-finite poses or stamps.
void write_carmen(const std::filesystem::path& path, const CarmenLog& log);

/// GMapping's default maximum range (its -maxrange), metres: it drops readings above it.
inline constexpr double kGmappingMaxRangeM = 80.0;

/// The reading written for a beam with no return: max(range_max, 80 m) + 1.91 m, i.e. 81.91
/// for any laser of up to 80 m, the value freiburg and csail logs use (intel: 81.83). It is
/// above range_max, so read_carmen gives +inf back, and above GMapping's default limit.
double no_return_reading(double range_max_m);

/// The angular resolution (degrees) GMapping's CARMEN reader imposes on FLASER lines of
/// `beams` beams whatever PARAM says (180/181: 1, 360/361 and 540/541: 0.5, 682/683 and 769:
/// 360/1024), or 0 when it takes laser_front_laser_resolution.
double gmapping_fixed_resolution_deg(std::size_t beams);

/// "" when GMapping lays the FLASER beams of `scan` (as written by write_carmen) at the
/// angles monoscan meant; otherwise a one-line warning naming the beam count and what GMapping
/// does with it. Only the fixed counts above are warned about.
std::string gmapping_beam_count_warning(const RangeScan& scan);

/// ODOM messages for odometry `poses` at `stamps` (same length, stamps increasing), with the
/// translational velocity (m/s, negative when driving backwards) and rotational velocity
/// (rad/s) of the interval that ends at each message; the first message takes the first
/// interval's. Throws std::invalid_argument when the lengths differ.
std::vector<CarmenOdom> carmen_odometry(const std::vector<Pose2>& poses,
                                        const std::vector<double>& stamps, const std::string& host);
/// ODOM messages at the lasers' stamps with their robot (odometry) poses, as above: the lines
/// `scan`, `flood` and `gp scan` write beside the FLASER lines of scans.carmen.
std::vector<CarmenOdom> carmen_odometry(const std::vector<CarmenLaser>& lasers,
                                        const std::string& host);

}  // namespace monoscan::io

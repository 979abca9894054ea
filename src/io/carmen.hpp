#pragma once
// CARMEN log files (plain or gzip): PARAM, ODOM, FLASER, RLASER and ROBOTLASER1 lines.
//   FLASER n r1..rn x y theta odom_x odom_y odom_theta timestamp host logger_timestamp
// Old-style FLASER/RLASER carry no field of view; the reader takes it from PARAM lines
// (robot_front_laser_fov / robot_front_laser_resolution, or laser_front_laser_fov ...) when
// present and otherwise assumes 180 degrees spread over the beams. The writer always emits
// PARAM lines for field of view and angular resolution.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/pose2.hpp"
#include "core/range_scan.hpp"

namespace monoscan::io {

struct CarmenLaser {
    enum class Kind { kFront, kRear, kRobotLaser1 };  ///< FLASER, RLASER, ROBOTLASER1
    Kind kind = Kind::kFront;
    RangeScan scan;    ///< stamp = timestamp
    Pose2 laser_pose;  ///< pose of the laser (FLASER x y theta)
    Pose2 robot_pose;  ///< odometry pose of the robot (FLASER odom_x odom_y odom_theta)
    std::string host;
    double logger_timestamp = 0.0;
};

struct CarmenOdom {
    Pose2 pose;
    double tv = 0.0, rv = 0.0, accel = 0.0;
    double timestamp = 0.0;
    std::string host;
    double logger_timestamp = 0.0;
};

struct CarmenLog {
    std::map<std::string, std::string> params;  ///< PARAM name value
    std::vector<CarmenLaser> lasers;            ///< in file order
    std::vector<CarmenOdom> odometry;           ///< in file order
};

CarmenLog read_carmen(const std::filesystem::path& path);
/// Writes (gzip when the name ends in .gz), atomically.
void write_carmen(const std::filesystem::path& path, const CarmenLog& log);

}  // namespace monoscan::io

// What other CARMEN readers need of monoscan's logs (issue 39): the no-return reading above
// GMapping's limit, the beam counts whose resolution GMapping fixes, and ODOM lines with
// velocities. Declared in carmen.hpp.

#include "io/carmen.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/units.hpp"
#include "io/text.hpp"

namespace monoscan::io {

double no_return_reading(double range_max_m) {
    // freiburg and csail: 81.91 for an 80 m laser; a longer laser keeps the same margin.
    return std::max(range_max_m, kGmappingMaxRangeM) + 1.91;
}

double gmapping_fixed_resolution_deg(std::size_t beams) {
    // GMapping's CarmenConfiguration::computeSensorMap (FLASER).
    switch (beams) {
        case 180:
        case 181:
            return 1.0;
        case 360:
        case 361:
        case 540:
        case 541:
            return 0.5;
        case 682:
        case 683:
        case 769:
            return 360.0 / 1024.0;
        default:
            return 0.0;
    }
}

std::string gmapping_beam_count_warning(const RangeScan& scan) {
    const std::size_t n = scan.size();
    const double fixed = gmapping_fixed_resolution_deg(n);
    if (fixed == 0.0) return "";
    // GMapping lays an odd count at (i - (n-1)/2) * res, symmetric about the axis, as the
    // writer's centred lines mean; an even one at +-res, +-2 res, ..., never on the axis, half
    // a beam from a centred scan. So only an odd count at GMapping's resolution matches.
    const double ours = std::abs(scan.angle_increment) / kDeg;
    if (n % 2 == 1 && std::abs(ours - fixed) <= 1e-6 * fixed) return "";
    char spacing[32];
    std::snprintf(spacing, sizeof spacing, "%.3g", ours);
    return "GMapping reads " + std::to_string(n) + "-beam CARMEN lines at a fixed " +
           format_number(fixed) + " deg resolution" + (n % 2 == 0 ? ", none on the axis," : "") +
           " whatever PARAM says (these beams are " + spacing +
           " deg apart): its map will be wrong; use another beam count (an odd one)";
}

std::vector<CarmenOdom> carmen_odometry(const std::vector<Pose2>& poses,
                                        const std::vector<double>& stamps,
                                        const std::string& host) {
    if (poses.size() != stamps.size())
        throw std::invalid_argument("carmen_odometry: poses and stamps differ in length");
    std::vector<CarmenOdom> out(poses.size());
    for (std::size_t i = 0; i < poses.size(); ++i) {
        CarmenOdom& o = out[i];
        o.pose = poses[i];
        o.timestamp = o.logger_timestamp = stamps[i];
        o.host = host;
        const std::size_t a = i == 0 ? 0 : i - 1, b = i == 0 ? 1 : i;
        if (b >= poses.size()) continue;
        const double dt = stamps[b] - stamps[a];
        if (!(dt > 0)) continue;
        const Pose2 d = poses[a].between(poses[b]);  // the motion in the earlier pose's frame
        o.tv = std::copysign(std::hypot(d.x, d.y), d.x) / dt;
        o.rv = normalize_angle(d.theta) / dt;
    }
    return out;
}

std::vector<CarmenOdom> carmen_odometry(const std::vector<CarmenLaser>& lasers,
                                        const std::string& host) {
    std::vector<Pose2> poses;
    std::vector<double> stamps;
    for (const CarmenLaser& l : lasers) {
        poses.push_back(l.robot_pose);
        stamps.push_back(l.scan.stamp);
    }
    return carmen_odometry(poses, stamps, host);
}

}  // namespace monoscan::io

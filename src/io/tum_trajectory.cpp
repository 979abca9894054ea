#include "io/tum_trajectory.hpp"

#include <string>

#include "core/error.hpp"
#include "io/text.hpp"

namespace monoscan::io {

std::vector<camera::StampedPose3> read_tum_trajectory(const std::filesystem::path& path) {
    LineReader reader(path);
    const std::string file = path.string();
    std::vector<camera::StampedPose3> poses;
    std::string line;
    while (reader.next(line)) {
        const std::string_view text = trim(line);
        if (text.empty() || text.front() == '#') continue;
        const int n = reader.line_number();
        const auto fields = split_whitespace(text);
        if (fields.size() != 8)
            throw Error(file, n,
                        "expected 8 numbers (timestamp tx ty tz qx qy qz qw), got " +
                            std::to_string(fields.size()));
        double v[8];
        for (int k = 0; k < 8; ++k)
            v[k] = k >= 1 && k <= 3 ? parse_coordinate(fields[k], file, n, "position")
                                    : parse_finite(fields[k], file, n, "pose");
        if (!poses.empty() && !(v[0] > poses.back().stamp))
            throw Error(file, n, "timestamp not after the previous pose's");
        Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);  // Eigen's order: w, x, y, z
        if (q.norm() < 1e-6) throw Error(file, n, "quaternion of zero length");
        camera::StampedPose3 p;
        p.stamp = v[0];
        p.T_world_camera.linear() = q.normalized().toRotationMatrix();
        p.T_world_camera.translation() = Eigen::Vector3d(v[1], v[2], v[3]);
        poses.push_back(p);
    }
    if (poses.empty()) throw Error(file, 0, "no pose in the file");
    return poses;
}

}  // namespace monoscan::io

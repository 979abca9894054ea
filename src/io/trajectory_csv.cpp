#include "io/trajectory_csv.hpp"

#include <iomanip>
#include <sstream>
#include <string>

#include "core/error.hpp"
#include "io/text.hpp"

namespace monoscan::io {

std::vector<TrajectoryRow> read_trajectory_csv(const std::filesystem::path& path) {
    require_file(path);
    LineReader in(path);
    std::string line;
    const std::string file = path.string();
    if (!in.next(line) || trim(line) != "index,stamp,x,y,theta")
        throw Error(file, 1, "expected the header 'index,stamp,x,y,theta'");
    std::vector<TrajectoryRow> rows;
    while (in.next(line)) {
        if (trim(line).empty()) continue;
        const auto f = split(trim(line), ',');
        const int n = in.line_number();
        if (f.size() != 5)
            throw Error(file, n, "expected 5 fields, got " + std::to_string(f.size()));
        TrajectoryRow r;
        r.index = static_cast<int>(parse_integer(f[0], file, n, "index"));
        r.stamp = parse_finite(f[1], file, n, "stamp");
        r.pose = Pose2(parse_finite(f[2], file, n, "x"), parse_finite(f[3], file, n, "y"),
                       parse_finite(f[4], file, n, "theta"));
        rows.push_back(r);
    }
    return rows;
}

std::string trajectory_csv_text(const std::vector<TrajectoryRow>& rows, int digits) {
    std::ostringstream csv;
    csv << "index,stamp,x,y,theta\n" << std::setprecision(digits);
    for (const TrajectoryRow& r : rows)
        csv << r.index << ',' << r.stamp << ',' << r.pose.x << ',' << r.pose.y << ','
            << r.pose.theta << '\n';
    return csv.str();
}

}  // namespace monoscan::io

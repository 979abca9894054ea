#include "map_jobs.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <stdexcept>

#include "commands.hpp"
#include "core/error.hpp"
#include "core/range_scan.hpp"
#include "io/progress.hpp"

namespace monoscan::cli {

void check_map_extent(const io::ScanSequence& seq, int first, int last, bool gt,
                      const mapping::ScanCut& cut, const mapping::MappingConfig& config) {
    double lo_x = HUGE_VAL, lo_y = HUGE_VAL, hi_x = -HUGE_VAL, hi_y = -HUGE_VAL;
    for (int i = first; i < last; ++i) {
        const io::PosedScan& s = seq.scans[static_cast<std::size_t>(i)];
        const std::optional<Pose2>& pose = gt ? s.reference : s.odometry;
        if (!pose) continue;
        RangeScan scan;
        try {
            scan = mapping::cut_scan(s.scan, cut);
        } catch (const std::invalid_argument& e) {
            throw Error(seq.source, s.line,
                        "scan " + std::to_string(s.index) + ": " + cut_scan_message(e.what()));
        }
        const auto include = [&](double x, double y) {
            lo_x = std::min(lo_x, x);
            lo_y = std::min(lo_y, y);
            hi_x = std::max(hi_x, x);
            hi_y = std::max(hi_y, y);
        };
        include(pose->x, pose->y);
        for (std::size_t b = 0; b < scan.size(); ++b) {
            if (!scan.is_hit(b) && !scan.is_free(b)) continue;
            const double r = scan.is_hit(b) ? scan.ranges[b] : scan.range_max;
            const double a = pose->theta + scan.angle(b);
            include(pose->x + r * std::cos(a), pose->y + r * std::sin(a));
        }
        if (const std::string problem = mapping::map_extent_problem(lo_x, lo_y, hi_x, hi_y, config);
            !problem.empty())
            throw Error(seq.source, s.line,
                        "scan " + std::to_string(s.index) + ": " + problem +
                            " (a pose or range far out; or a coarser --resolution)");
    }
}

BuiltMap build_map(const io::ScanSequence& seq, int first, int last, bool gt,
                   const mapping::ScanCut& cut, const mapping::MappingConfig& config,
                   double min_confidence, bool reflection, bool quiet) {
    mapping::LogOddsInserter inserter(config);
    BuiltMap m{mapping::make_occupancy_grid(config), mapping::make_reflection_map(config), {}};
    io::Progress progress("map", static_cast<std::size_t>(last - first), quiet);
    for (int i = first; i < last; ++i) {
        progress.tick();
        const io::PosedScan& s = seq.scans[static_cast<std::size_t>(i)];
        m.with_confidence += s.confidence.has_value();
        const std::optional<Pose2>& pose = gt ? s.reference : s.odometry;
        if (!pose) {
            ++m.skipped;
            continue;
        }
        if (s.confidence && *s.confidence < min_confidence) {
            ++m.unconfident;  // a degraded frame: not trusted (docs/robustness.md)
            continue;
        }
        RangeScan scan;
        try {
            scan = mapping::cut_scan(s.scan, cut);
            inserter.insert(scan, *pose, m.grid);
            if (reflection) mapping::insert_reflection_scan(scan, *pose, config, m.reflection);
        } catch (const std::invalid_argument& e) {
            throw Error(seq.source, s.line,
                        "scan " + std::to_string(s.index) + ": " + cut_scan_message(e.what()));
        }
        m.path.emplace_back(pose->x, pose->y);
        ++m.inserted;
    }
    progress.finish();
    return m;
}

cv::Mat reflection_picture(const mapping::ReflectionMap& reflection) {
    const mapping::GridGeometry& g = reflection.geometry();
    cv::Mat image(g.height(), g.width(), CV_8UC3, cv::Scalar(160, 90, 40));
    for (int y = 0; y < g.height(); ++y)
        for (int x = 0; x < g.width(); ++x)
            if (const auto p = mapping::reflection_probability(reflection.at({x, y}), 0.5)) {
                const auto v = static_cast<unsigned char>(std::lround(255.0 * (1.0 - *p)));
                image.at<cv::Vec3b>(g.height() - 1 - y, x) = {v, v, v};
            }
    return image;
}

}  // namespace monoscan::cli

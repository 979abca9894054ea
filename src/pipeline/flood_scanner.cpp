#include "pipeline/flood_scanner.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "camera/ipm.hpp"
#include "segment/mask_boundary.hpp"

namespace monoscan::pipeline {

void FloodScannerConfig::validate() const {
    flood.validate();
    walls.validate();
    scan.validate();
    if (beams < 0) throw std::invalid_argument("FloodScannerConfig.beams: must be >= 0");
    if (!(cell_m > 0)) throw std::invalid_argument("FloodScannerConfig.cell_m: must be > 0");
}

namespace {
scan::ScanConfig cut_scan_config(const FloodScannerConfig& c, const CameraModel& camera) {
    scan::ScanConfig s = c.scan;
    // Taylor et al. 3.2: beyond the range where one pixel spans more than a grid cell the
    // boundary smears over the map; the paper cut at 2-4 m, we cut where the camera says.
    if (const auto cut = camera::cutoff_range(camera, camera.cx, c.cell_m))
        s.range_max_m = std::min(s.range_max_m, *cut);
    return s;
}
}  // namespace

FloodScanner::FloodScanner(const FloodScannerConfig& config, const CameraModel& camera)
    : config_((config.validate(), config)),
      camera_(camera),
      floor_(config.flood, camera),
      layout_(scan::beam_columns(camera, config.beams, 1)),
      scan_config_(cut_scan_config(config, camera)) {}

const FloodScanResult& FloodScanner::scan(const cv::Mat& bgr, double stamp) {
    const segment::FloodFillResult& f = floor_.segment(bgr);
    FloodScanResult& r = result_;
    r.status = f.status;
    const std::vector<float> rows = segment::boundary_from_mask(f.floor);
    r.boundary.columns = layout_.columns;
    r.boundary.rows.resize(layout_.columns.size());
    for (std::size_t i = 0; i < layout_.columns.size(); ++i)
        r.boundary.rows[i] = rows[static_cast<std::size_t>(layout_.columns[i])];
    r.boundary.raw_rows = r.boundary.rows;
    r.scan = scan::boundary_to_scan(r.boundary, layout_, camera_, scan_config_, stamp);
    // A flagged column's boundary is unknown: NaN (invalid), never +inf (free to range_max).
    r.unknown_beams = 0;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (std::size_t i = 0; i < layout_.columns.size(); ++i) {
        if (!f.column_unknown[static_cast<std::size_t>(layout_.columns[i])]) continue;
        r.scan.ranges[i] = nan;
        if (i < r.scan.sigmas.size()) r.scan.sigmas[i] = nan;
        ++r.unknown_beams;
    }
    r.walls = segment::walls_from_contour(f.contour, camera_, f.column_unknown, config_.walls);
    return r;
}

}  // namespace monoscan::pipeline

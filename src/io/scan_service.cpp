#include "io/scan_service.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/pose2.hpp"
#include "io/camera_yaml.hpp"
#include "io/pixellaser_model.hpp"
#include "io/scanner_setup.hpp"
#include "mapping/config.hpp"
#include "mapping/grid_geometry.hpp"
#include "mapping/log_odds_update.hpp"
#include "pipeline/scan_confidence.hpp"

namespace monoscan::io {

CameraModel read_camera_file(const std::filesystem::path& path) { return read_camera_yaml(path); }

struct FileScanner::Impl {
    Settings settings;
    pipeline::PixelLaserModel model;
    std::unique_ptr<pipeline::PixelLaserScanner> scanner;
    std::optional<pipeline::ScanConfidenceMeter> meter;
    RangeScan last;  // the scan with unseen free space withheld
    double confidence = 0.0;

    void make() {
        ScannerSetup setup;
        setup.columns = settings.columns;
        setup.range_min_m = settings.range_min_m;
        setup.range_max_m = settings.range_max_m;
        scanner = make_pixellaser_scanner(model, settings.model, settings.camera,
                                          settings.camera_source, setup);
        if (!meter) meter.emplace(model, settings.camera);  // the training distances, once
    }
};

FileScanner::FileScanner(Settings settings) : impl_(std::make_unique<Impl>()) {
    impl_->settings = std::move(settings);
    impl_->model = load_pixellaser_model(impl_->settings.model);
    impl_->make();
}

FileScanner::~FileScanner() = default;

const RangeScan& FileScanner::scan(const cv::Mat& bgr, double stamp) {
    Impl& m = *impl_;
    const auto& result = m.scanner->scan(bgr, stamp);  // the scan carries the stamp
    // Degraded frames are flagged and claim no free space (pipeline/scan_confidence.hpp).
    m.confidence = m.meter->assess(*m.scanner, result).confidence;
    m.last = result.scan;
    pipeline::withhold_unseen_free_space(m.last, m.confidence, m.meter->config().min_confidence);
    return m.last;
}

double FileScanner::last_confidence() const { return impl_->confidence; }

void FileScanner::set_mounting(const CameraMounting& mounting) {
    impl_->settings.camera.mounting = mounting;
    impl_->make();
}

const CameraModel& FileScanner::camera() const { return impl_->settings.camera; }
const FileScanner::Settings& FileScanner::settings() const { return impl_->settings; }

LocalGrid local_grid(const RangeScan& scan, double resolution_m) {
    mapping::MappingConfig config;
    config.resolution_m = resolution_m;
    config.validate();
    scan.validate();
    const double r = scan.range_max;
    const std::string problem = mapping::map_extent_problem(-r, -r, r, r, config);
    if (!problem.empty()) throw std::invalid_argument("local grid: " + problem);
    const int cells = static_cast<int>(std::ceil(2.0 * r / resolution_m));
    mapping::OccupancyGrid grid(
        mapping::GridGeometry(resolution_m, Eigen::Vector2d(-r, -r), cells, cells), 0.0f);
    mapping::LogOddsInserter inserter(config);
    inserter.insert(scan, Pose2{}, grid);
    const mapping::GridGeometry& g = grid.geometry();  // the inserter may have grown it
    LocalGrid out;
    out.resolution_m = g.resolution();
    out.origin_x_m = g.origin().x();
    out.origin_y_m = g.origin().y();
    out.width = g.width();
    out.height = g.height();
    out.cells.resize(g.cell_count());
    for (std::size_t i = 0; i < out.cells.size(); ++i) {
        const float lo = grid.cells()[i];
        out.cells[i] = lo == 0.0f ? std::int8_t{-1}
                                  : static_cast<std::int8_t>(std::lround(
                                        100.0 * mapping::probability_from_log_odds(lo)));
    }
    return out;
}

}  // namespace monoscan::io

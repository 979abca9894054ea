#include "drive/camera_scans.hpp"

#include <chrono>
#include <stdexcept>
#include <string>

#include "sim/random.hpp"

namespace monoscan::drive {

namespace {
double ms_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

CameraScanSource::CameraScanSource(const sim::Renderer& renderer, pipeline::PixelLaserModel model,
                                   int beams, std::uint64_t seed)
    : renderer_(renderer), seed_(seed) {
    if (beams < 0) throw std::invalid_argument("beams: must be >= 0");
    model.config.search.columns = beams;
    model.config.scan.range_min_m = 0.0;
    model.config.scan.range_max_m = renderer.config().range_max_m;
    scanner_.emplace(model, renderer.camera());
}

const RangeScan& CameraScanSource::scan(const Pose2& T_world_robot, double time_s) {
    const sim::RenderedFrame frame =
        renderer_.render(T_world_robot, time_s, sim::mix64(seed_ ^ (frame_++ * 0x9e37ULL)));
    const auto t0 = std::chrono::steady_clock::now();
    // PixelLaser 2.4-2.5: column search on the frame, boundary -> range scan.
    scan_ = scanner_->scan(frame.image, time_s).scan;
    last_scan_ms_ = ms_since(t0);
    return scan_;
}

TruthScanSource::TruthScanSource(const sim::Renderer& renderer, int beams,
                                 const scan::ScanConfig& config)
    : renderer_(renderer),
      layout_(scan::beam_columns(renderer.camera(), beams, 1)),
      config_(config) {
    config_.validate();
    boundary_.columns = layout_.columns;
}

const RangeScan& TruthScanSource::scan(const Pose2& T_world_robot, double time_s) {
    const sim::RenderedFrame frame = renderer_.render(T_world_robot, time_s, 1);
    const auto t0 = std::chrono::steady_clock::now();
    boundary_.rows.clear();
    for (const int c : layout_.columns)
        boundary_.rows.push_back(frame.boundary_row[static_cast<std::size_t>(c)]);
    boundary_.raw_rows = boundary_.rows;
    scan_ = scan::boundary_to_scan(boundary_, layout_, renderer_.camera(), config_, time_s);
    last_scan_ms_ = ms_since(t0);
    return scan_;
}

CameraModel scaled_camera(const CameraModel& camera, int width, int height) {
    if (width < 8 || height < 8)
        throw std::invalid_argument("image size must be at least 8 x 8, got " +
                                    std::to_string(width) + " x " + std::to_string(height));
    CameraModel out = camera;
    const double sx = static_cast<double>(width) / camera.width;
    const double sy = static_cast<double>(height) / camera.height;
    // Pixel centres are integers, so the image edge sits at -0.5: scale about that edge.
    out.fx *= sx;
    out.fy *= sy;
    out.cx = (camera.cx + 0.5) * sx - 0.5;
    out.cy = (camera.cy + 0.5) * sy - 0.5;
    out.width = width;
    out.height = height;
    return out;
}

}  // namespace monoscan::drive

#include "flood_jobs.hpp"

#include <array>
#include <chrono>
#include <cstddef>
#include <exception>
#include <filesystem>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "commands.hpp"
#include "core/camera_model.hpp"
#include "core/error.hpp"
#include "core/statistics.hpp"
#include "io/atomic_file.hpp"
#include "io/carmen.hpp"
#include "io/dataset.hpp"
#include "io/images.hpp"
#include "io/plots.hpp"
#include "io/progress.hpp"
#include "io/scans_jsonl.hpp"
#include "io/walls_jsonl.hpp"
#include "pipeline/flood_scanner.hpp"
#include "scan_carmen_log.hpp"

namespace monoscan::cli {

void run_flood(const FloodOptions& o, bool quiet) {
    int beams = 0;
    if (o.columns != "all") {
        try {
            beams = std::stoi(o.columns);
        } catch (const std::exception&) {
            beams = -1;
        }
        if (beams < 1) throw UsageError("--columns must be a positive number or 'all'");
    }
    const io::Dataset dataset = io::read_dataset(o.dataset);
    const auto [first, last] =
        io::parse_frame_range(o.frames, static_cast<int>(dataset.frames.size()));
    const CameraModel& cam = dataset.info.camera;
    pipeline::FloodScannerConfig config;
    config.beams = beams;
    config.cell_m = o.cell_m;
    config.flood.fill_range = o.fill_range;
    config.flood.fill_range_factor = o.fill_factor;
    config.flood.blur_px = o.blur_px;
    config.walls.min_length_m = o.min_wall_m;
    config.scan.range_min_m = dataset.info.range_min_m;
    config.scan.range_max_m = dataset.info.range_max_m;
    try {
        config.validate();
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    }
    std::optional<pipeline::FloodScanner> scanner;
    try {
        scanner.emplace(config, cam);
    } catch (const std::invalid_argument& e) {
        throw Error((dataset.root / "dataset.yaml").string(), 0,
                    std::string("camera: ") + e.what());
    }

    std::vector<io::ScanRecord> records;
    std::vector<io::WallRecord> walls;
    io::CarmenLog log;
    std::vector<double> times_ms;
    std::array<int, 5> status_count{};
    std::size_t segments = 0;
    io::Progress progress("flood", static_cast<std::size_t>(last - first), quiet);
    for (int i = first; i < last; ++i) {
        const auto& rec = dataset.frames[static_cast<std::size_t>(i)];
        const cv::Mat bgr = io::read_color_image(dataset.resolve(rec.image), cam.width, cam.height);
        const auto t0 = std::chrono::steady_clock::now();
        const pipeline::FloodScanResult& r = scanner->scan(bgr, rec.stamp);
        times_ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count());
        ++status_count[static_cast<std::size_t>(r.status)];
        // No confidence (that rates the kNN scanner): map, localize and slam keep every scan.
        records.push_back({i, r.scan, r.boundary.columns, r.boundary.rows, {}, {}});
        walls.push_back(
            {i, segment::flood_status_name(r.status), r.unknown_beams, r.walls.segments});
        segments += r.walls.segments.size();
        log.lasers.push_back(frame_carmen_laser(rec, r.scan));  // in CARMEN's order on writing
        if (o.pictures)
            io::write_image_atomic(
                o.out / "pictures" / io::frame_file_name(i, ".png"),
                io::scan_picture(bgr, r.boundary.columns, r.boundary.rows, r.scan, i));
        progress.tick();
    }
    progress.finish();
    io::write_scans_jsonl(o.out / "scans.jsonl", records);
    log.odometry = io::carmen_odometry(log.lasers, "monoscan");  // for readers of ODOM lines
    io::write_carmen(o.out / "scans.carmen", log);
    io::write_walls_jsonl(o.out / "walls.jsonl", walls);
    std::cout << "flood: " << (last - first) << " frames, " << records.front().scan.size()
              << " beams each (range cut " << scanner->range_max_m() << " m), median "
              << median(times_ms) << " ms per frame, " << segments << " wall segments -> "
              << o.out.string() << "\n";
    // Bad frames are reported and flagged in the scans (NaN beams), and the run goes on.
    for (int s = 1; s < 5; ++s)
        if (status_count[s])
            std::cout << "note: " << status_count[s] << " frames "
                      << segment::flood_status_name(static_cast<segment::FloodStatus>(s))
                      << " (their flagged beams are NaN, not free; see walls.jsonl)\n";
}

}  // namespace monoscan::cli

// `monoscan scan`: turn a dataset's images into range scans with a trained model

#include <chrono>
#include <iostream>
#include <memory>
#include <mutex>
#include <string>

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "commands.hpp"
#include "core/statistics.hpp"
#include "io/atomic_file.hpp"
#include "io/carmen.hpp"
#include "io/frame_data.hpp"
#include "io/plots.hpp"
#include "io/progress.hpp"
#include "io/scans_jsonl.hpp"
#include "io/staged_folder.hpp"
#include "jobs.hpp"
#include "pipeline/scan_confidence.hpp"
#ifdef MONOSCAN_WITH_ROS
#include "ros1/bag_io.hpp"
#endif
#include "scan_carmen_log.hpp"
#include "scan_dispatch.hpp"

namespace monoscan::cli {
namespace fs = std::filesystem;

ScanReport run_scan(const ScanOptions& o, bool quiet) {
    const int columns = parse_columns(o.columns);
    const pipeline::PixelLaserModel model = io::load_pixellaser_model(o.model);
    const io::Dataset dataset = io::read_dataset(o.dataset);
    const auto [first, last] =
        io::parse_frame_range(o.frames, static_cast<int>(dataset.frames.size()));
    // One scanner per thread (a scanner keeps per-frame buffers); the first one made here, so
    // that a model that does not fit the dataset is refused before any work.
    auto checked = make_scanner(model, o.model, dataset, columns);
    tbb::enumerable_thread_specific<std::unique_ptr<pipeline::PixelLaserScanner>> scanners(
        [&] { return make_scanner(model, o.model, dataset, columns); });
    scanners.local() = std::move(checked);
    // Per-scan confidence (docs/robustness.md): the training set's own distances, once.
    const pipeline::ScanConfidenceMeter meter(model, dataset.info.camera);

    // Frames are independent: each is scanned on any core, into its own slot.
    const auto count = static_cast<std::size_t>(last - first);
    std::vector<io::ScanRecord> records(count);
    std::vector<double> times_ms(count);
    if (o.pictures) fs::create_directories(o.out / "pictures");
    io::Progress progress("scan", count, quiet);
    std::mutex progress_mutex;
    tbb::parallel_for(std::size_t{0}, count, [&](std::size_t k) {
        const int i = first + static_cast<int>(k);
        const auto& rec = dataset.frames[static_cast<std::size_t>(i)];
        const cv::Mat bgr = io::load_frame_image(dataset, rec);
        const auto t0 = std::chrono::steady_clock::now();
        const auto& result = scanners.local()->scan(bgr, rec.stamp);
        times_ms[k] =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count();
        io::ScanRecord& sr = records[k];
        sr.frame = i;
        sr.scan = result.scan;
        sr.scan.stamp = rec.stamp;
        sr.columns = result.boundary.columns;
        sr.boundary = result.boundary.rows;
        sr.raw_boundary = result.boundary.raw_rows;
        // A degraded frame is flagged, and claims no free space it did not see.
        sr.confidence = meter.assess(*scanners.local(), result).confidence;
        pipeline::withhold_unseen_free_space(sr.scan, *sr.confidence,
                                             meter.config().min_confidence);
        if (o.pictures)
            io::write_image_atomic(o.out / "pictures" / io::frame_file_name(i, ".png"),
                                   io::scan_picture(bgr, sr.columns, sr.boundary, sr.scan, i));
        const std::lock_guard lock(progress_mutex);
        progress.tick();
    });
    progress.finish();

    io::CarmenLog log;  // the writer puts the beams in CARMEN's counter-clockwise order
    for (const io::ScanRecord& r : records) {
        io::CarmenLaser laser =
            frame_carmen_laser(dataset.frames[static_cast<std::size_t>(r.frame)], r.scan);
        laser.confidence = r.confidence;  // as a `# monoscan_confidence` comment
        log.lasers.push_back(laser);
    }
    log.odometry = io::carmen_odometry(log.lasers, "monoscan");  // for readers of ODOM lines
    if (!records.empty())
        if (const std::string w = io::gmapping_beam_count_warning(records.front().scan); !w.empty())
            std::cerr << "warning: scans.carmen: " << w << "\n";
    io::write_scans_jsonl(o.out / "scans.jsonl", records);
    io::write_carmen(o.out / "scans.carmen", log);
#ifdef MONOSCAN_WITH_ROS
    if (!o.rosbag_out.empty()) {  // docs/ros.md: topic /scan, frame base_link (the robot's)
        std::vector<RangeScan> scans;
        for (const auto& r : records) scans.push_back(r.scan);
        ros1::write_scans_bag(scans, o.rosbag_out, "/scan", "base_link");
    }
#endif

    ScanReport r;
    r.frames = last - first;
    r.beams = records.empty() ? 0 : records.front().scan.size();
    r.median_ms_per_frame = median(times_ms);
    for (const auto& rec : records)
        r.unconfident += *rec.confidence < meter.config().min_confidence;
    return r;
}

void register_scan(CLI::App& app, const GlobalOptions& global) {
    auto* cmd =
        app.add_subcommand("scan", "turn images into range scans (scans.jsonl, scans.carmen)");
    auto o = std::make_shared<ScanOptions>();
    cmd->add_option("--model", o->model, "model file from 'monoscan train' (kNN or GP)");
    auto method = std::make_shared<ScanMethodFlags>();
    add_scan_method_options(cmd, *method);
    cmd->add_option("--dataset", o->dataset, "dataset folder")->required();
    cmd->add_option("--frames", o->frames, "frames A:B to scan (default: all)");
    cmd->add_option("--columns", o->columns, "image columns (beams) per scan: N or all")
        ->capture_default_str()
        ->check(columns_check());
    cmd->add_option("--out", o->out, "output folder")->required()->check(non_empty_path());
    cmd->add_flag("--pictures", o->pictures,
                  "also write pictures/<frame>.png: the boundary over the image and the scan "
                  "from above");
#ifdef MONOSCAN_WITH_ROS
    cmd->add_option("--rosbag-out", o->rosbag_out,
                    "also write the scans as sensor_msgs/LaserScan on /scan into this ROS bag")
        ->check(non_empty_path());
#endif
    cmd->callback([o, method, &global, cmd] {
        if (scan_by_other_method(*cmd, *o, *method, global.quiet)) return;  // scan_dispatch.cpp
        // Every output, pictures included, is staged and moved into place together
        // (docs/robustness.md): a killed run leaves the earlier scans whole.
        io::StagedFolder staged(o->out);
        ScanOptions staged_options = *o;
        staged_options.out = staged.path();
        const ScanReport r = run_scan(staged_options, global.quiet);
        staged.commit("scans.jsonl");
        std::cout << "scanned " << r.frames << " frames, " << r.beams << " beams each, median "
                  << r.median_ms_per_frame << " ms per frame, " << r.unconfident
                  << " under confidence " << pipeline::ScanConfidenceConfig{}.min_confidence
                  << " (free beams withheld) -> " << o->out.string() << "\n";
    });
}

}  // namespace monoscan::cli

#include "io/scan_sequence.hpp"

#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>

#include "core/error.hpp"
#include "io/carmen.hpp"
#include "io/dataset.hpp"
#include "io/scans_jsonl.hpp"

namespace monoscan::io {

namespace {
// A stamp as the text files hold it (shortest form, up to 10 significant digits).
std::string format_seconds(double t) {
    std::ostringstream out;
    out.precision(10);
    out << t;
    return out.str();
}
}  // namespace

ScanSequence read_carmen_sequence(const std::filesystem::path& log, double max_range_override_m) {
    CarmenReadOptions options;
    options.max_range_override_m = max_range_override_m;
    const CarmenLog carmen = read_carmen(log, options);
    ScanSequence seq;
    seq.source = log.string();
    int index = 0;
    for (const CarmenLaser& laser : carmen.lasers) {
        if (laser.kind == CarmenLaser::Kind::kRear) continue;  // front-facing laser only
        PosedScan s;
        s.index = index++;
        s.scan = laser.scan;
        s.reference = laser.laser_pose;
        s.odometry = laser.robot_pose;
        s.line = laser.line;
        s.confidence = laser.confidence;
        seq.scans.push_back(std::move(s));
    }
    if (seq.scans.empty()) throw Error(seq.source, 0, "no front laser scans in the log");
    return seq;
}

ScanSequence read_dataset_sequence(const std::filesystem::path& dataset_dir,
                                   const std::filesystem::path& scans_dir) {
    const Dataset dataset = read_dataset(dataset_dir);
    const std::filesystem::path jsonl = scans_dir / "scans.jsonl";
    const std::vector<ScanRecord> records = read_scans_jsonl(jsonl);
    check_scans_match_dataset(scans_dir, records, dataset);
    ScanSequence seq;
    seq.source = jsonl.string();
    for (const ScanRecord& r : records) {
        if (r.frame < 0 || r.frame >= static_cast<int>(dataset.frames.size()))
            throw Error(jsonl.string(), r.line,
                        "scan of frame " + std::to_string(r.frame) + " is not in " +
                            (dataset_dir / "frames.csv").string());
        const FrameRecord& f = dataset.frames[static_cast<std::size_t>(r.frame)];
        check_scan_is_of_frame(r, f, jsonl.string(), (dataset_dir / "frames.csv").string());
        PosedScan s;
        s.index = r.frame;
        s.scan = r.scan;
        s.reference = f.gt_pose;
        s.odometry = f.odom;
        s.line = r.line;
        s.confidence = r.confidence;
        seq.scans.push_back(std::move(s));
    }
    if (seq.scans.empty()) throw Error(jsonl.string(), 0, "no scans");
    return seq;
}

void check_scans_match_dataset(const std::filesystem::path& scans_dir,
                               const std::vector<ScanRecord>& scans, const Dataset& dataset) {
    for (const ScanRecord& r : scans)
        if (r.frame < 0 || r.frame >= static_cast<int>(dataset.frames.size()))
            throw Error((scans_dir / "scans.jsonl").string(), r.line,
                        "scan of frame " + std::to_string(r.frame) + " is not in " +
                            (dataset.root / "frames.csv").string() + " (" +
                            std::to_string(dataset.frames.size()) + " frames)");
    // Stamps first (the cheaper, older check, with the scans.jsonl line), then the poses.
    for (const ScanRecord& r : scans)
        check_scan_is_of_frame(r, dataset.frames[static_cast<std::size_t>(r.frame)],
                               (scans_dir / "scans.jsonl").string(),
                               (dataset.root / "frames.csv").string());
    const std::filesystem::path carmen_path = scans_dir / "scans.carmen";
    if (!std::filesystem::exists(carmen_path)) return;
    const CarmenLog log = read_carmen(carmen_path);
    const std::string file = carmen_path.string();
    if (log.lasers.size() != scans.size())
        throw Error(file, 0,
                    "holds " + std::to_string(log.lasers.size()) + " scans, " +
                        (scans_dir / "scans.jsonl").string() + " " + std::to_string(scans.size()) +
                        " (the folder mixes two runs?)");
    for (std::size_t i = 0; i < scans.size(); ++i) {
        const int frame = scans[i].frame;
        const FrameRecord& f = dataset.frames[static_cast<std::size_t>(frame)];
        const Pose2 expected = f.gt_pose ? *f.gt_pose : f.odom.value_or(Pose2{});
        const Pose2& got = log.lasers[i].laser_pose;
        if (std::abs(got.x - expected.x) <= 1e-3 && std::abs(got.y - expected.y) <= 1e-3 &&
            std::abs(std::remainder(got.theta - expected.theta, 2.0 * std::numbers::pi)) <= 1e-6)
            continue;
        throw Error(file, log.lasers[i].line,
                    "the scan of frame " + std::to_string(frame) + " was taken at (" +
                        format_seconds(got.x) + ", " + format_seconds(got.y) + ") m, but frame " +
                        std::to_string(frame) + " of " + (dataset.root / "frames.csv").string() +
                        " is at (" + format_seconds(expected.x) + ", " +
                        format_seconds(expected.y) + ") m (scanned from another dataset?)");
    }
}

void check_scan_is_of_frame(const ScanRecord& scan, const FrameRecord& frame,
                            const std::string& scans_file, const std::string& frames_file) {
    if (std::abs(scan.scan.stamp - frame.stamp) <= 1e-6) return;
    throw Error(scans_file, scan.line,
                "the scan of frame " + std::to_string(scan.frame) + " is stamped " +
                    format_seconds(scan.scan.stamp) + " s, but frame " +
                    std::to_string(frame.index) + " of " + frames_file + " is at " +
                    format_seconds(frame.stamp) +
                    " s (scanned from another dataset, or the dataset was made again since?)");
}

}  // namespace monoscan::io

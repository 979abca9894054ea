// `monoscan map`: build an occupancy grid from scans and poses (docs/spatial.md)

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/dataset.hpp"
#include "io/map_render.hpp"
#include "io/occupancy_map_io.hpp"
#include "io/progress.hpp"
#include "io/scan_sequence.hpp"
#include "io/text.hpp"
#include "map_jobs.hpp"
#include "mapping/config.hpp"
#include "mapping/log_odds_update.hpp"
#include "mapping/map_agreement.hpp"
#include "mapping/reflection_map.hpp"
#include "mapping/scan_cut.hpp"
#include "motion_check.hpp"
#include "pipeline/scan_confidence.hpp"

namespace monoscan::cli {

namespace {

struct MapOptions {
    std::filesystem::path log, dataset, scans, out, compare;
    std::string poses = "gt";
    std::string frames;
    double resolution_m = 0.05;
    double fov_deg = 0.0;
    double max_range_m = 0.0;
    double compare_radius_m = 4.0;
    bool reflection = false;
    bool no_motion_check = false;
    /// Scans under this confidence are not inserted (pipeline/scan_confidence.hpp).
    double min_confidence = pipeline::ScanConfidenceConfig{}.min_confidence;
};

std::filesystem::path with_suffix(const std::filesystem::path& prefix, const char* suffix) {
    std::filesystem::path p = prefix;
    p += suffix;
    return p;
}

void run_map(const MapOptions& o, const GlobalOptions& global) {
    if (o.log.empty() == o.dataset.empty())
        throw UsageError("give either --log or --dataset (with --scans)");
    if (!o.dataset.empty() && o.scans.empty()) throw UsageError("--dataset needs --scans");
    if (!o.log.empty() && !o.scans.empty()) throw UsageError("--scans goes with --dataset");
    if (o.poses != "gt" && o.poses != "odom") throw UsageError("--poses must be gt or odom");

    mapping::MappingConfig config;
    config.resolution_m = o.resolution_m;
    config.validate();
    io::ScanSequence seq = o.log.empty() ? io::read_dataset_sequence(o.dataset, o.scans)
                                         : io::read_carmen_sequence(o.log, 0.0);
    const auto [first, last] = io::parse_frame_range(o.frames, static_cast<int>(seq.scans.size()));
    const mapping::ScanCut cut{o.fov_deg * std::numbers::pi / 180.0, o.max_range_m};

    check_map_extent(seq, first, last, o.poses == "gt", cut, config);
    if (!o.dataset.empty() && !o.no_motion_check)  // camera scans (a laser's follow the motion)
        require_scans_follow_motion(seq, first, last, o.poses == "gt", o.min_confidence);

    BuiltMap m = build_map(seq, first, last, o.poses == "gt", cut, config, o.min_confidence,
                           o.reflection, global.quiet);
    if (m.inserted == 0 && m.unconfident > 0)
        throw Error(seq.source, 0,
                    "every scan with a pose has a confidence under --min-confidence " +
                        io::format_number(o.min_confidence) + ": nothing to map");
    if (m.inserted == 0)
        throw Error(seq.source, 0, "no scan has a '" + o.poses + "' pose: nothing to map");

    io::write_occupancy_map(o.out, m.grid, config, m.path);
    // The confidence count only where some scan carries one: a laser log's scans do not.
    std::cout << "map: " << m.inserted << " scans inserted (" << m.skipped << " without a pose"
              << (m.with_confidence > 0
                      ? ", " + std::to_string(m.unconfident) + " under confidence " +
                            io::format_number(o.min_confidence)
                      : std::string())
              << "), " << m.grid.geometry().width() << " x " << m.grid.geometry().height()
              << " cells of " << config.resolution_m << " m\n"
              << "wrote " << with_suffix(o.out, ".yaml").string() << ", "
              << with_suffix(o.out, ".pgm").string() << ", " << with_suffix(o.out, ".png").string()
              << '\n';
    if (o.reflection) {
        io::write_image_atomic(with_suffix(o.out, ".reflection.png"),
                               reflection_picture(m.reflection));
        std::cout << "wrote " << with_suffix(o.out, ".reflection.png").string() << '\n';
    }
    if (!o.compare.empty()) {
        const io::LoadedMap truth = io::read_occupancy_map(o.compare);
        const mapping::MapAgreement a = mapping::map_agreement(
            m.grid, config, truth.grid, truth.config, m.path, o.compare_radius_m);
        std::cout << "agreement with " << o.compare.string() << " within " << o.compare_radius_m
                  << " m of the path: " << a.agreeing << " / " << a.compared
                  << " cells = " << 100.0 * a.fraction()
                  << " %; occupied cells found: " << a.occupied_agreeing << " / "
                  << a.occupied_compared << '\n';
    }
}

}  // namespace

void register_map(CLI::App& app, const GlobalOptions& global) {
    auto* cmd = app.add_subcommand("map", "build an occupancy grid from scans and poses");
    auto o = std::make_shared<MapOptions>();
    cmd->add_option("--log", o->log, "CARMEN log (plain or .gz); poses from its FLASER lines");
    cmd->add_option("--dataset", o->dataset, "dataset folder (poses from frames.csv)");
    cmd->add_option("--scans", o->scans, "folder with scans.jsonl made by `monoscan scan`");
    cmd->add_option("--poses", o->poses, "gt (ground truth / corrected) or odom")
        ->capture_default_str();
    cmd->add_option("--out", o->out, "output prefix: writes <prefix>.yaml, .pgm and .png")
        ->required();
    cmd->add_option("--frames", o->frames, "scans A:B only (0-based, like a Python slice)");
    cmd->add_option("--resolution", o->resolution_m, "cell size, metres")
        ->capture_default_str()
        ->check(in_range(0.001, 100.0));
    cmd->add_option("--fov-deg", o->fov_deg,
                    "keep only the central field of view, degrees (camera-like cut; 0 = all)")
        ->check(in_range(0.0, 360.0));
    cmd->add_option("--max-range", o->max_range_m,
                    "shorten the range limit, metres; hits beyond become free space (0 = keep)")
        ->check(in_range(0.0, 1000.0));
    cmd->add_flag("--reflection", o->reflection,
                  "also build the reflection-probability map (<prefix>.reflection.png)");
    cmd->add_option("--min-confidence", o->min_confidence,
                    "skip scans whose confidence (scans.jsonl, CARMEN comment) is under this; "
                    "0 = keep all")
        ->capture_default_str()
        ->check(in_range(0.0, 1.0));
    add_motion_check_flag(*cmd, o->no_motion_check);
    cmd->add_option("--compare", o->compare, "true map (map_server YAML) to measure agreement");
    cmd->add_option("--compare-radius", o->compare_radius_m,
                    "agreement counts cells within this distance of the path, metres")
        ->capture_default_str()
        ->check(bounds_check(0.0, true, 1000.0));
    cmd->callback([o, &global] { run_map(*o, global); });
}

}  // namespace monoscan::cli

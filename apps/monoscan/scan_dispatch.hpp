#pragma once
// The common commands' dispatch to the methods that have their own commands: `train --method
// gp` runs `gp train`, `scan` with a GP model file runs `gp scan`, `scan --method flood` runs
// `flood` (the training-free segmentation). cmd_train.cpp and cmd_scan.cpp call these; the
// work itself stays in gp_jobs.cpp and flood_jobs.cpp.

#include <filesystem>
#include <string>

#include <CLI/CLI.hpp>

#include "jobs.hpp"

namespace monoscan::cli {

/// `train`'s options that only `--method gp` takes.
struct TrainGpFlags {
    std::string features = "edges";  ///< --gp-features
    bool gbp = false;                ///< --gbp
};
void add_train_gp_options(CLI::App* cmd, TrainGpFlags& flags);
/// With --method gp: trains the GP range function (gp_jobs.cpp's run_gp_train) and returns
/// true. Otherwise returns false, after refusing the GP-only flags (UsageError).
bool train_by_other_method(const CLI::App& cmd, const TrainOptions& o, const TrainGpFlags& flags,
                           bool quiet);

/// `scan`'s --method.
struct ScanMethodFlags {
    std::string method = "model";  ///< model (what the model file holds) or flood
};
void add_scan_method_options(CLI::App* cmd, ScanMethodFlags& flags);
/// True when the file is a GP range model (JSON, io/gp_model.hpp) rather than a PixelLaser
/// model (YAML): its first non-blank character is '{'.
bool is_gp_model_file(const std::filesystem::path& path);
/// `scan --method flood`, or a GP model: scans into o.out (staged, as `scan` does) and returns
/// true. A PixelLaser model: returns false (cmd_scan.cpp's run_scan does it). Throws
/// UsageError for option combinations that do not apply.
bool scan_by_other_method(const CLI::App& cmd, const ScanOptions& o, const ScanMethodFlags& flags,
                          bool quiet);

}  // namespace monoscan::cli

#pragma once
// The monoscan subcommands. Each register_<name>() adds one subcommand to the app, with its
// options and a callback that does the work. Callbacks throw monoscan::Error for bad input
// (exit 1) and UsageError for wrong arguments (exit 2); main() prints either as one line.

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>

namespace monoscan::cli {

/// Options shared by every subcommand.
struct GlobalOptions {
    bool quiet = false;  ///< no progress bars
    int threads = 0;     ///< cores the frame loops may use (0 = all)
};

/// Arguments that parse but do not make sense together (exit code 2).
class UsageError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// Bounds on an option's number with a short message ("--confirm: must be >= 1, got 0");
/// CLI::PositiveNumber's and CLI::Range's messages spell out the whole range of a double.
inline CLI::Validator bounds_check(double lo, bool strict, double hi) {
    std::ostringstream bound;
    if (hi < HUGE_VAL)
        bound << "in [" << lo << ", " << hi << "]";
    else
        bound << (strict ? "> " : ">= ") << lo;
    return CLI::Validator(
        [lo, strict, hi, bound = bound.str()](std::string& text) -> std::string {
            char* end = nullptr;
            const double v = std::strtod(text.c_str(), &end);
            if (end == text.c_str() || *end != '\0' || !std::isfinite(v))
                return "not a finite number: " + text;
            return (strict ? v > lo : v >= lo) && v <= hi ? ""
                                                          : "must be " + bound + ", got " + text;
        },
        bound.str());
}
inline CLI::Validator at_least(double lo) { return bounds_check(lo, false, HUGE_VAL); }
inline CLI::Validator greater_than(double lo) { return bounds_check(lo, true, HUGE_VAL); }
inline CLI::Validator in_range(double lo, double hi) { return bounds_check(lo, false, hi); }

/// Any finite number (for options whose negative values mean "automatic").
inline CLI::Validator finite_number() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            char* end = nullptr;
            const double v = std::strtod(text.c_str(), &end);
            if (end == text.c_str() || *end != '\0' || !std::isfinite(v))
                return "not a finite number: " + text;
            return "";
        },
        "NUMBER");
}

/// A path option that must not be empty (`--out ""` would write into the current folder).
inline CLI::Validator non_empty_path() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            return text.empty() ? "must not be empty (give a file or folder)" : "";
        },
        "PATH");
}

/// --columns of scan and demo: "all" or a whole number of beams in [2, 100000] (a scan of one
/// beam has no angle increment, and CARMEN's writer needs two).
inline CLI::Validator columns_check() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            if (text == "all") return "";
            char* end = nullptr;
            const long n = std::strtol(text.c_str(), &end, 10);
            if (end == text.c_str() || *end != '\0' || n < 2 || n > 100000)
                return "must be 'all' or a whole number in [2, 100000], got " + text;
            return "";
        },
        "N|all");
}

/// mapping::cut_scan's refusals in the words of map's and localize's flags.
inline std::string cut_scan_message(std::string what) {
    if (what.find("no beam inside the field of view") != std::string::npos)
        return "no beam inside the field of view of --fov-deg";
    if (what.find("max_range_m must exceed") != std::string::npos)
        return "--max-range must exceed the scan's range_min";
    if (what.rfind("cut_scan: ", 0) == 0) what.erase(0, 10);
    return what;
}

/// --hsv-smoothing for the commands that compute features (train, features): the size of the
/// binomial kernel applied before the HSV conversion (features::FeatureSet::hsv_smoothing).
inline void add_hsv_smoothing_option(CLI::App* cmd, int& size) {
    cmd->add_option("--hsv-smoothing", size,
                    "binomial kernel size that smooths the frame before hue, saturation and value "
                    "(1 = per pixel, as the paper; 3; 5 takes most pixel noise out of them)")
        ->capture_default_str()
        ->check(CLI::IsMember({1, 3, 5}));
}

void register_sim(CLI::App& app, const GlobalOptions& global);
void register_train(CLI::App& app, const GlobalOptions& global);
void register_scan(CLI::App& app, const GlobalOptions& global);
void register_eval(CLI::App& app, const GlobalOptions& global);
void register_features(CLI::App& app, const GlobalOptions& global);
void register_fit_range(CLI::App& app, const GlobalOptions& global);
void register_import(CLI::App& app, const GlobalOptions& global);
void register_calibrate(CLI::App& app, const GlobalOptions& global);
void register_mount(CLI::App& app, const GlobalOptions& global);
void register_camera_info(CLI::App& app, const GlobalOptions& global);
void register_map(CLI::App& app, const GlobalOptions& global);
void register_localize(CLI::App& app, const GlobalOptions& global);
void register_plan(CLI::App& app, const GlobalOptions& global);
void register_drive(CLI::App& app, const GlobalOptions& global);
void register_demo(CLI::App& app, const GlobalOptions& global);
void register_slam(CLI::App& app, const GlobalOptions& global);
void register_selfsup(CLI::App& app, const GlobalOptions& global);
void register_gp(CLI::App& app, const GlobalOptions& global);
void register_report(CLI::App& app, const GlobalOptions& global);
void register_label(CLI::App& app, const GlobalOptions& global);
void register_flood(CLI::App& app, const GlobalOptions& global);
void register_walls(CLI::App& app, const GlobalOptions& global);
void register_cluster(CLI::App& app, const GlobalOptions& global);
void register_fan_test(CLI::App& app, const GlobalOptions& global);
void register_travel(CLI::App& app, const GlobalOptions& global);  // Maier et al. Table II
void register_export(CLI::App& app, const GlobalOptions& global);  // with MONOSCAN_WITH_ROS

}  // namespace monoscan::cli

// monoscan: laser-like range scans, maps and localization from one ordinary camera.

#include <iostream>
#include <regex>
#include <string>

#include <memory>

#include <tbb/global_control.h>
#include <opencv2/core.hpp>
#include <opencv2/core/utils/logger.hpp>

#include "commands.hpp"
#include "core/error.hpp"

#ifndef MONOSCAN_VERSION
#define MONOSCAN_VERSION "unknown"
#endif

namespace {
// A message as one line without the library's internal names: config structs' validate()
// name their fields "MappingConfig.resolution_m: ..."; the user knows the field, not the type.
std::string plain(std::string text) {
    for (char& c : text)
        if (c == '\n' || c == '\r') c = ' ';
    static const std::regex internal(R"(\b[A-Z][A-Za-z0-9]*(Config|Options|Settings)\.)");
    return std::regex_replace(text, internal, "");
}

// The first word that is not an option names the command; CLI11 alone would only say that
// one is required.
std::string unknown_command(const CLI::App& app, int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--threads") ++i;  // the one option before the command that takes a value
        if (arg.empty() || arg[0] == '-') continue;
        for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
            if (sub->get_name() == arg) return "";
        return arg;
    }
    return "";
}
}  // namespace

int main(int argc, char** argv) {
    using namespace monoscan::cli;
    CLI::App app{
        "monoscan: laser-like range scans, occupancy maps, localization and planning "
        "from one ordinary camera"};
    app.set_version_flag("--version", std::string("monoscan ") + MONOSCAN_VERSION);
    app.require_subcommand(1);
    app.fallthrough();
    GlobalOptions global;
    app.add_flag("-q,--quiet", global.quiet, "No progress bars");
    // Frames are independent, so scan and eval spread them over the cores; the output is the
    // same for any count.
    std::unique_ptr<tbb::global_control> thread_limit;
    app.add_option("--threads", global.threads, "cores to use (0 = all)")
        ->capture_default_str()
        ->check(CLI::Range(0, 1024))
        ->each([&thread_limit](const std::string& n) {
            if (std::stoi(n) > 0)
                thread_limit = std::make_unique<tbb::global_control>(
                    tbb::global_control::max_allowed_parallelism, std::stoul(n));
        });

    register_sim(app, global);
    register_train(app, global);
    register_scan(app, global);
    register_eval(app, global);
    register_features(app, global);
    register_fit_range(app, global);
    register_import(app, global);
    register_calibrate(app, global);
    register_mount(app, global);
    register_camera_info(app, global);
    register_map(app, global);
    register_localize(app, global);
    register_plan(app, global);
    register_drive(app, global);
    register_demo(app, global);
    register_slam(app, global);
    register_selfsup(app, global);
    register_gp(app, global);
    register_report(app, global);
    register_label(app, global);
    register_flood(app, global);
    register_walls(app, global);
    register_cluster(app, global);
    register_fan_test(app, global);
    register_travel(app, global);
#ifdef MONOSCAN_WITH_ROS
    register_export(app, global);  // export rosbag (docs/ros.md)
#endif

    // Our errors say what is wrong in one line; OpenCV's own warnings would come before it.
    cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
    if (const std::string name = unknown_command(app, argc, argv); !name.empty()) {
        std::cerr << "monoscan: usage error: unknown command '" << name << "' (see --help)\n";
        return 2;
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // --help and --version are "errors" with exit code 0; real ones get exit code 2, as
        // one line (CLI11's own print adds a second line).
        if (e.get_exit_code() == 0) return app.exit(e);
        std::cerr << "monoscan: usage error: " << plain(e.what()) << " (see --help)\n";
        return 2;
    } catch (const UsageError& e) {
        std::cerr << "monoscan: usage error: " << plain(e.what()) << " (see --help)\n";
        return 2;
    } catch (const monoscan::Error& e) {
        // An Error about a flag ("--frames: ...") rather than a file is wrong usage.
        if (e.file().starts_with("--")) {
            std::cerr << "monoscan: usage error: " << plain(e.what()) << " (see --help)\n";
            return 2;
        }
        std::cerr << "monoscan: error: " << plain(e.what()) << '\n';
        return 1;
    } catch (const cv::Exception& e) {
        std::cerr << "monoscan: error: OpenCV: " << e.err << " in " << e.func << '\n';
        return 1;
    } catch (const std::invalid_argument& e) {
        std::cerr << "monoscan: error: " << plain(e.what()) << '\n';
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "monoscan: internal error: " << e.what() << '\n';
        return 3;
    }
    return 0;
}

// `monoscan fit-range`: fit PixelLaser 2.5's row-to-range model D = m / (row - horizon) + b

#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <utility>
#include <vector>

#include "camera/range_model.hpp"
#include "commands.hpp"
#include "core/error.hpp"
#include "io/camera_yaml.hpp"
#include "io/text.hpp"

namespace monoscan::cli {
namespace {

struct FitRangeOptions {
    std::filesystem::path pairs;
    std::filesystem::path camera;
    std::filesystem::path out;
};

// CSV "row,distance_m" per line; a first line that is not numeric is a header; '#' comments.
std::vector<std::pair<double, double>> read_pairs(const std::filesystem::path& path) {
    io::LineReader reader(path);
    std::vector<std::pair<double, double>> pairs;
    std::string line;
    while (reader.next(line)) {
        const auto text = io::trim(line);
        if (text.empty() || text.front() == '#') continue;
        const auto fields = io::split(text, ',');
        if (fields.size() != 2)
            throw Error(path.string(), reader.line_number(),
                        "expected 2 fields 'row,distance_m', got " + std::to_string(fields.size()));
        double row = 0, distance = 0;
        if (pairs.empty() && reader.line_number() == 1 &&
            !io::parse_double(io::trim(fields[0]), row))
            continue;  // header
        row = io::parse_finite(io::trim(fields[0]), path.string(), reader.line_number(), "row");
        distance = io::parse_finite(io::trim(fields[1]), path.string(), reader.line_number(),
                                    "distance_m");
        pairs.emplace_back(row, distance);
    }
    return pairs;
}

void run(const FitRangeOptions& o) {
    if (!o.out.empty() && o.camera.empty())
        throw UsageError("--out needs --camera (the intrinsics the mounting is written with)");
    const auto pairs = read_pairs(o.pairs);
    const camera::RowRangeFit fit = camera::fit_row_range(pairs);
    if (!fit.ok)
        throw Error(o.pairs.string(), 0, "cannot fit D = m/(row - horizon) + b: " + fit.reason);
    std::cout << std::fixed << std::setprecision(4) << "D = m / (row - horizon) + b\n"
              << "  m       = " << fit.m << " m*px\n"
              << "  horizon = " << fit.horizon_row << " px (image row)\n"
              << "  b       = " << fit.b << " m\n"
              << "  rms     = " << fit.rms_m << " m over " << pairs.size() << " pairs\n"
              << "  row        distance_m   fitted_m     residual_m\n";
    for (std::size_t i = 0; i < pairs.size(); ++i)
        std::cout << "  " << std::setw(9) << pairs[i].first << "  " << std::setw(10)
                  << pairs[i].second << "  " << std::setw(10)
                  << pairs[i].second + fit.residuals_m[i] << "  " << std::setw(10)
                  << fit.residuals_m[i] << "\n";
    if (o.out.empty()) return;
    // The mounting the fit implies for these intrinsics: the horizon row fixes the pitch
    // (horizon = cy - fy tan(pitch)); far from the camera D (row - horizon) tends to
    // fy h / cos^2(pitch), so h = m cos^2(pitch) / fy. b (an offset of the distance origin) is
    // not a mounting parameter and is reported only.
    CameraModel cam = io::read_camera_yaml(o.camera);
    const double pitch = std::atan2(cam.cy - fit.horizon_row, cam.fy);
    cam.mounting.pitch_rad = pitch;
    cam.mounting.height_m = fit.m * std::cos(pitch) * std::cos(pitch) / cam.fy;
    try {
        cam.validate();
    } catch (const std::invalid_argument& e) {
        throw Error(o.pairs.string(), 0,
                    std::string("the fit gives an impossible mounting: ") + e.what());
    }
    io::write_camera_yaml(o.out, cam, io::read_calibration_record(o.camera));
    std::cout << "mounting: height " << cam.mounting.height_m << " m, pitch "
              << pitch * 180.0 / M_PI << " deg -> " << o.out.string() << "\n";
}

}  // namespace

void register_fit_range(CLI::App& app, const GlobalOptions& /*global*/) {
    auto* cmd = app.add_subcommand(
        "fit-range",
        "fit the row-to-range model D = m/(row - horizon) + b (PixelLaser 2.5) to row/distance "
        "pairs");
    auto o = std::make_shared<FitRangeOptions>();
    cmd->add_option("--pairs", o->pairs, "CSV with lines 'row,distance_m' (optional header)")
        ->required();
    cmd->add_option("--camera", o->camera, "camera YAML whose intrinsics --out keeps");
    cmd->add_option("--out", o->out, "camera YAML to write with the mounting the fit implies");
    cmd->callback([o] { run(*o); });
}

}  // namespace monoscan::cli

// Checks of the PixelLaser jobs' inputs, shared by train, scan, eval and features (jobs.hpp).

#include <stdexcept>
#include <string>
#include <utility>

#include "commands.hpp"
#include "core/error.hpp"
#include "io/scanner_setup.hpp"
#include "jobs.hpp"

namespace monoscan::cli {

int parse_columns(const std::string& text) {
    if (text == "all") return 0;
    try {
        std::size_t used = 0;
        const int n = std::stoi(text, &used);
        if (used == text.size() && n > 0) return n;
    } catch (const std::exception&) {
    }
    throw UsageError("--columns must be a positive number or 'all', got '" + text + "'");
}

features::FeatureSet parse_features_option(const std::string& text) {
    try {
        return features::FeatureSet::parse(text);
    } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("--features: ") + e.what());
    }
}

void check_camera_sees_floor(const io::Dataset& dataset) {
    io::check_camera_sees_floor(dataset.info.camera, (dataset.root / "dataset.yaml").string());
}

std::unique_ptr<pipeline::PixelLaserScanner> make_scanner(pipeline::PixelLaserModel model,
                                                          const std::filesystem::path& model_path,
                                                          const io::Dataset& dataset, int columns) {
    io::ScannerSetup setup;
    setup.columns = columns;
    setup.range_min_m = dataset.info.range_min_m;
    setup.range_max_m = dataset.info.range_max_m;
    return io::make_pixellaser_scanner(std::move(model), model_path, dataset.info.camera,
                                       (dataset.root / "dataset.yaml").string(), setup);
}

}  // namespace monoscan::cli

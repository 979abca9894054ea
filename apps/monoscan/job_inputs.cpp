// Checks of the PixelLaser jobs' inputs, shared by train, scan, eval and features (jobs.hpp).

#include <stdexcept>
#include <string>

#include "commands.hpp"
#include "core/error.hpp"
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
    try {
        dataset.info.camera.validate();
        (void)scan::beam_columns(dataset.info.camera, 8, 20);
    } catch (const std::invalid_argument& e) {
        throw Error((dataset.root / "dataset.yaml").string(), 0,
                    std::string("camera: ") + e.what());
    }
}

std::unique_ptr<pipeline::PixelLaserScanner> make_scanner(pipeline::PixelLaserModel model,
                                                          const std::filesystem::path& model_path,
                                                          const io::Dataset& dataset, int columns) {
    const CameraModel& cam = dataset.info.camera;
    check_camera_sees_floor(dataset);
    if (model.image_width != 0 &&
        (model.image_width != cam.width || model.image_height != cam.height))
        throw Error(model_path.string(), 0,
                    "model was trained on " + std::to_string(model.image_width) + "x" +
                        std::to_string(model.image_height) + " images, the dataset's camera is " +
                        std::to_string(cam.width) + "x" + std::to_string(cam.height));
    // The beam count and range limits are the scan's, not the training's.
    model.config.search.columns = columns;
    model.config.scan.range_min_m = dataset.info.range_min_m;
    model.config.scan.range_max_m = dataset.info.range_max_m;
    try {
        return std::make_unique<pipeline::PixelLaserScanner>(model, cam);
    } catch (const std::invalid_argument& e) {
        throw Error((dataset.root / "dataset.yaml").string(), 0, e.what());
    }
}

}  // namespace monoscan::cli

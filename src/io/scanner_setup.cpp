#include "io/scanner_setup.hpp"

#include <stdexcept>
#include <string>

#include "core/error.hpp"
#include "scan/boundary_to_scan.hpp"

namespace monoscan::io {

void check_camera_sees_floor(const CameraModel& camera, const std::string& camera_source) {
    try {
        camera.validate();
        (void)scan::beam_columns(camera, 8, 20);
    } catch (const std::invalid_argument& e) {
        throw Error(camera_source, 0, std::string("camera: ") + e.what());
    }
}

std::unique_ptr<pipeline::PixelLaserScanner> make_pixellaser_scanner(
    pipeline::PixelLaserModel model, const std::filesystem::path& model_path,
    const CameraModel& camera, const std::string& camera_source, const ScannerSetup& setup) {
    check_camera_sees_floor(camera, camera_source);
    if (model.image_width != 0 &&
        (model.image_width != camera.width || model.image_height != camera.height))
        throw Error(model_path.string(), 0,
                    "model was trained on " + std::to_string(model.image_width) + "x" +
                        std::to_string(model.image_height) + " images, the camera is " +
                        std::to_string(camera.width) + "x" + std::to_string(camera.height));
    // The beam count and range limits are the scan's, not the training's.
    model.config.search.columns = setup.columns;
    model.config.scan.range_min_m = setup.range_min_m;
    model.config.scan.range_max_m = setup.range_max_m;
    try {
        return std::make_unique<pipeline::PixelLaserScanner>(model, camera);
    } catch (const std::invalid_argument& e) {
        throw Error(camera_source, 0, e.what());
    }
}

}  // namespace monoscan::io

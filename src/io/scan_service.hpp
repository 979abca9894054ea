#pragma once
// The scanner of `monoscan scan`, set up from files, behind a header that compiles as C++17:
// the adapters that embed monoscan (the ROS node: ROS 1's message headers do not compile as
// C++20, since they use std::allocator<void>::rebind) include this instead of pipeline/ and
// mapping/. Everything here calls the library's own code (io::make_pixellaser_scanner,
// mapping::LogOddsInserter); nothing is re-implemented.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "core/camera_model.hpp"
#include "core/range_scan.hpp"

namespace monoscan::io {

/// A camera file's model (io::read_camera_yaml: intrinsics and mount keys). Throws
/// monoscan::Error naming the file.
CameraModel read_camera_file(const std::filesystem::path& path);

class FileScanner {
  public:
    struct Settings {
        std::filesystem::path model;  ///< model file from `monoscan train`
        CameraModel camera;           ///< intrinsics and mounting
        std::string camera_source;    ///< the file the camera came from, for errors
        int columns = 32;             ///< beams per scan (0 = one per image column)
        double range_min_m = 0.0;
        double range_max_m = 5.0;
    };
    /// Loads the model and makes the scanner (io::make_pixellaser_scanner). Throws
    /// monoscan::Error naming the model or the camera's file.
    explicit FileScanner(Settings settings);
    ~FileScanner();
    FileScanner(const FileScanner&) = delete;
    FileScanner& operator=(const FileScanner&) = delete;

    /// The scan of one CV_8UC3 image of the camera's size (std::invalid_argument otherwise).
    /// The reference stays valid until the next call.
    /// A scan under the confidence threshold (pipeline::ScanConfidenceConfig::min_confidence)
    /// has its "free to range_max" beams made NaN: it claims no free space it did not see.
    const RangeScan& scan(const cv::Mat& bgr, double stamp);
    /// The confidence in [0, 1] of the last scan (pipeline/scan_confidence.hpp).
    double last_confidence() const;
    /// A new mounting (e.g. from tf): the scanner is made again for it. Throws monoscan::Error
    /// as the constructor when the camera then sees no floor.
    void set_mounting(const CameraMounting& mounting);
    const CameraModel& camera() const;
    const Settings& settings() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// One scan inserted, from the origin, into an empty log-odds grid (mapping::LogOddsInserter
/// with MappingConfig's defaults at `resolution_m`) covering +-range_max around the sensor; cells
/// as ROS OccupancyGrid and map_server have them: -1 never observed, else the occupancy
/// probability in percent; rows from the bottom, x fastest.
struct LocalGrid {
    double resolution_m = 0.05;
    double origin_x_m = 0.0, origin_y_m = 0.0;  ///< lower-left corner of cell (0, 0)
    int width = 0, height = 0;
    std::vector<std::int8_t> cells;
};
/// Throws std::invalid_argument for a bad resolution, an inconsistent scan, or a grid over
/// mapping::MappingConfig::max_cells.
LocalGrid local_grid(const RangeScan& scan, double resolution_m);

}  // namespace monoscan::io

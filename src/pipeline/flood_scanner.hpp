#pragma once
// The training-free scanner of Taylor et al. ("Visual SLAM with cheap cameras", 5): floor by
// edges and flood fill (segment/flood_fill_floor.hpp) -> boundary per column
// (segment::boundary_from_mask) -> RangeScan (scan::boundary_to_scan, sigma from the camera
// model), plus the frame's wall segments (segment/wall_segments.hpp) for the heading
// correction. The range is cut where one pixel spans more than a grid cell (3.2,
// camera::cutoff_range; `monoscan camera-info` prints the same number). The walls have their
// own range limit (WallConfig::max_range_m, 4 m as the paper's longest cut): a wall's direction
// averages many floor points, so it stays useful farther out than a single beam's range.
//
// Flags are never free space: beams of columns the segmentation flagged unknown (a leak
// above the horizon, a blind frame, no floor in front) are NaN (invalid), not +inf.

#include "core/camera_model.hpp"
#include "core/range_scan.hpp"
#include "scan/boundary_to_scan.hpp"
#include "segment/column_search.hpp"
#include "segment/flood_fill_floor.hpp"
#include "segment/wall_segments.hpp"

namespace monoscan::pipeline {

struct FloodScannerConfig {
    segment::FloodFillConfig flood;
    segment::WallConfig walls;
    scan::ScanConfig scan;
    int beams = 0;          ///< beams per scan; 0 = one per image column
    double cell_m = 0.05;   ///< grid cell: ranges beyond the pixel-footprint cutoff are +inf
    void validate() const;  ///< throws std::invalid_argument naming the field
};

struct FloodScanResult {
    RangeScan scan;
    segment::Boundary boundary;  ///< per beam, as PixelLaserScanner's
    segment::FloodStatus status = segment::FloodStatus::kOk;
    int unknown_beams = 0;      ///< beams set NaN because their column was flagged
    segment::WallResult walls;  ///< robot frame
};

class FloodScanner {
  public:
    /// Throws std::invalid_argument for a bad config or a camera that sees no floor.
    FloodScanner(const FloodScannerConfig& config, const CameraModel& camera);
    /// Throws std::invalid_argument when the image is not CV_8UC3 of the camera's size.
    const FloodScanResult& scan(const cv::Mat& bgr, double stamp);
    const segment::FloodFillFloor& segmenter() const { return floor_; }
    const scan::BeamLayout& layout() const { return layout_; }
    double range_max_m() const { return scan_config_.range_max_m; }

  private:
    FloodScannerConfig config_;
    CameraModel camera_;
    segment::FloodFillFloor floor_;
    scan::BeamLayout layout_;
    scan::ScanConfig scan_config_;
    FloodScanResult result_;
};

}  // namespace monoscan::pipeline

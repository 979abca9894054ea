#pragma once
// Where the driving robot's scans come from: the camera frame rendered at the true pose by the
// simulator, turned into a RangeScan by PixelLaser (CameraScanSource) exactly as `monoscan
// scan` does, or, for tests and as an upper bound, the renderer's ground-truth boundary turned
// into a scan through the same camera geometry (TruthScanSource).

#include <cstdint>
#include <optional>

#include "core/camera_model.hpp"
#include "core/pose2.hpp"
#include "core/range_scan.hpp"
#include "pipeline/pixellaser.hpp"
#include "scan/boundary_to_scan.hpp"
#include "sim/renderer.hpp"

namespace monoscan::drive {

/// A source of robot-frame scans at given true poses. Not thread-safe.
class ScanSource {
  public:
    virtual ~ScanSource() = default;
    /// The scan seen from T_world_robot at simulated time `time_s`; valid until the next call.
    virtual const RangeScan& scan(const Pose2& T_world_robot, double time_s) = 0;
    /// Milliseconds the last scan() spent turning the image into a scan (not rendering).
    double last_scan_ms() const { return last_scan_ms_; }

  protected:
    double last_scan_ms_ = 0.0;
};

/// PixelLaser on rendered frames. The renderer must outlive the source.
class CameraScanSource final : public ScanSource {
  public:
    /// `beams`: columns searched per frame (0 = every column). The model's range limits are
    /// replaced by [0, renderer range_max]. `seed` draws each frame's sensor noise. Throws
    /// std::invalid_argument when the model does not fit the renderer's camera.
    CameraScanSource(const sim::Renderer& renderer, pipeline::PixelLaserModel model, int beams,
                     std::uint64_t seed);
    const RangeScan& scan(const Pose2& T_world_robot, double time_s) override;

  private:
    const sim::Renderer& renderer_;
    std::optional<pipeline::PixelLaserScanner> scanner_;
    std::uint64_t seed_;
    std::uint64_t frame_ = 0;
    RangeScan scan_;
};

/// The renderer's true boundary at the beam columns, through the camera model: what a perfect
/// classifier would give. The renderer must outlive the source.
class TruthScanSource final : public ScanSource {
  public:
    TruthScanSource(const sim::Renderer& renderer, int beams, const scan::ScanConfig& config);
    const RangeScan& scan(const Pose2& T_world_robot, double time_s) override;

  private:
    const sim::Renderer& renderer_;
    scan::BeamLayout layout_;
    scan::ScanConfig config_;
    segment::Boundary boundary_;
    RangeScan scan_;
};

/// The camera with its image resized to width x height and the same field of view (focal
/// lengths and principal point scaled; pixel centres at integer coordinates). Throws
/// std::invalid_argument for a size below 8 x 8.
CameraModel scaled_camera(const CameraModel& camera, int width, int height);

}  // namespace monoscan::drive

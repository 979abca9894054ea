#pragma once
// `monoscan selfsup --grid`: Maier et al. IV-E on the run's I_p (pipeline/birdseye_grid): each
// frame's bird's-eye local grid inserted at the frame's pose into one occupancy grid, written
// as a map_server map (grid.yaml, grid.pgm), and A* on the distance-transform costmap from the
// last frame's pose to the farthest free cell ahead (grid_plan.png). With the simulated world
// the dataset was rendered from, each local grid is scored against the world where seen.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "core/pose2.hpp"
#include "io/dataset.hpp"
#include "mapping/config.hpp"
#include "mapping/log_odds_update.hpp"
#include "pipeline/birdseye_grid.hpp"

namespace monoscan::sim {
class Scene;
}

namespace monoscan::cli {

class SelfSupGridOutput {
  public:
    /// `world`: a world name or file for the agreement ("" = none); `range_m`: the local
    /// grid's far edge ahead of the robot. Throws monoscan::Error.
    SelfSupGridOutput(const io::Dataset& dataset, const std::string& world, double range_m);
    ~SelfSupGridOutput();
    /// One frame's I_p at the frame's true pose (else its odometry; skipped without either).
    void add(const io::FrameRecord& frame, const cv::Mat& probability);
    /// Writes grid.yaml, grid.pgm and grid_plan.png into `out`; returns the metrics.
    nlohmann::json write(const std::filesystem::path& out) const;

  private:
    CameraModel camera_;
    pipeline::BirdsEyeGrid birdseye_;
    mapping::MappingConfig mapping_;
    mapping::OccupancyGrid grid_;
    std::unique_ptr<sim::Scene> scene_;
    pipeline::GridAgreement agreement_;
    std::optional<Pose2> last_pose_;
    int frames_ = 0;
};

}  // namespace monoscan::cli

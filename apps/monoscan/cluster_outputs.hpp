#pragma once
// What `monoscan cluster` writes besides its metrics: cluster-id pictures in the style of the
// thesis's figures 4.9-4.14, and the cluster-id grid with the occupancy grid it implies through
// the lookup table (Zeltner 3.2.4, Ch. 6), built on mapping's grid types.

#include <map>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "cluster/terrain_lookup.hpp"
#include "core/camera_model.hpp"
#include "core/pose2.hpp"
#include "mapping/grid_storage.hpp"
#include "mapping/log_odds_update.hpp"

namespace monoscan::cli {

/// Per pixel of an image of `size` the cluster id of its cell (CV_32SC1), -1 outside the cells.
cv::Mat pixel_ids(const cv::Mat& labels, int cell_px, const cv::Rect& fov, cv::Size size);
/// A colour per id (black for -1), the same in every picture of a run.
cv::Mat cluster_picture(const cv::Mat& ids);
/// Frames side by side at half size, the input above its clusters (the thesis's figure layout).
cv::Mat cluster_figure(const std::vector<cv::Mat>& images, const std::vector<cv::Mat>& pictures);

/// The cluster-id grid: the world's floor cut into cells, each holding the id most of the
/// depth points above it carried.
class ClusterMapper {
  public:
    explicit ClusterMapper(double resolution_m) : resolution_m_(resolution_m) {}
    /// Adds every stride-th pixel with depth and a cluster id, seen from T_world_robot.
    void add(const cv::Mat& depth_mm, const cv::Mat& ids, const CameraModel& camera,
             const Pose2& T_world_robot, int stride_px);
    [[nodiscard]] bool empty() const { return votes_.empty(); }
    /// Ids per cell (-1 where nothing was seen).
    [[nodiscard]] mapping::Grid<int> id_grid() const;
    /// The occupancy grid of the ids through the lookup: obstacle clusters occupied, drivable
    /// ones free, unknown ones unknown.
    [[nodiscard]] mapping::OccupancyGrid occupancy(const mapping::Grid<int>& ids,
                                                   const cluster::ClusterLookup& lookup) const;

  private:
    double resolution_m_;
    std::map<std::pair<int, int>, std::map<int, int>> votes_;  ///< cell (x, y) -> id -> count
};

/// The cluster-id grid as a picture, north up, in the colours of cluster_picture.
cv::Mat id_grid_picture(const mapping::Grid<int>& ids);

}  // namespace monoscan::cli

#pragma once
// From clusters to traversability (Zeltner 3.2.4): a lookup table maps each cluster id to
// unknown, drivable or obstacle. Geometry decides first: a cluster whose pixels lie on the ground
// plane is drivable; one whose pixels stand above (or below) it is an obstacle candidate. The fan
// test decides a candidate: if its pixels move in the air stream it is a pseudo-obstacle (tall
// grass) and drivable, if they stay put it is an obstacle; untested, it stays unknown.

#include <cstdint>
#include <map>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

namespace monoscan::cluster {

enum class Terrain : std::uint8_t { kUnknown = 0, kDrivable = 1, kObstacle = 2 };
[[nodiscard]] const char* terrain_name(Terrain terrain);

/// What was seen of one cluster over the frames, in pixels.
struct ClusterEvidence {
    long long pixels = 0;  ///< with a geometry label (ground or not)
    long long above = 0;   ///< ... off the ground plane
    long long tested = 0;  ///< off the ground and within the fan's reach in a fan test
    long long moving = 0;  ///< ... that moved
};

struct LookupConfig {
    /// A cluster with at least this share of its pixels off the ground is an obstacle candidate.
    double candidate_share = 0.5;
    /// A candidate with at least this share of its tested pixels moving is a pseudo-obstacle
    /// (rigid clusters move on well under 1 % of their pixels: sensor noise after the erosion).
    double moving_share = 0.1;
    long long min_pixels = 64;  ///< fewer seen: unknown
    long long min_tested = 64;  ///< fewer tested: the candidate stays unknown
    /// Farther pixels do not count as tested: the air stream falls off with distance and the
    /// depth noise grows (garden table, docs/cluster.md: 2 m, 3 m and 4 m tried).
    int fan_reach_mm = 3000;
    void validate() const;  ///< throws std::invalid_argument naming the field
};

class ClusterLookup {
  public:
    [[nodiscard]] Terrain at(int id) const;  ///< kUnknown for an id not in the table
    void set(int id, Terrain terrain) { table_[id] = terrain; }
    [[nodiscard]] const std::map<int, Terrain>& entries() const { return table_; }

  private:
    std::map<int, Terrain> table_;
};

/// Adds one frame's evidence. `labels`: cluster ids per cell (CV_32SC1, -1 = none) of the
/// cell_px cells of `fov` in the pixel images; `geometry`: CV_8UC1 in the Mask convention
/// (255 on the ground plane, 0 off it, 128 unknown); `depth_mm`: CV_16UC1; `moving`: the fan
/// test's CV_8UC1 (255 = moved) or empty when the fan was not run for this frame. Throws
/// std::invalid_argument on sizes that do not fit.
void add_evidence(std::map<int, ClusterEvidence>& evidence, const cv::Mat& labels, int cell_px,
                  const cv::Rect& fov, const cv::Mat& geometry, const cv::Mat& depth_mm,
                  const cv::Mat& moving, const LookupConfig& config = {});

/// The lookup table from the evidence (the rules in the header comment).
[[nodiscard]] ClusterLookup classify_clusters(const std::map<int, ClusterEvidence>& evidence,
                                              const LookupConfig& config = {});

/// Per pixel of an image of `image_size` (CV_8UC1, Mask convention), by the pixel's cluster:
/// drivable 255, obstacle 0; where the cluster is unknown, 255 on the ground plane (`geometry`
/// 255: flat ground needs no test) and 128 elsewhere; 128 outside the cells. The cluster comes
/// first so that the foot of a rock, within the step height of the plane, stays an obstacle.
[[nodiscard]] cv::Mat traversability_mask(const cv::Mat& labels, int cell_px, const cv::Rect& fov,
                                          cv::Size image_size, const cv::Mat& geometry,
                                          const ClusterLookup& lookup);

}  // namespace monoscan::cluster

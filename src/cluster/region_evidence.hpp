#pragma once
// The fan's evidence per connected region (Zeltner 3.2.4). The thesis decides a cluster: its
// region is an obstacle candidate by geometry, the movement test decides whether it is solid,
// "a cluster that moves is drivable", and the movement map is "cross-referenced with the
// clusters ... to update the corresponding cluster labels" (4.3). When a cluster id spans
// several materials (an impure cluster: bush and hedge, a rock's border cells in a lawn
// cluster), one answer per id is wrong for some of them. The thesis's reasoning, applied where
// the clusters are impure: a connected region of cells that share a cluster id and are obstacle
// candidates is one object in this frame, and the movement inside that region decides it. The
// region's decision can vote for its cluster's lookup entry, and can stand for that frame's
// mask where the region was tested.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include "cluster/terrain_lookup.hpp"

namespace monoscan::cluster {

/// Where the fan's evidence is decided.
enum class FanEvidence : std::uint8_t {
    kCluster,  ///< pooled per cluster id over all frames (the thesis as written)
    kVote,     ///< per connected region; each tested region votes for its cluster's entry
    kFrame,    ///< kVote, and a tested region keeps its own decision in that frame's mask
};
[[nodiscard]] const char* fan_evidence_name(FanEvidence mode);
[[nodiscard]] std::optional<FanEvidence> fan_evidence_from_name(const std::string& name);

/// One connected region of candidate cells of one cluster id in one frame.
struct RegionEvidence {
    int cluster = -1;
    int cells = 0;
    ClusterEvidence pixels;               ///< the region's pixels, counted as add_evidence does
    ClusterEvidence near;                 ///< the same within RegionConfig::still_reach_mm
    Terrain terrain = Terrain::kUnknown;  ///< kUnknown: too few tested pixels
};

/// One frame's regions. `cell_region`: CV_32SC1 of the labels' size, the index into `regions`
/// of each cell, -1 for cells that are not candidates.
struct FrameRegions {
    cv::Mat cell_region;
    std::vector<RegionEvidence> regions;
};

struct RegionConfig {
    /// A region with fewer tested pixels is not decided (one 8x8 cell holds 64; the erosion
    /// removes a moving region's rim, so half a cell is the smallest object the test can see).
    long long min_tested = 32;
    /// A region that does not move is an obstacle only from its pixels nearer than this. The
    /// sway falls off with distance: on the garden, vegetation regions beyond 2.5 m moved on a
    /// median 1.3 % of their tested pixels, rigid ones on 0 %: indistinguishable there, while
    /// movement, where it is seen, is evidence at any distance within the fan's reach
    /// (docs/cluster.md, "The fan's evidence per region").
    int still_reach_mm = 2000;
    /// A region's decision stands for all its cells, so the tested pixels must cover at least
    /// this share of its pixels off the ground (a wall 4 m away whose nearest corner is within
    /// the reach is not decided by that corner).
    double min_tested_share = 0.5;
    void validate() const;  ///< throws std::invalid_argument naming the field
};

/// The regions of one frame: a cell is a candidate when at least `lookup.candidate_share` of
/// its pixels with a geometry label are off the ground plane; candidate cells of the same id
/// that touch (4-neighbourhood) form a region. Pixels count as in add_evidence (tested: within
/// `lookup.fan_reach_mm`, with a reading, and a movement mask present). A region is drivable
/// when at least `lookup.moving_share` of its tested pixels moved, or of those within
/// `config.still_reach_mm`; else an obstacle when enough of its pixels within
/// `config.still_reach_mm` were tested; else undecided. Enough: at least `config.min_tested`
/// and `config.min_tested_share` of the region's pixels off the ground. Same arguments and checks
/// as add_evidence.
[[nodiscard]] FrameRegions find_regions(const cv::Mat& labels, int cell_px, const cv::Rect& fov,
                                        const cv::Mat& geometry, const cv::Mat& depth_mm,
                                        const cv::Mat& moving, const LookupConfig& lookup = {},
                                        const RegionConfig& config = {});

/// Tested pixels of a cluster's decided regions, by their decision, over the frames.
struct RegionVotes {
    long long drivable = 0;
    long long obstacle = 0;
};
void add_region_votes(std::map<int, RegionVotes>& votes, const FrameRegions& frame);

/// The lookup table as classify_clusters makes it, except that an obstacle candidate with
/// votes is decided by them: drivable when the drivable regions' tested pixels are the larger
/// part, else obstacle (a tie keeps it an obstacle: the safe side). Candidates without votes
/// follow classify_clusters (its pooled test, else unknown).
[[nodiscard]] ClusterLookup classify_by_votes(const std::map<int, ClusterEvidence>& evidence,
                                              const std::map<int, RegionVotes>& votes,
                                              const LookupConfig& config = {});

/// Writes the decided regions into a traversability mask (Mask convention: drivable 255,
/// obstacle 0) made by traversability_mask for the same labels, cell_px and fov: in a decided
/// region's cells, the pixels off the ground plane (`geometry` 0, the pixels the test looked
/// at) take the region's answer; its pixels on the plane and undecided regions keep theirs.
void apply_region_decisions(cv::Mat& mask, const FrameRegions& frame, int cell_px,
                            const cv::Rect& fov, const cv::Mat& geometry);

}  // namespace monoscan::cluster

#include "cluster/region_evidence.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <utility>

#include <opencv2/core.hpp>

namespace monoscan::cluster {

const char* fan_evidence_name(FanEvidence mode) {
    switch (mode) {
        case FanEvidence::kCluster:
            return "cluster";
        case FanEvidence::kVote:
            return "vote";
        case FanEvidence::kFrame:
            return "frame";
    }
    return "?";
}

std::optional<FanEvidence> fan_evidence_from_name(const std::string& name) {
    for (const FanEvidence m : {FanEvidence::kCluster, FanEvidence::kVote, FanEvidence::kFrame})
        if (name == fan_evidence_name(m)) return m;
    return std::nullopt;
}

void RegionConfig::validate() const {
    if (min_tested < 1) throw std::invalid_argument("RegionConfig.min_tested must be >= 1");
    if (still_reach_mm < 1) throw std::invalid_argument("RegionConfig.still_reach_mm must be >= 1");
}

namespace {

void add_counts(ClusterEvidence& sum, const ClusterEvidence& e) {
    sum.pixels += e.pixels;
    sum.above += e.above;
    sum.tested += e.tested;
    sum.moving += e.moving;
}

}  // namespace

FrameRegions find_regions(const cv::Mat& labels, int cell_px, const cv::Rect& fov,
                          const cv::Mat& geometry, const cv::Mat& depth_mm, const cv::Mat& moving,
                          const LookupConfig& lookup, const RegionConfig& config) {
    config.validate();
    if (labels.type() != CV_32SC1) throw std::invalid_argument("cluster labels must be CV_32SC1");
    // Every cell's own evidence, counted by add_evidence (one "cluster" per cell index), so that
    // a region's pixels obey exactly the rules of a cluster's.
    cv::Mat cell_index(labels.size(), CV_32SC1);
    for (int r = 0; r < labels.rows; ++r)
        for (int c = 0; c < labels.cols; ++c)
            cell_index.at<std::int32_t>(r, c) =
                labels.at<std::int32_t>(r, c) < 0 ? -1 : r * labels.cols + c;
    std::map<int, ClusterEvidence> cells, near;
    add_evidence(cells, cell_index, cell_px, fov, geometry, depth_mm, moving, lookup);
    LookupConfig near_rules = lookup;
    near_rules.fan_reach_mm = std::min(lookup.fan_reach_mm, config.still_reach_mm);
    add_evidence(near, cell_index, cell_px, fov, geometry, depth_mm, moving, near_rules);
    auto candidate = [&](int r, int c) {
        const auto it = cells.find(r * labels.cols + c);
        if (it == cells.end() || it->second.pixels == 0) return false;
        return static_cast<double>(it->second.above) >=
               lookup.candidate_share * static_cast<double>(it->second.pixels);
    };

    FrameRegions out;
    out.cell_region = cv::Mat(labels.size(), CV_32SC1, cv::Scalar(-1));
    std::vector<std::pair<int, int>> stack;
    for (int r0 = 0; r0 < labels.rows; ++r0)
        for (int c0 = 0; c0 < labels.cols; ++c0) {
            if (out.cell_region.at<std::int32_t>(r0, c0) >= 0 || !candidate(r0, c0)) continue;
            // A region: the candidate cells of this id connected to (r0, c0), 4-neighbourhood.
            const int id = labels.at<std::int32_t>(r0, c0);
            const int index = static_cast<int>(out.regions.size());
            RegionEvidence region;
            region.cluster = id;
            stack.assign(1, {r0, c0});
            out.cell_region.at<std::int32_t>(r0, c0) = index;
            while (!stack.empty()) {
                const auto [r, c] = stack.back();
                stack.pop_back();
                ++region.cells;
                add_counts(region.pixels, cells.at(r * labels.cols + c));
                add_counts(region.near, near.at(r * labels.cols + c));
                const int nr[4] = {r - 1, r + 1, r, r};
                const int nc[4] = {c, c, c - 1, c + 1};
                for (int k = 0; k < 4; ++k) {
                    if (nr[k] < 0 || nc[k] < 0 || nr[k] >= labels.rows || nc[k] >= labels.cols)
                        continue;
                    std::int32_t& mark = out.cell_region.at<std::int32_t>(nr[k], nc[k]);
                    if (mark >= 0 || labels.at<std::int32_t>(nr[k], nc[k]) != id ||
                        !candidate(nr[k], nc[k]))
                        continue;
                    mark = index;
                    stack.emplace_back(nr[k], nc[k]);
                }
            }
            // Zeltner 3.2.4, per region: "pseudo-objects will move when the fans blow against
            // them while actual obstacles, such as trees, will not"; "will not" is only seen
            // where the air stream still moves vegetation visibly (still_reach_mm).
            const auto enough = [&](const ClusterEvidence& e) {
                return e.tested >= config.min_tested &&
                       static_cast<double>(e.tested) >=
                           config.min_tested_share * static_cast<double>(region.pixels.above);
            };
            const auto moved = [&](const ClusterEvidence& e) {
                return enough(e) && static_cast<double>(e.moving) >=
                                        lookup.moving_share * static_cast<double>(e.tested);
            };
            if (moved(region.pixels) || moved(region.near))
                region.terrain = Terrain::kDrivable;
            else if (enough(region.near))
                region.terrain = Terrain::kObstacle;
            out.regions.push_back(region);
        }
    return out;
}

void add_region_votes(std::map<int, RegionVotes>& votes, const FrameRegions& frame) {
    for (const RegionEvidence& region : frame.regions) {
        if (region.terrain == Terrain::kUnknown) continue;
        RegionVotes& v = votes[region.cluster];
        (region.terrain == Terrain::kDrivable ? v.drivable : v.obstacle) += region.pixels.tested;
    }
}

ClusterLookup classify_by_votes(const std::map<int, ClusterEvidence>& evidence,
                                const std::map<int, RegionVotes>& votes,
                                const LookupConfig& config) {
    ClusterLookup lookup = classify_clusters(evidence, config);
    for (const auto& [id, e] : evidence) {
        const auto it = votes.find(id);
        if (it == votes.end() || e.pixels < config.min_pixels ||
            static_cast<double>(e.above) < config.candidate_share * static_cast<double>(e.pixels))
            continue;  // no votes, too little seen, or flat ground: classify_clusters decided
        // "A cluster that moves is drivable": here, one whose moving regions are the larger
        // part of what the fan tested of it.
        lookup.set(id, it->second.drivable > it->second.obstacle ? Terrain::kDrivable
                                                                 : Terrain::kObstacle);
    }
    return lookup;
}

void apply_region_decisions(cv::Mat& mask, const FrameRegions& frame, int cell_px,
                            const cv::Rect& fov, const cv::Mat& geometry) {
    if (mask.type() != CV_8UC1) throw std::invalid_argument("the mask must be CV_8UC1");
    if (geometry.type() != CV_8UC1 || geometry.size() != mask.size())
        throw std::invalid_argument("geometry must be CV_8UC1 of the mask's size");
    if (frame.cell_region.type() != CV_32SC1)
        throw std::invalid_argument("the regions' cell image must be CV_32SC1");
    const cv::Rect crop = fov.empty() ? cv::Rect(0, 0, mask.cols, mask.rows) : fov;
    if (cell_px < 1 || crop.x < 0 || crop.y < 0 ||
        crop.x + frame.cell_region.cols * cell_px > mask.cols ||
        crop.y + frame.cell_region.rows * cell_px > mask.rows)
        throw std::invalid_argument("the region cells do not fit into the mask");
    for (int r = 0; r < frame.cell_region.rows; ++r)
        for (int c = 0; c < frame.cell_region.cols; ++c) {
            const int index = frame.cell_region.at<std::int32_t>(r, c);
            if (index < 0) continue;
            const Terrain t = frame.regions.at(static_cast<std::size_t>(index)).terrain;
            if (t == Terrain::kUnknown) continue;
            const cv::Rect cell(crop.x + c * cell_px, crop.y + r * cell_px, cell_px, cell_px);
            mask(cell).setTo(t == Terrain::kDrivable ? 255 : 0, geometry(cell) == 0);
        }
}

}  // namespace monoscan::cluster

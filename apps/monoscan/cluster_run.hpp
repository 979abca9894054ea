#pragma once
// The frame loop of `monoscan cluster` (cmd_cluster.cpp): loading and checking a frame's
// colour, depth, infrared, material and fan-on depth; encoding, clustering, the geometry and
// fan-test evidence; then the per-frame outputs and the metrics.

#include <array>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "cluster/cluster_builder.hpp"
#include "cluster/feature_encoder.hpp"
#include "cluster/movement.hpp"
#include "cluster/region_evidence.hpp"
#include "cluster/terrain_lookup.hpp"
#include "cluster_outputs.hpp"
#include "io/dataset.hpp"

namespace monoscan::cli {

struct ClusterRunOptions {
    std::filesystem::path dataset, out, model, fan_device, fan_reply;
    std::string encoder = "cells";
    std::string builder_name = "kmeans";  // the best of the garden table (docs/cluster.md)
    std::string search_name = "fd";
    std::string fan_evidence_name = "frame";  // parsed into fan_evidence
    std::string frames;                       // A:B
    bool reverse = false;
    bool standardise = false;  // features per dimension to mean 0, spread 1 (feature_scaling)
    int figure_frames = 6;
    cluster::ClusterConfig cluster;
    cluster::LookupConfig lookup;
    /// Per connected region, its decision kept in the frame's mask (the garden table,
    /// docs/cluster.md "The fan's evidence per region").
    cluster::FanEvidence fan_evidence = cluster::FanEvidence::kFrame;
    cluster::RegionConfig regions;
    cluster::MovementConfig movement;
};

class ClusterRun {
  public:
    /// Checks the options against the dataset (every selected frame has depth; infrared in all
    /// frames or none). Throws monoscan::Error naming frames.csv and the line.
    ClusterRun(const io::Dataset& dataset, const ClusterRunOptions& options);
    [[nodiscard]] int channels() const { return channels_; }
    [[nodiscard]] const std::vector<int>& order() const { return order_; }

    /// Frame i's features (for fitting a FeatureScaling before the run).
    [[nodiscard]] cluster::FeatureMap encode_frame(int i,
                                                   const cluster::FeatureEncoder& encoder) const;
    /// Encodes and clusters frame i, and adds its geometry and fan-test evidence.
    void add_frame(int i, const cluster::FeatureEncoder& encoder, cluster::ClusterBuilder& builder);
    /// The lookup table from all the evidence (Zeltner 3.2.4).
    [[nodiscard]] cluster::ClusterLookup decide() const;
    /// Masks, cluster pictures and id images per frame, figure.png, point clouds of the figure's
    /// frames, the cluster-id grid's votes; counts the truth of the masks.
    void write_frames(const std::filesystem::path& out, const cluster::ClusterLookup& lookup,
                      ClusterMapper& mapper);
    [[nodiscard]] std::string lookup_csv(const cluster::ClusterLookup& lookup) const;
    [[nodiscard]] nlohmann::json metrics(const cluster::ClusterLookup& lookup,
                                         const cluster::ClusterBuilder& builder) const;
    /// Zeltner 4.2.6: the first frames labelled again after the whole run; the share of cells
    /// that keep their id.
    [[nodiscard]] double stability(const cluster::FeatureEncoder& encoder,
                                   cluster::ClusterBuilder& builder);

  private:
    struct Loaded {
        cv::Mat colour, depth_mm, infrared, material, depth_fan;
    };
    [[nodiscard]] Loaded load(int i) const;
    [[nodiscard]] cluster::FeatureMap encode_loaded(const Loaded& f,
                                                    const cluster::FeatureEncoder& encoder,
                                                    int i) const;
    [[nodiscard]] cv::Mat label_frame(const Loaded& f, const cluster::FeatureEncoder& encoder,
                                      cluster::ClusterBuilder& builder, int i) const;

    const io::Dataset& dataset_;
    ClusterRunOptions options_;
    cv::Rect fov_;
    int channels_ = 4;
    int cell_px_ = 8;
    std::vector<int> order_;
    std::unique_ptr<cluster::FanController> fan_;
    std::map<int, cluster::ClusterEvidence> evidence_;
    std::map<int, cluster::RegionVotes> votes_;
    std::map<int, cluster::FrameRegions> regions_;  ///< per frame, kFrame only
    std::map<int, cv::Mat> labels_, geometry_;
    std::vector<int> cell_ids_, cell_truth_;
    bool material_truth_ = false;
    int fan_tests_ = 0, fan_unknown_ = 0;
    long long grass_ = 0, grass_drivable_ = 0, rigid_ = 0, rigid_obstacle_ = 0;
    long long floor_ = 0, floor_drivable_ = 0;
    std::map<int, std::array<long long, 3>> by_material_;  ///< id -> mask 0, 128, 255 pixels
};

}  // namespace monoscan::cli

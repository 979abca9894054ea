#include "cluster_run.hpp"

#include <algorithm>
#include <cstdint>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <opencv2/imgproc.hpp>

#include "cluster/cluster_metrics.hpp"
#include "cluster/network_input.hpp"
#include "commands.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/fan_serial.hpp"
#include "io/frame_data.hpp"
#include "io/images.hpp"
#include "io/network_frames.hpp"
#include "io/ply_points.hpp"
#include "selfsup/image_labels.hpp"

namespace monoscan::cli {
namespace fs = std::filesystem;

namespace {

std::string csv_name(const io::Dataset& d) { return (d.root / "frames.csv").string(); }

}  // namespace

ClusterRun::ClusterRun(const io::Dataset& dataset, const ClusterRunOptions& options)
    : dataset_(dataset), options_(options) {
    options_.lookup.validate();
    options_.movement.validate();
    options_.regions.validate();
    const auto [first, last] =
        io::parse_frame_range(options.frames, static_cast<int>(dataset.frames.size()));
    channels_ = io::network_channels(dataset, first, last);  // checks depth, infrared all or none
    for (int i = first; i < last; ++i) order_.push_back(i);
    if (options.reverse) std::reverse(order_.begin(), order_.end());
    fov_ = io::network_input_config(dataset).common_fov;
    material_truth_ = !dataset.info.materials.empty();
    if (options.fan_device.empty())
        fan_ = std::make_unique<cluster::SimulatedFan>();
    else
        fan_ = std::make_unique<io::SerialFan>(options.fan_device, options.fan_reply, 1000);
}

ClusterRun::Loaded ClusterRun::load(int i) const {
    const io::FrameRecord& f = dataset_.frames[static_cast<std::size_t>(i)];
    Loaded out;
    cluster::RgbdIrImages images = io::load_network_images(dataset_, f);
    out.colour = images.colour;
    out.depth_mm = images.depth_mm;
    out.infrared = images.infrared;
    // Depth in millimetres, as the thesis's preparation expects.
    const double to_mm = dataset_.info.depth_scale_m / 0.001;
    auto to_millimetres = [&](const cv::Mat& d) {
        cv::Mat mm;
        d.convertTo(mm, CV_16UC1, to_mm);
        return mm;
    };
    if (auto m = io::load_frame_material(dataset_, f)) out.material = *m;
    if (auto d = io::load_frame_depth_fan(dataset_, f)) out.depth_fan = to_millimetres(*d);
    return out;
}

cluster::FeatureMap ClusterRun::encode_frame(int i, const cluster::FeatureEncoder& encoder) const {
    return encode_loaded(load(i), encoder, i);
}

cluster::FeatureMap ClusterRun::encode_loaded(const Loaded& f,
                                              const cluster::FeatureEncoder& encoder, int i) const {
    cluster::NetworkInputConfig input;
    input.common_fov = fov_;
    try {
        return encoder.encode(
            cluster::prepare_network_input({f.colour, f.depth_mm, f.infrared}, input));
    } catch (const std::invalid_argument& e) {
        throw Error(csv_name(dataset_), i + 2, "frame " + std::to_string(i) + ": " + e.what());
    }
}

cv::Mat ClusterRun::label_frame(const Loaded& f, const cluster::FeatureEncoder& encoder,
                                cluster::ClusterBuilder& builder, int i) const {
    const cluster::FeatureMap features = encode_loaded(f, encoder, i);
    try {
        return builder.label(features);
    } catch (const std::invalid_argument& e) {
        throw Error(csv_name(dataset_), i + 2, "frame " + std::to_string(i) + ": " + e.what());
    }
}

void ClusterRun::add_frame(int i, const cluster::FeatureEncoder& encoder,
                           cluster::ClusterBuilder& builder) {
    const Loaded f = load(i);
    const cv::Mat labels = label_frame(f, encoder, builder, i);
    cell_px_ = encoder.cell_px();
    // Geometry (the self-supervision module's ground plane): on it, or off it.
    const cv::Mat geometry =
        io::mask_to_mat(selfsup::labels_from_depth(f.depth_mm, 0.001, dataset_.info.camera).mask);
    // The fan test (3.2.4) where the frame has a fan-on depth image.
    cv::Mat moving;
    if (!f.depth_fan.empty()) {
        ++fan_tests_;
        const cluster::FanTestResult test = cluster::run_fan_test(
            *fan_, [&](bool on) { return on ? f.depth_fan : f.depth_mm; }, options_.movement);
        if (test.status == cluster::FanTestStatus::kOk)
            moving = test.moving;
        else
            ++fan_unknown_;
    }
    cluster::add_evidence(evidence_, labels, cell_px_, fov_, geometry, f.depth_mm, moving,
                          options_.lookup);
    if (options_.fan_evidence != cluster::FanEvidence::kCluster) {
        cluster::FrameRegions regions =
            cluster::find_regions(labels, cell_px_, fov_, geometry, f.depth_mm, moving,
                                  options_.lookup, options_.regions);
        cluster::add_region_votes(votes_, regions);
        if (options_.fan_evidence == cluster::FanEvidence::kFrame) regions_[i] = std::move(regions);
    }
    // Truth per cell: the simulator's materials, else the dataset's mask (import rgbd derives
    // it from the depth's floor plane), else the ground-plane labels of the geometry above.
    const std::optional<Mask> mask =
        io::load_frame_mask(dataset_, dataset_.frames[static_cast<std::size_t>(i)]);
    const cv::Mat truth =
        material_truth_ && !f.material.empty()
            ? cluster::cell_majority(f.material, cell_px_, fov_, 0)
            : cluster::cell_majority(mask ? io::mask_to_mat(*mask) : geometry, cell_px_, fov_, 128);
    for (int r = 0; r < std::min(labels.rows, truth.rows); ++r)
        for (int c = 0; c < std::min(labels.cols, truth.cols); ++c) {
            cell_ids_.push_back(labels.at<std::int32_t>(r, c));
            cell_truth_.push_back(truth.at<std::int32_t>(r, c));
        }
    labels_[i] = labels;
    geometry_[i] = geometry;
}

cluster::ClusterLookup ClusterRun::decide() const {
    return options_.fan_evidence == cluster::FanEvidence::kCluster
               ? cluster::classify_clusters(evidence_, options_.lookup)
               : cluster::classify_by_votes(evidence_, votes_, options_.lookup);
}

void ClusterRun::write_frames(const fs::path& out, const cluster::ClusterLookup& lookup,
                              ClusterMapper& mapper) {
    std::vector<bool> moves(256, false), rigid(256, false), floor(256, false);
    for (const io::DatasetMaterial& m : dataset_.info.materials) {
        moves[static_cast<std::size_t>(m.id)] = m.moves;
        rigid[static_cast<std::size_t>(m.id)] = !m.traversable;
        floor[static_cast<std::size_t>(m.id)] = m.traversable && !m.moves;
    }
    const CameraModel& cam = dataset_.info.camera;
    const int n_figure = std::min<int>(options_.figure_frames, static_cast<int>(order_.size()));
    std::vector<cv::Mat> figure_images, figure_pictures;
    for (std::size_t k = 0; k < order_.size(); ++k) {
        const int i = order_[k];
        const Loaded f = load(i);
        const cv::Mat& labels = labels_.at(i);
        cv::Mat mask = cluster::traversability_mask(labels, cell_px_, fov_, f.depth_mm.size(),
                                                    geometry_.at(i), lookup);
        if (const auto it = regions_.find(i); it != regions_.end())
            cluster::apply_region_decisions(mask, it->second, cell_px_, fov_, geometry_.at(i));
        const cv::Mat ids = pixel_ids(labels, cell_px_, fov_, f.depth_mm.size());
        const cv::Mat picture = cluster_picture(ids);
        io::write_image_atomic(out / "masks" / io::frame_file_name(i, ".png"), mask);
        io::write_image_atomic(out / "clusters" / io::frame_file_name(i, ".png"), picture);
        cv::Mat ids16;
        ids.convertTo(ids16, CV_16UC1, 1.0, 1.0);  // id + 1, 0 = none
        io::write_image_atomic(out / "cluster_ids" / io::frame_file_name(i, ".png"), ids16);
        const io::FrameRecord& rec = dataset_.frames[static_cast<std::size_t>(i)];
        if (const auto& pose = rec.gt_pose ? rec.gt_pose : rec.odom)
            mapper.add(f.depth_mm, ids, cam, *pose, 2);
        if (!f.material.empty()) {
            for (int y = fov_.y; y < fov_.y + labels.rows * cell_px_; ++y)
                for (int x = fov_.x; x < fov_.x + labels.cols * cell_px_; ++x) {
                    // Scored where the depth camera sees the surface within the network's
                    // range: without a reading there is nothing to classify.
                    const std::uint16_t d = f.depth_mm.at<std::uint16_t>(y, x);
                    if (d == 0 || d > options_.movement.max_depth_mm) continue;
                    const std::uint8_t m = f.material.at<std::uint8_t>(y, x);
                    const std::uint8_t v = mask.at<std::uint8_t>(y, x);
                    if (m != 0) ++by_material_[m][v == 0 ? 0 : v == 255 ? 2 : 1];
                    if (moves[m]) ++grass_, grass_drivable_ += v == 255 ? 1 : 0;
                    if (m != 0 && rigid[m]) ++rigid_, rigid_obstacle_ += v == 0 ? 1 : 0;
                    if (floor[m]) ++floor_, floor_drivable_ += v == 255 ? 1 : 0;
                }
        }
        if (n_figure > 0 && static_cast<int>(figure_images.size()) < n_figure &&
            static_cast<int>(k) == static_cast<int>(figure_images.size()) *
                                       static_cast<int>(order_.size()) / n_figure) {
            figure_images.push_back(f.colour);
            figure_pictures.push_back(picture);
            io::write_ply_points(out / "clouds" / io::frame_file_name(i, ".ply"),
                                 selfsup::depth_points(f.depth_mm, 0.001, cam, 2));
        }
    }
    if (!figure_images.empty())
        io::write_image_atomic(out / "figure.png", cluster_figure(figure_images, figure_pictures));
}

std::string ClusterRun::lookup_csv(const cluster::ClusterLookup& lookup) const {
    std::ostringstream s;
    s << "id,terrain,pixels,above_ground,tested,moving\n";
    for (const auto& [id, e] : evidence_)
        s << id << ',' << cluster::terrain_name(lookup.at(id)) << ',' << e.pixels << ',' << e.above
          << ',' << e.tested << ',' << e.moving << '\n';
    return s.str();
}

nlohmann::json ClusterRun::metrics(const cluster::ClusterLookup& lookup,
                                   const cluster::ClusterBuilder& builder) const {
    const cluster::ClusterScores s = cluster::score_clusters(cell_ids_, cell_truth_);
    nlohmann::json j;
    j["frames"] = order_.size();
    j["builder"] = cluster::builder_name(builder.config().builder);
    j["search"] = cluster::search_name(builder.config().search);
    j["clusters"] = s.clusters;
    j["ids_created"] = builder.ids_created();
    j["truth"] = material_truth_ ? "materials" : "floor labels (mask, else ground plane)";
    j["purity"] = s.purity;
    j["nmi"] = s.nmi;
    auto share = [](long long part, long long whole) {
        return whole > 0 ? nlohmann::json(static_cast<double>(part) / static_cast<double>(whole))
                         : nlohmann::json(nullptr);
    };
    if (material_truth_) {
        j["grass_drivable"] = share(grass_drivable_, grass_);
        j["rigid_obstacle"] = share(rigid_obstacle_, rigid_);
        j["floor_drivable"] = share(floor_drivable_, floor_);
        // Per material, where its pixels went: obstacle, unknown, drivable.
        for (const io::DatasetMaterial& m : dataset_.info.materials) {
            const auto it = by_material_.find(m.id);
            if (it == by_material_.end()) continue;
            j["materials"][m.name] = {{"obstacle", it->second[0]},
                                      {"unknown", it->second[1]},
                                      {"drivable", it->second[2]}};
        }
    }
    j["fan_evidence"] = cluster::fan_evidence_name(options_.fan_evidence);
    j["fan_tests"] = fan_tests_;
    j["fan_unknown"] = fan_unknown_;
    int counts[3] = {0, 0, 0};
    for (const auto& [id, t] : lookup.entries()) ++counts[static_cast<int>(t)];
    j["lookup"] = {{"unknown", counts[0]}, {"drivable", counts[1]}, {"obstacle", counts[2]}};
    return j;
}

double ClusterRun::stability(const cluster::FeatureEncoder& encoder,
                             cluster::ClusterBuilder& builder) {
    const std::size_t n = std::min<std::size_t>(5, order_.size());
    double sum = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
        const int i = order_[k];
        sum += cluster::id_agreement(labels_.at(i), label_frame(load(i), encoder, builder, i));
    }
    return n > 0 ? sum / static_cast<double>(n) : 1.0;
}

}  // namespace monoscan::cli

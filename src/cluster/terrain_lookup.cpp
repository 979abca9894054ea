#include "cluster/terrain_lookup.hpp"

#include <cstdint>
#include <stdexcept>

#include <opencv2/core.hpp>

namespace monoscan::cluster {

const char* terrain_name(Terrain terrain) {
    switch (terrain) {
        case Terrain::kUnknown:
            return "unknown";
        case Terrain::kDrivable:
            return "drivable";
        case Terrain::kObstacle:
            return "obstacle";
    }
    return "?";
}

void LookupConfig::validate() const {
    if (!(candidate_share > 0.0 && candidate_share <= 1.0))
        throw std::invalid_argument("LookupConfig.candidate_share must be in (0, 1]");
    if (!(moving_share > 0.0 && moving_share <= 1.0))
        throw std::invalid_argument("LookupConfig.moving_share must be in (0, 1]");
    if (min_pixels < 1 || min_tested < 1)
        throw std::invalid_argument("LookupConfig.min_pixels/min_tested must be >= 1");
    if (fan_reach_mm < 1) throw std::invalid_argument("LookupConfig.fan_reach_mm must be >= 1");
}

Terrain ClusterLookup::at(int id) const {
    const auto it = table_.find(id);
    return it == table_.end() ? Terrain::kUnknown : it->second;
}

namespace {

cv::Rect checked_fov(const cv::Mat& labels, int cell_px, const cv::Rect& fov, cv::Size image) {
    if (labels.type() != CV_32SC1) throw std::invalid_argument("cluster labels must be CV_32SC1");
    if (cell_px < 1) throw std::invalid_argument("cell_px must be >= 1");
    const cv::Rect crop = fov.empty() ? cv::Rect(0, 0, image.width, image.height) : fov;
    if (crop.x < 0 || crop.y < 0 || crop.x + labels.cols * cell_px > image.width ||
        crop.y + labels.rows * cell_px > image.height)
        throw std::invalid_argument("the cluster cells do not fit into the image");
    return crop;
}

}  // namespace

void add_evidence(std::map<int, ClusterEvidence>& evidence, const cv::Mat& labels, int cell_px,
                  const cv::Rect& fov, const cv::Mat& geometry, const cv::Mat& depth_mm,
                  const cv::Mat& moving, const LookupConfig& config) {
    config.validate();
    if (geometry.type() != CV_8UC1) throw std::invalid_argument("geometry must be CV_8UC1");
    if (depth_mm.type() != CV_16UC1 || depth_mm.size() != geometry.size())
        throw std::invalid_argument("depth must be CV_16UC1 of the geometry's size");
    if (!moving.empty() && (moving.type() != CV_8UC1 || moving.size() != geometry.size()))
        throw std::invalid_argument("the movement mask must be CV_8UC1 of the geometry's size");
    const cv::Rect crop = checked_fov(labels, cell_px, fov, geometry.size());
    for (int r = 0; r < labels.rows; ++r)
        for (int c = 0; c < labels.cols; ++c) {
            const int id = labels.at<std::int32_t>(r, c);
            if (id < 0) continue;
            ClusterEvidence& e = evidence[id];
            for (int y = crop.y + r * cell_px; y < crop.y + (r + 1) * cell_px; ++y)
                for (int x = crop.x + c * cell_px; x < crop.x + (c + 1) * cell_px; ++x) {
                    const std::uint8_t g = geometry.at<std::uint8_t>(y, x);
                    if (g != 0 && g != 255) continue;
                    ++e.pixels;
                    if (g == 255) continue;
                    ++e.above;
                    const std::uint16_t d = depth_mm.at<std::uint16_t>(y, x);
                    if (moving.empty() || d == 0 || d > config.fan_reach_mm) continue;
                    ++e.tested;
                    if (moving.at<std::uint8_t>(y, x) != 0) ++e.moving;
                }
        }
}

ClusterLookup classify_clusters(const std::map<int, ClusterEvidence>& evidence,
                                const LookupConfig& config) {
    config.validate();
    ClusterLookup lookup;
    for (const auto& [id, e] : evidence) {
        Terrain t = Terrain::kUnknown;
        if (e.pixels < config.min_pixels) {
            t = Terrain::kUnknown;
        } else if (static_cast<double>(e.above) <
                   config.candidate_share * static_cast<double>(e.pixels)) {
            t = Terrain::kDrivable;  // flat ground: "can immediately be marked free" (Ch. 6)
        } else if (e.tested >= config.min_tested) {
            // 3.2.4: "pseudo-objects will move when the fans blow against them while actual
            // obstacles, such as trees, will not"; "A cluster that moves is drivable."
            t = static_cast<double>(e.moving) >= config.moving_share * static_cast<double>(e.tested)
                    ? Terrain::kDrivable
                    : Terrain::kObstacle;
        }
        lookup.set(id, t);
    }
    return lookup;
}

cv::Mat traversability_mask(const cv::Mat& labels, int cell_px, const cv::Rect& fov,
                            cv::Size image_size, const cv::Mat& geometry,
                            const ClusterLookup& lookup) {
    if (geometry.type() != CV_8UC1 || geometry.size() != image_size)
        throw std::invalid_argument("geometry must be CV_8UC1 of the image's size");
    const cv::Rect crop = checked_fov(labels, cell_px, fov, image_size);
    cv::Mat mask(image_size, CV_8UC1, cv::Scalar(128));
    for (int r = 0; r < labels.rows; ++r)
        for (int c = 0; c < labels.cols; ++c) {
            const int id = labels.at<std::int32_t>(r, c);
            const Terrain t = id < 0 ? Terrain::kUnknown : lookup.at(id);
            const std::uint8_t v = t == Terrain::kDrivable   ? 255
                                   : t == Terrain::kObstacle ? 0
                                                             : 128;
            for (int y = crop.y + r * cell_px; y < crop.y + (r + 1) * cell_px; ++y)
                for (int x = crop.x + c * cell_px; x < crop.x + (c + 1) * cell_px; ++x)
                    mask.at<std::uint8_t>(y, x) =
                        v == 128 && geometry.at<std::uint8_t>(y, x) == 255 ? 255 : v;
        }
    return mask;
}

}  // namespace monoscan::cluster

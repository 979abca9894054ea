#include "sim/rgbd_ir.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include <opencv2/core.hpp>

#include "core/mask.hpp"
#include "sim/random.hpp"

namespace monoscan::sim {

cv::Rect colour_fov(const RgbdIrSensor& sensor, cv::Size size) {
    const int mx = static_cast<int>(std::lround(sensor.colour_margin_x * size.width));
    const int my = static_cast<int>(std::lround(sensor.colour_margin_y * size.height));
    return {mx, my, std::max(1, size.width - 2 * mx), std::max(1, size.height - 2 * my)};
}

void black_outside(cv::Mat& image, const cv::Rect& fov) {
    cv::Mat keep = cv::Mat::zeros(image.size(), CV_8UC1);
    keep(fov & cv::Rect(0, 0, image.cols, image.rows)).setTo(255);
    image.setTo(cv::Scalar::all(0), keep == 0);
}

namespace {

void check_material(const cv::Mat& material, const World& world) {
    if (material.type() != CV_8UC1)
        throw std::invalid_argument("material image must be 8-bit single-channel");
    double max_id = 0.0;
    cv::minMaxLoc(material, nullptr, &max_id);
    if (max_id > static_cast<double>(world.materials.size()))
        throw std::invalid_argument("material image names a material the world does not have");
}

}  // namespace

cv::Mat traversable_truth(const cv::Mat& material, const World& world) {
    check_material(material, world);
    std::vector<std::uint8_t> label(256, Mask::kUnknown);
    for (std::size_t m = 0; m < world.materials.size(); ++m) {
        const bool floor = world.is_floor_material(static_cast<int>(m));
        label[m + 1] =
            floor || world.materials[m].vegetation ? Mask::kTraversable : Mask::kObstacle;
    }
    cv::Mat out(material.size(), CV_8UC1);
    cv::LUT(material, cv::Mat(1, 256, CV_8UC1, label.data()), out);
    return out;
}

cv::Mat fan_depth(const cv::Mat& depth_mm, const cv::Mat& material, const World& world,
                  const RgbdIrSensor& sensor, std::uint64_t seed) {
    if (depth_mm.type() != CV_16UC1)
        throw std::invalid_argument("depth image must be 16-bit single-channel");
    if (material.size() != depth_mm.size())
        throw std::invalid_argument("material and depth images differ in size");
    check_material(material, world);
    std::vector<std::uint8_t> moves(256, 0);
    for (std::size_t m = 0; m < world.materials.size(); ++m)
        moves[m + 1] = world.materials[m].vegetation ? 1 : 0;
    cv::Mat out(depth_mm.size(), CV_16UC1);
    const double patch = sensor.fan_patch_px;
    for (int v = 0; v < depth_mm.rows; ++v) {
        const auto* d = depth_mm.ptr<std::uint16_t>(v);
        const auto* m = material.ptr<std::uint8_t>(v);
        auto* o = out.ptr<std::uint16_t>(v);
        for (int u = 0; u < depth_mm.cols; ++u) {
            if (d[u] == 0) {
                o[u] = 0;
                continue;
            }
            const double z = d[u] * 1e-3;
            const auto idx =
                static_cast<std::uint64_t>(v) * static_cast<std::uint64_t>(depth_mm.cols) +
                static_cast<std::uint64_t>(u);
            // The renderer's Kinect noise model, drawn afresh for the second capture.
            const double sigma = 0.0012 + 0.0019 * (z - 0.4) * (z - 0.4);
            double dz = sigma * fast_normal(mix64(seed ^ (idx * 0x51edu + 11u)));
            if (moves[m[u]] != 0) {
                // One displacement per patch: a leaf or stalk moves as a whole, pushed back or
                // springing forward; |amplitude| in [0.5, 1] of the fall-off envelope.
                const auto pu = static_cast<std::uint64_t>(std::floor(u / patch));
                const auto pv = static_cast<std::uint64_t>(std::floor(v / patch));
                const std::uint64_t h = mix64(seed ^ mix64(pu * 0x9e3779b1u + pv * 0x85ebca6bu));
                const double mag = 0.5 + 0.5 * static_cast<double>(h >> 11) * 0x1.0p-53;
                const double sign = (h & 1u) != 0u ? 1.0 : -1.0;
                dz += sign * mag * sensor.fan_sway_m * std::exp(-z / sensor.fan_falloff_m);
            }
            o[u] =
                static_cast<std::uint16_t>(std::clamp(std::lround((z + dz) * 1000.0), 1L, 65535L));
        }
    }
    return out;
}

}  // namespace monoscan::sim

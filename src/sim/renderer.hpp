#pragma once
// Renders what the robot's camera sees in a world, with the ground truth for every stage.
//
// Each pixel's ray comes from CameraModel::ray() (distortion removed), so the image, the mask
// and the ranges use exactly the geometry the rest of the pipeline assumes. Lighting: ambient
// with contact darkening plus point lights whose soft shadows fall on the floor, walls, boxes
// and cylinders, baked once per Renderer into light maps (sim/lighting.hpp; the world is
// static). Then the camera: optical
// softness, auto-exposure with slow hunting over time, vignetting, shot + read noise, a gamma
// curve, optional motion blur and JPEG round trip.
//
// With RenderConfig::omni set, the image is omnidirectional instead (sim::OmniProjection): each
// pixel's ray comes from the mirror model, pixels outside the ring are black and unknown (128),
// there is no depth (0), and the per-column ground truth below is per column of the panorama
// that camera::OmniUnwarper(omni_ring()) makes of the image (one column per image column, row
// 0 at the outer radius): "going up from the bottom" is going out from the inner radius, and
// the pixel of panorama (column, row) is the image pixel nearest to its ring point.
//
// Ground truth definitions (docs/sim.md):
//  - mask: 255 where the pixel's centre ray meets the floor, 0 where it meets an obstacle,
//    128 where it meets the ceiling or nothing;
//  - boundary_row[u]: the first row, going up from the bottom, whose mask is not 255 (rows
//    below are floor); NaN when the column is all floor or the floor meets the ceiling/nothing;
//  - foot_robot[u] / floor_range_m[u]: the obstacle's foot is the floor point straight below
//    where the boundary pixel's ray meets the side of an obstacle standing on the floor (for a
//    floating obstacle: the plan footprint of the ray through (u, boundary_row + 0.5) cast
//    along the floor to the first standing obstacle); its distance from the robot origin is
//    the floor range (+inf beyond range_max or when the floor meets nothing);
//  - thin_leg[u]: 1 when the obstacle whose foot gives floor_range_m[u] is a thin leg (a
//    cylinder of diameter <= kThinLegMaxDiameterM: chair, easel and table legs), else 0;
//  - depth_mm: camera z of the hit in millimetres, 0 outside the Kinect-like range, on dark or
//    grazing surfaces.

#include <cstdint>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "camera/omni.hpp"
#include "core/camera_model.hpp"
#include "core/mask.hpp"
#include "core/pose2.hpp"
#include "sim/lighting.hpp"
#include "sim/scene.hpp"

namespace monoscan::sim {

/// Cylinders up to this diameter count as thin legs in RenderedFrame::thin_leg, metres.
inline constexpr double kThinLegMaxDiameterM = 0.03;
/// True when the prism is a thin leg (see kThinLegMaxDiameterM).
inline bool is_thin_leg(const Prism& prism) {
    return prism.shape == Prism::Shape::kCircle && 2.0 * prism.half.x() <= kThinLegMaxDiameterM;
}

struct RenderedFrame {
    cv::Mat image;        ///< CV_8UC3, BGR
    Mask mask;            ///< what each pixel's ray meets (see above)
    Mask footprint_mask;  ///< like mask, but floor under an overhang (table top, seat) is 0
    cv::Mat depth_mm;     ///< CV_16UC1, millimetres, 0 = no reading
    cv::Mat material;     ///< CV_8UC1, World::materials index + 1 of the surface; 0 = none
    cv::Mat infrared;     ///< CV_16UC1 active IR (World::rgbd_ir worlds only, else empty)
    std::vector<float> boundary_row;          ///< per column
    std::vector<float> floor_range_m;         ///< per column
    std::vector<Eigen::Vector2d> foot_robot;  ///< obstacle foot, robot frame; NaN when none
    std::vector<std::uint8_t> thin_leg;       ///< per column, 1 = the foot is a thin leg's
    double exposure = 1.0;                    ///< the exposure factor applied to this frame
};

class Renderer {
  public:
    /// Builds the scene and bakes the light maps (about 0.1-1 s for a room on one core).
    /// Throws std::invalid_argument for a bad world, camera or config.
    Renderer(World world, const CameraModel& camera, const RenderConfig& config);
    // The light maps refer to the scene member: not copyable or movable.
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    /// The frame seen from pose T_world_robot at time `time_s` (drives exposure hunting);
    /// `seed` draws the sensor noise. With motion blur on, `T_world_robot_shutter_open` is the
    /// pose when the shutter opened (the image averages poses from it to T_world_robot; the
    /// ground truth is for T_world_robot). Deterministic for equal arguments, threads or not.
    RenderedFrame render(const Pose2& T_world_robot, double time_s, std::uint64_t seed,
                         const Pose2* T_world_robot_shutter_open = nullptr) const;

    const Scene& scene() const { return scene_; }
    const CameraModel& camera() const { return camera_; }
    const RenderConfig& config() const { return config_; }
    /// The panorama geometry of an omnidirectional render (centre, ring, one column per image
    /// column), for camera::OmniUnwarper; nullopt for a perspective one.
    std::optional<camera::OmniConfig> omni_ring() const;

    /// Floor irradiance (light map, bilinear) at world point (x, y).
    Eigen::Vector3f floor_irradiance(double x, double y) const { return lights_.floor(x, y); }
    /// The baked light maps (floor and obstacle faces).
    const LightMaps& lights() const { return lights_; }

  private:
    struct Trace;
    void trace_rows(const Pose2& T_world_robot, const std::vector<float>& clear, int row_begin,
                    int row_end, Trace& out, bool with_truth, std::uint64_t seed) const;
    /// Per bearing bin (robot frame): a lower bound on the plan distance from the camera to
    /// every obstacle footprint in that bin's directions. A pixel whose floor point is nearer
    /// sees the floor without a grid walk.
    std::vector<float> clear_bearings(const Pose2& T_world_robot) const;
    /// The bin of a robot-frame bearing (radians) in clear_bearings().
    static int bearing_bin(double bearing_rad);
    /// The first hit of the world-frame ray origin + t d (plan length of d: `plan_length`),
    /// using the bound `clear_m` of clear_bearings() for its bearing; `floor_first` tells
    /// whether the floor shortcut answered. The same hit as Scene::cast.
    Hit cast_bounded(const Eigen::Vector3d& origin, const Eigen::Vector3d& d, double plan_length,
                     float clear_m, bool& floor_first) const;

    static constexpr int kBearingBins = 4096;
    struct Disc {
        Eigen::Vector2d center;
        double radius = 0.0;
    };

    Scene scene_;
    CameraModel camera_;
    RenderConfig config_;
    std::vector<Eigen::Vector3f> rays_robot_;       ///< per pixel, camera ray in the robot frame
    std::vector<float> vignette_;                   ///< per pixel brightness factor
    Eigen::Vector3d camera_robot_{0, 0, 0};         ///< camera centre in the robot frame
    LightMaps lights_;                              ///< after scene_: it refers to it
    std::vector<Disc> footprint_discs_;             ///< small discs covering every obstacle in plan
    std::vector<std::uint16_t> bearing_bin_;        ///< per pixel, bearing bin of its ray
    std::vector<float> plan_length_;                ///< per pixel, plan length of its ray
    double pixel_angle_rad_ = 0.0;                  ///< angle one pixel spans (footprints)
    std::optional<camera::OmniUnwarper> panorama_;  ///< omnidirectional: the truth's panorama
    /// Robot-frame ray of the omnidirectional image point at `radius_px` from the centre and
    /// at image angle `bearing_rad` (sim::OmniProjection); unit length.
    Eigen::Vector3d omni_ray(double bearing_rad, double radius_px) const;
};

}  // namespace monoscan::sim

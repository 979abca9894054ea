#include "sim/renderer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/geometry_util.hpp"
#include "sim/random.hpp"
#include "sim/texture.hpp"

namespace monoscan::sim {

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInfF = std::numeric_limits<float>::infinity();

/// std::lround (halves away from zero) for |x| < 2^52, without the library call: the
/// fractional part x - trunc(x) is exact in double.
long round_half_away(double x) {
    const auto i = static_cast<long>(x);
    const double fraction = x - static_cast<double>(i);
    return fraction >= 0.5 ? i + 1 : (fraction <= -0.5 ? i - 1 : i);
}

float luminance(const Rgb& c) { return 0.2126f * c[0] + 0.7152f * c[1] + 0.0722f * c[2]; }

/// The mask label of what a ray meets (renderer.hpp): floor, obstacle, or ceiling/nothing.
std::uint8_t mask_label(Surface surface) {
    switch (surface) {
        case Surface::kFloor:
            return Mask::kTraversable;
        case Surface::kSide:
        case Surface::kTop:
        case Surface::kBottom:
            return Mask::kObstacle;
        default:
            return Mask::kUnknown;
    }
}

/// 8-bit output for a linear value in [0, 1]: a gamma 2.2 curve with a gentle toe, as webcams
/// deliver.
struct ToneCurve {
    static constexpr int kSize = 4096;
    std::array<std::uint8_t, kSize> lut{};
    ToneCurve() {
        for (int i = 0; i < kSize; ++i) {
            const double x = static_cast<double>(i) / (kSize - 1);
            const double y = std::pow(x, 1.0 / 2.2) * (0.96 + 0.04 * x);
            lut[static_cast<std::size_t>(i)] =
                static_cast<std::uint8_t>(std::clamp(std::lround(255.0 * y), 0L, 255L));
        }
    }
    std::uint8_t operator()(float x) const {
        const int i = static_cast<int>(std::clamp(x, 0.0f, 1.0f) * (kSize - 1) + 0.5f);
        return lut[static_cast<std::size_t>(i)];
    }
};

const ToneCurve& tone_curve() {
    static const ToneCurve curve;
    return curve;
}

/// The light maps' settings from the render config, validated first so that a bad config is
/// reported before any baking.
LightingConfig lighting_config(const RenderConfig& config) {
    config.validate();
    LightingConfig c;
    c.shadows = config.shadows;
    c.cell_m = config.light_map_cell_m;
    c.parallel = config.parallel;
    return c;
}

}  // namespace

struct Renderer::Trace {
    cv::Mat radiance;  ///< CV_32FC3, BGR, linear
    Mask mask, footprint;
    cv::Mat depth;
    cv::Mat material, infrared;  ///< CV_8UC1 and (RGB-D + IR worlds) CV_16UC1
    std::vector<double> row_luma;
};

Renderer::Renderer(World world, const CameraModel& camera, const RenderConfig& config)
    : scene_(std::move(world)),
      camera_(camera),
      config_(config),
      lights_(scene_, lighting_config(config)) {
    camera_.validate();
    const Eigen::Isometry3d T_robot_camera = camera_.T_robot_camera();
    camera_robot_ = T_robot_camera.translation();
    const auto n = static_cast<std::size_t>(camera_.width) * camera_.height;
    rays_robot_.resize(n);
    vignette_.resize(n);
    const double corner = std::hypot(std::max(camera_.cx, camera_.width - camera_.cx),
                                     std::max(camera_.cy, camera_.height - camera_.cy));
    bearing_bin_.resize(n);
    plan_length_.resize(n);
    const std::optional<camera::OmniConfig> ring = omni_ring();
    if (ring) panorama_.emplace(*ring);
    pixel_angle_rad_ = 1.0 / camera_.fx;
    if (ring)
        pixel_angle_rad_ = (config_.omni->elevation_outer_deg - config_.omni->elevation_inner_deg) *
                           (std::numbers::pi / 180.0) /
                           (ring->outer_radius_px - ring->inner_radius_px);
    for_blocks(camera_.height, 8, config_.parallel, [&](int r0, int r1) {
        for (int v = r0; v < r1; ++v)
            for (int u = 0; u < camera_.width; ++u) {
                const auto i = static_cast<std::size_t>(v) * camera_.width + u;
                if (ring) {
                    // Outside the ring (with a pixel to spare, so that every ring point's
                    // nearest pixel is rendered) the ray stays zero: a black, unknown pixel.
                    const double du = u - ring->centre_u_px, dv = v - ring->centre_v_px;
                    const double radius = std::hypot(du, dv);
                    rays_robot_[i] = Eigen::Vector3f::Zero();
                    if (radius >= ring->inner_radius_px - 1.0 &&
                        radius <= ring->outer_radius_px + 1.0)
                        rays_robot_[i] = omni_ray(std::atan2(-dv, du), radius).cast<float>();
                } else {
                    const Eigen::Vector3d ray = camera_.ray(Eigen::Vector2d(u, v));
                    rays_robot_[i] = (T_robot_camera.linear() * ray).cast<float>();
                }
                const Eigen::Vector3f& r = rays_robot_[i];
                bearing_bin_[i] = static_cast<std::uint16_t>(
                    bearing_bin(std::atan2(static_cast<double>(r.y()), r.x())));
                plan_length_[i] = std::hypot(r.x(), r.y());
                const double rn = ring ? std::hypot(u - ring->centre_u_px, v - ring->centre_v_px) /
                                             ring->outer_radius_px
                                       : std::hypot(u - camera_.cx, v - camera_.cy) / corner;
                // Natural vignetting falls roughly with the fourth power of the field angle;
                // a quadratic in the radius is its webcam-sized approximation.
                vignette_[i] = static_cast<float>(1.0 - config_.vignetting * rn * rn);
            }
    });
    // Discs of at most ~0.14 m radius covering every footprint (long walls in pieces), so that
    // the bearings they block stay narrow.
    for (const Prism& p : scene_.prisms()) {
        if (p.shape == Prism::Shape::kCircle) {
            footprint_discs_.push_back({p.center, p.half.x()});
            continue;
        }
        const int nx = std::max(1, static_cast<int>(std::ceil(2.0 * p.half.x() / 0.2)));
        const int ny = std::max(1, static_cast<int>(std::ceil(2.0 * p.half.y() / 0.2)));
        const double lx = 2.0 * p.half.x() / nx, ly = 2.0 * p.half.y() / ny;
        const double radius = 0.5 * std::hypot(lx, ly) * (1.0 + 1e-9) + 1e-9;
        for (int i = 0; i < nx; ++i)
            for (int j = 0; j < ny; ++j)
                footprint_discs_.push_back({p.center + p.axis * (-p.half.x() + (i + 0.5) * lx) +
                                                perp(p.axis) * (-p.half.y() + (j + 0.5) * ly),
                                            radius});
    }
}

std::optional<camera::OmniConfig> Renderer::omni_ring() const {
    if (!config_.omni) return std::nullopt;
    camera::OmniConfig ring;
    ring.centre_u_px = 0.5 * (camera_.width - 1);
    ring.centre_v_px = 0.5 * (camera_.height - 1);
    ring.inner_radius_px = config_.omni->inner_radius_px;
    ring.outer_radius_px = config_.omni->outer_radius_px;
    ring.columns = camera_.width;
    return ring;
}

Eigen::Vector3d Renderer::omni_ray(double bearing_rad, double radius_px) const {
    const OmniProjection& o = *config_.omni;
    const double f = (radius_px - o.inner_radius_px) / (o.outer_radius_px - o.inner_radius_px);
    const double elevation =
        (o.elevation_inner_deg + f * (o.elevation_outer_deg - o.elevation_inner_deg)) *
        (std::numbers::pi / 180.0);
    const double bearing = bearing_rad + camera_.mounting.yaw_rad;
    return {std::cos(elevation) * std::cos(bearing), std::cos(elevation) * std::sin(bearing),
            std::sin(elevation)};
}

int Renderer::bearing_bin(double bearing_rad) {
    return std::clamp(static_cast<int>(std::floor((bearing_rad + std::numbers::pi) /
                                                  (2.0 * std::numbers::pi) * kBearingBins)),
                      0, kBearingBins - 1);
}

Hit Renderer::cast_bounded(const Eigen::Vector3d& origin, const Eigen::Vector3d& d,
                           double plan_length, float clear_m, bool& floor_first) const {
    // The floor point nearer than every obstacle in its bearing (clear_bearings, with 1 mm to
    // spare): the floor is the hit, without a grid walk. Otherwise the grid walk starts where
    // the bearing's nearest obstacle could begin. Same result as a plain cast either way.
    constexpr double kMaxT = 1e4;
    const double t_floor = d.z() < 0.0 ? -origin.z() / d.z() : kMaxT;
    const double clear_plan = clear_m - 1e-3;
    floor_first = t_floor < kMaxT && t_floor * plan_length < clear_plan;
    if (floor_first) return scene_.cast_floor_ceiling(origin, d, kMaxT);
    return scene_.cast(origin, d, kMaxT,
                       plan_length > 0.0 && clear_plan > 0.0 ? clear_plan / plan_length : 0.0);
}

std::vector<float> Renderer::clear_bearings(const Pose2& T_world_robot) const {
    std::vector<float> clear(kBearingBins, kInfF);
    const Eigen::Vector2d cam_xy = T_world_robot * Eigen::Vector2d(camera_robot_.head<2>());
    const double bin_width = 2.0 * std::numbers::pi / kBearingBins;
    for (const Disc& disc : footprint_discs_) {
        const Eigen::Vector2d rel = disc.center - cam_xy;
        const double dist = rel.norm();
        const double nearest = dist - disc.radius;
        if (nearest <= 0.0) return std::vector<float>(kBearingBins, 0.0f);  // camera inside
        const double half = std::asin(disc.radius / dist);
        const double bearing = std::atan2(rel.y(), rel.x()) - T_world_robot.theta;
        // One bin of margin on each side against rounding of the pixels' bins.
        const auto b0 =
            static_cast<long>(std::floor((bearing - half + std::numbers::pi) / bin_width) - 1.0);
        const auto b1 =
            static_cast<long>(std::floor((bearing + half + std::numbers::pi) / bin_width) + 1.0);
        const auto near_f = static_cast<float>(nearest);
        for (long b = b0; b <= std::min(b1, b0 + kBearingBins); ++b) {
            auto& c =
                clear[static_cast<std::size_t>(((b % kBearingBins) + kBearingBins) % kBearingBins)];
            c = std::min(c, near_f);
        }
    }
    return clear;
}

void Renderer::trace_rows(const Pose2& T_world_robot, const std::vector<float>& clear,
                          int row_begin, int row_end, Trace& out, bool with_truth,
                          std::uint64_t seed) const {
    const World& world = scene_.world();
    const double c = std::cos(T_world_robot.theta), s = std::sin(T_world_robot.theta);
    const Eigen::Vector2d cam_xy = T_world_robot * Eigen::Vector2d(camera_robot_.head<2>());
    const Eigen::Vector3d origin(cam_xy.x(), cam_xy.y(), camera_robot_.z());
    const double pixel_angle = pixel_angle_rad_;
    const bool omni = config_.omni.has_value();
    const RenderConfig& cfg = config_;
    for (int v = row_begin; v < row_end; ++v) {
        auto* rad = out.radiance.ptr<cv::Vec3f>(v);
        auto* depth = with_truth ? out.depth.ptr<std::uint16_t>(v) : nullptr;
        auto* material = with_truth ? out.material.ptr<std::uint8_t>(v) : nullptr;
        auto* infrared = with_truth && world.rgbd_ir ? out.infrared.ptr<std::uint16_t>(v) : nullptr;
        double row_luma = 0.0;
        for (int u = 0; u < camera_.width; ++u) {
            const auto idx = static_cast<std::size_t>(v) * camera_.width + u;
            const Eigen::Vector3f& r = rays_robot_[idx];
            if (omni && r.z() == 0.0f && r.x() == 0.0f && r.y() == 0.0f) {  // outside the ring
                rad[u] = cv::Vec3f(0, 0, 0);
                if (!with_truth) continue;
                out.mask.at(v, u) = out.footprint.at(v, u) = Mask::kUnknown;
                depth[u] = 0;
                material[u] = 0;
                if (infrared != nullptr) infrared[u] = 0;
                continue;
            }
            const Eigen::Vector3d d(c * r.x() - s * r.y(), s * r.x() + c * r.y(), r.z());
            bool floor_first = false;
            const Hit hit =
                cast_bounded(origin, d, plan_length_[idx], clear[bearing_bin_[idx]], floor_first);
            const Eigen::Vector3d p = origin + hit.t * d;
            const double length = d.norm();
            const double cos_incidence = std::abs(hit.normal.dot(d)) / length;
            // Pixel footprint on the surface: distance times the angle a pixel spans (1 / focal
            // length), stretched by the incidence (geometric mean of the two directions).
            const double footprint =
                hit.t * length * pixel_angle / std::sqrt(std::max(cos_incidence, 0.02));
            Rgb albedo{0, 0, 0};
            Eigen::Vector3f e = Eigen::Vector3f::Zero();
            const std::uint8_t label = mask_label(hit.surface);
            switch (hit.surface) {
                case Surface::kFloor:
                    albedo = texture_albedo(world.materials[static_cast<std::size_t>(
                                                world.floor_material_at(p.x(), p.y()))],
                                            p.x(), p.y(), footprint, 0u);
                    e = lights_.floor(p.x(), p.y());
                    break;
                case Surface::kSide:
                case Surface::kTop:
                case Surface::kBottom: {
                    const Prism& prism = scene_.prisms()[static_cast<std::size_t>(hit.prism)];
                    const Material& m = world.materials[static_cast<std::size_t>(prism.material)];
                    const auto salt = static_cast<std::uint32_t>(hit.prism + 1);
                    if (hit.surface == Surface::kSide) {
                        albedo = texture_albedo(m, hit.tangent, p.z(), footprint, salt);
                        // Contact darkening near the floor for things standing on it.
                        const double contact =
                            prism.z_min > 0.0 ? 1.0 : 1.0 - 0.4 * std::exp(-p.z() / 0.06);
                        e = Eigen::Vector3f::Constant(static_cast<float>(world.ambient * contact));
                    } else {
                        albedo = texture_albedo(m, p.x(), p.y(), footprint, salt);
                        const double ambient =
                            hit.surface == Surface::kTop ? world.ambient : 0.5 * world.ambient;
                        e = Eigen::Vector3f::Constant(static_cast<float>(ambient));
                    }
                    e += lights_.surface(hit.prism, hit.surface, p, hit.normal);
                    break;
                }
                case Surface::kCeiling:
                    albedo = world.ceiling_color;
                    e = Eigen::Vector3f::Constant(static_cast<float>(1.5 * world.ambient));
                    break;
                case Surface::kNone:
                    albedo = {0.02f, 0.02f, 0.02f};
                    e = Eigen::Vector3f::Ones();
                    break;
            }
            const cv::Vec3f pixel(albedo[2] * e.z(), albedo[1] * e.y(), albedo[0] * e.x());
            rad[u] = pixel;
            row_luma += 0.0722 * pixel[0] + 0.7152 * pixel[1] + 0.2126 * pixel[2];
            if (!with_truth) continue;
            out.mask.at(v, u) = label;
            std::uint8_t foot_label = label;
            // A floor point nearer than every footprint in its bearing is under none of them.
            if (label == Mask::kTraversable && !floor_first) {
                const int over = scene_.prism_at(p.head<2>());
                if (over >= 0) foot_label = Mask::kObstacle;
            }
            out.footprint.at(v, u) = foot_label;
            // Kinect-like depth: camera z (= t, rays have unit z), with holes on dark and
            // grazing surfaces and outside the working range; noise grows with z^2.
            std::uint16_t mm = 0;
            const bool seen = !omni && hit.surface != Surface::kNone && hit.t >= cfg.depth_min_m &&
                              hit.t <= cfg.depth_max_m && cos_incidence > 0.15 &&
                              luminance(albedo) > 0.04f;
            if (seen) {
                const double sigma = 0.0012 + 0.0019 * (hit.t - 0.4) * (hit.t - 0.4);
                const double z = hit.t + sigma * fast_normal(mix64(seed ^ (idx * 0x9e37u + 7u)));
                mm =
                    static_cast<std::uint16_t>(std::clamp(round_half_away(z * 1000.0), 1L, 65535L));
            }
            depth[u] = mm;
            // The material seen (index + 1; 0 = ceiling or nothing), and the Kinect's active
            // infrared: its emitter sits at the camera, so the return falls off with the square
            // of the distance and grows with the surface's IR reflectance and incidence.
            int seen_material = -1;
            if (hit.surface == Surface::kFloor) {
                seen_material = world.floor_material_at(p.x(), p.y());
            } else if (hit.prism >= 0) {
                seen_material = scene_.prisms()[static_cast<std::size_t>(hit.prism)].material;
            }
            material[u] = static_cast<std::uint8_t>(seen_material + 1);
            if (infrared != nullptr) {
                double ir = 0.0;
                if (seen_material >= 0 && hit.t > 0.0) {
                    const Material& m = world.materials[static_cast<std::size_t>(seen_material)];
                    const double rho = m.ir_reflectance >= 0.0
                                           ? m.ir_reflectance
                                           : (m.color[0] + m.color[1] + m.color[2]) / 3.0;
                    ir = world.rgbd_ir->ir_gain * rho * cos_incidence / (hit.t * hit.t);
                }
                infrared[u] = static_cast<std::uint16_t>(std::clamp(ir, 0.0, 1.0) * 65535.0 + 0.5);
            }
        }
        out.row_luma[static_cast<std::size_t>(v)] = row_luma;
    }
}

RenderedFrame Renderer::render(const Pose2& T_world_robot, double time_s, std::uint64_t seed,
                               const Pose2* T_world_robot_shutter_open) const {
    const int w = camera_.width, h = camera_.height;
    Trace trace;
    trace.radiance.create(h, w, CV_32FC3);
    trace.mask = Mask(w, h);
    trace.footprint = Mask(w, h);
    trace.depth.create(h, w, CV_16UC1);
    trace.material.create(h, w, CV_8UC1);
    if (scene_.world().rgbd_ir) trace.infrared.create(h, w, CV_16UC1);
    trace.row_luma.assign(static_cast<std::size_t>(h), 0.0);
    const std::vector<float> clear = clear_bearings(T_world_robot);
    for_blocks(h, 8, config_.parallel, [&](int r0, int r1) {
        trace_rows(T_world_robot, clear, r0, r1, trace, true, seed);
    });

    // Motion blur: average the radiance over poses from shutter-open to now.
    const int blur_n = config_.motion_blur_samples;
    if (blur_n >= 2 && T_world_robot_shutter_open != nullptr) {
        const Pose2& a = *T_world_robot_shutter_open;
        cv::Mat sum = trace.radiance.clone();
        Trace sub;
        sub.radiance.create(h, w, CV_32FC3);
        sub.row_luma.assign(static_cast<std::size_t>(h), 0.0);
        for (int k = 0; k < blur_n - 1; ++k) {
            const double f = static_cast<double>(k) / (blur_n - 1);
            const Pose2 pose(a.x + f * (T_world_robot.x - a.x), a.y + f * (T_world_robot.y - a.y),
                             a.theta + f * normalize_angle(T_world_robot.theta - a.theta));
            const std::vector<float> sub_clear = clear_bearings(pose);
            for_blocks(h, 8, config_.parallel, [&](int r0, int r1) {
                trace_rows(pose, sub_clear, r0, r1, sub, false, seed);
            });
            sum += sub.radiance;
        }
        trace.radiance = sum / static_cast<double>(blur_n);
    }

    RenderedFrame frame;
    double luma = 0.0;
    for (double l : trace.row_luma) luma += l;
    luma /= static_cast<double>(w) * h;
    double exposure = config_.auto_exposure ? config_.exposure_target / std::max(luma, 1e-4) : 1.0;
    // Auto-exposure hunts slowly around its target, as webcams do when the scene changes.
    exposure *= 1.0 + config_.exposure_drift *
                          std::sin(2.0 * std::numbers::pi * time_s / config_.exposure_period_s);
    exposure = std::clamp(exposure, 0.02, 50.0);
    frame.exposure = exposure;

    if (config_.blur_sigma_px > 0.0)
        cv::GaussianBlur(trace.radiance, trace.radiance, cv::Size(0, 0), config_.blur_sigma_px);

    frame.image.create(h, w, CV_8UC3);
    const ToneCurve& curve = tone_curve();
    const auto read2 = static_cast<float>(config_.noise_read * config_.noise_read);
    const auto shot = static_cast<float>(config_.noise_shot);
    const bool noisy = read2 > 0.0f || shot > 0.0f;
    for_blocks(h, 8, config_.parallel, [&](int r0, int r1) {
        for (int v = r0; v < r1; ++v) {
            const auto* rad = trace.radiance.ptr<cv::Vec3f>(v);
            auto* out = frame.image.ptr<cv::Vec3b>(v);
            for (int u = 0; u < w; ++u) {
                const auto idx = static_cast<std::size_t>(v) * w + u;
                const auto gain = static_cast<float>(exposure) * vignette_[idx];
                const std::uint64_t hash = mix64(seed * 0x100000001b3ull + idx);
                for (int ch = 0; ch < 3; ++ch) {
                    float x = rad[u][ch] * gain;
                    if (noisy) {
                        const float sigma = std::sqrt(shot * std::max(x, 0.0f) + read2);
                        x += sigma * fast_normal(mix64(hash + static_cast<std::uint64_t>(ch)));
                    }
                    out[u][ch] = curve(x);
                }
            }
        }
    });
    if (config_.jpeg_quality > 0) {
        std::vector<std::uint8_t> buffer;
        cv::imencode(".jpg", frame.image, buffer, {cv::IMWRITE_JPEG_QUALITY, config_.jpeg_quality});
        frame.image = cv::imdecode(buffer, cv::IMREAD_COLOR);
    }

    // Ground truth per column (definitions in the header). A truth column is an image column,
    // or a panorama column of the omnidirectional ring: `rows` samples from the top (0) down.
    const std::optional<camera::OmniUnwarper>& panorama = panorama_;
    const int rows = panorama ? panorama->size().height : h;
    // The robot-frame ray at (column, row), row fractional.
    const Eigen::Matrix3d R_robot_camera = camera_.T_robot_camera().linear();
    auto ray_at = [&](int col, double row) -> Eigen::Vector3d {
        if (panorama)
            return omni_ray(panorama->bearing_of_column(col), panorama->radius_of_row(row));
        return R_robot_camera * camera_.ray(Eigen::Vector2d(col, row));
    };
    const double c = std::cos(T_world_robot.theta), s = std::sin(T_world_robot.theta);
    const Eigen::Vector2d cam_xy = T_world_robot * Eigen::Vector2d(camera_robot_.head<2>());
    const Eigen::Vector3d cam_world(cam_xy.x(), cam_xy.y(), camera_robot_.z());
    // The mask label of a truth sample: the pixel's, or for a panorama sample what its own
    // ray meets (a nearest pixel looks along a slightly different bearing and can miss a thin
    // leg that the ray meets).
    auto label_of = [&](int col, int row) -> std::uint8_t {
        if (!panorama) return trace.mask.at(row, col);
        const Eigen::Vector3d r = ray_at(col, row);
        const Eigen::Vector3d d(c * r.x() - s * r.y(), s * r.x() + c * r.y(), r.z());
        bool floor_first = false;
        return mask_label(
            cast_bounded(cam_world, d, std::hypot(r.x(), r.y()),
                         clear[static_cast<std::size_t>(bearing_bin(std::atan2(r.y(), r.x())))],
                         floor_first)
                .surface);
    };
    const int columns = w;
    frame.boundary_row.assign(static_cast<std::size_t>(columns), kNaN);
    frame.floor_range_m.assign(static_cast<std::size_t>(columns), kNaN);
    frame.foot_robot.assign(static_cast<std::size_t>(columns),
                            Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN()));
    frame.thin_leg.assign(static_cast<std::size_t>(columns), 0);
    const Pose2 T_robot_world = T_world_robot.inverse();
    for (int u = 0; u < columns; ++u) {
        int row = -1;
        for (int v = rows - 1; v >= 0; --v)
            if (label_of(u, v) != Mask::kTraversable) {
                row = v;
                break;
            }
        const auto cu = static_cast<std::size_t>(u);
        if (row < 0 || label_of(u, row) == Mask::kUnknown) {
            // The floor runs to the top of the image or meets the ceiling/nothing: no obstacle
            // within range when the last floor pixel is already beyond range_max.
            const int top = row < 0 ? 0 : row + 1;
            if (top < rows) {
                const Eigen::Vector3d d = ray_at(u, top);
                if (d.z() < 0.0) {
                    const double t = -camera_robot_.z() / d.z();
                    const Eigen::Vector2d floor_point = camera_robot_.head<2>() + t * d.head<2>();
                    if (row >= 0 || floor_point.norm() > config_.range_max_m)
                        frame.floor_range_m[cu] = kInfF;
                }
            }
            continue;
        }
        frame.boundary_row[cu] = static_cast<float>(row);
        // The boundary pixel's own ray: where it meets the side of an obstacle standing on the
        // floor, the foot is straight below the hit (this also holds on silhouette edges).
        const Eigen::Vector3d r =
            panorama ? ray_at(u, row)
                     : rays_robot_[static_cast<std::size_t>(row) * w + cu].cast<double>();
        const Eigen::Vector3d d_pixel(c * r.x() - s * r.y(), s * r.x() + c * r.y(), r.z());
        const Hit seen = scene_.cast(cam_world, d_pixel, 1e4);
        Eigen::Vector2d foot_world;
        int foot_prism = seen.prism;
        if (seen.surface == Surface::kSide &&
            scene_.prisms()[static_cast<std::size_t>(seen.prism)].z_min <= 0.0) {
            foot_world = (cam_world + seen.t * d_pixel).head<2>();
        } else {
            // Otherwise (a floating obstacle): along the floor under the ray through the
            // boundary pixel's lower edge to the first obstacle standing on the floor.
            const Eigen::Vector3d d_robot = ray_at(u, row + 0.5);
            Eigen::Vector2d dir(c * d_robot.x() - s * d_robot.y(),
                                s * d_robot.x() + c * d_robot.y());
            if (dir.norm() < 1e-12) continue;
            dir.normalize();
            const Hit foot =
                scene_.cast(Eigen::Vector3d(cam_xy.x(), cam_xy.y(), 1e-3),
                            Eigen::Vector3d(dir.x(), dir.y(), 0.0), config_.range_max_m + 50.0);
            if (foot.surface != Surface::kSide) continue;
            foot_world = cam_xy + foot.t * dir;
            foot_prism = foot.prism;
        }
        frame.thin_leg[cu] =
            is_thin_leg(scene_.prisms()[static_cast<std::size_t>(foot_prism)]) ? 1 : 0;
        const Eigen::Vector2d foot_robot = T_robot_world * foot_world;
        frame.foot_robot[cu] = foot_robot;
        const double range = foot_robot.norm();
        frame.floor_range_m[cu] = range > config_.range_max_m ? kInfF : static_cast<float>(range);
    }
    frame.mask = std::move(trace.mask);
    frame.footprint_mask = std::move(trace.footprint);
    frame.depth_mm = trace.depth;
    frame.material = trace.material;
    frame.infrared = trace.infrared;
    return frame;
}

}  // namespace monoscan::sim

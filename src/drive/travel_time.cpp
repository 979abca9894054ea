#include "drive/travel_time.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "drive/camera_scans.hpp"
#include "selfsup/image_labels.hpp"
#include "sim/random.hpp"

namespace monoscan::drive {

namespace {

/// Robot B's scans: each frame rendered at the true pose goes through the self-supervised
/// runner (Maier et al. Fig. 2); when the runner asks for range labels, the robot stands still
/// for a tilting-laser sweep there, which is recorded.
class SelfSupScanSource final : public ScanSource {
  public:
    SelfSupScanSource(const sim::Renderer& renderer, const TravelConfig& config)
        : renderer_(renderer),
          config_(config),
          runner_(config.selfsup, renderer.camera()),
          rng_(sim::mix64(config.seed ^ 0x5157ULL)) {}

    const RangeScan& scan(const Pose2& T_world_robot, double time_s) override {
        const sim::RenderedFrame frame = renderer_.render(
            T_world_robot, time_s, sim::mix64(config_.seed ^ (frame_ * 0x9e37ULL + 1ULL)));
        const auto t0 = std::chrono::steady_clock::now();
        const pipeline::LabelSource labels = [&](int) -> std::optional<selfsup::ImageLabels> {
            sweep_at_s_.push_back(time_s);
            // Maier et al. IV-A: the sweep's end points label the image (IV-B.1).
            return selfsup::labels_from_points(
                sim::simulate_sweep(renderer_.scene(), T_world_robot, config_.sweep, rng_),
                renderer_.camera());
        };
        pipeline::SelfSupFrame f =
            runner_.step(static_cast<int>(frame_), frame.image, time_s, labels);
        ++frame_;
        if (f.mode == pipeline::FrameMode::kCamera)
            ++camera_frames_;
        else
            ++range_only_frames_;
        scan_ = std::move(f.scan);
        last_scan_ms_ =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count();
        return scan_;
    }

    const std::vector<double>& sweep_at_s() const { return sweep_at_s_; }
    int camera_frames() const { return camera_frames_; }
    int range_only_frames() const { return range_only_frames_; }

  private:
    const sim::Renderer& renderer_;
    const TravelConfig& config_;
    pipeline::SelfSupRunner runner_;
    sim::Rng rng_;
    std::uint64_t frame_ = 0;
    std::vector<double> sweep_at_s_;
    int camera_frames_ = 0, range_only_frames_ = 0;
    RangeScan scan_;
};

void check_field(bool ok, const char* field, const std::string& what) {
    if (!ok) throw std::invalid_argument(std::string(field) + ": " + what);
}

}  // namespace

const char* sweep_policy_name(SweepPolicy policy) {
    return policy == SweepPolicy::kEveryDistance ? "sweep-every" : "camera-trigger";
}

void TravelConfig::validate() const {
    drive.validate();
    sweep.validate();
    selfsup.validate();
    check_field(std::isfinite(sweep_time_s) && sweep_time_s >= 0.0, "sweep_time_s", "must be >= 0");
    check_field(std::isfinite(sweep_every_m) && sweep_every_m > 0.0, "sweep_every_m",
                "must be a positive number");
    check_field(truth_beams >= 0, "truth_beams", "must be >= 0");
}

TravelResult travel(const sim::Renderer& renderer, const Pose2& start, const Eigen::Vector2d& goal,
                    SweepPolicy policy, const TravelConfig& config, const DriveProgress& progress) {
    config.validate();
    DriveConfig dc = config.drive;
    dc.stop_after_goals = 1;  // one trip, start to goal
    TravelResult r;
    r.policy = policy;
    DriveResult d;
    if (policy == SweepPolicy::kEveryDistance) {
        TruthScanSource source(renderer, config.truth_beams, config.selfsup.scan);
        d = drive(renderer.scene(), start, source, dc, {goal}, progress);
        // Maier et al. V-C: robot A stops for a sweep at the start and every 1.3 m after it.
        r.sweep_at_s.push_back(0.0);
        double since_m = 0.0;
        for (std::size_t k = 1; k < d.steps.size(); ++k) {
            const Pose2& a = d.steps[k - 1].pose;
            const Pose2& b = d.steps[k].pose;
            since_m += std::hypot(b.x - a.x, b.y - a.y);
            if (since_m >= config.sweep_every_m) {
                since_m -= config.sweep_every_m;
                r.sweep_at_s.push_back(d.steps[k].time_s);
            }
        }
        r.range_only_frames = d.frames;
    } else {
        SelfSupScanSource source(renderer, config);
        d = drive(renderer.scene(), start, source, dc, {goal}, progress);
        r.sweep_at_s = source.sweep_at_s();
        r.camera_frames = source.camera_frames();
        r.range_only_frames = source.range_only_frames();
    }
    r.reached = d.goals_reached >= 1;
    r.drive_time_s = d.steps.back().time_s;
    r.sweeps = static_cast<int>(r.sweep_at_s.size());
    r.travel_time_s = r.drive_time_s + r.sweeps * config.sweep_time_s;
    r.collisions = d.collisions;
    r.distance_m = d.distance_m;
    r.steps = std::move(d.steps);
    return r;
}

sim::World with_random_obstacles(sim::World world, const RandomObstacles& config) {
    check_field(config.count >= 0 && config.count <= 100, "count", "must be in [0, 100]");
    check_field(config.lo.allFinite() && config.hi.allFinite() && config.lo.x() <= config.hi.x() &&
                    config.lo.y() <= config.hi.y(),
                "lo/hi", "must be finite with lo <= hi");
    check_field(config.size_min_m > 0.0 && config.size_max_m >= config.size_min_m, "size_min_m",
                "must be positive and <= size_max_m");
    std::vector<int> materials;
    for (const sim::Box& b : world.boxes)
        if (b.z_min_m == 0.0) materials.push_back(b.material);
    if (materials.empty())
        throw std::invalid_argument(
            "random obstacles: the world has no box standing on the floor "
            "to copy a material from");
    sim::Rng rng(sim::mix64(config.seed ^ 0x0b57ULL));
    std::vector<Eigen::Vector2d> placed;
    for (int i = 0; i < config.count; ++i) {
        bool ok = false;
        for (int attempt = 0; attempt < 500 && !ok; ++attempt) {
            sim::Box b;
            b.center = {rng.uniform(config.lo.x(), config.hi.x()),
                        rng.uniform(config.lo.y(), config.hi.y())};
            b.size_m = {rng.uniform(config.size_min_m, config.size_max_m),
                        rng.uniform(config.size_min_m, config.size_max_m)};
            b.yaw_rad = rng.uniform(-0.8, 0.8);
            b.height_m = config.height_m;
            const auto pick =
                static_cast<std::size_t>(rng.uniform() * static_cast<double>(materials.size()));
            b.material = materials[std::min(pick, materials.size() - 1)];
            bool far = true;
            for (const Eigen::Vector2d& p : placed)
                far = far && (p - b.center).norm() >= config.min_gap_m;
            for (const Eigen::Vector2d& p : config.keep_clear)
                far = far && (p - b.center).norm() >= config.keep_clear_m;
            if (!far) continue;
            world.boxes.push_back(b);
            if (find_world_problem(world)) {  // overlaps the world's geometry
                world.boxes.pop_back();
                continue;
            }
            placed.push_back(b.center);
            ok = true;
        }
        if (!ok)
            throw std::invalid_argument("random obstacles: box " + std::to_string(i + 1) + " of " +
                                        std::to_string(config.count) +
                                        " does not fit in the given area");
    }
    return world;
}

}  // namespace monoscan::drive

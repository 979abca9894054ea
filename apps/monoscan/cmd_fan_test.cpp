// `monoscan fan-test`: the movement test of Zeltner 3.2.4 on a depth pair, fan off and fan on
// (two files, or a dataset frame's depth and depth_fan images), with the fan driven through its
// serial protocol or simulated (docs/cluster.md).

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "cluster/movement.hpp"
#include "commands.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/dataset.hpp"
#include "io/fan_serial.hpp"
#include "io/frame_data.hpp"
#include "io/images.hpp"

namespace monoscan::cli {
namespace {
namespace fs = std::filesystem;

struct FanTestOptions {
    fs::path off, on, dataset, out, fan_device, fan_reply;
    int frame = 0;
    int duty = 100;
    cluster::MovementConfig movement;
};

void run_fan_test(const FanTestOptions& o) {
    if (o.dataset.empty() == (o.off.empty() || o.on.empty()))
        throw UsageError("give either --off and --on, or --dataset (and --frame)");
    try {
        o.movement.validate();
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    }
    cv::Mat off, on;
    std::string on_name;
    if (!o.dataset.empty()) {
        const io::Dataset d = io::read_dataset(o.dataset);
        if (o.frame < 0 || o.frame >= static_cast<int>(d.frames.size()))
            throw UsageError("--frame must be in 0.." + std::to_string(d.frames.size() - 1));
        const io::FrameRecord& f = d.frames[static_cast<std::size_t>(o.frame)];
        const auto a = io::load_frame_depth(d, f);
        const auto b = io::load_frame_depth_fan(d, f);
        const std::string csv = (d.root / "frames.csv").string();
        if (!a) throw Error(csv, o.frame + 2, "the frame has no depth image");
        if (!b) throw Error(csv, o.frame + 2, "the frame has no depth_fan image (fan on)");
        const double to_mm = d.info.depth_scale_m / 0.001;
        a->convertTo(off, CV_16UC1, to_mm);
        b->convertTo(on, CV_16UC1, to_mm);
        on_name = d.resolve(f.depth_fan).string();
    } else {
        off = io::read_depth(o.off);
        on = io::read_depth(o.on);
        on_name = o.on.string();
        if (on.size() != off.size())
            throw Error(on_name, 0,
                        "depth image is " + std::to_string(on.cols) + "x" +
                            std::to_string(on.rows) + ", the fan-off one (" + o.off.string() +
                            ") " + std::to_string(off.cols) + "x" + std::to_string(off.rows));
    }
    std::unique_ptr<cluster::FanController> fan;
    if (o.fan_device.empty())
        fan = std::make_unique<cluster::SimulatedFan>();
    else
        fan = std::make_unique<io::SerialFan>(o.fan_device, o.fan_reply, 1000);
    const cluster::FanTestResult result = cluster::run_fan_test(
        *fan, [&](bool fan_on) { return fan_on ? on : off; }, o.movement, o.duty);

    nlohmann::json j;
    j["status"] = result.status == cluster::FanTestStatus::kOk ? "ok" : "unknown";
    j["reason"] = result.reason;
    fs::create_directories(o.out);
    if (result.status == cluster::FanTestStatus::kOk) {
        const int moving = cv::countNonZero(result.moving);
        j["moving_pixels"] = moving;
        j["moving_share"] =
            static_cast<double>(moving) / static_cast<double>(result.moving.total());
        io::write_image_atomic(o.out / "moving.png", result.moving);
        std::cout << "fan test: " << moving << " moving pixels ("
                  << j["moving_share"].get<double>() * 100.0 << " %) -> " << o.out.string() << "\n";
    } else {
        std::cout << "fan test: unknown (" << result.reason << ")\n";
    }
    io::write_file_atomic(o.out / "fan_test.json", j.dump(2) + "\n");
}

}  // namespace

void register_fan_test(CLI::App& app, const GlobalOptions& /*global*/) {
    auto* cmd = app.add_subcommand(
        "fan-test", "movement test on depth with the fan off and on (Zeltner 3.2.4)");
    auto o = std::make_shared<FanTestOptions>();
    cmd->add_option("--off", o->off, "depth image (16-bit PNG, mm) with the fan off");
    cmd->add_option("--on", o->on, "depth image with the fan on");
    cmd->add_option("--dataset", o->dataset, "dataset with depth and depth_fan columns");
    cmd->add_option("--frame", o->frame, "the dataset's frame")->capture_default_str();
    cmd->add_option("--out", o->out, "output folder (moving.png, fan_test.json)")
        ->required()
        ->check(non_empty_path());
    cmd->add_option("--fan-device", o->fan_device,
                    "the fan's serial device (default: a simulated fan)");
    cmd->add_option("--fan-reply", o->fan_reply, "read the fan's answers from this file");
    cmd->add_option("--duty", o->duty, "fan speed, PWM duty cycle %")
        ->capture_default_str()
        ->check(in_range(1, 100));
    cmd->add_option("--max-depth-mm", o->movement.max_depth_mm, "farther readings are cleared")
        ->capture_default_str();
    cmd->add_option("--max-jump-mm", o->movement.max_jump_mm, "larger differences are cleared")
        ->capture_default_str();
    cmd->add_option("--threshold-mm", o->movement.threshold_mm, "movement threshold")
        ->capture_default_str();
    cmd->add_option("--erode", o->movement.erode_width_px, "erosion rectangle width, pixels")
        ->capture_default_str();
    cmd->callback([o] { run_fan_test(*o); });
}

}  // namespace monoscan::cli

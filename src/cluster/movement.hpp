#pragma once
// Movement detection under an air stream (Zeltner 3.2.4): a depth image with the fan off and
// one with it on; pixels farther than a limit are set to 0 (as for the network input), the
// absolute difference is taken, differences above a second, lower limit are set to 0 (edges and
// readings present in only one image), a binary threshold marks movement, and an erosion with a
// rectangle removes single-pixel regions. What remains is where something moved.

#include <optional>
#include <string>

#include <opencv2/core/mat.hpp>

namespace monoscan::cluster {

struct MovementConfig {
    int max_depth_mm = 4000;  ///< farther readings become 0 before the difference (3.2.2, 3.2.4)
    int max_jump_mm = 250;    ///< larger differences become 0 (holes, edges, misreadings)
    int threshold_mm = 8;     ///< a difference above this is movement
    int erode_width_px = 3;   ///< the rectangular erosion kernel
    int erode_height_px = 3;
    void validate() const;  ///< throws std::invalid_argument naming the field
};

/// CV_8UC1, 255 where movement was detected, 0 elsewhere. Both images CV_16UC1 millimetres of
/// one size (0 = no reading); throws std::invalid_argument naming which image is wrong.
[[nodiscard]] cv::Mat detect_movement(const cv::Mat& depth_off_mm, const cv::Mat& depth_on_mm,
                                      const MovementConfig& config = {});

/// The robot's fan (Zeltner 3.1.3): speed as the PWM duty cycle in percent, 0 = off.
class FanController {
  public:
    virtual ~FanController() = default;
    /// Sets the speed; false when the fan (its microcontroller) did not acknowledge it.
    [[nodiscard]] virtual bool set_speed(int duty_percent) = 0;
};

/// A fan in the simulator: answers unless told not to, and remembers its speed.
class SimulatedFan final : public FanController {
  public:
    explicit SimulatedFan(bool answers = true) : answers_(answers) {}
    [[nodiscard]] bool set_speed(int duty_percent) override;
    [[nodiscard]] int speed() const { return speed_; }

  private:
    bool answers_;
    int speed_ = 0;
};

enum class FanTestStatus { kOk, kUnknown };

struct FanTestResult {
    FanTestStatus status = FanTestStatus::kUnknown;
    std::string reason;  ///< why the result is unknown
    cv::Mat moving;      ///< detect_movement's output when ok
};

/// The classification sequence: fan off, capture; fan to `duty_percent`, capture; fan off.
/// `capture(on)` returns the depth image (CV_16UC1 mm) taken with the fan off (false) or on.
/// A fan that does not acknowledge a command gives kUnknown, and so does an empty capture.
template <typename Capture>
[[nodiscard]] FanTestResult run_fan_test(FanController& fan, Capture&& capture,
                                         const MovementConfig& config = {},
                                         int duty_percent = 100) {
    FanTestResult result;
    if (!fan.set_speed(0)) {
        result.reason = "the fan did not answer (speed 0)";
        return result;
    }
    const cv::Mat off = capture(false);
    if (!fan.set_speed(duty_percent)) {
        result.reason = "the fan did not answer (speed " + std::to_string(duty_percent) + ")";
        return result;
    }
    const cv::Mat on = capture(true);
    const bool stopped = fan.set_speed(0);
    if (off.empty() || on.empty()) {
        result.reason = "no depth image captured";
        return result;
    }
    result.moving = detect_movement(off, on, config);
    result.status = FanTestStatus::kOk;
    if (!stopped) result.reason = "the fan did not acknowledge stopping";
    return result;
}

}  // namespace monoscan::cluster

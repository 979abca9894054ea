#include "cluster/movement.hpp"

#include <stdexcept>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace monoscan::cluster {

void MovementConfig::validate() const {
    if (max_depth_mm < 1 || max_depth_mm > 65535)
        throw std::invalid_argument("MovementConfig.max_depth_mm must be in 1..65535");
    if (max_jump_mm < 1) throw std::invalid_argument("MovementConfig.max_jump_mm must be >= 1");
    if (threshold_mm < 0 || threshold_mm >= max_jump_mm)
        throw std::invalid_argument("MovementConfig.threshold_mm must be in [0, max_jump_mm)");
    if (erode_width_px < 1 || erode_height_px < 1 || erode_width_px > 99 || erode_height_px > 99)
        throw std::invalid_argument("MovementConfig.erode_width_px/height_px must be in 1..99");
}

cv::Mat detect_movement(const cv::Mat& depth_off_mm, const cv::Mat& depth_on_mm,
                        const MovementConfig& config) {
    config.validate();
    if (depth_off_mm.empty() || depth_off_mm.type() != CV_16UC1)
        throw std::invalid_argument("fan-off depth image must be 16-bit single-channel");
    if (depth_on_mm.empty() || depth_on_mm.type() != CV_16UC1)
        throw std::invalid_argument("fan-on depth image must be 16-bit single-channel");
    if (depth_off_mm.size() != depth_on_mm.size())
        throw std::invalid_argument("fan-on depth image is " + std::to_string(depth_on_mm.cols) +
                                    "x" + std::to_string(depth_on_mm.rows) + ", the fan-off one " +
                                    std::to_string(depth_off_mm.cols) + "x" +
                                    std::to_string(depth_off_mm.rows));
    // Zeltner 3.2.4: "we set any pixels larger than a certain threshold to zero".
    cv::Mat off, on;
    depth_off_mm.convertTo(off, CV_32S);
    depth_on_mm.convertTo(on, CV_32S);
    off.setTo(0, off > config.max_depth_mm);
    on.setTo(0, on > config.max_depth_mm);
    cv::Mat diff;
    cv::absdiff(off, on, diff);
    // "We repeat this thresholding operation on the resulting image as well with a lower
    // maximum value to filter out regions where the depth change is very high." A reading in
    // one image only is such a jump (its difference is the whole depth).
    diff.setTo(0, diff > config.max_jump_mm);
    diff.setTo(0, (off == 0) | (on == 0));
    cv::Mat moving = diff > config.threshold_mm;  // the binary threshold, 255 / 0
    // "a subsequent erosion pass with a rectangular kernel to filter out most of the single
    // pixel regions"
    cv::erode(moving, moving,
              cv::getStructuringElement(cv::MORPH_RECT,
                                        cv::Size(config.erode_width_px, config.erode_height_px)));
    return moving;
}

bool SimulatedFan::set_speed(int duty_percent) {
    if (duty_percent < 0 || duty_percent > 100)
        throw std::invalid_argument("fan speed must be a duty cycle of 0..100 %");
    if (!answers_) return false;
    speed_ = duty_percent;
    return true;
}

}  // namespace monoscan::cluster

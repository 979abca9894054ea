#include "drive/config.hpp"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace monoscan::drive {
namespace {

template <class Config, class Edit>
std::string error_of(Edit edit) {
    Config c;
    edit(c);
    try {
        c.validate();
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "";
}

TEST(DriveConfig, DefaultsAreValid) {
    EXPECT_NO_THROW(DriveConfig{}.validate());
    EXPECT_NO_THROW(TrueMapConfig{}.validate());
}

TEST(DriveConfig, BadFieldsAreNamed) {
    EXPECT_NE(error_of<DriveConfig>([](DriveConfig& c) { c.rate_hz = 0; }).find("rate_hz"),
              std::string::npos);
    EXPECT_NE(error_of<DriveConfig>([](DriveConfig& c) { c.duration_s = -1; }).find("duration_s"),
              std::string::npos);
    EXPECT_NE(error_of<DriveConfig>([](DriveConfig& c) {
                  c.robot_radius_m = std::numeric_limits<double>::quiet_NaN();
              }).find("robot_radius_m"),
              std::string::npos);
    EXPECT_NE(error_of<DriveConfig>([](DriveConfig& c) {
                  c.recovery_turn_max_rad = c.recovery_turn_min_rad - 0.1;
              }).find("recovery_turn_max_rad"),
              std::string::npos);
    EXPECT_NE(error_of<DriveConfig>([](DriveConfig& c) {
                  c.avoidance.max_speed_mps = -1;
              }).find("avoidance."),
              std::string::npos);
    EXPECT_NE(
        error_of<TrueMapConfig>([](TrueMapConfig& c) { c.resolution_m = 0; }).find("resolution_m"),
        std::string::npos);
    EXPECT_NE(error_of<TrueMapConfig>([](TrueMapConfig& c) {
                  c.below_height_m = 0;
              }).find("below_height_m"),
              std::string::npos);
}

}  // namespace
}  // namespace monoscan::drive

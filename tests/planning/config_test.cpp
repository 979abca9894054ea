#include "planning/config.hpp"

#include <gtest/gtest.h>

namespace monoscan::planning {
namespace {

TEST(PlanningConfig, DefaultsAreValidAndBadFieldsAreNamed) {
    EXPECT_NO_THROW(PlanningConfig{}.validate());
    PlanningConfig c;
    c.robot_radius_m = -1;
    try {
        c.validate();
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("robot_radius_m"), std::string::npos);
    }
    c = {};
    c.slow_distance_m = c.stop_distance_m;
    EXPECT_THROW(c.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::planning

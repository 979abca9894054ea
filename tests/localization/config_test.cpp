#include "localization/config.hpp"

#include <gtest/gtest.h>

namespace monoscan::localization {
namespace {

TEST(LocalizationConfig, DefaultsAreValidAndBadFieldsAreNamed) {
    EXPECT_NO_THROW(LocalizationConfig{}.validate());
    auto message = [](LocalizationConfig c) {
        try {
            c.validate();
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    LocalizationConfig c;
    c.particles = 0;
    EXPECT_NE(message(c).find("particles"), std::string::npos);
    c = {};
    c.alpha3 = -1;
    EXPECT_NE(message(c).find("alpha3"), std::string::npos);
    c = {};
    c.sigma_hit_m = 0;
    EXPECT_NE(message(c).find("sigma_hit_m"), std::string::npos);
    c = {};
    c.resample_neff_fraction = 2;
    EXPECT_NE(message(c).find("resample_neff_fraction"), std::string::npos);
    c = {};
    c.max_free_rays = -1;
    EXPECT_NE(message(c).find("max_free_rays"), std::string::npos);
}

}  // namespace
}  // namespace monoscan::localization

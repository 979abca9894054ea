#include "mapping/config.hpp"

#include <gtest/gtest.h>

namespace monoscan::mapping {
namespace {

TEST(MappingConfig, DefaultsAreValid) { EXPECT_NO_THROW(MappingConfig{}.validate()); }

TEST(MappingConfig, RejectsBadFieldsByName) {
    auto message = [](MappingConfig c) {
        try {
            c.validate();
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    MappingConfig c;
    c.resolution_m = 0.0;
    EXPECT_NE(message(c).find("resolution_m"), std::string::npos);
    c = {};
    c.p_hit = 0.4;
    EXPECT_NE(message(c).find("p_hit"), std::string::npos);
    c = {};
    c.p_miss = 0.6;
    EXPECT_NE(message(c).find("p_miss"), std::string::npos);
    c = {};
    c.free_thresh = 0.7;
    EXPECT_NE(message(c).find("free_thresh"), std::string::npos);
    c = {};
    c.default_sigma_m = -1.0;
    EXPECT_NE(message(c).find("default_sigma_m"), std::string::npos);
}

}  // namespace
}  // namespace monoscan::mapping

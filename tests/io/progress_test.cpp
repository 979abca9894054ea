#include "io/progress.hpp"

#include <gtest/gtest.h>

namespace monoscan::io {
namespace {

TEST(Progress, RenderShowsCountRateAndEta) {
    const std::string line = Progress::render("scan", 25, 100, 5.0, 10);
    EXPECT_EQ(line, "scan [###.......] 25/100  5.0/s  ETA 15s");
}

TEST(Progress, QuietIsDisabled) {
    Progress p("x", 10, true);
    EXPECT_FALSE(p.enabled());
    p.tick(3);
}

}  // namespace
}  // namespace monoscan::io

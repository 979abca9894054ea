// Soak (issue: nothing bad gets in): one scanner scans simulated frames in a loop, as a robot's
// node does for hours, and its resident memory must stay flat after warm-up; under AddressSanitizer
// LeakSanitizer checks at exit that nothing leaked. CI runs 2,000 frames; the full soak is
// MONOSCAN_SOAK_FRAMES=100000 (docs/robustness.md).

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "../segment/synthetic_scene.hpp"
#include "pipeline/pixellaser.hpp"

namespace monoscan::pipeline {
namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;  // ASan's quarantine and shadow memory make RSS meaningless
#else
constexpr bool kSanitized = false;
#endif

// Resident set size in bytes (Linux /proc/self/statm: pages, second field).
double resident_bytes() {
    std::ifstream statm("/proc/self/statm");
    long pages_total = 0, pages_resident = 0;
    statm >> pages_total >> pages_resident;
    return static_cast<double>(pages_resident) * static_cast<double>(sysconf(_SC_PAGESIZE));
}

int soak_frames() {
    const char* env = std::getenv("MONOSCAN_SOAK_FRAMES");
    const int n = env ? std::atoi(env) : 2000;
    return n > 0 ? n : 2000;
}

TEST(Soak, ResidentMemoryStaysFlatOverThousandsOfFrames) {
    const CameraModel cam = testing::scene_camera();
    std::vector<LabelledFrame> train, test;
    for (int i = 0; i < 24; ++i) {
        const auto s = testing::make_scene(160, 120, 40.0 + 2.5 * i, 8.0 + i % 5, 100u + i);
        (i < 4 ? train : test).push_back({s.bgr, s.boundary});
    }
    PixelLaserConfig config;
    config.search.columns = 0;  // every column: the most buffers a frame can touch
    PixelLaserScanner scanner(train_pixellaser(train, config, 1), cam);

    const int frames = soak_frames();
    const int warm_up = frames / 10;
    double after_warm_up = 0.0, peak = 0.0;
    std::size_t beams = 0;
    for (int k = 0; k < frames; ++k) {
        const auto& frame = test[static_cast<std::size_t>(k) % test.size()];
        beams += scanner.scan(frame.bgr, 0.1 * k).scan.size();
        if (k + 1 == warm_up) after_warm_up = resident_bytes();
        if (k + 1 > warm_up && (k + 1) % 100 == 0) peak = std::max(peak, resident_bytes());
    }
    EXPECT_EQ(beams, static_cast<std::size_t>(frames) * 160u);
    RecordProperty("frames", frames);
    RecordProperty("resident_after_warm_up_kb", static_cast<int>(after_warm_up / 1024));
    RecordProperty("resident_peak_kb", static_cast<int>(peak / 1024));
    if (kSanitized) GTEST_SKIP() << "resident memory is not measured under AddressSanitizer";
    ASSERT_GT(after_warm_up, 0.0);
    EXPECT_LE(peak, after_warm_up * 1.01)
        << "resident memory grew from " << after_warm_up / 1024 << " kB after " << warm_up
        << " frames to " << peak / 1024 << " kB over " << frames << " frames";
}

}  // namespace
}  // namespace monoscan::pipeline

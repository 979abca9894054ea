// io/scan_service and io/scanner_setup: the file-backed scanner the ROS node uses is exactly
// the library's PixelLaserScanner set up as `monoscan scan` sets it up; its errors name the
// file; the one-scan local grid marks hits and clears in front.

#include "io/scan_service.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "../segment/synthetic_scene.hpp"
#include "core/error.hpp"
#include "io/model_file.hpp"
#include "io/pixellaser_model.hpp"
#include "io/scanner_setup.hpp"
#include "io_test_util.hpp"
#include "pipeline/pixellaser.hpp"

namespace monoscan::io {
namespace {

/// A model trained on two synthetic scenes, written to `path`; the model itself.
pipeline::PixelLaserModel trained_model(const std::filesystem::path& path) {
    std::vector<pipeline::LabelledFrame> frames;
    for (int i = 0; i < 2; ++i) {
        const auto s = monoscan::testing::make_scene(160, 120, 45.0 + 4 * i, 8.0 + i, 11 + i);
        frames.push_back({s.bgr, s.boundary});
    }
    pipeline::PixelLaserModel model = pipeline::train_pixellaser(frames, {}, 3);
    model.image_width = 160;
    model.image_height = 120;
    write_model_file(path, to_model_file(model, "synthetic", "0:2", 2));
    return model;
}

TEST(FileScanner, ScansExactlyAsTheLibrarysScannerSetUpForScan) {
    const auto dir = testing::scratch_dir();
    const pipeline::PixelLaserModel model = trained_model(dir / "model.yaml");
    FileScanner::Settings s;
    s.model = dir / "model.yaml";
    s.camera = monoscan::testing::scene_camera();
    s.camera_source = "camera.yaml";
    s.columns = 21;
    s.range_min_m = 0.1;
    s.range_max_m = 4.0;
    FileScanner scanner(s);
    // The reference: the model as read back, with scan's beam count and limits, by hand.
    pipeline::PixelLaserModel by_hand = load_pixellaser_model(dir / "model.yaml");
    by_hand.config.search.columns = 21;
    by_hand.config.scan.range_min_m = 0.1;
    by_hand.config.scan.range_max_m = 4.0;
    pipeline::PixelLaserScanner reference(by_hand, monoscan::testing::scene_camera());
    for (int k = 0; k < 3; ++k) {
        const auto scene = monoscan::testing::make_scene(160, 120, 50.0 + 3 * k, 9.0, 40 + k);
        const RangeScan& a = scanner.scan(scene.bgr, 2.5 + k);
        const RangeScan& b = reference.scan(scene.bgr, 2.5 + k).scan;
        ASSERT_EQ(a.size(), 21u);
        EXPECT_DOUBLE_EQ(a.stamp, 2.5 + k);
        EXPECT_DOUBLE_EQ(a.angle_min, b.angle_min);
        EXPECT_DOUBLE_EQ(a.range_max, 4.0);
        for (std::size_t i = 0; i < a.size(); ++i) {
            if (std::isnan(b.ranges[i]))
                EXPECT_TRUE(std::isnan(a.ranges[i]));
            else
                EXPECT_EQ(a.ranges[i], b.ranges[i]) << k << " " << i;
        }
    }
    // A new mounting makes the scanner again: a camera mounted higher sees the same rows
    // further away.
    const auto scene = monoscan::testing::make_scene(160, 120, 50.0, 9.0, 40);
    const RangeScan low = scanner.scan(scene.bgr, 0.0);
    CameraMounting higher = monoscan::testing::scene_camera().mounting;
    higher.height_m = 0.45;
    scanner.set_mounting(higher);
    EXPECT_DOUBLE_EQ(scanner.camera().mounting.height_m, 0.45);
    const RangeScan& high = scanner.scan(scene.bgr, 0.0);
    int compared = 0;
    for (std::size_t i = 0; i < low.size(); ++i)
        if (std::isfinite(low.ranges[i]) && std::isfinite(high.ranges[i])) {
            EXPECT_NEAR(high.ranges[i] / low.ranges[i], 1.5, 0.05) << i;
            ++compared;
        }
    EXPECT_GT(compared, 0);
}

TEST(FileScanner, ErrorsNameTheModelOrTheCameraFile) {
    const auto dir = testing::scratch_dir();
    trained_model(dir / "model.yaml");
    FileScanner::Settings s;
    s.model = dir / "model.yaml";
    s.camera = monoscan::testing::scene_camera();
    s.camera.width = 320;
    s.camera.cx = 159.5;
    s.camera_source = "cam.yaml";
    try {
        FileScanner scanner(s);
        ADD_FAILURE() << "a 160x120 model on a 320x120 camera was taken";
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), (dir / "model.yaml").string());
        EXPECT_NE(std::string(e.what()).find("trained on 160x120"), std::string::npos);
    }
    s.camera = monoscan::testing::scene_camera();
    s.camera.mounting.pitch_rad = -1.2;  // looks at the sky: no floor rows
    try {
        FileScanner scanner(s);
        ADD_FAILURE() << "a camera that sees no floor was taken";
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), "cam.yaml");
    }
    s.model = dir / "missing.yaml";
    EXPECT_THROW(FileScanner{s}, Error);
}

TEST(LocalGrid, OneScanMarksItsHitsAndClearsInFront) {
    RangeScan s;
    s.angle_min = -0.1;
    s.angle_increment = 0.01;
    s.range_max = 3.0;
    s.ranges.assign(21, 2.0f);
    s.sigmas.assign(21, 0.01f);
    const LocalGrid g = local_grid(s, 0.05);
    ASSERT_EQ(g.cells.size(), static_cast<std::size_t>(g.width) * g.height);
    EXPECT_LE(g.origin_x_m, -3.0);
    EXPECT_GE(g.origin_x_m + g.width * 0.05, 3.0);
    const auto at = [&](double x, double y) {
        const int cx = static_cast<int>(std::floor((x - g.origin_x_m) / 0.05));
        const int cy = static_cast<int>(std::floor((y - g.origin_y_m) / 0.05));
        return static_cast<int>(g.cells[static_cast<std::size_t>(cy) * g.width + cx]);
    };
    EXPECT_GT(at(2.02, 0.0), 50);  // the obstacle
    EXPECT_GE(at(1.0, 0.0), 0);    // seen free
    EXPECT_LT(at(1.0, 0.0), 50);
    EXPECT_EQ(at(-1.0, 0.0), -1);  // behind: never observed
    EXPECT_EQ(at(1.0, 1.5), -1);   // outside the field of view
    EXPECT_THROW(local_grid(s, 0.0), std::invalid_argument);
    s.range_max = 1e6;  // a grid far past the memory limit
    EXPECT_THROW(local_grid(s, 0.05), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::io

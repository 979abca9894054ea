#include "pipeline/pixellaser.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

#include "../segment/synthetic_scene.hpp"

namespace monoscan::pipeline {
namespace {

CameraModel small_camera() {
    CameraModel cam;
    cam.width = 160;
    cam.height = 120;
    cam.fx = cam.fy = 130.0;
    cam.cx = 79.5;
    cam.cy = 59.5;
    cam.mounting.height_m = 0.3;
    cam.mounting.pitch_rad = 0.35;
    return cam;
}

std::vector<LabelledFrame> frames(unsigned first_seed, int count) {
    std::vector<LabelledFrame> out;
    for (int i = 0; i < count; ++i) {
        const auto s = testing::make_scene(160, 120, 45.0 + 4 * i, 8.0 + i, first_seed + i);
        out.push_back({s.bgr, s.boundary});
    }
    return out;
}

TEST(PixelLaser, TrainingSamplesFollowSection21) {
    const auto f = frames(1, 2);
    const auto patches = sample_training_patches(160, 120, f[0].boundary_row, 20, 32, 9);
    int trav = 0, untrav = 0;
    for (const PatchSample& p : patches) {
        EXPECT_GE(p.x, 0);
        EXPECT_LE(p.x + 20, 160);
        EXPECT_GE(p.y, 0);
        EXPECT_LE(p.y + 20, 120);
        ++(p.traversable ? trav : untrav);
        if (p.x == 0 || p.x == 140) continue;  // clamped at the image border: column unknown
        const float b = f[0].boundary_row[p.x + 10];
        // Untraversable patches lie entirely above the boundary, traversable ones below it.
        if (p.traversable) {
            EXPECT_GT(p.y, b);
        } else {
            EXPECT_LE(p.y + 19, b);
        }
    }
    EXPECT_EQ(trav, 64);  // 32 immediately below + 32 further below
    EXPECT_EQ(untrav, 64);
    // Deterministic for a seed.
    const auto again = sample_training_patches(160, 120, f[0].boundary_row, 20, 32, 9);
    ASSERT_EQ(again.size(), patches.size());
    EXPECT_EQ(again[5].y, patches[5].y);

    const PixelLaserModel model = train_pixellaser(f, PixelLaserConfig{}, 3);
    EXPECT_EQ(model.dims, 6);
    EXPECT_EQ(model.traversable.size(), 2u * 64u * 6u);
    EXPECT_EQ(model.untraversable.size(), 2u * 64u * 6u);
    EXPECT_TRUE(model.standardization.has_value());
}

TEST(PixelLaser, EndToEndOnSyntheticFrames) {
    const CameraModel cam = small_camera();
    PixelLaserConfig config;
    config.search.columns = 0;  // every column
    config.scan.range_max_m = 10.0;
    const PixelLaserModel model = train_pixellaser(frames(10, 3), config, 1);
    PixelLaserScanner scanner(model, cam);
    const auto test = testing::make_scene(160, 120, 52.0, 12.0, 99);
    const auto& result = scanner.scan(test.bgr, 4.0);
    ASSERT_EQ(result.scan.size(), 160u);
    ASSERT_EQ(result.boundary.size(), 160u);
    double err = 0.0;
    for (std::size_t i = 0; i < result.boundary.size(); ++i) {
        const int c = result.boundary.columns[i];
        err += std::abs(result.boundary.rows[i] - test.boundary[c]);
        const double expected = scan::boundary_range(cam, c, test.boundary[c]);
        EXPECT_NEAR(result.scan.ranges[i], expected, 0.05 * expected) << "beam " << i;
    }
    EXPECT_LT(err / 160.0, 1.0);
    EXPECT_DOUBLE_EQ(result.scan.stamp, 4.0);
    // Patch scores of the current frame: floor at the bottom, wall at the top.
    EXPECT_TRUE(scanner.patch_traversable(70, 100));
    EXPECT_FALSE(scanner.patch_traversable(70, 0));
    EXPECT_THROW(scanner.patch_score(150, 0), std::invalid_argument);

    // Second frame reuses the scanner; 32 columns by default.
    PixelLaserScanner coarse(train_pixellaser(frames(10, 3), PixelLaserConfig{}, 1), cam);
    const auto& r32 = coarse.scan(test.bgr, 5.0);
    EXPECT_EQ(r32.scan.size(), 32u);
    const std::vector<float> rows32 = r32.boundary.rows;
    // The scan prepares features on its columns' strips only; a patch elsewhere (left edge 3)
    // falls back to the whole frame and scores as a freshly prepared extractor does.
    const PixelLaserModel m32 = train_pixellaser(frames(10, 3), PixelLaserConfig{}, 1);
    features::PatchFeatureExtractor ex(m32.config.features);
    ex.prepare(test.bgr);
    std::vector<float> f(static_cast<std::size_t>(m32.dims));
    ex.compute(3, 50, 20, f.data());
    const classify::KnnRatioClassifier clf(m32.traversable, m32.untraversable, m32.dims,
                                           m32.config.knn, *m32.standardization);
    EXPECT_DOUBLE_EQ(coarse.patch_score(3, 50), clf.score(f.data()));
    // ... and the next scan is unchanged by that.
    const auto& again = coarse.scan(test.bgr, 6.0);
    for (std::size_t i = 0; i < rows32.size(); ++i) {
        if (!std::isnan(rows32[i])) {
            EXPECT_EQ(again.boundary.rows[i], rows32[i]);
        }
    }
}

TEST(PixelLaser, FeatureStudyRanksSinglesAndPairs) {
    const FeatureStudy study = feature_study(frames(20, 1), frames(30, 1), PixelLaserConfig{}, 1);
    EXPECT_EQ(study.singles.size(), 30u);
    EXPECT_EQ(study.pairs.size(), 435u);
    EXPECT_EQ(study.test_patches, 128u);
    EXPECT_GT(study.singles.front().accuracy, 0.9);  // the two textures differ in colour
    EXPECT_GE(study.singles.front().accuracy, study.singles.back().accuracy);
    EXPECT_GE(study.pairs.front().accuracy, study.pairs.back().accuracy);
    // Forward selection: each step adds one new feature and strictly raises the accuracy.
    double previous = study.pairs.front().accuracy;
    for (std::size_t k = 0; k < study.forward.size(); ++k) {
        const auto& set = study.forward[k].features;
        EXPECT_EQ(set.size(), k + 3);
        EXPECT_EQ(std::set<features::Feature>(set.begin(), set.end()).size(), set.size());
        EXPECT_GT(study.forward[k].accuracy, previous);
        previous = study.forward[k].accuracy;
    }
    EXPECT_LE(study.forward.size(), FeatureStudy::kMaxForwardFeatures - 2u);
}

TEST(PixelLaser, BadInputIsRejected) {
    const PixelLaserConfig config;
    // One class empty: no frame has a known boundary.
    auto no_boundary = frames(40, 1);
    std::fill(no_boundary[0].boundary_row.begin(), no_boundary[0].boundary_row.end(),
              std::numeric_limits<float>::quiet_NaN());
    EXPECT_THROW(train_pixellaser(no_boundary, config, 1), std::invalid_argument);
    // Mask / boundary of the wrong size.
    auto wrong = frames(41, 1);
    wrong[0].boundary_row.pop_back();
    EXPECT_THROW(train_pixellaser(wrong, config, 1), std::invalid_argument);
    EXPECT_THROW(train_pixellaser({}, config, 1), std::invalid_argument);

    const PixelLaserModel model = train_pixellaser(frames(42, 1), config, 1);
    // A model whose samples come from another feature set.
    PixelLaserModel other = model;
    other.config.features = features::FeatureSet::parse("red_mean,green_mean");
    EXPECT_THROW(PixelLaserScanner(other, small_camera()), std::invalid_argument);
    // A camera whose horizon leaves no floor in the image.
    CameraModel up = small_camera();
    up.mounting.pitch_rad = -0.8;
    EXPECT_THROW(PixelLaserScanner(model, up), std::invalid_argument);
    // A camera of another size than the training frames.
    CameraModel big = small_camera();
    big.width = 320;
    big.cx = 159.5;
    EXPECT_THROW(PixelLaserScanner(model, big), std::invalid_argument);
    // An image of the wrong size.
    PixelLaserScanner scanner(model, small_camera());
    EXPECT_THROW(scanner.scan(cv::Mat(60, 80, CV_8UC3), 0.0), std::invalid_argument);
    EXPECT_THROW(scanner.patch_score(0, 0), std::invalid_argument);  // before scan()
    PixelLaserConfig bad;
    bad.patches_per_group = 0;
    EXPECT_THROW(bad.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::pipeline

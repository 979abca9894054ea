#include "camera/calibration.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <string>

#include <opencv2/imgcodecs.hpp>

namespace monoscan::camera {
namespace {

std::vector<cv::Mat> opencv_left(std::size_t max_views) {
    const std::filesystem::path dir =
        std::filesystem::path(MONOSCAN_SHARED_DATA) / "calib/opencv-left";
    std::vector<cv::Mat> images;
    for (int i : {1, 2, 3, 4, 5, 6, 7, 8, 9, 11, 12, 13, 14}) {
        if (images.size() >= max_views) break;
        char name[32];
        std::snprintf(name, sizeof name, "left%02d.jpg", i);
        cv::Mat image = cv::imread((dir / name).string(), cv::IMREAD_GRAYSCALE);
        if (image.empty()) return {};
        images.push_back(image);
    }
    return images;
}

// OpenCV's own result on these 13 views: fx = fy = 535.916, cx = 342.283, cy = 235.571,
// rms 0.393 px.
TEST(Calibration, MatchesOpenCvReferenceOnOpenCvLeft) {
    const auto images = opencv_left(13);  // about 1.5 s, even under ASan
    if (images.empty()) GTEST_SKIP() << "no calib/opencv-left";
    const auto start = std::chrono::steady_clock::now();
    const CalibrationResult result = calibrate(images, {9, 6, 0.025});
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ASSERT_TRUE(result.ok) << result.reason;
    EXPECT_EQ(result.used_views(), static_cast<int>(images.size()));
    const double tol_f = 0.005, tol_c = 2.0;
    EXPECT_NEAR(result.camera.fx, 535.916, tol_f * 535.916);
    EXPECT_NEAR(result.camera.fy, 535.916, tol_f * 535.916);
    EXPECT_NEAR(result.camera.cx, 342.283, tol_c);
    EXPECT_NEAR(result.camera.cy, 235.571, tol_c);
    EXPECT_LE(result.rms_px, 0.45);
    for (const auto& v : result.views) EXPECT_GT(v.rms_px, 0.0);
    std::printf("opencv-left (%zu views): fx %.3f fy %.3f cx %.3f cy %.3f rms %.3f px, %.1f s\n",
                images.size(), result.camera.fx, result.camera.fy, result.camera.cx,
                result.camera.cy, result.rms_px, seconds);
}

TEST(Calibration, WrongBoardSizeIsAClearFailure) {
    auto images = opencv_left(3);
    if (images.empty()) GTEST_SKIP() << "no calib/opencv-left";
    const CalibrationResult result = calibrate(images, {7, 5, 0.025});
    EXPECT_FALSE(result.ok);
    EXPECT_NE(result.reason.find("7x5"), std::string::npos) << result.reason;
    for (const auto& v : result.views) EXPECT_EQ(v.status, ViewStatus::kBoardNotFound);
}

TEST(Calibration, FlagsViewsWithoutABoardAndTooFewViews) {
    auto images = opencv_left(2);
    if (images.empty()) GTEST_SKIP() << "no calib/opencv-left";
    images.push_back(cv::Mat(480, 640, CV_8UC1, cv::Scalar(128)));  // no board
    images.push_back(cv::Mat(100, 100, CV_8UC1, cv::Scalar(128)));  // other size
    const CalibrationResult result = calibrate(images, {9, 6, 0.025});
    EXPECT_FALSE(result.ok);  // 2 boards < min_views 3
    ASSERT_EQ(result.views.size(), 4u);
    EXPECT_EQ(result.views[0].corners.size(), 54u);
    EXPECT_EQ(result.views[2].status, ViewStatus::kBoardNotFound);
    EXPECT_EQ(result.views[3].status, ViewStatus::kSizeMismatch);
}

TEST(Calibration, RejectsImpossibleSpecs) {
    EXPECT_THROW(calibrate({}, {1, 6, 0.025}), std::invalid_argument);
    EXPECT_THROW(calibrate({}, {9, 6, -1.0}), std::invalid_argument);
    CalibrationConfig cfg;
    cfg.outlier_factor = 0.5;
    EXPECT_THROW(calibrate({}, {9, 6, 0.025}, cfg), std::invalid_argument);
    EXPECT_FALSE(calibrate({}, {9, 6, 0.025}).ok);
}

TEST(Calibration, ObjectPointsFollowOpenCvOrder) {
    const auto pts = ChessboardSpec{4, 3, 0.5}.object_points();
    ASSERT_EQ(pts.size(), 12u);
    EXPECT_FLOAT_EQ(pts[1].x, 0.5f);
    EXPECT_FLOAT_EQ(pts[4].y, 0.5f);
    EXPECT_FLOAT_EQ(pts[11].x, 1.5f);
}

}  // namespace
}  // namespace monoscan::camera

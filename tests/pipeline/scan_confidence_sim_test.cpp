// The per-scan confidence on the simulator's frames (docs/robustness.md, "Per-scan
// confidence"): a model trained on the built-in lab world, scanned on clean frames and on the
// same frames degraded as the issue lists them (blackout, lens cap, heavy blur, overexposure, a
// 10 degree pitch error in the camera file). Each degraded frame must fall under the threshold
// and then claim no free space ("inf"); the clean frames must stay above it. The figures are
// printed (and recorded as test properties) for the docs.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "drive/camera_scans.hpp"
#include "io/world_yaml.hpp"
#include "pipeline/motion_agreement.hpp"
#include "pipeline/pixellaser.hpp"
#include "pipeline/scan_confidence.hpp"
#include "sim/builtin_worlds.hpp"
#include "sim/renderer.hpp"
#include "sim/trajectory.hpp"

namespace monoscan::pipeline {
namespace {

// What a condition must show.
enum class Expect {
    kTrusted,   // clean: every frame at or above the threshold
    kFlagged,   // degraded: every frame under it, and no "inf" beam left
    kShorter,   // a camera file pitched down from the truth: the frame is fine, the ranges are
                // shorter than the truth, so no more free space is claimed than the clean scan's
    kReported,  // figures only (mild blur)
};

struct Condition {
    std::string name;
    std::function<cv::Mat(const cv::Mat&)> degrade;  // the frame as the camera delivers it
    Expect expect = Expect::kFlagged;
    double pitch_error_deg = 0.0;  // the camera file's pitch minus the true one
};

cv::Mat blurred(const cv::Mat& m, double sigma_px) {
    cv::Mat out;
    cv::GaussianBlur(m, out, cv::Size(), sigma_px);
    return out;
}

struct Figures {
    double mean = 0.0, min = 1.0, max = 0.0;
    double decided = 0.0, margin = 0.0, familiar = 0.0;  // means of the three terms
    double inf_share_raw = 0.0;                          // of beams, before withholding
    double inf_share = 0.0;                              // after
};

TEST(ScanConfidenceSim, DegradedLabFramesFallUnderTheThresholdAndClaimNoFreeSpace) {
    const auto yaml = sim::builtin_world_yaml("lab");
    ASSERT_TRUE(yaml);
    const sim::World world = io::parse_world(*yaml, "lab");
    const CameraModel camera = drive::scaled_camera(world.camera, 320, 240);
    const sim::Renderer renderer(world, camera, world.render);
    const std::vector<Pose2> poses =
        sim::wander_trajectory(renderer.scene(), world.start, sim::TrajectoryConfig{}, 60, 5);
    std::vector<LabelledFrame> train;
    std::vector<cv::Mat> test;
    std::vector<Pose2> test_poses;
    for (std::size_t i = 0; i < poses.size(); i += 5) {
        const sim::RenderedFrame f = renderer.render(poses[i], 0.1 * static_cast<double>(i), i);
        if ((i / 5) % 2 == 0)
            train.push_back({f.image, f.boundary_row});
        else
            test.push_back(f.image), test_poses.push_back(poses[i]);
    }
    const PixelLaserModel model = train_pixellaser(train, PixelLaserConfig{}, 1);
    const ScanConfidenceMeter meter(model, camera);
    const double threshold = meter.config().min_confidence;

    const auto same = [](const cv::Mat& m) { return m.clone(); };
    const std::vector<Condition> conditions = {
        {"clean", same, Expect::kTrusted},
        {"blackout", [](const cv::Mat& m) { return cv::Mat(m.size(), m.type(), cv::Scalar(0)); }},
        {"lens cap",  // a dark frame with the sensor's read noise
         [](const cv::Mat& m) {
             cv::Mat noise(m.size(), CV_32FC3);
             cv::RNG rng(7);
             rng.fill(noise, cv::RNG::NORMAL, cv::Scalar::all(4.0), cv::Scalar::all(2.0));
             cv::Mat out;
             noise.convertTo(out, CV_8UC3);
             return out;
         }},
        {"blur 0.5 px", [](const cv::Mat& m) { return blurred(m, 0.5); }, Expect::kReported},
        {"blur 1 px", [](const cv::Mat& m) { return blurred(m, 1.0); }, Expect::kReported},
        {"blur 2 px", [](const cv::Mat& m) { return blurred(m, 2.0); }, Expect::kReported},
        {"blur 3 px", [](const cv::Mat& m) { return blurred(m, 3.0); }, Expect::kReported},
        // sigma 6 px at 320 x 240 (12 px at 640 x 480)
        {"heavy blur 6 px", [](const cv::Mat& m) { return blurred(m, 6.0); }},
        {"overexposure",  // 4x the exposure, clipped
         [](const cv::Mat& m) {
             cv::Mat out;
             m.convertTo(out, CV_8UC3, 4.0);
             return out;
         }},
        {"pitch +10 deg", same, Expect::kShorter, 10.0},
        {"pitch -10 deg", same, Expect::kFlagged, -10.0},
    };
    double assess_ms = 0.0;  // the cost of the confidence, for the docs
    int assessed = 0;
    std::vector<RangeScan> clean_scans;  // the clean condition's, per test frame
    double clean_inf_share = 0.0;
    std::printf("%-16s %6s %6s %6s %8s %8s %8s %8s %9s\n", "condition", "mean", "min", "max",
                "decided", "margin", "familiar", "inf raw", "inf after");
    for (const Condition& c : conditions) {
        CameraModel believed = camera;
        believed.mounting.pitch_rad += c.pitch_error_deg * std::numbers::pi / 180.0;
        PixelLaserScanner scanner(model, believed);
        Figures f;
        std::size_t beams = 0, inf_raw = 0, inf_after = 0, longer = 0, finite = 0;
        std::vector<RangeScan> run;  // as scanned, for the check against the motion
        for (std::size_t k = 0; k < test.size(); ++k) {
            const auto& result = scanner.scan(c.degrade(test[k]), 0.0);
            const auto t0 = std::chrono::steady_clock::now();
            const ScanConfidence sc = meter.assess(scanner, result);
            assess_ms +=
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                    .count();
            ++assessed;
            const double conf = sc.confidence;
            const auto n = static_cast<double>(test.size());
            f.decided += sc.decided / n;
            f.margin += sc.margin / n;
            f.familiar += sc.familiar / n;
            RangeScan scan = result.scan;
            run.push_back(scan);
            for (const float r : scan.ranges) inf_raw += r == INFINITY;
            withhold_unseen_free_space(scan, conf, threshold);
            for (const float r : scan.ranges) inf_after += r == INFINITY;
            if (c.expect == Expect::kTrusted) clean_scans.push_back(scan);
            if (c.expect == Expect::kShorter) {
                const RangeScan& truth = clean_scans.at(k);
                for (std::size_t b = 0; b < scan.size(); ++b) {
                    if (!scan.is_hit(b)) continue;
                    ++finite;
                    // 5 cm or 5 %: a boundary row that snapped to another edge
                    longer += truth.is_hit(b) && scan.ranges[b] > 1.05f * truth.ranges[b] + 0.05f;
                }
            }
            beams += scan.size();
            f.mean += conf / static_cast<double>(test.size());
            f.min = std::min(f.min, conf);
            f.max = std::max(f.max, conf);
        }
        const MotionAgreement motion = motion_agreement(run, test_poses);
        std::printf("%-16s motion: %d pairs, disagreement %.3f\n", c.name.c_str(), motion.pairs,
                    motion.disagreement);
        f.inf_share_raw = static_cast<double>(inf_raw) / static_cast<double>(beams);
        f.inf_share = static_cast<double>(inf_after) / static_cast<double>(beams);
        std::printf("%-16s %6.3f %6.3f %6.3f %8.3f %8.3f %8.3f %8.3f %9.3f\n", c.name.c_str(),
                    f.mean, f.min, f.max, f.decided, f.margin, f.familiar, f.inf_share_raw,
                    f.inf_share);
        RecordProperty(c.name + " mean", std::to_string(f.mean));
        switch (c.expect) {
            case Expect::kTrusted:
                EXPECT_GE(f.min, threshold) << "a clean frame was not trusted";
                // Six frames, mostly free beams: too few pairs for a verdict (docs/robustness.md
                // has the runs of scripts/degraded-frames), but never a false alarm.
                EXPECT_FALSE(motion.disagrees({})) << motion.disagreement;
                clean_inf_share = f.inf_share;
                break;
            case Expect::kFlagged:
                EXPECT_LT(f.max, threshold) << c.name << ": a degraded frame was trusted";
                EXPECT_EQ(f.inf_share, 0.0) << c.name << ": a degraded frame claimed free space";
                break;
            case Expect::kShorter:
                // Each frame looks fine; the run does not follow the motion (motion_agreement).
                EXPECT_TRUE(motion.disagrees({})) << c.name << ": " << motion.disagreement;
                EXPECT_LE(f.inf_share, clean_inf_share) << c.name;
                EXPECT_GT(finite, 0u);
                EXPECT_LE(longer, finite / 20) << c.name << ": ranges longer than the truth";
                break;
            case Expect::kReported:
                break;
        }
    }
    std::printf("confidence: %.2f ms per frame (mean of %d, 320 x 240, 32 beams)\n",
                assess_ms / assessed, assessed);
}

}  // namespace
}  // namespace monoscan::pipeline

#include "pipeline/motion_agreement.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace monoscan::pipeline {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// A scan from inside the room [0, 6] x [0, 4] m, ray cast exactly: `beams` beams from
// angle_min in steps of angle_increment.
RangeScan room_scan(const Pose2& pose, int beams = 61, double angle_min = 30.0 * kDeg,
                    double increment = -1.0 * kDeg) {
    RangeScan s;
    s.angle_min = angle_min;
    s.angle_increment = increment;
    s.range_min = 0.05;
    s.range_max = 10.0;
    for (int i = 0; i < beams; ++i) {
        const double a = pose.theta + s.angle(static_cast<std::size_t>(i));
        const double dx = std::cos(a), dy = std::sin(a);
        double t = INFINITY;
        if (dx > 1e-12) t = std::min(t, (6.0 - pose.x) / dx);
        if (dx < -1e-12) t = std::min(t, -pose.x / dx);
        if (dy > 1e-12) t = std::min(t, (4.0 - pose.y) / dy);
        if (dy < -1e-12) t = std::min(t, -pose.y / dy);
        s.ranges.push_back(static_cast<float>(t));
    }
    return s;
}

struct PosedRun {
    std::vector<RangeScan> scans;
    std::vector<Pose2> poses;
};

// Straight down the room and back along a curve, 0.1 m a step.
PosedRun drive(const std::function<float(float)>& seen = [](float r) { return r; }) {
    PosedRun run;
    for (int k = 0; k < 30; ++k) {
        const Pose2 pose(1.0 + 0.1 * k, 2.0 + 0.02 * k, 0.01 * k);
        RangeScan s = room_scan(pose);
        for (float& r : s.ranges) r = seen(r);
        run.scans.push_back(s);
        run.poses.push_back(pose);
    }
    return run;
}

// A camera file pitched `error` down from the truth, for a camera `h` m above the floor: a
// floor point at r is seen at depression atan(h / r), and read as h / tan(atan(h / r) + error).
float pitched_down(float r, double error = 10.0 * kDeg, double h = 0.5) {
    return static_cast<float>(h / std::tan(std::atan(h / r) + error));
}

TEST(MotionAgreement, TrueScansAgreeWithTheirPoses) {
    const PosedRun run = drive();
    const MotionAgreement m = motion_agreement(run.scans, run.poses);
    EXPECT_GE(m.pairs, 20);
    EXPECT_LT(m.disagreement, 1e-3);
    EXPECT_FALSE(m.disagrees({}));
}

// The 10 deg and more are flagged; 5 deg (0.10 here) disagrees less than the limit.
TEST(MotionAgreement, RangesOfACameraFilePitchedDownDisagree) {
    double previous = 0.0;
    for (const double error_deg : {5.0, 10.0, 20.0}) {
        const PosedRun run = drive([&](float r) { return pitched_down(r, error_deg * kDeg); });
        const MotionAgreement m = motion_agreement(run.scans, run.poses);
        EXPECT_GE(m.pairs, 20) << error_deg;
        EXPECT_GT(m.disagreement, previous) << error_deg;
        EXPECT_EQ(m.disagrees({}), error_deg >= 10.0) << error_deg << " deg: " << m.disagreement;
        previous = m.disagreement;
    }
}

// A wrong camera height scales every range by the same factor s; a move of t toward a wall at
// r then disagrees by only |1 - s| t / r: it grows with the error but stays under the limit.
TEST(MotionAgreement, AUniformScaleDisagreesLittle) {
    double previous = 0.0;
    for (const float s : {0.95f, 0.8f, 0.6f}) {
        const PosedRun run = drive([&](float r) { return s * r; });
        const MotionAgreement m = motion_agreement(run.scans, run.poses);
        EXPECT_GT(m.disagreement, previous) << s;
        EXPECT_FALSE(m.disagrees({})) << s << ": " << m.disagreement;
        previous = m.disagreement;
    }
}

TEST(MotionAgreement, TurningOnTheSpotGivesNoVerdict) {
    PosedRun run;
    for (int k = 0; k < 20; ++k) {
        const Pose2 pose(3.0, 2.0, 0.1 * k);
        run.scans.push_back(room_scan(pose));
        run.poses.push_back(pose);
    }
    const MotionAgreement m = motion_agreement(run.scans, run.poses);
    EXPECT_EQ(m.pairs, 0);
    EXPECT_TRUE(std::isnan(m.disagreement));
    EXPECT_FALSE(m.has_verdict({}));
    EXPECT_FALSE(m.disagrees({}));
}

// A robot that stands still for 100,000 scans, then drives: one pass, not a search per scan
// (a quadratic search would take minutes here).
TEST(MotionAgreement, ALongStopCostsOnePass) {
    PosedRun run;
    const RangeScan still = room_scan(Pose2(1.0, 2.0, 0.0));
    run.scans.assign(100000, still);
    run.poses.assign(100000, Pose2(1.0, 2.0, 0.0));
    for (int k = 1; k <= 10; ++k) {
        const Pose2 pose(1.0 + 0.1 * k, 2.0, 0.0);
        run.scans.push_back(room_scan(pose));
        run.poses.push_back(pose);
    }
    const MotionAgreement m = motion_agreement(run.scans, run.poses);
    EXPECT_GE(m.pairs, 3);
    EXPECT_LT(m.disagreement, 1e-3);
}

TEST(MotionAgreement, FreeAndUnknownBeamsAreNotMeasured) {
    PosedRun run = drive();
    for (RangeScan& s : run.scans)
        for (std::size_t b = 0; b < s.size(); ++b)
            s.ranges[b] = b % 2 == 0 ? INFINITY : std::numeric_limits<float>::quiet_NaN();
    EXPECT_EQ(motion_agreement(run.scans, run.poses).pairs, 0);
}

// The figure depends on the poses relative to each other only.
TEST(MotionAgreement, MovingTheWholeRunChangesNothing) {
    const PosedRun run = drive([](float r) { return 0.7f * r; });
    std::vector<Pose2> moved;
    const Pose2 T(5.0, -3.0, 2.0);
    for (const Pose2& p : run.poses) moved.push_back(T * p);
    const MotionAgreement a = motion_agreement(run.scans, run.poses);
    const MotionAgreement b = motion_agreement(run.scans, moved);
    EXPECT_EQ(a.pairs, b.pairs);
    EXPECT_NEAR(a.disagreement, b.disagreement, 1e-9);
}

TEST(MotionAgreement, FullCircleScansFromZeroToTwoPi) {
    PosedRun run;
    for (int k = 0; k < 20; ++k) {
        const Pose2 pose(1.5 + 0.1 * k, 2.0, 0.0);
        run.scans.push_back(room_scan(pose, 360, 0.0, 1.0 * kDeg));
        run.poses.push_back(pose);
    }
    const MotionAgreement m = motion_agreement(run.scans, run.poses);
    EXPECT_GE(m.pairs, 10);
    EXPECT_LT(m.disagreement, 0.02);  // nearest-beam rounding at 1 degree only
}

TEST(MotionAgreement, BadInputIsRefused) {
    const PosedRun run = drive();
    EXPECT_THROW(motion_agreement(run.scans, std::span(run.poses).first(3)), std::invalid_argument);
    MotionAgreementConfig c;
    c.min_move_m = 0.0;
    EXPECT_THROW(motion_agreement(run.scans, run.poses, c), std::invalid_argument);
    c = {};
    c.max_disagreement = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(c.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace monoscan::pipeline

#include "slam/manhattan_heading.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "slam/wall_run_metrics.hpp"

namespace monoscan::slam {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
using segment::WallSegment;

// The paper's step 7 literally: the whole mean deviation is applied.
ManhattanConfig full_gain() {
    ManhattanConfig c;
    c.gain = 1.0;
    return c;
}

// A wall of the world (a -> b) as the robot at T_world_robot sees it.
WallSegment seen(const Pose2& T_world_robot, Eigen::Vector2d a, Eigen::Vector2d b) {
    const Pose2 inv = T_world_robot.inverse();
    WallSegment s;
    s.a = inv * a;
    s.b = inv * b;
    s.points = 20;
    return s;
}

TEST(AxisDeviation, IsPeriodicInAQuarterTurnAndBounded) {
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-10, 10);
    for (int k = 0; k < 200; ++k) {
        const double a = u(rng), axis = u(rng) / 10;
        const double d = axis_deviation(a, axis);
        EXPECT_GE(d, -std::numbers::pi / 4);
        EXPECT_LT(d, std::numbers::pi / 4);
        EXPECT_NEAR(axis_deviation(a + std::numbers::pi / 2, axis), d, 1e-9);
        EXPECT_NEAR(axis_deviation(a + std::numbers::pi, axis), d, 1e-9);
    }
    EXPECT_NEAR(axis_deviation(3 * kDeg, 0), 3 * kDeg, 1e-12);
    EXPECT_NEAR(axis_deviation(93 * kDeg, 0), 3 * kDeg, 1e-12);
    EXPECT_NEAR(axis_deviation(-88 * kDeg, 0), 2 * kDeg, 1e-12);
}

TEST(ManhattanCorrection, UndoesAHeadingErrorFromAxisWalls) {
    const Pose2 truth(2, 1, 30 * kDeg);
    const std::vector<WallSegment> walls = {seen(truth, {0, 3}, {4, 3}),
                                            seen(truth, {4, 0}, {4, 3})};
    for (double error_deg : {-6.0, -1.0, 0.5, 4.0}) {
        const Pose2 estimate(2, 1, truth.theta + error_deg * kDeg);
        const HeadingCorrection c = manhattan_correction(0.0, estimate, walls, full_gain());
        ASSERT_TRUE(c.applied);
        EXPECT_EQ(c.used, 2);
        EXPECT_NEAR(c.correction_rad, -error_deg * kDeg, 1e-9);
    }
}

TEST(ManhattanCorrection, AFortyFiveDegreeWallDoesNotBendTheHeading) {
    const Pose2 truth(0, 0, 0);
    const Pose2 estimate(0, 0, 3 * kDeg);
    const std::vector<WallSegment> diagonal = {seen(truth, {2, 0}, {4, 2})};
    const HeadingCorrection c = manhattan_correction(0.0, estimate, diagonal, full_gain());
    EXPECT_FALSE(c.applied);
    EXPECT_EQ(c.rejected, 1);
    EXPECT_EQ(c.correction_rad, 0.0);
    // Beside a Manhattan wall, only that wall counts.
    auto both = diagonal;
    both.push_back(seen(truth, {3, -1}, {3, 1}));
    EXPECT_NEAR(manhattan_correction(0.0, estimate, both, full_gain()).correction_rad, -3 * kDeg,
                1e-9);
}

TEST(ManhattanCorrection, DeviationsAreWeightedByLengthAndShortWallsIgnored) {
    const Pose2 pose(0, 0, 0);
    WallSegment a, b, tiny;
    a.b = {2.0 * std::cos(2 * kDeg), 2.0 * std::sin(2 * kDeg)};     // 2 m at +2 deg
    b.b = {1.0 * std::cos(-4 * kDeg), 1.0 * std::sin(-4 * kDeg)};   // 1 m at -4 deg
    tiny.b = {0.2 * std::cos(8 * kDeg), 0.2 * std::sin(8 * kDeg)};  // clutter
    const HeadingCorrection c = manhattan_correction(0.0, pose, {a, b, tiny}, full_gain());
    EXPECT_NEAR(c.correction_rad, -(2 * 2 - 4 * 1) / 3.0 * kDeg, 1e-9);
    EXPECT_NEAR(c.support_m, 3.0, 1e-9);
    EXPECT_EQ(c.rejected, 1);
    ManhattanConfig half;
    half.gain = 0.5;
    a.b = {std::cos(2 * kDeg), std::sin(2 * kDeg)};
    EXPECT_NEAR(manhattan_correction(0.0, pose, {a}, half).correction_rad, -1 * kDeg, 1e-9);
}

TEST(ManhattanHeading, TheFirstLongestWallSetsTheAxes) {
    ManhattanHeading h;
    Pose2 pose(0, 0, 10 * kDeg);
    WallSegment shortish, longest;
    shortish.b = {0.8, 0.1};
    longest.b = {0.0, 3.0};  // along the robot's y: world direction 100 deg -> axis 10 deg
    EXPECT_FALSE(h.update(pose, {}).applied);  // no wall: no axes yet
    EXPECT_FALSE(h.axis().has_value());
    h.update(pose, {shortish, longest});
    ASSERT_TRUE(h.axis().has_value());
    EXPECT_NEAR(*h.axis(), 10 * kDeg, 1e-9);
    EXPECT_NEAR(pose.theta, 10 * kDeg, 1e-12);  // the setting frame is not corrected
}

// A robot driving a square loop of corridors (walls along x and y) with heading drift.
struct Loop {
    std::vector<Pose2> truth, odometry;
    std::vector<std::vector<WallSegment>> walls;
};
Loop drive_loop(double drift_deg_per_step, double wall_angle_deg) {
    Loop l;
    Pose2 p(0, 0, 0), o(0, 0, 0);
    const double w = wall_angle_deg * kDeg;
    for (int k = 0; k < 200; ++k) {
        const Pose2 step = (k % 50 == 49) ? Pose2(0.1, 0, std::numbers::pi / 2) : Pose2(0.1, 0, 0);
        if (k > 0) {
            p = p * step;
            o = o * Pose2(step.x, step.y, step.theta + drift_deg_per_step * kDeg);
        }
        l.truth.push_back(p);
        l.odometry.push_back(o);
        // A wall 1 m to the left along the heading (turned by wall_angle in the world).
        const Eigen::Vector2d dir(std::cos(p.theta + w), std::sin(p.theta + w));
        const Eigen::Vector2d left(-std::sin(p.theta), std::cos(p.theta));
        const Eigen::Vector2d c = Eigen::Vector2d(p.x, p.y) + left;
        l.walls.push_back({seen(p, c - dir, c + dir)});
    }
    return l;
}

TEST(CorrectHeadings, RemovesDriftAlongAManhattanLoop) {
    const Loop l = drive_loop(0.3, 0.0);
    std::vector<HeadingCorrection> log;
    ManhattanConfig paper = full_gain();
    paper.axis_settle_m = 0.0;  // the first wall sets the axes for good
    const auto corrected = correct_headings(l.odometry, l.walls, paper, &log);
    const TrajectoryError odom = trajectory_error(l.odometry, l.truth);
    const TrajectoryError walls = trajectory_error(corrected, l.truth);
    EXPECT_GT(odom.heading_mean_deg, 10.0);
    EXPECT_LT(walls.heading_max_deg, 0.31);  // one step's drift at most
    EXPECT_LT(walls.ate_rmse_m, 0.2 * odom.ate_rmse_m);
    EXPECT_EQ(log.size(), l.odometry.size());
}

TEST(CorrectHeadings, DiagonalWallsLeaveOdometryAlone) {
    // The first frame sees an axis wall (it sets the axes); every later one a 45 degree wall.
    Loop l = drive_loop(0.1, 45.0);
    l.walls[0] = drive_loop(0.1, 0.0).walls[0];
    ManhattanConfig paper = full_gain();
    paper.axis_settle_m = 0.0;
    const auto corrected = correct_headings(l.odometry, l.walls, paper);
    for (std::size_t k = 0; k < corrected.size(); ++k)
        EXPECT_NEAR(normalize_angle(corrected[k].theta - l.odometry[k].theta), 0.0, 1e-9);
    EXPECT_THROW(correct_headings(l.odometry, {}, {}), std::invalid_argument);
}

TEST(ManhattanHeading, LaterWallsSettleAnAxisTheFirstWallGotWrong) {
    ManhattanHeading h(full_gain());  // settles over 5 m of walls
    Pose2 pose(0, 0, 0);
    WallSegment first, wall;
    first.b = {2.0 * std::cos(3 * kDeg), 2.0 * std::sin(3 * kDeg)};  // 3 deg off
    wall.b = {2.0, 0.0};
    h.update(pose, {first});
    EXPECT_NEAR(*h.axis(), 3 * kDeg, 1e-9);
    for (int k = 0; k < 2; ++k) EXPECT_FALSE(h.update(pose, {wall}).applied);  // settling
    EXPECT_TRUE(h.settled());
    EXPECT_NEAR(*h.axis(), 1 * kDeg, 1e-9);  // the length-weighted mean of 2 m at 3, 4 m at 0
    EXPECT_TRUE(h.update(pose, {wall}).applied);
    EXPECT_NEAR(pose.theta, 1 * kDeg, 1e-9);  // now the heading follows the settled axes
}

TEST(ManhattanConfig, ValidateNamesTheField) {
    ManhattanConfig c;
    c.max_deviation_deg = 50;
    try {
        c.validate();
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("max_deviation_deg"), std::string::npos);
    }
}

}  // namespace
}  // namespace monoscan::slam

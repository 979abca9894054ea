// What write_carmen does so that GMapping's CARMEN reader takes the logs as meant (issue 39):
// no-return beams above every limit, millimetre ranges, the beam counts GMapping fixes, and
// ODOM lines with real velocities.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/pose2.hpp"
#include "core/range_scan.hpp"
#include "core/units.hpp"
#include "io/carmen.hpp"
#include "io_test_util.hpp"

namespace monoscan::io {
namespace {
namespace fs = std::filesystem;
using testing::read_text;
using testing::scratch_dir;
using testing::write_text;

CarmenLog one_scan(std::vector<float> ranges, double range_max, double increment_deg = 1.0) {
    CarmenLog log;
    CarmenLaser l;
    l.scan.angle_increment = increment_deg * kDeg;
    l.scan.angle_min = -0.5 * static_cast<double>(ranges.size() - 1) * l.scan.angle_increment;
    l.scan.range_max = range_max;
    l.scan.ranges = std::move(ranges);
    log.lasers.push_back(l);
    return log;
}

// The FLASER line's readings as written.
std::vector<std::string> readings(const std::string& text) {
    const auto at = text.find("\nFLASER ");
    EXPECT_NE(at, std::string::npos);
    std::istringstream in(text.substr(at + 8, text.find('\n', at + 1) - at - 8));
    std::size_t n = 0;
    in >> n;
    std::vector<std::string> out(n);
    for (auto& r : out) in >> r;
    return out;
}

// A laser's confidence goes into a `# monoscan_confidence` comment before its line (other
// readers skip comments) and comes back on that laser only.
TEST(CarmenWriter, ConfidenceCommentBeforeTheLaserLine) {
    const fs::path file = scratch_dir() / "confidence.log";
    CarmenLog log = one_scan(std::vector<float>(10, 2.0f), 8.0);
    log.lasers.push_back(log.lasers[0]);
    log.lasers.push_back(log.lasers[0]);
    log.lasers[0].confidence = 0.25;
    log.lasers[2].confidence = 1.0;
    for (std::size_t k = 0; k < 3; ++k) log.lasers[k].scan.stamp = static_cast<double>(k);
    write_carmen(file, log);
    const std::string text = read_text(file);
    EXPECT_NE(text.find("\n# monoscan_confidence 0.25\nFLASER 10 "), std::string::npos) << text;
    const CarmenLog back = read_carmen(file);
    ASSERT_EQ(back.lasers.size(), 3u);
    ASSERT_TRUE(back.lasers[0].confidence);
    EXPECT_DOUBLE_EQ(*back.lasers[0].confidence, 0.25);
    EXPECT_FALSE(back.lasers[1].confidence);
    ASSERT_TRUE(back.lasers[2].confidence);
    EXPECT_DOUBLE_EQ(*back.lasers[2].confidence, 1.0);
    // A value outside [0, 1] or not a number names the line; other comments are skipped.
    for (const char* bad : {"1.5", "nan", "x"}) {
        std::string t = "# monoscan wrote this\n" + text;
        const std::size_t at = t.find("0.25");
        t.replace(at, 4, bad);
        write_text(file, t);
        const int line = 1 + static_cast<int>(std::count(t.begin(), t.begin() + at, '\n'));
        testing::expect_error([&] { read_carmen(file); }, file, line, "confidence");
    }
    log.lasers[1].confidence = -0.5;
    EXPECT_THROW(write_carmen(file, log), std::invalid_argument);
}

TEST(CarmenWriter, NoReturnIsWrittenAboveTheMaximumAndGmappingsLimit) {
    EXPECT_DOUBLE_EQ(no_return_reading(8.0), 81.91);
    EXPECT_DOUBLE_EQ(no_return_reading(80.0), 81.91);
    EXPECT_DOUBLE_EQ(no_return_reading(120.0), 121.91);
    for (const double max : {5.0, 8.0, 150.0}) {
        const fs::path file = scratch_dir() / "inf.log";
        write_carmen(file, one_scan({1.0f, INFINITY, NAN}, max, 10.0));
        const std::vector<std::string> r = readings(read_text(file));
        ASSERT_EQ(r.size(), 3u);
        EXPECT_EQ(r[0], "1.000");
        EXPECT_GT(std::stod(r[1]), max);
        EXPECT_GT(std::stod(r[1]), kGmappingMaxRangeM);  // GMapping drops it
        EXPECT_EQ(r[2], "0");
        const RangeScan back = read_carmen(file).lasers.at(0).scan;
        EXPECT_EQ(back.range_max, max);
        EXPECT_EQ(back.ranges[0], 1.0f);
        EXPECT_EQ(back.ranges[1], INFINITY);
        EXPECT_TRUE(std::isnan(back.ranges[2]));
    }
}

TEST(CarmenWriter, RangesInMillimetresNeverBecomeInfOrNaN) {
    const fs::path file = scratch_dir() / "mm.log";
    write_carmen(file, one_scan({0.12345678f, 7.9999f, 0.0001f, 3.0005f, 8.0f}, 8.0, 10.0));
    const std::vector<std::string> r = readings(read_text(file));
    ASSERT_EQ(r.size(), 5u);
    EXPECT_EQ(r[0], "0.123");
    EXPECT_EQ(r[1], "7.999");  // not 8.000, which would read back as +inf
    EXPECT_EQ(r[2], "0.001");  // not 0, which would read back as NaN
    EXPECT_EQ(r[3].size(), 5u);
    EXPECT_EQ(r[4], "8.000");  // at the maximum: read back as +inf, as any reader would
    const RangeScan back = read_carmen(file).lasers.at(0).scan;
    EXPECT_TRUE(std::isfinite(back.ranges[1]));
    EXPECT_GT(back.ranges[2], 0.0f);
    EXPECT_EQ(back.ranges[4], INFINITY);
}

TEST(CarmenWriter, A1081BeamLineFitsGmappingsLineBuffer) {
    std::vector<float> ranges(1081);
    for (std::size_t i = 0; i < ranges.size(); ++i)
        ranges[i] = 10.0f + 19.0f * std::sin(0.37f * static_cast<float>(i)) / 3.0f + 1e-4f;
    const fs::path file = scratch_dir() / "long.log";
    CarmenLog log = one_scan(ranges, 30.0, 0.25);
    log.lasers[0].laser_pose = log.lasers[0].robot_pose = Pose2(12.345678901, -3.14159265, 1.0);
    log.lasers[0].scan.stamp = 1234567890.123456;
    write_carmen(file, log);
    const std::string text = read_text(file);
    const auto at = text.find("\nFLASER ");
    const std::size_t length = text.find('\n', at + 1) - at - 1;
    EXPECT_LT(length, 8000u) << length;
}

TEST(CarmenWriter, GmappingsFixedBeamCountsAreWarnedAbout) {
    EXPECT_EQ(gmapping_fixed_resolution_deg(181), 1.0);
    EXPECT_EQ(gmapping_fixed_resolution_deg(361), 0.5);
    EXPECT_EQ(gmapping_fixed_resolution_deg(541), 0.5);
    EXPECT_NEAR(gmapping_fixed_resolution_deg(769), 0.3515625, 1e-12);
    EXPECT_EQ(gmapping_fixed_resolution_deg(182), 0.0);
    const auto warning = [](std::size_t n, double res_deg) {
        return gmapping_beam_count_warning(
            one_scan(std::vector<float>(n, 1.0f), 8, res_deg).lasers[0].scan);
    };
    EXPECT_EQ(warning(181, 1.0), "");  // SICK's own geometry: GMapping matches it exactly
    EXPECT_EQ(warning(361, 0.5), "");
    EXPECT_EQ(warning(32, 2.0), "");  // not a fixed count: GMapping takes the PARAM
    EXPECT_EQ(warning(33, 2.0), "");
    const std::string w180 = warning(180, 0.356);  // scan --columns 180 over 64 degrees
    EXPECT_NE(w180.find("180-beam"), std::string::npos) << w180;
    EXPECT_NE(w180.find("1 deg"), std::string::npos) << w180;
    EXPECT_NE(warning(180, 1.0), "");  // even: GMapping puts no beam on the axis
    EXPECT_NE(warning(683, 0.5), "");
}

TEST(CarmenWriter, OdometryVelocitiesFromThePoses) {
    // Forward 0.1 m and +0.05 rad every 0.5 s, then 0.2 m backwards in 0.5 s.
    const std::vector<Pose2> poses = {Pose2(0, 0, 0), Pose2(0.1, 0, 0.05),
                                      Pose2(0.1 + 0.1 * std::cos(0.05), 0.1 * std::sin(0.05), 0.1),
                                      Pose2(0.1 + 0.1 * std::cos(0.05) - 0.2 * std::cos(0.1),
                                            0.1 * std::sin(0.05) - 0.2 * std::sin(0.1), 0.1)};
    const std::vector<double> stamps = {1.0, 1.5, 2.0, 2.5};
    const std::vector<CarmenOdom> odom = carmen_odometry(poses, stamps, "robot");
    ASSERT_EQ(odom.size(), 4u);
    EXPECT_NEAR(odom[0].tv, 0.2, 1e-12);  // the first interval's
    EXPECT_NEAR(odom[0].rv, 0.1, 1e-12);
    EXPECT_NEAR(odom[2].tv, 0.2, 1e-9);
    EXPECT_NEAR(odom[2].rv, 0.1, 1e-9);
    EXPECT_NEAR(odom[3].tv, -0.4, 1e-9);
    EXPECT_NEAR(odom[3].rv, 0.0, 1e-9);
    EXPECT_EQ(odom[3].timestamp, 2.5);
    EXPECT_EQ(odom[3].host, "robot");
    EXPECT_EQ(odom[1].pose.x, 0.1);
    EXPECT_THROW(carmen_odometry(poses, {1.0}, "robot"), std::invalid_argument);
    // A single pose, and equal stamps, give zero velocities rather than inf.
    EXPECT_EQ(carmen_odometry({Pose2(1, 2, 3)}, {5.0}, "r").at(0).tv, 0.0);
    EXPECT_EQ(carmen_odometry({Pose2(0, 0, 0), Pose2(1, 0, 0)}, {5.0, 5.0}, "r").at(1).tv, 0.0);
}

}  // namespace
}  // namespace monoscan::io

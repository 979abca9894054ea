#include "io/carmen.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/units.hpp"
#include "io_test_util.hpp"

namespace monoscan::io {
namespace {
namespace fs = std::filesystem;
using testing::expect_error;
using testing::read_text;
using testing::scratch_dir;
using testing::write_text;

const fs::path kTiny = fs::path(MONOSCAN_TEST_DATA) / "io" / "tiny.carmen.log";

TEST(Carmen, TinyLogAllMessageKinds) {
    const CarmenLog log = read_carmen(kTiny);
    EXPECT_EQ(log.params.at("robot_use_laser"), "on");
    EXPECT_EQ(log.skipped_lines, 1u);  // NEFF
    ASSERT_EQ(log.odometry.size(), 1u);
    EXPECT_DOUBLE_EQ(log.odometry[0].pose.y, 2.0);
    EXPECT_DOUBLE_EQ(log.odometry[0].tv, 0.3);
    EXPECT_EQ(log.odometry[0].host, "host0");
    ASSERT_EQ(log.lasers.size(), 3u);

    const CarmenLaser& f = log.lasers[0];
    EXPECT_EQ(f.kind, CarmenLaser::Kind::kFront);
    EXPECT_NEAR(f.scan.angle_min, -45.0 * kDeg, 1e-12);  // -fov/2 from PARAM
    EXPECT_NEAR(f.scan.angle_increment, 22.5 * kDeg, 1e-12);
    EXPECT_DOUBLE_EQ(f.scan.range_max, 80.0);
    ASSERT_EQ(f.scan.size(), 5u);
    EXPECT_EQ(f.scan.ranges[0], 1.0f);
    EXPECT_EQ(f.scan.ranges[2], INFINITY);      // >= max range
    EXPECT_TRUE(std::isnan(f.scan.ranges[3]));  // 0 = no reading
    EXPECT_DOUBLE_EQ(f.laser_pose.theta, 0.3);
    EXPECT_DOUBLE_EQ(f.robot_pose.x, 0.4);
    EXPECT_DOUBLE_EQ(f.scan.stamp, 100.5);
    EXPECT_DOUBLE_EQ(f.logger_timestamp, 100.6);

    const CarmenLaser& r = log.lasers[1];  // no rear PARAMs: CARMEN's guess for 4 beams
    EXPECT_EQ(r.kind, CarmenLaser::Kind::kRear);
    EXPECT_NEAR(r.scan.angle_min, -90.0 * kDeg, 1e-12);
    EXPECT_NEAR(r.scan.angle_increment, 45.0 * kDeg, 1e-12);
    EXPECT_DOUBLE_EQ(r.scan.range_max, 80.0);

    const CarmenLaser& rl = log.lasers[2];
    EXPECT_EQ(rl.kind, CarmenLaser::Kind::kRobotLaser1);
    EXPECT_DOUBLE_EQ(rl.scan.angle_min, -0.5);
    EXPECT_DOUBLE_EQ(rl.scan.angle_increment, 0.25);
    EXPECT_DOUBLE_EQ(rl.scan.range_max, 30.0);
    EXPECT_EQ(rl.scan.ranges[4], INFINITY);
    EXPECT_EQ(rl.remissions, (std::vector<float>{100, 200}));
    EXPECT_DOUBLE_EQ(rl.tv, 0.5);
    EXPECT_DOUBLE_EQ(rl.turn_axis, 0.4);
    EXPECT_DOUBLE_EQ(rl.accuracy, 0.01);
    EXPECT_EQ(rl.host, "host2");
}

// ---- the real logs in the shared data --------------------------------------------------

struct RealLog {
    const char* file;
    std::size_t flaser, beams, odom;
    double angle_min_deg, increment_deg, range_max;
    float first_range;
    double first_x, first_theta, first_stamp;
    std::size_t infinite;  // readings at or beyond the maximum range
};

class CarmenRealLogs : public ::testing::TestWithParam<RealLog> {};

TEST_P(CarmenRealLogs, LoadWithExpectedCountsAndValues) {
    const RealLog& e = GetParam();
    const fs::path path = fs::path(MONOSCAN_SHARED_DATA) / "carmen" / e.file;
    if (!fs::exists(path)) GTEST_SKIP() << "no shared data";
    const CarmenLog log = read_carmen(path);
    ASSERT_EQ(log.lasers.size(), e.flaser);
    EXPECT_EQ(log.odometry.size(), e.odom);
    std::size_t infinite = 0;
    for (const CarmenLaser& l : log.lasers) {
        ASSERT_EQ(l.kind, CarmenLaser::Kind::kFront);
        ASSERT_EQ(l.scan.size(), e.beams);
        for (float r : l.scan.ranges) {
            infinite += std::isinf(r) ? 1 : 0;
            ASSERT_FALSE(std::isnan(r));
        }
    }
    EXPECT_EQ(infinite, e.infinite);
    const CarmenLaser& first = log.lasers.front();
    EXPECT_NEAR(first.scan.angle_min, e.angle_min_deg * kDeg, 1e-5);
    EXPECT_NEAR(first.scan.angle_increment, e.increment_deg * kDeg, 1e-12);
    EXPECT_DOUBLE_EQ(first.scan.range_max, e.range_max);
    if (std::isinf(e.first_range)) {
        EXPECT_EQ(first.scan.ranges[0], INFINITY);
    } else {
        EXPECT_EQ(first.scan.ranges[0], e.first_range);
    }
    EXPECT_DOUBLE_EQ(first.laser_pose.x, e.first_x);
    EXPECT_DOUBLE_EQ(first.laser_pose.theta, e.first_theta);
    EXPECT_DOUBLE_EQ(first.scan.stamp, e.first_stamp);
    // Corrected logs: both pose fields hold the same pose.
    EXPECT_DOUBLE_EQ(first.robot_pose.x, e.first_x);
}

INSTANTIATE_TEST_SUITE_P(
    SharedData, CarmenRealLogs,
    ::testing::Values(
        // intel: no PARAMs -> 180 deg, CARMEN's guess of 1 deg for 180 beams, 80 m max.
        RealLog{"intel-corrected.log.gz", 910, 180, 14541, -90.0, 1.0, 80.0, 1.09f, 0.600266,
                -0.354665, 32.9068, 4172},
        // aces clips no-returns at 50 m without saying so: they stay finite by default.
        RealLog{"aces-corrected.log.gz", 440, 180, 7814, -90.0, 1.0, 80.0, 6.66f, 0.89706,
                -0.454003, 21.0199, 0},
        // freiburg: PARAM resolution 0.5 deg, robot_front_laser_max 80.99.
        RealLog{"freiburg-079-corrected.log.gz", 4791, 360, 9725, -90.0, 0.5, 80.99, 1.65f,
                0.00123601, 2.85e-05, 0.227623, 36004},
        // csail: PARAM fov 3.14159 (radians), resolution 0.5 deg, max 50 m; 361 beams.
        RealLog{"csail-corrected.log.gz", 406, 361, 2394, -89.99985, 0.5, 50.0, INFINITY, 0.154,
                0.562729, 1.13486e+09, 3907}),
    [](const ::testing::TestParamInfo<RealLog>& info) {
        std::string name = info.param.file;
        return name.substr(0, name.find('-')) +
               (name.find("079") != std::string::npos ? "079" : "");
    });

TEST(Carmen, AcesWithItsRealMaximumRange) {
    const fs::path path = fs::path(MONOSCAN_SHARED_DATA) / "carmen" / "aces-corrected.log.gz";
    if (!fs::exists(path)) GTEST_SKIP() << "no shared data";
    CarmenReadOptions options;
    options.max_range_override_m = 50.0;
    const CarmenLog log = read_carmen(path, options);
    std::size_t infinite = 0;
    for (const CarmenLaser& l : log.lasers)
        for (float r : l.scan.ranges) infinite += std::isinf(r) ? 1 : 0;
    EXPECT_EQ(infinite, 620u);
}

TEST(Carmen, RealLogSurvivesWriteAndRead) {
    const fs::path path = fs::path(MONOSCAN_SHARED_DATA) / "carmen" / "csail-corrected.log.gz";
    if (!fs::exists(path)) GTEST_SKIP() << "no shared data";
    const CarmenLog log = read_carmen(path);
    const fs::path out = scratch_dir() / "csail.log.gz";  // 361 beams, -90..+90 degrees
    write_carmen(out, log);
    const CarmenLog back = read_carmen(out);
    ASSERT_EQ(back.lasers.size(), log.lasers.size());
    ASSERT_EQ(back.odometry.size(), log.odometry.size());
    for (std::size_t i = 0; i < log.lasers.size(); i += 37) {
        const RangeScan &a = log.lasers[i].scan, &b = back.lasers[i].scan;
        EXPECT_NEAR(b.angle_min, a.angle_min, 1e-12);
        EXPECT_NEAR(b.angle_increment, a.angle_increment, 1e-15);
        EXPECT_EQ(b.range_max, a.range_max);
        EXPECT_EQ(b.ranges, a.ranges);
    }
    EXPECT_EQ(back.params.at("laser_front_laser_type"), "LMS");
}

// ---- writing ------------------------------------------------------------------------------

RangeScan front_scan(double stamp, float first) {
    RangeScan s;
    s.stamp = stamp;
    s.angle_min = -90.0 * kDeg;
    s.angle_increment = 1.0 * kDeg;
    s.range_max = 30.0;
    s.ranges.assign(181, 2.5f);
    s.ranges[0] = first;
    s.ranges[1] = INFINITY;
    s.ranges[2] = NAN;
    s.ranges[180] = 29.999f;
    return s;
}

CarmenLog sample_log() {
    CarmenLog log;
    log.params["robot_use_laser"] = "on";
    log.params["laser_front_laser_fov"] = "3.14159";  // restated by the writer
    for (int i = 0; i < 3; ++i) {
        CarmenOdom o;
        o.pose = Pose2(0.1 * i, 0.2, -0.3);
        o.tv = 0.5;
        o.timestamp = 10.0 + i;
        o.host = "robot";
        o.logger_timestamp = 10.01 + i;
        log.odometry.push_back(o);
    }
    for (int i = 0; i < 2; ++i) {
        CarmenLaser l;
        l.scan = front_scan(10.5 + i, 1.0f + 0.1f * static_cast<float>(i));
        l.laser_pose = Pose2(1.0 / 3.0, 2, 3);
        l.robot_pose = Pose2(-1, -2, -3);
        l.host = "robot";
        l.logger_timestamp = 10.6 + i;
        log.lasers.push_back(l);
    }
    CarmenLaser rear;
    rear.kind = CarmenLaser::Kind::kRear;
    rear.scan.stamp = 11.7;
    rear.scan.angle_min = -45.0 * kDeg;
    rear.scan.angle_increment = 0.5 * kDeg;
    rear.scan.range_max = 8.0;
    rear.scan.ranges.assign(180, 7.0f);
    rear.host = "robot";
    log.lasers.push_back(rear);
    CarmenLaser rl;
    rl.kind = CarmenLaser::Kind::kRobotLaser1;
    rl.scan.stamp = 12.5;
    rl.scan.angle_min = 0.2;  // a camera looking left: not centred, fine for ROBOTLASER1
    rl.scan.angle_increment = -0.01;
    rl.scan.range_max = 5.0;
    rl.scan.ranges = {1.0f, INFINITY, NAN, 4.5f};
    rl.remissions = {0.5f, 0.25f};
    rl.tv = 0.2;
    rl.turn_axis = 1e5;
    rl.host = "cam";
    log.lasers.push_back(rl);
    return log;
}

void expect_same_ranges(const std::vector<float>& a, const std::vector<float>& b) {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (std::isnan(a[i])) {
            EXPECT_TRUE(std::isnan(b[i])) << i;
        } else {
            EXPECT_EQ(a[i], b[i]) << i;
        }
    }
}

TEST(Carmen, CarmenStyle180BeamsNeedNoPadding) {
    const fs::path file = scratch_dir() / "intel_like.log";
    CarmenLog log;
    CarmenLaser l;
    l.scan.angle_min = -90.0 * kDeg;  // as read from intel: -90 .. +89 degrees
    l.scan.angle_increment = 1.0 * kDeg;
    l.scan.range_max = 80.0;
    l.scan.ranges.assign(180, 3.0f);
    log.lasers.push_back(l);
    write_carmen(file, log);
    const CarmenLog back = read_carmen(file);
    EXPECT_EQ(back.lasers.at(0).scan.size(), 180u);
    EXPECT_NEAR(back.lasers[0].scan.angle_min, l.scan.angle_min, 1e-12);
}

TEST(Carmen, RoundTripPlainAndGzip) {
    const fs::path dir = scratch_dir();
    const CarmenLog log = sample_log();
    for (const char* name : {"out.log", "out.log.gz"}) {
        write_carmen(dir / name, log);
        const std::string bytes = read_text(dir / name);
        const bool gz = std::string(name).ends_with(".gz");
        EXPECT_EQ(bytes.size() >= 2 && bytes[0] == '\x1f' && bytes[1] == '\x8b', gz) << name;
        const CarmenLog back = read_carmen(dir / name);
        EXPECT_EQ(back.params.at("robot_use_laser"), "on");
        EXPECT_EQ(back.params.at("laser_front_laser_fov"), "180");
        EXPECT_EQ(back.params.at("laser_front_laser_resolution"), "1");
        EXPECT_EQ(back.params.at("robot_front_laser_max"), "30");
        EXPECT_EQ(back.params.at("laser_rear_laser_fov"), "90");
        ASSERT_EQ(back.odometry.size(), 3u);
        EXPECT_EQ(back.odometry[2].pose.x, log.odometry[2].pose.x);
        EXPECT_EQ(back.odometry[1].logger_timestamp, log.odometry[1].logger_timestamp);
        ASSERT_EQ(back.lasers.size(), log.lasers.size());
        for (std::size_t i = 0; i < log.lasers.size(); ++i) {
            const CarmenLaser &a = log.lasers[i], &b = back.lasers[i];
            EXPECT_EQ(a.kind, b.kind);
            EXPECT_NEAR(b.scan.angle_min, a.scan.angle_min, 1e-12);
            EXPECT_NEAR(b.scan.angle_increment, a.scan.angle_increment, 1e-12);
            EXPECT_DOUBLE_EQ(b.scan.range_max, a.scan.range_max);
            EXPECT_EQ(b.scan.stamp, a.scan.stamp);
            expect_same_ranges(a.scan.ranges, b.scan.ranges);
            EXPECT_EQ(b.laser_pose.x, a.laser_pose.x);
            EXPECT_EQ(b.robot_pose.theta, a.robot_pose.theta);
            EXPECT_EQ(b.host, a.host);
            EXPECT_EQ(b.remissions, a.remissions);
            EXPECT_EQ(b.tv, a.tv);
            EXPECT_EQ(b.turn_axis, a.turn_axis);
        }
    }
}

TEST(Carmen, WriterStatesGeometryBeforeMessages) {
    const fs::path file = scratch_dir() / "g.log";
    write_carmen(file, sample_log());
    const std::string text = read_text(file);
    const auto fov = text.find("PARAM laser_front_laser_fov 180 ");
    const auto res = text.find("PARAM laser_front_laser_resolution 1 ");
    ASSERT_NE(fov, std::string::npos);
    ASSERT_NE(res, std::string::npos);
    EXPECT_LT(fov, text.find("\nFLASER 181"));
    EXPECT_LT(res, text.find("\nODOM "));
    // Merged by time: the first laser (10.5) comes after the first odometry (10.0).
    EXPECT_LT(text.find("\nODOM 0 0.2"), text.find("\nFLASER "));
    EXPECT_LT(text.find("\nFLASER "), text.find("\nODOM 0.1 0.2"));
}

// A camera scan: off-centre principal point, angles decreasing (left to right in the image).
TEST(Carmen, OffCentreAndReversedScansArePaddedKeepingEveryAngle) {
    const fs::path file = scratch_dir() / "cam.log";
    CarmenLog log;
    CarmenLaser l;
    l.scan.angle_min = 0.5;
    l.scan.angle_increment = -0.01;
    l.scan.range_max = 5.0;
    for (int i = 0; i < 81; ++i) l.scan.ranges.push_back(1.0f + 0.01f * static_cast<float>(i));
    log.lasers.push_back(l);  // beams from +0.5 to -0.3 rad
    write_carmen(file, log);
    const CarmenLog back = read_carmen(file);
    const RangeScan& b = back.lasers.at(0).scan;
    EXPECT_NEAR(b.angle_min, -0.5, 1e-12);
    EXPECT_NEAR(b.angle_increment, 0.01, 1e-12);
    ASSERT_EQ(b.size(), 101u);  // 20 padding beams from -0.5 to -0.31
    for (std::size_t i = 0; i < 20; ++i) EXPECT_TRUE(std::isnan(b.ranges[i]));
    for (std::size_t i = 0; i < l.scan.size(); ++i) {
        // Beam i of the original, at angle 0.5 - 0.01 i, is beam 100 - i of the file.
        EXPECT_NEAR(b.angle(100 - i), l.scan.angle(i), 1e-9);
        // Ranges are written in millimetres.
        EXPECT_EQ(b.ranges[100 - i],
                  static_cast<float>(std::round(l.scan.ranges[i] * 1000.0) / 1000.0));
    }
}

TEST(Carmen, WriterRejectsWhatOldLinesCannotSay) {
    const fs::path file = scratch_dir() / "w.log";
    CarmenLog log = sample_log();
    log.lasers[1].scan.angle_min = -80.0 * kDeg;  // differs from the first FLASER
    EXPECT_THROW(write_carmen(file, log), std::invalid_argument);
    log = sample_log();
    for (int i = 0; i < 2; ++i) {  // a 1.8-degree fov
        log.lasers[i].scan.angle_min = -0.9 * kDeg;
        log.lasers[i].scan.angle_increment = 0.01 * kDeg;
    }
    EXPECT_THROW(write_carmen(file, log), std::invalid_argument);
    log = sample_log();
    log.lasers[1].scan.range_max = 31.0;  // geometry differs between FLASER lines
    EXPECT_THROW(write_carmen(file, log), std::invalid_argument);
    log = sample_log();
    log.odometry[0].pose.x = NAN;
    EXPECT_THROW(write_carmen(file, log), std::invalid_argument);
    log = sample_log();
    log.lasers[0].host = "two words";
    EXPECT_THROW(write_carmen(file, log), std::invalid_argument);
    EXPECT_FALSE(fs::exists(file));
}

// ---- bad input ----------------------------------------------------------------------------

class BadCarmen : public ::testing::Test {
  protected:
    void SetUp() override { file = scratch_dir() / "bad.log"; }
    void log(const std::string& text) { write_text(file, text); }
    fs::path file;
};

TEST_F(BadCarmen, TruncatedLine) {
    log("PARAM a b\nFLASER 3 1 2 3 0 0 0 0 0 0 5.0 host 5.0\nFLASER 3 1 2 3 0 0 0 0 0\n");
    expect_error([&] { read_carmen(file); }, file, 3, "expected 14 fields, found 10");
    log("ODOM 1 2 3 0 0\n");
    expect_error([&] { read_carmen(file); }, file, 1, "ODOM: expected 10 fields");
    log("PARAM onlyname\n");
    expect_error([&] { read_carmen(file); }, file, 1, "PARAM");
    log("FLASER\n");
    expect_error([&] { read_carmen(file); }, file, 1, "truncated");
    log("ROBOTLASER1 0 -0.5 1.0 0.25 30 0.01 0 5 1 2 3\n");
    expect_error([&] { read_carmen(file); }, file, 1, "ROBOTLASER1");
}

TEST_F(BadCarmen, WrongBeamCount) {
    log("FLASER 4 1 2 3 0 0 0 0 0 0 5.0 host 5.0\n");
    expect_error([&] { read_carmen(file); }, file, 1, "wrong beam count");
    log("PARAM laser_front_laser_fov 180\nPARAM laser_front_laser_resolution 1\n"
        "FLASER 3 1 2 3 0 0 0 0 0 0 5.0 host 5.0\n");
    expect_error([&] { read_carmen(file); }, file, 3, "3 readings do not fit");
    log("ROBOTLASER1 0 -0.5 1.0 0.25 30 0.01 0 5 1 2 3 4 30 3 100 200 0.1 0.2 0.3 0.1 0.2 0.3 "
        "0.5 0.1 0.2 0.3 0.4 101.0 host2 101.1\n");
    expect_error([&] { read_carmen(file); }, file, 1, "remission count");
    log("FLASER -3 1 2 3 0 0 0 0 0 0 5.0 host 5.0\n");
    expect_error([&] { read_carmen(file); }, file, 1, "impossible count");
    log("FLASER 3.5 1 2 3 0 0 0 0 0 0 5.0 host 5.0\n");
    expect_error([&] { read_carmen(file); }, file, 1, "expected an integer");
}

TEST_F(BadCarmen, NaNAndNonNumbers) {
    log("ODOM 0 0 0 0 0 0 1 h 1\nFLASER 3 1 nan 3 0 0 0 0 0 0 5.0 host 5.0\n");
    expect_error([&] { read_carmen(file); }, file, 2, "FLASER reading 1: NaN");
    log("FLASER 3 1 2 3 0 0 x 0 0 0 5.0 host 5.0\n");
    expect_error([&] { read_carmen(file); }, file, 1, "FLASER theta: expected a number");
    log("ODOM 0 0 0 0 0 0 inf h 1\n");
    expect_error([&] { read_carmen(file); }, file, 1, "ODOM timestamp: infinite");
    log("FLASER 3 1 -2 3 0 0 0 0 0 0 5.0 host 5.0\n");
    expect_error([&] { read_carmen(file); }, file, 1, "negative range");
}

TEST_F(BadCarmen, BadParams) {
    log("PARAM laser_front_laser_resolution -0.5\n");
    expect_error([&] { read_carmen(file); }, file, 1, "must be positive");
    log("PARAM laser_front_laser_fov wide\n");
    expect_error([&] { read_carmen(file); }, file, 1, "expected a number");
    log("PARAM robot_front_laser_max nan\n");
    expect_error([&] { read_carmen(file); }, file, 1, "NaN");
}

TEST_F(BadCarmen, MissingOrTruncatedFile) {
    expect_error([&] { read_carmen(file.parent_path() / "none.log"); }, "none.log", 0,
                 "file not found");
    const fs::path gz = file.parent_path() / "t.log.gz";
    write_carmen(gz, sample_log());
    const std::string bytes = read_text(gz);
    write_text(gz, bytes.substr(0, bytes.size() * 2 / 3));
    expect_error([&] { read_carmen(gz); }, gz, 0, "");
}

}  // namespace
}  // namespace monoscan::io

namespace monoscan::io {
namespace {
TEST(Carmen, DamagedLogsNeverCrash) {
    const fs::path file = testing::scratch_dir() / "damaged.log";
    const int rejected =
        testing::expect_no_crash(file, testing::read_text(kTiny), 40, [&] { read_carmen(file); });
    EXPECT_GT(rejected, 10);
}
}  // namespace
}  // namespace monoscan::io

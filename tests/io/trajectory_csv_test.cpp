#include "io/trajectory_csv.hpp"

#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace monoscan::io {
namespace {

namespace fs = std::filesystem;

fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = fs::temp_directory_path() / ("monoscan_traj_" + name + ".csv");
    std::ofstream(p) << text;
    return p;
}

TEST(TrajectoryCsv, ReadsRows) {
    const auto rows =
        read_trajectory_csv(write("ok", "index,stamp,x,y,theta\n0,0.5,1,2,0.25\n3,1.5,-1,0,3\n"));
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_EQ(rows[1].index, 3);
    EXPECT_DOUBLE_EQ(rows[0].stamp, 0.5);
    EXPECT_DOUBLE_EQ(rows[0].pose.y, 2.0);
    EXPECT_DOUBLE_EQ(rows[0].pose.theta, 0.25);
}

TEST(TrajectoryCsv, WrittenTextReadsBack) {
    const std::vector<TrajectoryRow> rows = {{0, 1.25, Pose2(1.5, -2.0, 0.5)},
                                             {7, 2.5, Pose2(-0.125, 3.0, -3.0)}};
    const std::string text = trajectory_csv_text(rows, 10);
    EXPECT_EQ(text, "index,stamp,x,y,theta\n0,1.25,1.5,-2,0.5\n7,2.5,-0.125,3,-3\n");
    const auto back = read_trajectory_csv(write("back", text));
    ASSERT_EQ(back.size(), rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
        EXPECT_EQ(back[i].index, rows[i].index);
        EXPECT_DOUBLE_EQ(back[i].stamp, rows[i].stamp);
        EXPECT_DOUBLE_EQ(back[i].pose.x, rows[i].pose.x);
        EXPECT_DOUBLE_EQ(back[i].pose.y, rows[i].pose.y);
        EXPECT_DOUBLE_EQ(back[i].pose.theta, rows[i].pose.theta);
    }
}

TEST(TrajectoryCsv, DigitsDecideWhetherALogStampKeepsItsFraction) {
    // A CARMEN stamp of 1e9 s: 15 digits keep it to 1e-5 s (slam), 10 keep whole seconds.
    const std::vector<TrajectoryRow> rows = {{0, 1234567890.123456, Pose2()}};
    EXPECT_NEAR(read_trajectory_csv(write("d15", trajectory_csv_text(rows, 15)))[0].stamp,
                1234567890.123456, 1e-5);
    EXPECT_GT(std::abs(read_trajectory_csv(write("d10", trajectory_csv_text(rows, 10)))[0].stamp -
                       1234567890.123456),
              0.1);
}

TEST(TrajectoryCsv, RejectsBadInputNamingTheLine) {
    EXPECT_THROW(read_trajectory_csv(write("hdr", "i,t,x,y\n")), Error);
    try {
        read_trajectory_csv(write("nan", "index,stamp,x,y,theta\n0,0,1,2,0\n1,0,nan,2,0\n"));
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(e.line(), 3);
    }
    EXPECT_THROW(read_trajectory_csv(write("short", "index,stamp,x,y,theta\n0,0,1\n")), Error);
    EXPECT_THROW(read_trajectory_csv("/nonexistent/t.csv"), Error);
}

}  // namespace
}  // namespace monoscan::io

#include "io/trajectory_csv.hpp"

#include <filesystem>
#include <fstream>
#include <string>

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

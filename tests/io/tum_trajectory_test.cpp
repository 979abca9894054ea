#include "io/tum_trajectory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "core/error.hpp"
#include "io_test_util.hpp"

namespace monoscan::io {
namespace {
namespace fs = std::filesystem;

fs::path write(const std::string& text) {
    const fs::path file = testing::scratch_dir() / "groundtruth.txt";
    std::ofstream(file, std::ios::binary) << text;
    return file;
}

TEST(TumTrajectory, ReadsPosesAndSkipsComments) {
    // 90 deg about z: q = (w, x, y, z) = (cos 45, 0, 0, sin 45), written x y z w.
    const auto poses = read_tum_trajectory(
        write("# ground truth trajectory\n# timestamp tx ty tz qx qy qz qw\n\n"
              "1305031102.1753 1.5 -0.5 2.0 0 0 0.7071067811865476 0.7071067811865476\n"
              "1305031102.1853 1.6 -0.5 2.0 0 0 0 2\n"));  // not unit: normalised
    ASSERT_EQ(poses.size(), 2u);
    EXPECT_DOUBLE_EQ(poses[0].stamp, 1305031102.1753);
    EXPECT_TRUE(poses[0].T_world_camera.translation().isApprox(Eigen::Vector3d(1.5, -0.5, 2.0)));
    const Eigen::Vector3d x = poses[0].T_world_camera.linear() * Eigen::Vector3d::UnitX();
    EXPECT_TRUE(x.isApprox(Eigen::Vector3d::UnitY(), 1e-12)) << x.transpose();
    EXPECT_TRUE(poses[1].T_world_camera.linear().isApprox(Eigen::Matrix3d::Identity(), 1e-12));
}

TEST(TumTrajectory, BadLinesAreErrorsNamingTheLine) {
    const auto error_of = [](const std::string& text) {
        try {
            read_tum_trajectory(write(text));
        } catch (const Error& e) {
            return std::to_string(e.line()) + ": " + e.message();
        }
        return std::string("no error");
    };
    EXPECT_EQ(error_of("# c\n1 0 0 0 0 0 0\n"),
              "2: expected 8 numbers (timestamp tx ty tz qx qy qz qw), got 7");
    EXPECT_EQ(error_of("2 0 0 0 0 0 0 1\n1 0 0 0 0 0 0 1\n"),
              "2: timestamp not after the previous pose's");
    EXPECT_EQ(error_of("1 0 0 0 0 0 0 0\n"), "1: quaternion of zero length");
    EXPECT_NE(error_of("1 0 0 x 0 0 0 1\n").find("1: "), std::string::npos);
    EXPECT_EQ(error_of("# only comments\n"), "0: no pose in the file");
}

}  // namespace
}  // namespace monoscan::io

#include "io/ply_points.hpp"

#include <gtest/gtest.h>

#include "io_test_util.hpp"

namespace monoscan::io {
namespace {

TEST(PlyPoints, RoundTripBinaryAndAscii) {
    const auto dir = testing::scratch_dir();
    const std::vector<Eigen::Vector3f> pts{{1.5f, -2.0f, 0.25f}, {0.0f, 3.0f, -1e-3f}};
    write_ply_points(dir / "a.ply", pts);
    EXPECT_EQ(read_ply_points(dir / "a.ply"), pts);
    testing::write_text(
        dir / "b.ply",
        "ply\nformat ascii 1.0\ncomment x\nelement vertex 2\nproperty float x\n"
        "property float y\nproperty float z\nend_header\n1.5 -2 0.25\n0 3 -0.001\n");
    EXPECT_EQ(read_ply_points(dir / "b.ply"), pts);
    write_ply_points(dir / "empty.ply", {});
    EXPECT_TRUE(read_ply_points(dir / "empty.ply").empty());
}

TEST(PlyPoints, CommentGoesIntoTheHeader) {
    const auto dir = testing::scratch_dir();
    const std::vector<Eigen::Vector3f> pts{{1.0f, 2.0f, 3.0f}};
    write_ply_points(dir / "c.ply", pts, "robot frame, metres");
    const std::string bytes = testing::read_text(dir / "c.ply");
    EXPECT_EQ(bytes.rfind("ply\nformat binary_little_endian 1.0\ncomment robot frame, metres\n"
                          "element vertex 1\n",
                          0),
              0u);
    EXPECT_EQ(read_ply_points(dir / "c.ply"), pts);
    write_ply_points(dir / "none.ply", pts);  // no comment: no comment line
    EXPECT_EQ(testing::read_text(dir / "none.ply").find("comment"), std::string::npos);
}

TEST(PlyPoints, BadFilesNameTheProblem) {
    const auto dir = testing::scratch_dir();
    write_ply_points(dir / "a.ply", {{1, 2, 3}, {4, 5, 6}});
    std::string bytes = testing::read_text(dir / "a.ply");
    testing::write_text(dir / "short.ply", bytes.substr(0, bytes.size() - 5));
    const auto msg = [](const std::filesystem::path& p) {
        try {
            read_ply_points(p);
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(msg(dir / "short.ply").find("truncated"), std::string::npos);
    EXPECT_NE(msg(dir / "missing.ply").find("missing.ply"), std::string::npos);
    testing::write_text(dir / "c.ply", "PLY\n");
    EXPECT_NE(msg(dir / "c.ply").find("not a PLY"), std::string::npos);
    testing::write_text(
        dir / "d.ply",
        "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty double x\n"
        "property float y\nproperty float z\nend_header\n");
    EXPECT_NE(msg(dir / "d.ply").find(":4: vertex property 'x' is double"), std::string::npos);
    testing::write_text(
        dir / "e.ply",
        "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
        "property float z\nend_header\nnan 0 0\n");
    EXPECT_NE(msg(dir / "e.ply").find("not finite"), std::string::npos);
}

}  // namespace
}  // namespace monoscan::io

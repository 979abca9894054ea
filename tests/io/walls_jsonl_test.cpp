#include "io/walls_jsonl.hpp"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace monoscan::io {
namespace {

std::filesystem::path temp_file(const std::string& name) {
    return std::filesystem::temp_directory_path() /
           (name + "_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
}

TEST(WallsJsonl, RoundTripsRecords) {
    WallRecord a;
    a.frame = 3;
    a.status = "leak";
    a.unknown_beams = 12;
    segment::WallSegment s;
    s.a = {1.25, -0.5};
    s.b = {2.0, 0.75};
    s.points = 40;
    a.segments = {s, s};
    WallRecord b;
    b.frame = 4;
    const auto path = temp_file("walls_roundtrip.jsonl");
    write_walls_jsonl(path, {a, b});
    const auto back = read_walls_jsonl(path);
    std::filesystem::remove(path);
    ASSERT_EQ(back.size(), 2u);
    EXPECT_EQ(back[0].frame, 3);
    EXPECT_EQ(back[0].status, "leak");
    EXPECT_EQ(back[0].unknown_beams, 12);
    ASSERT_EQ(back[0].segments.size(), 2u);
    EXPECT_DOUBLE_EQ(back[0].segments[1].b.y(), 0.75);
    EXPECT_EQ(back[0].segments[1].points, 40);
    EXPECT_TRUE(back[1].segments.empty());
}

TEST(WallsJsonl, BadLinesNameFileAndLine) {
    const auto path = temp_file("walls_bad.jsonl");
    std::ofstream(path)
        << "{\"frame\":0,\"status\":\"ok\",\"unknown_beams\":0,\"segments\":[]}\n"
        << "{\"frame\":1,\"status\":\"ok\",\"unknown_beams\":0,\"segments\":[[1,2]]}\n";
    try {
        read_walls_jsonl(path);
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(":2"), std::string::npos) << e.what();
    }
    std::filesystem::remove(path);
}

}  // namespace
}  // namespace monoscan::io

#include "io/text.hpp"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <limits>
#include <random>

#include "io_test_util.hpp"

namespace monoscan::io {
namespace {
namespace fs = std::filesystem;
using testing::expect_error;
using testing::scratch_dir;
using testing::write_text;

std::vector<std::string> all_lines(const fs::path& path) {
    LineReader reader(path);
    std::vector<std::string> lines;
    std::string line;
    while (reader.next(line)) lines.push_back(line);
    return lines;
}

TEST(LineReader, PlainGzipCrlfAndLongLines) {
    const fs::path dir = scratch_dir();
    const std::string longline(200000, 'x');
    const std::string text = "a b\r\n\n" + longline + "\nlast";
    write_text(dir / "p.txt", text);
    gzFile gz = gzopen((dir / "z.txt.gz").string().c_str(), "wb");
    gzwrite(gz, text.data(), static_cast<unsigned>(text.size()));
    gzclose(gz);
    for (const char* name : {"p.txt", "z.txt.gz"}) {
        const auto lines = all_lines(dir / name);
        ASSERT_EQ(lines.size(), 4u) << name;
        EXPECT_EQ(lines[0], "a b");
        EXPECT_EQ(lines[1], "");
        EXPECT_EQ(lines[2], longline);
        EXPECT_EQ(lines[3], "last");
    }
}

TEST(LineReader, MissingAndTruncatedGzip) {
    const fs::path dir = scratch_dir();
    expect_error([&] { LineReader r(dir / "none.txt"); }, "none.txt", 0, "file not found");
    std::string text;
    std::mt19937 rng(7);
    for (int i = 0; i < 20000; ++i) text += std::to_string(rng()) + "\n";
    gzFile gz = gzopen((dir / "t.gz").string().c_str(), "wb");
    gzwrite(gz, text.data(), static_cast<unsigned>(text.size()));
    gzclose(gz);
    const std::string bytes = testing::read_text(dir / "t.gz");
    write_text(dir / "t.gz", bytes.substr(0, bytes.size() / 2));
    expect_error([&] { all_lines(dir / "t.gz"); }, "t.gz", 0, "truncated");
}

TEST(Text, SplitAndTrim) {
    EXPECT_EQ(split("a,,b", ',').size(), 3u);
    EXPECT_EQ(split("", ',').size(), 1u);
    EXPECT_EQ(split_whitespace("  a \t b  ").size(), 2u);
    EXPECT_EQ(trim(" \tx y\r\n"), "x y");
}

TEST(Text, StrictNumbers) {
    double v = 0;
    EXPECT_TRUE(parse_double("1.5e3", v));
    EXPECT_EQ(v, 1500.0);
    EXPECT_TRUE(parse_double("+2", v));
    EXPECT_FALSE(parse_double("1.5x", v));
    EXPECT_FALSE(parse_double("", v));
    EXPECT_FALSE(parse_double(" 1", v));
    EXPECT_TRUE(parse_double("inf", v));
    EXPECT_TRUE(std::isinf(v));
    expect_error([] { parse_finite("nan", "f.txt", 3, "x"); }, "f.txt", 3, "x: NaN");
    expect_error([] { parse_finite("-inf", "f.txt", 3, "x"); }, "f.txt", 3, "infinite");
    expect_error([] { parse_finite("abc", "f.txt", 3, "x"); }, "f.txt", 3, "expected a number");
    expect_error([] { parse_finite("", "f.txt", 3, "x"); }, "f.txt", 3, "missing");
    EXPECT_EQ(parse_integer("-12", "f", 1, "n"), -12);
    EXPECT_THROW(parse_integer("1.0", "f", 1, "n"), Error);
    EXPECT_THROW(parse_integer("1e3", "f", 1, "n"), Error);
}

TEST(Text, FormatRoundTripsExactly) {
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> u(-1e6, 1e6);
    for (int i = 0; i < 1000; ++i) {
        const double d = u(rng);
        double back = 0;
        ASSERT_TRUE(parse_double(format_number(d), back));
        EXPECT_EQ(back, d);
        const float f = static_cast<float>(d);
        ASSERT_TRUE(parse_double(format_number(f), back));
        EXPECT_EQ(static_cast<float>(back), f);
    }
    EXPECT_EQ(format_number(0.1), "0.1");
    EXPECT_EQ(format_number(std::numeric_limits<double>::infinity()), "inf");
    EXPECT_EQ(format_number(std::nanf("")), "nan");
}

}  // namespace
}  // namespace monoscan::io

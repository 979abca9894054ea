#include "io/scans_jsonl.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "io_test_util.hpp"

namespace monoscan::io {
namespace {
namespace fs = std::filesystem;
using testing::expect_error;
using testing::read_text;
using testing::scratch_dir;
using testing::write_text;

ScanRecord record(int frame) {
    ScanRecord r;
    r.frame = frame;
    r.scan.stamp = 12.5 + frame;
    r.scan.angle_min = 0.5;
    r.scan.angle_increment = -0.01;
    r.scan.range_min = 0.1;
    r.scan.range_max = 5.0;
    r.scan.ranges = {1.25f, INFINITY, NAN, 0.1f};
    r.scan.sigmas = {0.05f, 0.5f, NAN, 0.001f};
    r.columns = {0, 10, 20, 639};
    r.boundary = {400.5f, NAN, 239.0f, 479.0f};
    return r;
}

TEST(ScansJsonl, RoundTrip) {
    const fs::path file = scratch_dir() / "out" / "scans.jsonl";
    std::vector<ScanRecord> scans{record(0), record(3)};
    scans[1].scan.sigmas.clear();  // sigmas may be empty
    write_scans_jsonl(file, scans);
    const auto back = read_scans_jsonl(file);
    ASSERT_EQ(back.size(), 2u);
    for (std::size_t k = 0; k < 2; ++k) {
        const ScanRecord &a = scans[k], &b = back[k];
        EXPECT_EQ(b.frame, a.frame);
        EXPECT_EQ(b.scan.stamp, a.scan.stamp);
        EXPECT_EQ(b.scan.angle_min, a.scan.angle_min);
        EXPECT_EQ(b.scan.angle_increment, a.scan.angle_increment);
        EXPECT_EQ(b.scan.range_min, a.scan.range_min);
        EXPECT_EQ(b.scan.range_max, a.scan.range_max);
        ASSERT_EQ(b.scan.ranges.size(), 4u);
        EXPECT_EQ(b.scan.ranges[0], 1.25f);
        EXPECT_EQ(b.scan.ranges[1], INFINITY);
        EXPECT_TRUE(std::isnan(b.scan.ranges[2]));
        EXPECT_EQ(b.scan.ranges[3], 0.1f);
        EXPECT_EQ(b.scan.sigmas.size(), a.scan.sigmas.size());
        EXPECT_EQ(b.columns, a.columns);
        EXPECT_EQ(b.boundary[0], 400.5f);
        EXPECT_TRUE(std::isnan(b.boundary[1]));
        EXPECT_EQ(b.line, static_cast<int>(k) + 1);
    }
    EXPECT_EQ(back[0].scan.sigmas[3], 0.001f);
    // Each record knows its line in the file (for errors), blank lines counted.
    std::stringstream text;
    text << "\n" << std::ifstream(file).rdbuf();
    std::ofstream(file) << text.str();
    const auto shifted = read_scans_jsonl(file);
    ASSERT_EQ(shifted.size(), 2u);
    EXPECT_EQ(shifted[0].line, 2);
    EXPECT_EQ(shifted[1].line, 3);
}

// The scan's confidence (pipeline/scan_confidence.hpp): written to 4 decimals when set, read
// back; a record without one has none; outside [0, 1] or not a number is an error.
TEST(ScansJsonl, ConfidenceRoundTripAndChecks) {
    const fs::path file = scratch_dir() / "confidence" / "scans.jsonl";
    std::vector<ScanRecord> scans{record(0), record(1)};
    scans[0].confidence = 0.831264;
    write_scans_jsonl(file, scans);
    EXPECT_NE(read_text(file).find(",\"confidence\":0.8313}"), std::string::npos)
        << read_text(file);
    const auto back = read_scans_jsonl(file);
    ASSERT_EQ(back.size(), 2u);
    ASSERT_TRUE(back[0].confidence);
    EXPECT_DOUBLE_EQ(*back[0].confidence, 0.8313);
    EXPECT_FALSE(back[1].confidence);
    scans[1].confidence = 1.5;
    EXPECT_THROW(write_scans_jsonl(file, scans), std::invalid_argument);
    const std::string good = read_text(file);
    for (const char* bad : {"1.2", "-0.1", "null", "\"high\""}) {
        std::string text = good;
        text.replace(text.find("0.8313"), 6, bad);
        write_text(file, text);
        expect_error([&] { read_scans_jsonl(file); }, file, 1, "confidence");
    }
}

TEST(ScansJsonl, TextIsDesignMdLayout) {
    const fs::path file = scratch_dir() / "scans.jsonl";
    write_scans_jsonl(file, {record(7)});
    const std::string text = read_text(file);
    EXPECT_EQ(text,
              "{\"frame\":7,\"stamp\":19.5,\"angle_min\":0.5,\"angle_increment\":-0.01,"
              "\"range_min\":0.1,\"range_max\":5.0,\"ranges\":[1.25,\"inf\",null,0.1],"
              "\"sigmas\":[0.05,0.5,null,0.001],\"columns\":[0,10,20,639],"
              "\"boundary\":[400.5,null,239.0,479.0]}\n");
}

TEST(ScansJsonl, WriterRejectsInconsistentRecords) {
    const fs::path file = scratch_dir() / "scans.jsonl";
    ScanRecord r = record(0);
    r.scan.sigmas.pop_back();
    EXPECT_THROW(write_scans_jsonl(file, {r}), std::invalid_argument);
    r = record(0);
    r.boundary.pop_back();
    EXPECT_THROW(write_scans_jsonl(file, {r}), std::invalid_argument);
    r = record(0);
    r.scan.ranges[0] = -INFINITY;
    EXPECT_THROW(write_scans_jsonl(file, {r}), std::invalid_argument);
    EXPECT_FALSE(fs::exists(file));
}

class BadScans : public ::testing::Test {
  protected:
    void SetUp() override {
        file = scratch_dir() / "scans.jsonl";
        write_scans_jsonl(file, {record(0)});
        good = read_text(file);
        good.pop_back();  // the newline
    }
    // The good line with `from` replaced by `to`, as line 2 after a good line 1.
    void second_line(const std::string& from, const std::string& to) {
        std::string bad = good;
        const auto at = bad.find(from);
        ASSERT_NE(at, std::string::npos) << from;
        bad.replace(at, from.size(), to);
        write_text(file, good + "\n" + bad + "\n");
    }
    fs::path file;
    std::string good;
};

TEST_F(BadScans, TruncatedLine) {
    write_text(file, good + "\n" + good.substr(0, good.size() / 2) + "\n");
    expect_error([&] { read_scans_jsonl(file); }, file, 2, "invalid JSON");
}

TEST_F(BadScans, WrongSizes) {
    second_line("\"sigmas\":[0.05,", "\"sigmas\":[");
    expect_error([&] { read_scans_jsonl(file); }, file, 2, "sigmas has 3 values, ranges 4");
    second_line("\"boundary\":[400.5,", "\"boundary\":[");
    expect_error([&] { read_scans_jsonl(file); }, file, 2, "boundary has 3 values, columns 4");
    second_line("\"columns\":[0,10,20,639],\"boundary\":[400.5,",
                "\"columns\":[0,10,20],\"boundary\":[");
    expect_error([&] { read_scans_jsonl(file); }, file, 2, "one column per beam");
}

TEST_F(BadScans, NaNAndNonNumbers) {
    second_line("\"range_max\":5.0", "\"range_max\":null");
    expect_error([&] { read_scans_jsonl(file); }, file, 2, "range_max: expected a number");
    second_line("[1.25,", "[\"nan\",");
    expect_error([&] { read_scans_jsonl(file); }, file, 2, "ranges[0]");
    second_line("[1.25,", "[NaN,");
    expect_error([&] { read_scans_jsonl(file); }, file, 2, "invalid JSON");
    second_line("[1.25,", "[-1.25,");
    expect_error([&] { read_scans_jsonl(file); }, file, 2, "negative range");
    second_line("\"frame\":0", "\"frame\":1.5");
    expect_error([&] { read_scans_jsonl(file); }, file, 2, "frame");
    second_line("[0,10,", "[0.5,10,");
    expect_error([&] { read_scans_jsonl(file); }, file, 2, "columns");
    second_line("\"range_min\":0.1", "\"range_min\":7");
    expect_error([&] { read_scans_jsonl(file); }, file, 2, "range_min < range_max");
}

TEST_F(BadScans, MissingAndUnknownFields) {
    second_line("\"stamp\":12.5,", "");
    expect_error([&] { read_scans_jsonl(file); }, file, 2, "missing field 'stamp'");
    second_line("\"stamp\":12.5,", "\"stamp\":12.5,\"extra\":1,");
    expect_error([&] { read_scans_jsonl(file); }, file, 2, "unknown field 'extra'");
    write_text(file, "[1, 2]\n");
    expect_error([&] { read_scans_jsonl(file); }, file, 1, "expected a JSON object");
    expect_error([&] { read_scans_jsonl(file.parent_path() / "none.jsonl"); }, "none.jsonl", 0,
                 "file not found");
}

}  // namespace
}  // namespace monoscan::io

namespace monoscan::io {
namespace {
TEST(ScansJsonl, DamagedFilesNeverCrash) {
    const fs::path file = testing::scratch_dir() / "scans.jsonl";
    write_scans_jsonl(file, {record(0), record(1)});
    const int rejected = testing::expect_no_crash(file, testing::read_text(file), 40,
                                                  [&] { read_scans_jsonl(file); });
    EXPECT_GT(rejected, 10);
}
}  // namespace
}  // namespace monoscan::io

#include "io/map_server.hpp"

#include <gtest/gtest.h>

#include <random>

#include <opencv2/imgcodecs.hpp>

#include "io_test_util.hpp"

namespace monoscan::io {
namespace {
namespace fs = std::filesystem;
using testing::expect_error;
using testing::read_text;
using testing::scratch_dir;
using testing::write_text;

const fs::path kTinyMap = fs::path(MONOSCAN_TEST_DATA) / "io" / "tiny_map.yaml";

TEST(MapServer, TinyGoldenMapTrinary) {
    const MapServerMap m = read_map(kTinyMap);
    EXPECT_EQ(m.width, 4);
    EXPECT_EQ(m.height, 3);
    EXPECT_DOUBLE_EQ(m.resolution, 0.5);
    EXPECT_DOUBLE_EQ(m.origin_x, -1.0);
    EXPECT_DOUBLE_EQ(m.origin_y, 2.0);
    EXPECT_DOUBLE_EQ(m.origin_yaw, 0.25);
    EXPECT_EQ(m.mode, "trinary");
    // Row 0 in memory is the bottom row of the image: 0 0 254 254.
    EXPECT_EQ(m.at(0, 0), 100);
    EXPECT_EQ(m.at(0, 2), 0);
    // Top image row (memory row 2): 254 0 205 128 -> free, occupied, unknown, unknown.
    EXPECT_EQ(m.at(2, 0), 0);
    EXPECT_EQ(m.at(2, 1), 100);
    EXPECT_EQ(m.at(2, 2), -1);  // 205: p = 0.19608 > 0.196, the map_saver trick
    EXPECT_EQ(m.at(2, 3), -1);
    // Middle row: 255 10 230 200.
    EXPECT_EQ(m.at(1, 0), 0);
    EXPECT_EQ(m.at(1, 1), 100);
    EXPECT_EQ(m.at(1, 2), 0);   // p = 0.098
    EXPECT_EQ(m.at(1, 3), -1);  // p = 0.216
}

// map_server's rule for one grey value, written out for the test.
int reference(int value, bool negate, const std::string& mode, double occ_th, double free_th) {
    double c = value;
    if (negate) c = 255 - c;
    if (mode == "raw") return static_cast<std::int8_t>(static_cast<int>(c));
    const double occ = (255 - c) / 255.0;
    if (occ > occ_th) return 100;
    if (occ < free_th) return 0;
    if (mode == "trinary") return -1;
    return static_cast<int>(99 * (occ - free_th) / (occ_th - free_th));
}

TEST(MapServer, ModesAndNegateMatchMapServer) {
    const fs::path dir = scratch_dir();
    cv::Mat grey(1, 256, CV_8UC1);
    for (int v = 0; v < 256; ++v) grey.at<std::uint8_t>(0, v) = static_cast<std::uint8_t>(v);
    cv::imwrite((dir / "g.png").string(), grey);
    for (const std::string mode : {"trinary", "scale", "raw"}) {
        for (int negate = 0; negate < 2; ++negate) {
            write_text(dir / "m.yaml",
                       "image: g.png\nresolution: 0.1\norigin: [0, 0, 0]\n"
                       "mode: " +
                           mode + "\nnegate: " + std::to_string(negate) +
                           "\noccupied_thresh: 0.7\nfree_thresh: 0.2\n");
            const MapServerMap m = read_map(dir / "m.yaml");
            ASSERT_EQ(m.width, 256);
            for (int v = 0; v < 256; ++v)
                ASSERT_EQ(m.at(0, v), reference(v, negate == 1, mode, 0.7, 0.2))
                    << mode << " negate " << negate << " value " << v;
        }
    }
}

TEST(MapServer, ColourAndTransparentPixels) {
    const fs::path dir = scratch_dir();
    cv::Mat bgra(1, 2, CV_8UC4);
    bgra.at<cv::Vec4b>(0, 0) = {255, 255, 255, 255};  // white, opaque: free
    bgra.at<cv::Vec4b>(0, 1) = {120, 120, 120, 0};    // grey, transparent: unknown in scale
    cv::imwrite((dir / "c.png").string(), bgra);
    write_text(dir / "m.yaml", "image: c.png\nresolution: 1\norigin: [0, 0, 0]\nmode: scale\n");
    const MapServerMap m = read_map(dir / "m.yaml");
    EXPECT_EQ(m.at(0, 0), 0);
    EXPECT_EQ(m.at(0, 1), -1);
}

TEST(MapServer, RoundTripLikeMapSaver) {
    const fs::path dir = scratch_dir();
    MapServerMap m;
    m.width = 7;
    m.height = 5;
    m.resolution = 0.05;
    m.origin_x = -3.25;
    m.origin_y = 1.0 / 3.0;
    m.origin_yaw = 0.1;
    std::mt19937 rng(3);
    const std::int8_t values[] = {-1, 0, 100};
    for (int i = 0; i < m.width * m.height; ++i) m.cells.push_back(values[rng() % 3]);
    write_map(dir / "sub" / "map", m);
    EXPECT_TRUE(fs::exists(dir / "sub" / "map.pgm"));
    const std::string pgm = read_text(dir / "sub" / "map.pgm");
    EXPECT_EQ(pgm.substr(0, 3), "P5\n");
    // OpenCV (like map_server) reads the image; check map_saver's pixel values and row order.
    const cv::Mat img = cv::imread((dir / "sub" / "map.pgm").string(), cv::IMREAD_UNCHANGED);
    ASSERT_EQ(img.type(), CV_8UC1);
    const auto expected_px = [](int v) { return v == 0 ? 254 : v == 100 ? 0 : 205; };
    EXPECT_EQ(img.at<std::uint8_t>(0, 0), expected_px(m.at(m.height - 1, 0)));
    EXPECT_EQ(img.at<std::uint8_t>(4, 6), expected_px(m.at(0, 6)));
    const MapServerMap r = read_map(dir / "sub" / "map.yaml");
    EXPECT_EQ(r.width, m.width);
    EXPECT_EQ(r.height, m.height);
    EXPECT_EQ(r.cells, m.cells);
    EXPECT_EQ(r.resolution, m.resolution);
    EXPECT_EQ(r.origin_y, m.origin_y);
    EXPECT_EQ(r.origin_yaw, m.origin_yaw);
    EXPECT_NE(read_text(dir / "sub" / "map.yaml").find("image: map.pgm"), std::string::npos);
}

TEST(MapServer, SaverThresholdsInBetweenValues) {
    const fs::path dir = scratch_dir();
    MapServerMap m;
    m.width = 5;
    m.height = 1;
    m.cells = {10, 19, 50, 65, 99};  // <= 19.6 free, >= 65 occupied, else unknown
    write_map(dir / "t", m);
    const MapServerMap r = read_map(dir / "t.yaml");
    EXPECT_EQ(r.cells, (std::vector<std::int8_t>{0, 0, -1, 100, 100}));
}

TEST(MapServer, WriterRejectsImpossibleMaps) {
    const fs::path dir = scratch_dir();
    MapServerMap m;
    m.width = 2;
    m.height = 2;
    m.cells = {0, 0, 0};
    EXPECT_THROW(write_map(dir / "a", m), std::invalid_argument);
    m.cells.push_back(0);
    m.resolution = -0.05;
    EXPECT_THROW(write_map(dir / "a", m), std::invalid_argument);
    EXPECT_FALSE(fs::exists(dir / "a.yaml"));
}

class BadMap : public ::testing::Test {
  protected:
    void SetUp() override {
        dir = scratch_dir();
        cv::imwrite((dir / "m.pgm").string(), cv::Mat(2, 3, CV_8UC1, cv::Scalar(254)));
    }
    void yaml(const std::string& text) { write_text(dir / "m.yaml", text); }
    fs::path dir;
    const std::string base = "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n";
};

TEST_F(BadMap, NegativeOrZeroResolution) {
    yaml("image: m.pgm\nresolution: -0.05\norigin: [0, 0, 0]\n");
    expect_error([&] { read_map(dir / "m.yaml"); }, "m.yaml", 2, "resolution: must be positive");
    yaml("image: m.pgm\nresolution: 0\norigin: [0, 0, 0]\n");
    expect_error([&] { read_map(dir / "m.yaml"); }, "m.yaml", 2, "must be positive");
    yaml("image: m.pgm\nresolution: nan\norigin: [0, 0, 0]\n");
    expect_error([&] { read_map(dir / "m.yaml"); }, "m.yaml", 2, "NaN");
}

TEST_F(BadMap, UnknownKeyAndBadValues) {
    yaml(base + "occupied_threshold: 0.6\n");
    expect_error([&] { read_map(dir / "m.yaml"); }, "m.yaml", 4,
                 "unknown key 'occupied_threshold'");
    yaml(base + "mode: fancy\n");
    expect_error([&] { read_map(dir / "m.yaml"); }, "m.yaml", 4, "mode");
    yaml(base + "free_thresh: 0.7\n");
    expect_error([&] { read_map(dir / "m.yaml"); }, "m.yaml", 4, "free_thresh < occupied_thresh");
    yaml(base + "negate: 2\n");
    expect_error([&] { read_map(dir / "m.yaml"); }, "m.yaml", 4, "negate");
    yaml("image: m.pgm\nresolution: 0.05\norigin: [0, 0]\n");
    expect_error([&] { read_map(dir / "m.yaml"); }, "m.yaml", 3, "origin");
    yaml("image: m.pgm\nresolution: 0.05\n");
    expect_error([&] { read_map(dir / "m.yaml"); }, "m.yaml", 0, "missing 'origin'");
    yaml("image: m.pgm\nresolution: [0.05\n");
    expect_error([&] { read_map(dir / "m.yaml"); }, "m.yaml", 0, "YAML");
}

TEST_F(BadMap, MissingOrUnreadableImage) {
    yaml("image: other.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n");
    expect_error([&] { read_map(dir / "m.yaml"); }, "m.yaml", 1, "image file not found");
    // A name longer than the system allows (fuzzing found it): not found, not a crash.
    yaml("image: " + std::string(300, 'i') + ".pgm\nresolution: 0.05\norigin: [0, 0, 0]\n");
    expect_error([&] { read_map(dir / "m.yaml"); }, "m.yaml", 1, "image file not found");
    write_text(dir / "bad.pgm", "P5\n3 2\n255\n\x01");  // truncated pixel data
    yaml("image: bad.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n");
    expect_error([&] { read_map(dir / "m.yaml"); }, "bad.pgm", 0,
                 "truncated pixel data (1 of 6 bytes)");
    write_text(dir / "bad.pgm", "P5\n3 2\n65535\n\x01");
    expect_error([&] { read_map(dir / "m.yaml"); }, "bad.pgm", 0, "8-bit");
    write_text(dir / "bad.pgm", "P5\n3");
    expect_error([&] { read_map(dir / "m.yaml"); }, "bad.pgm", 0, "header");
    write_text(dir / "bad.pgm", "not an image");
    expect_error([&] { read_map(dir / "m.yaml"); }, "bad.pgm", 0, "not an image file");
    cv::imwrite((dir / "d.png").string(), cv::Mat(2, 2, CV_16UC1, cv::Scalar(9)));
    yaml("image: d.png\nresolution: 0.05\norigin: [0, 0, 0]\n");
    expect_error([&] { read_map(dir / "m.yaml"); }, "d.png", 0, "8-bit");
    expect_error([&] { read_map(dir / "none.yaml"); }, "none.yaml", 0, "file not found");
}

}  // namespace
}  // namespace monoscan::io

namespace monoscan::io {
namespace {
TEST(MapServer, DamagedFilesNeverCrash) {
    const fs::path dir = testing::scratch_dir();
    fs::copy_file(kTinyMap.parent_path() / "tiny_map.pgm", dir / "tiny_map.pgm");
    const std::string yaml = testing::read_text(kTinyMap);
    int rejected =
        testing::expect_no_crash(dir / "m.yaml", yaml, 40, [&] { read_map(dir / "m.yaml"); });
    EXPECT_GT(rejected, 10);
    testing::write_text(dir / "m.yaml", yaml);
    const std::string pgm = testing::read_text(dir / "tiny_map.pgm");
    rejected =
        testing::expect_no_crash(dir / "tiny_map.pgm", pgm, 40, [&] { read_map(dir / "m.yaml"); });
    EXPECT_GT(rejected, 5);
}
}  // namespace
}  // namespace monoscan::io

// The limits and checks of docs/robustness.md where values enter: ROS camera_info files, the
// position limit, the map's cell limit, the simulator's world limit, image files checked before
// the decoder, and staging folders of killed runs removed by the next run.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/error.hpp"
#include "io/camera_yaml.hpp"
#include "io/images.hpp"
#include "io/staged_dataset.hpp"
#include "io/text.hpp"
#include "io/world_yaml.hpp"
#include "io_test_util.hpp"
#include "mapping/config.hpp"
#include "mapping/log_odds_update.hpp"

namespace monoscan::io {
namespace {
namespace fs = std::filesystem;
using testing::expect_error;
using testing::scratch_dir;
using testing::write_text;

// What ROS's camera_calibration writes (camera_calibration_parsers' YAML layout).
const char* kRosCameraInfo = R"(image_width: 640
image_height: 480
camera_name: narrow_stereo
camera_matrix:
  rows: 3
  cols: 3
  data: [525.0, 0.0, 319.5, 0.0, 526.0, 239.5, 0.0, 0.0, 1.0]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [0.1, -0.2, 0.001, 0.002, 0.05]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
projection_matrix:
  rows: 3
  cols: 4
  data: [525.0, 0.0, 319.5, 0.0, 0.0, 526.0, 239.5, 0.0, 0.0, 0.0, 1.0, 0.0]
)";

TEST(RosCameraInfo, IsReadWithoutTheOpenCvHeader) {
    const fs::path file = scratch_dir() / "camera_info.yaml";
    write_text(file, kRosCameraInfo);
    const CameraModel c = read_camera_yaml(file);
    EXPECT_EQ(c.width, 640);
    EXPECT_EQ(c.height, 480);
    EXPECT_DOUBLE_EQ(c.fx, 525.0);
    EXPECT_DOUBLE_EQ(c.fy, 526.0);
    EXPECT_DOUBLE_EQ(c.cx, 319.5);
    EXPECT_DOUBLE_EQ(c.cy, 239.5);
    EXPECT_DOUBLE_EQ(c.distortion[0], 0.1);
    EXPECT_DOUBLE_EQ(c.distortion[4], 0.05);
    EXPECT_EQ(c.mounting.height_m, CameraMounting{}.height_m);  // no mounting keys: defaults
    EXPECT_FALSE(read_calibration_record(file).nr_of_frames);
}

TEST(RosCameraInfo, RationalPolynomialNeedsItsExtraTermsZero) {
    const fs::path file = scratch_dir() / "camera_info.yaml";
    std::string text = testing::replace_once(kRosCameraInfo, "plumb_bob", "rational_polynomial");
    text = testing::replace_once(text, "cols: 5\n  data: [0.1, -0.2, 0.001, 0.002, 0.05]",
                                 "cols: 8\n  data: [0.1, -0.2, 0.001, 0.002, 0.05, 0, 0, 0]");
    write_text(file, text);
    EXPECT_DOUBLE_EQ(read_camera_yaml(file).distortion[4], 0.05);
    write_text(file, testing::replace_once(text, "0.05, 0, 0, 0]", "0.05, 0.3, 0, 0]"));
    expect_error([&] { read_camera_yaml(file); }, file, 9, "term 6 is not zero");
}

TEST(RosCameraInfo, EveryNumberMustBeFinite) {
    const fs::path file = scratch_dir() / "camera_info.yaml";
    write_text(file,
               testing::replace_once(kRosCameraInfo, "[525.0, 0.0, 319.5", "[.nan, 0.0, 319.5"));
    expect_error([&] { read_camera_yaml(file); }, file, 7,
                 "camera_matrix.data: NaN is not allowed");
    write_text(file, testing::replace_once(kRosCameraInfo, "0.001, 0.002", ".inf, 0.002"));
    expect_error([&] { read_camera_yaml(file); }, file, 12,
                 "distortion_coefficients.data: infinite value is not allowed");
}

TEST(RosCameraInfo, OpenCvsLayoutIsStillWritten) {
    const fs::path ros = scratch_dir() / "camera_info.yaml", out = scratch_dir() / "camera.yml";
    write_text(ros, kRosCameraInfo);
    const CameraModel c = read_camera_yaml(ros);
    write_camera_yaml(out, c);
    EXPECT_EQ(testing::read_text(out).rfind("%YAML:1.0", 0), 0u);
    const CameraModel back = read_camera_yaml(out);
    EXPECT_DOUBLE_EQ(back.fx, c.fx);
    EXPECT_DOUBLE_EQ(back.distortion[1], c.distortion[1]);
}

TEST(Limits, CoordinatesBeyondTheLimitAreRefusedWithTheLimit) {
    EXPECT_DOUBLE_EQ(parse_coordinate("-999999", "f.csv", 3, "gt_x"), -999999.0);
    expect_error([] { parse_coordinate("1e10", "f.csv", 3, "gt_x"); }, "f.csv", 3,
                 "gt_x: 1e10 m is beyond the position limit of +-1e+06 m");
    expect_error([] { parse_coordinate(".nan", "f.csv", 3, "gt_x"); }, "f.csv", 3,
                 "gt_x: NaN is not allowed");
}

TEST(Limits, MapExtentIsCheckedInFloatingPoint) {
    mapping::MappingConfig config;
    EXPECT_EQ(mapping::map_extent_problem(0, 0, 100, 100, config), "");
    const std::string far = mapping::map_extent_problem(0, 0, 1e6, 10, config);
    EXPECT_NE(far.find("the map would span 1e+06 x 10 m"), std::string::npos) << far;
    EXPECT_NE(far.find("more than the limit of 5e+07 cells"), std::string::npos) << far;
    EXPECT_NE(mapping::map_extent_problem(0, 0, NAN, 1, config), "");
    EXPECT_NE(mapping::map_extent_problem(-1e300, 0, 1e300, 1, config), "");  // would overflow
    config.resolution_m = 1e-6;  // a 10 m room at a micrometre: 1e14 cells
    EXPECT_NE(mapping::map_extent_problem(0, 0, 10, 10, config), "");
}

TEST(Limits, InserterRefusesAFarPoseBeforeTheGridGrows) {
    mapping::MappingConfig config;
    mapping::LogOddsInserter inserter(config);
    mapping::OccupancyGrid grid = mapping::make_occupancy_grid(config);
    RangeScan scan;
    scan.angle_min = -0.5;
    scan.angle_increment = 0.5;
    scan.range_max = 8.0;
    scan.ranges = {2.0f, 2.0f, 2.0f};
    inserter.insert(scan, Pose2(1.0, 1.0, 0.0), grid);
    const std::size_t cells = grid.geometry().cell_count();
    EXPECT_GT(cells, 0u);
    // 1e10 m would overflow the int cell index (the issue's segfault); 1e6 m is 16 GB.
    for (const double x : {1e10, 1e6, 1e5}) {
        EXPECT_THROW(inserter.insert(scan, Pose2(x, 1.0, 0.0), grid), std::invalid_argument) << x;
        EXPECT_EQ(grid.geometry().cell_count(), cells) << x;
    }
}

TEST(Limits, AWallPastTheWorldLimitIsRefused) {
    const std::string world =
        "name: w\nmaterials:\n  m: {type: paint, color: [0.5, 0.5, 0.5]}\nfloor: {material: m}\n"
        "walls:\n  - {from: [0, 0], to: [1e9, 0], height: 2, material: m}\n";
    expect_error([&] { parse_world(world, "w.yaml"); }, "w.yaml", 6,
                 "walls[0]: end points must be finite (within +-500 m of the origin");
    expect_error(
        [&] { parse_world(testing::replace_once(world, "[1e9, 0]", "[.nan, 0]"), "w.yaml"); },
        "w.yaml", 6, "walls[0]: to must be finite");
}

std::string png_bytes() {
    std::vector<uchar> bytes;
    cv::imencode(".png", cv::Mat(20, 30, CV_8UC3, cv::Scalar(10, 200, 30)), bytes);
    return {bytes.begin(), bytes.end()};
}

TEST(ImageFiles, AWholePngReads) {
    const fs::path file = scratch_dir() / "a.png";
    write_text(file, png_bytes());
    EXPECT_EQ(read_color_image(file, 30, 20).cols, 30);
}

TEST(ImageFiles, ATruncatedOrDamagedPngIsRefusedBeforeTheDecoder) {
    const fs::path file = scratch_dir() / "a.png";
    const std::string png = png_bytes();
    write_text(file, png.substr(0, png.size() - 20));
    expect_error([&] { read_color_image(file); }, file, 0, "truncated PNG file");
    std::string damaged = png;
    damaged[damaged.size() / 2] = static_cast<char>(damaged[damaged.size() / 2] ^ 0x55);
    write_text(file, damaged);
    expect_error([&] { read_color_image(file); }, file, 0,
                 "damaged PNG file (a chunk's CRC is wrong)");
    write_text(file, "GIF89a....");
    expect_error([&] { read_color_image(file); }, file, 0, "not an image file");
}

TEST(ImageFiles, ATruncatedJpegIsRefused) {
    std::vector<uchar> bytes;
    cv::imencode(".jpg", cv::Mat(16, 16, CV_8UC3, cv::Scalar(90, 90, 90)), bytes);
    const fs::path file = scratch_dir() / "a.jpg";
    write_text(file, std::string(bytes.begin(), bytes.end() - 10));
    expect_error([&] { read_color_image(file); }, file, 0, "truncated JPEG file");
}

// The staging folder of a run killed with kill -9 is removed by the next run on that target;
// that of a run still going is not.
TEST(StagedDatasetLeftovers, AKilledRunsStagingIsRemovedByTheNextRun) {
    const fs::path dir = scratch_dir();
    const pid_t child = fork();
    if (child == 0) {
        pause();  // stands for a `monoscan sim` about to be killed
        _exit(0);
    }
    ASSERT_GT(child, 0);
    const fs::path dead = dir / (".run.partial-" + std::to_string(child));
    write_text(dead / "images" / "000000.png", "half a run");
    write_text(dir / (".run.old-" + std::to_string(child)) / "frames.csv", "old parts");
    kill(child, SIGKILL);
    waitpid(child, nullptr, 0);
    const fs::path live = dir / (".run.partial-" + std::to_string(getppid()));
    write_text(live / "x", "a run going on");
    const fs::path other = dir / ".other.partial-1";  // another target's
    write_text(other / "x", "not ours");
    {
        StagedDataset staged(dir / "run");
        EXPECT_FALSE(fs::exists(dead));
        EXPECT_FALSE(fs::exists(dir / (".run.old-" + std::to_string(child))));
        EXPECT_TRUE(fs::exists(live));
        EXPECT_TRUE(fs::exists(other));
    }
}

}  // namespace
}  // namespace monoscan::io

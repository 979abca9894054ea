#include "io/dataset.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "io/camera_yaml.hpp"
#include "io_test_util.hpp"

namespace monoscan::io {
namespace {
namespace fs = std::filesystem;
using testing::expect_error;
using testing::read_text;
using testing::scratch_dir;
using testing::write_text;

constexpr const char* kHeader =
    "index,stamp,image,mask,depth,truth,odom_x,odom_y,odom_theta,gt_x,gt_y,gt_theta\n";

CameraModel test_camera() {
    CameraModel c;
    c.width = 8;
    c.height = 6;
    c.fx = 10.5;
    c.fy = 11.25;
    c.cx = 3.5;
    c.cy = 2.5;
    c.distortion = {-0.25, 0.1, 0.001, -0.002, 0.05};
    c.mounting.height_m = 0.42;
    c.mounting.pitch_rad = 12.0 * std::numbers::pi / 180.0;
    c.mounting.roll_rad = -0.5 * std::numbers::pi / 180.0;
    c.mounting.yaw_rad = 3.0 * std::numbers::pi / 180.0;
    c.mounting.x_m = 0.1;
    c.mounting.y_m = -0.02;
    return c;
}

void write_png(const fs::path& path) {
    fs::create_directories(path.parent_path());
    cv::imwrite(path.string(), cv::Mat(6, 8, CV_8UC3, cv::Scalar(1, 2, 3)));
}

Dataset small_dataset(const fs::path& root) {
    Dataset d;
    d.root = root;
    d.info.name = "unit test: three frames";
    d.info.source = "sim:lab seed 1";
    d.info.camera = test_camera();
    d.info.range_min_m = 0.2;
    d.info.range_max_m = 4.5;
    d.info.depth_scale_m = 0.0002;
    for (int i = 0; i < 3; ++i) {
        FrameRecord f;
        f.index = i;
        f.stamp = 1000.0 + 0.1 * i;
        f.image = "images/" + std::to_string(i) + ".png";
        write_png(root / f.image);
        if (i != 1) {
            f.mask = "masks/" + std::to_string(i) + ".png";
            write_png(root / f.mask);
            f.odom = Pose2(0.1 * i, -0.2 * i, 0.3 * i);
        }
        if (i == 2) {
            f.truth = "truth/2.csv";
            write_text(root / f.truth, "column,boundary_row,floor_range_m\n");
            f.gt_pose = Pose2(1.0 / 3.0, 2.0, -3.0);
        }
        d.frames.push_back(f);
    }
    return d;
}

void expect_same_camera(const CameraModel& a, const CameraModel& b) {
    EXPECT_EQ(a.width, b.width);
    EXPECT_EQ(a.height, b.height);
    EXPECT_DOUBLE_EQ(a.fx, b.fx);
    EXPECT_DOUBLE_EQ(a.fy, b.fy);
    EXPECT_DOUBLE_EQ(a.cx, b.cx);
    EXPECT_DOUBLE_EQ(a.cy, b.cy);
    for (std::size_t i = 0; i < 5; ++i) EXPECT_DOUBLE_EQ(a.distortion[i], b.distortion[i]);
    EXPECT_NEAR(a.mounting.height_m, b.mounting.height_m, 1e-12);
    EXPECT_NEAR(a.mounting.pitch_rad, b.mounting.pitch_rad, 1e-12);
    EXPECT_NEAR(a.mounting.roll_rad, b.mounting.roll_rad, 1e-12);
    EXPECT_NEAR(a.mounting.yaw_rad, b.mounting.yaw_rad, 1e-12);
    EXPECT_NEAR(a.mounting.x_m, b.mounting.x_m, 1e-12);
    EXPECT_NEAR(a.mounting.y_m, b.mounting.y_m, 1e-12);
}

TEST(Dataset, RoundTrip) {
    const fs::path root = scratch_dir();
    const Dataset written = small_dataset(root);
    write_dataset(written);
    const Dataset read = read_dataset(root);
    EXPECT_EQ(read.info.name, written.info.name);
    EXPECT_EQ(read.info.source, written.info.source);
    expect_same_camera(read.info.camera, written.info.camera);
    EXPECT_DOUBLE_EQ(read.info.range_min_m, 0.2);
    EXPECT_DOUBLE_EQ(read.info.range_max_m, 4.5);
    EXPECT_DOUBLE_EQ(read.info.depth_scale_m, 0.0002);
    EXPECT_EQ(read.info.laser_log, "");
    ASSERT_EQ(read.frames.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
        const FrameRecord &a = read.frames[i], &b = written.frames[i];
        EXPECT_EQ(a.index, b.index);
        EXPECT_EQ(a.stamp, b.stamp);  // shortest round-trip formatting: exact
        EXPECT_EQ(a.image, b.image);
        EXPECT_EQ(a.mask, b.mask);
        EXPECT_EQ(a.depth, b.depth);
        EXPECT_EQ(a.truth, b.truth);
        ASSERT_EQ(a.odom.has_value(), b.odom.has_value());
        if (a.odom) {
            EXPECT_EQ(a.odom->x, b.odom->x);
            EXPECT_EQ(a.odom->theta, b.odom->theta);
        }
        ASSERT_EQ(a.gt_pose.has_value(), b.gt_pose.has_value());
        if (a.gt_pose) {
            EXPECT_EQ(a.gt_pose->x, b.gt_pose->x);
        }
    }
    EXPECT_EQ(read.resolve("images/0.png"), root / "images/0.png");
    // Writing what was read gives the same files.
    const std::string yaml = read_text(root / "dataset.yaml");
    const std::string csv = read_text(root / "frames.csv");
    write_dataset(read);
    EXPECT_EQ(read_text(root / "dataset.yaml"), yaml);
    EXPECT_EQ(read_text(root / "frames.csv"), csv);
    EXPECT_EQ(csv.substr(0, csv.find('\n') + 1), kHeader);
}

TEST(Dataset, RgbdIrColumnsColourViewAndMaterialsRoundTrip) {
    const fs::path root = scratch_dir();
    Dataset written = small_dataset(root);
    written.info.colour_fov = std::array<int, 4>{0, 1, 8, 4};
    written.info.materials = {
        {1, "lawn", true, false}, {2, "tall_grass", true, true}, {3, "rock", false, false}};
    written.frames[0].infrared = "infrared/0.png";
    written.frames[0].material = "material/0.png";
    written.frames[0].depth_fan = "depth_fan/0.png";
    for (const auto* p :
         {&written.frames[0].infrared, &written.frames[0].material, &written.frames[0].depth_fan})
        write_png(root / *p);
    write_dataset(written);
    const std::string csv = read_text(root / "frames.csv");
    EXPECT_EQ(csv.substr(0, csv.find('\n')),
              std::string(kHeader).substr(0, std::string(kHeader).size() - 1) +
                  ",infrared,material,depth_fan");
    const Dataset read = read_dataset(root);
    ASSERT_TRUE(read.info.colour_fov);
    EXPECT_EQ((*read.info.colour_fov)[1], 1);
    EXPECT_EQ((*read.info.colour_fov)[3], 4);
    ASSERT_EQ(read.info.materials.size(), 3u);
    EXPECT_EQ(read.info.materials[1].name, "tall_grass");
    EXPECT_TRUE(read.info.materials[1].moves);
    EXPECT_FALSE(read.info.materials[2].traversable);
    EXPECT_EQ(read.frames[0].depth_fan, "depth_fan/0.png");
    EXPECT_EQ(read.frames[1].infrared, "");
    const std::string yaml = read_text(root / "dataset.yaml");
    write_dataset(read);
    EXPECT_EQ(read_text(root / "dataset.yaml"), yaml);
    EXPECT_EQ(read_text(root / "frames.csv"), csv);
    // A listed file that is missing is named with its column.
    fs::remove(root / "depth_fan/0.png");
    expect_error([&] { (void)read_dataset(root); }, "frames.csv", 2, "depth_fan: file not found");
}

TEST(Dataset, OmnidirectionalRingRoundTrip) {
    const fs::path root = scratch_dir();
    Dataset written = small_dataset(root);
    write_dataset(written);
    EXPECT_EQ(read_text(root / "dataset.yaml").find("omni"), std::string::npos);  // perspective
    camera::OmniConfig omni;
    omni.centre_u_px = 319.5;
    omni.inner_radius_px = 35.5;
    omni.outer_radius_px = 210;
    omni.columns = 640;
    written.info.omni = omni;
    write_dataset(written);
    const Dataset read = read_dataset(root);
    ASSERT_TRUE(read.info.omni);
    EXPECT_EQ(read.info.omni->centre_u_px, 319.5);
    EXPECT_EQ(read.info.omni->centre_v_px, omni.centre_v_px);
    EXPECT_EQ(read.info.omni->inner_radius_px, 35.5);
    EXPECT_EQ(read.info.omni->outer_radius_px, 210.0);
    EXPECT_EQ(read.info.omni->columns, 640);
    EXPECT_EQ(read.info.omni->rows, 0);
    // A ring that is inside out names the file and the omni block's line.
    std::string yaml = read_text(root / "dataset.yaml");
    const std::string outer = "outer_radius_px: 210";
    ASSERT_NE(yaml.find(outer), std::string::npos);
    write_text(root / "dataset.yaml",
               yaml.replace(yaml.find(outer), outer.size(), "outer_radius_px: 20"));
    try {
        read_dataset(root);
        FAIL() << "no error";
    } catch (const Error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("dataset.yaml:"), std::string::npos) << what;
        EXPECT_NE(what.find("outer_radius_px"), std::string::npos) << what;
    }
}

TEST(Dataset, CameraFileReferenceWithMountingOverride) {
    const fs::path root = scratch_dir();
    Dataset d = small_dataset(root);
    CameraModel in_file = test_camera();
    in_file.mounting = CameraMounting{};
    write_camera_yaml(root / "calib" / "camera.yml", in_file);
    d.info.camera_file = "calib/camera.yml";
    write_dataset(d);
    EXPECT_EQ(read_text(root / "dataset.yaml").find("camera_matrix"), std::string::npos);
    const Dataset read = read_dataset(root);
    EXPECT_EQ(read.info.camera_file, "calib/camera.yml");
    expect_same_camera(read.info.camera, d.info.camera);  // mounting from dataset.yaml
}

TEST(Dataset, OpenCvMatrixLayoutAccepted) {
    const fs::path root = scratch_dir();
    write_dataset(small_dataset(root));
    write_text(root / "dataset.yaml",
               "format: monoscan-dataset\nversion: 1\ncamera:\n  image_width: 8\n"
               "  image_height: 6\n  camera_matrix: !!opencv-matrix\n    rows: 3\n    cols: 3\n"
               "    dt: d\n    data: [10, 0, 4, 0, 10, 3, 0, 0, 1]\n");
    const Dataset read = read_dataset(root);
    EXPECT_DOUBLE_EQ(read.info.camera.fx, 10.0);
    EXPECT_DOUBLE_EQ(read.info.camera.cy, 3.0);
    EXPECT_DOUBLE_EQ(read.info.range_max_m, 5.0);  // default
}

// ---- bad dataset.yaml ---------------------------------------------------------------------

class BadDatasetYaml : public ::testing::Test {
  protected:
    void SetUp() override {
        root = scratch_dir();
        write_dataset(small_dataset(root));
        yaml = read_text(root / "dataset.yaml");
    }
    // Replaces the first line that starts with `key` by `replacement` (or appends it).
    void set_line(const std::string& key, const std::string& replacement) {
        std::string out, line;
        std::istringstream in(yaml);
        bool done = false;
        while (std::getline(in, line)) {
            if (!done && line.rfind(key, 0) == 0) {
                out += replacement + "\n";
                done = true;
            } else {
                out += line + "\n";
            }
        }
        if (!done) out += replacement + "\n";
        write_text(root / "dataset.yaml", out);
    }
    int line_of(const std::string& key) const {
        std::istringstream in(read_text(root / "dataset.yaml"));
        std::string line;
        for (int n = 1; std::getline(in, line); ++n)
            if (line.find(key) != std::string::npos) return n;
        return -1;
    }
    fs::path root;
    std::string yaml;
};

TEST_F(BadDatasetYaml, UnknownKeyNamesKeyAndLine) {
    set_line("laser_log", "laser_logg: x.log");
    expect_error([&] { read_dataset(root); }, "dataset.yaml", line_of("laser_logg"),
                 "unknown key 'laser_logg'");
}

TEST_F(BadDatasetYaml, UnknownCameraKey) {
    set_line("  mount_y_m", "  mount_z_m: 1");
    expect_error([&] { read_dataset(root); }, "dataset.yaml", line_of("mount_z_m"),
                 "unknown key 'mount_z_m'");
}

TEST_F(BadDatasetYaml, NegativeDepthScale) {
    set_line("depth_scale_m", "depth_scale_m: -0.001");
    expect_error([&] { read_dataset(root); }, "dataset.yaml", line_of("depth_scale_m"),
                 "must be positive");
}

TEST_F(BadDatasetYaml, NaNRange) {
    set_line("range_max_m", "range_max_m: nan");
    expect_error([&] { read_dataset(root); }, "dataset.yaml", line_of("range_max_m"), "NaN");
    set_line("range_max_m", "range_max_m: .nan");
    expect_error([&] { read_dataset(root); }, "dataset.yaml", line_of("range_max_m"),
                 "NaN is not allowed");
}

TEST_F(BadDatasetYaml, RangeMaxBelowMin) {
    set_line("range_max_m", "range_max_m: 0.1");
    expect_error([&] { read_dataset(root); }, "dataset.yaml", 0, "range_min_m < range_max_m");
}

TEST_F(BadDatasetYaml, WrongFormatOrVersion) {
    set_line("format", "format: something-else");
    expect_error([&] { read_dataset(root); }, "dataset.yaml", 1, "format");
    set_line("format", "format: monoscan-dataset");
    set_line("version", "version: 2");
    expect_error([&] { read_dataset(root); }, "dataset.yaml", 2, "unsupported version");
}

TEST_F(BadDatasetYaml, NegativeFocalLength) {
    set_line("  camera_matrix", "  camera_matrix: [-10, 0, 4, 0, 10, 3, 0, 0, 1]");
    expect_error([&] { read_dataset(root); }, "dataset.yaml", 0, "fx");
}

TEST_F(BadDatasetYaml, TruncatedYaml) {
    write_text(root / "dataset.yaml", yaml.substr(0, yaml.find("camera_matrix") + 20));
    expect_error([&] { read_dataset(root); }, "dataset.yaml", 0, "");
}

TEST_F(BadDatasetYaml, MissingFiles) {
    fs::remove(root / "dataset.yaml");
    expect_error([&] { read_dataset(root); }, "dataset.yaml", 0, "file not found");
    expect_error([&] { read_dataset(root / "nope"); }, "nope", 0, "not found");
    write_text(root / "dataset.yaml", yaml);
    fs::remove(root / "frames.csv");
    expect_error([&] { read_dataset(root); }, "frames.csv", 0, "file not found");
}

TEST_F(BadDatasetYaml, MissingLaserLog) {
    set_line("laser_log", "laser_log: laser.log.gz");
    expect_error([&] { read_dataset(root); }, "dataset.yaml", line_of("laser_log"),
                 "file not found");
}

// ---- bad frames.csv -----------------------------------------------------------------------

class BadFrames : public ::testing::Test {
  protected:
    void SetUp() override {
        root = scratch_dir();
        write_dataset(small_dataset(root));
    }
    void frames(const std::string& rows) { write_text(root / "frames.csv", kHeader + rows); }
    fs::path root;
};

TEST_F(BadFrames, TruncatedLine) {
    frames("0,1.0,images/0.png,,,,,,,,,\n1,1.1,images/1.png,,");
    expect_error([&] { read_dataset(root); }, "frames.csv", 3, "expected 12 columns, got 5");
}

TEST_F(BadFrames, TooManyColumns) {
    frames("0,1.0,images/0.png,,,,,,,,,,\n");
    expect_error([&] { read_dataset(root); }, "frames.csv", 2, "got 13");
}

TEST_F(BadFrames, NotANumberAndNaN) {
    frames("0,abc,images/0.png,,,,,,,,,\n");
    expect_error([&] { read_dataset(root); }, "frames.csv", 2, "stamp: expected a number");
    frames("0,1,images/0.png,,,,nan,0,0,,,\n");
    expect_error([&] { read_dataset(root); }, "frames.csv", 2, "odom_x: NaN");
    frames("0,1,images/0.png,,,,,,,1,2,inf\n");
    expect_error([&] { read_dataset(root); }, "frames.csv", 2, "gt_theta: infinite");
}

TEST_F(BadFrames, PartialPose) {
    frames("0,1,images/0.png,,,,1,2,,,,\n");
    expect_error([&] { read_dataset(root); }, "frames.csv", 2, "all three or none");
}

TEST_F(BadFrames, MissingImage) {
    frames("0,1,,,,,,,,,,\n");
    expect_error([&] { read_dataset(root); }, "frames.csv", 2, "image: missing");
    frames("0,1,images/9.png,,,,,,,,,\n");
    expect_error([&] { read_dataset(root); }, "frames.csv", 2, "file not found: images/9.png");
    frames("0,1,images/0.png,masks/1.png,,,,,,,,\n");
    expect_error([&] { read_dataset(root); }, "frames.csv", 2, "mask: file not found");
}

TEST_F(BadFrames, DuplicateAndNonConsecutiveIndices) {
    frames("0,1,images/0.png,,,,,,,,,\n0,2,images/1.png,,,,,,,,,\n");
    expect_error([&] { read_dataset(root); }, "frames.csv", 3, "duplicate index 0");
    frames("0,1,images/0.png,,,,,,,,,\n2,2,images/1.png,,,,,,,,,\n");
    expect_error([&] { read_dataset(root); }, "frames.csv", 3, "index 2 out of order");
    frames("1,1,images/0.png,,,,,,,,,\n");
    expect_error([&] { read_dataset(root); }, "frames.csv", 2, "expected 0");
    frames("0.5,1,images/0.png,,,,,,,,,\n");
    expect_error([&] { read_dataset(root); }, "frames.csv", 2, "index: expected an integer");
}

TEST_F(BadFrames, WrongHeaderOrEmpty) {
    write_text(root / "frames.csv", "index,stamp,image\n0,1,images/0.png\n");
    expect_error([&] { read_dataset(root); }, "frames.csv", 1, "header");
    frames("");
    expect_error([&] { read_dataset(root); }, "frames.csv", 0, "no frames");
}

TEST(Dataset, WriterRejectsBrokenTables) {
    const fs::path root = scratch_dir();
    Dataset d = small_dataset(root);
    d.frames[1].index = 5;
    EXPECT_THROW(write_dataset(d), std::invalid_argument);
    d = small_dataset(root);
    d.frames[0].image = "a,b.png";
    EXPECT_THROW(write_dataset(d), std::invalid_argument);
    d = small_dataset(root);
    d.info.depth_scale_m = -1;
    EXPECT_THROW(write_dataset(d), std::invalid_argument);
    EXPECT_FALSE(fs::exists(root / "frames.csv"));  // nothing written
}

// ---- column truth -------------------------------------------------------------------------

TEST(ColumnTruth, RoundTripWithInfAndNaN) {
    const fs::path dir = scratch_dir();
    ColumnTruth t;
    t.boundary_row = {400.5f, NAN, 0.0f, 479.0f};
    t.floor_range_m = {1.25f, NAN, INFINITY, 0.1f};
    write_column_truth(dir / "t.csv", t);
    const ColumnTruth r = read_column_truth(dir / "t.csv", 4);
    ASSERT_EQ(r.boundary_row.size(), 4u);
    EXPECT_EQ(r.boundary_row[0], 400.5f);
    EXPECT_TRUE(std::isnan(r.boundary_row[1]));
    EXPECT_TRUE(std::isnan(r.floor_range_m[1]));
    EXPECT_EQ(r.floor_range_m[2], INFINITY);
    EXPECT_EQ(r.floor_range_m[3], 0.1f);
}

TEST(ColumnTruth, EmptyCellsAreUnknown) {
    const fs::path dir = scratch_dir();
    write_text(dir / "t.csv", "column,boundary_row,floor_range_m\n0,,\n1,12,inf\n");
    const ColumnTruth r = read_column_truth(dir / "t.csv", 2);
    EXPECT_TRUE(std::isnan(r.boundary_row[0]));
    EXPECT_TRUE(std::isnan(r.floor_range_m[0]));
    EXPECT_EQ(r.boundary_row[1], 12.0f);
}

TEST(ColumnTruth, ThinColumnRoundTrip) {
    const fs::path dir = scratch_dir();
    ColumnTruth t;
    t.boundary_row = {400.5f, NAN, 300.0f};
    t.floor_range_m = {1.25f, INFINITY, 2.0f};
    t.thin = {1, 0, 0};
    write_column_truth(dir / "t.csv", t);
    // No boundary: an empty cell, not 0.
    EXPECT_EQ(read_text(dir / "t.csv"),
              "column,boundary_row,floor_range_m,thin\n0,400.5,1.25,1\n1,nan,inf,\n2,300,2,0\n");
    const ColumnTruth r = read_column_truth(dir / "t.csv", 3);
    EXPECT_EQ(r.thin, (std::vector<std::uint8_t>{1, 0, 0}));
    EXPECT_EQ(r.boundary_row[0], 400.5f);
    EXPECT_EQ(r.floor_range_m[2], 2.0f);
}

TEST(ColumnTruth, ThreeColumnFilesStillRead) {
    const fs::path dir = scratch_dir();
    ColumnTruth t;
    t.boundary_row = {10.0f, NAN};
    t.floor_range_m = {1.0f, NAN};
    write_column_truth(dir / "t.csv", t);  // no thin flags: the old 3-column layout
    EXPECT_EQ(read_text(dir / "t.csv"), "column,boundary_row,floor_range_m\n0,10,1\n1,nan,nan\n");
    const ColumnTruth r = read_column_truth(dir / "t.csv", 2);
    EXPECT_TRUE(r.thin.empty());
    EXPECT_EQ(r.boundary_row[0], 10.0f);
}

TEST(ColumnTruth, BadThinColumn) {
    const fs::path dir = scratch_dir();
    const fs::path f = dir / "t.csv";
    const std::string h = "column,boundary_row,floor_range_m,thin\n";
    write_text(f, h + "0,1,2,1\n1,1,2\n");
    expect_error([&] { read_column_truth(f, 2); }, f, 3, "expected 4 columns");
    write_text(f, h + "0,1,2,2\n");
    expect_error([&] { read_column_truth(f, 1); }, f, 2, "thin: expected 0, 1 or empty");
    write_text(f, "column,boundary_row,floor_range_m,thick\n0,1,2,1\n");
    expect_error([&] { read_column_truth(f, 1); }, f, 1, "expected the header line");
    ColumnTruth t;
    t.boundary_row = {1.0f, 2.0f};
    t.floor_range_m = {1.0f, 2.0f};
    t.thin = {1};
    EXPECT_THROW(write_column_truth(f, t), std::invalid_argument);
    t.thin = {1, 3};
    EXPECT_THROW(write_column_truth(f, t), std::invalid_argument);
}

TEST(ColumnTruth, BadInput) {
    const fs::path dir = scratch_dir();
    const fs::path f = dir / "t.csv";
    const std::string h = "column,boundary_row,floor_range_m\n";
    write_text(f, h + "0,1,2\n1,1\n");
    expect_error([&] { read_column_truth(f, 2); }, f, 3, "expected 3 columns");
    write_text(f, h + "0,1,2\n");
    expect_error([&] { read_column_truth(f, 2); }, f, 2, "expected one per image column (2)");
    write_text(f, h + "0,1,2\n1,1,2\n2,1,2\n");
    expect_error([&] { read_column_truth(f, 2); }, f, 4, "more rows");
    write_text(f, h + "0,x,2\n");
    expect_error([&] { read_column_truth(f, 1); }, f, 2, "boundary_row: expected a number");
    write_text(f, h + "0,1,-2\n");
    expect_error([&] { read_column_truth(f, 1); }, f, 2, "negative");
    write_text(f, h + "1,1,2\n");
    expect_error([&] { read_column_truth(f, 2); }, f, 2, "out of order");
    write_text(f, h + "0,inf,2\n");
    expect_error([&] { read_column_truth(f, 1); }, f, 2, "boundary_row: infinite");
    expect_error([&] { read_column_truth(dir / "none.csv", 1); }, "none.csv", 0, "not found");
}

// ---- frame ranges -------------------------------------------------------------------------

TEST(FrameRange, PythonSliceSemantics) {
    EXPECT_EQ(parse_frame_range("", 10), std::make_pair(0, 10));
    EXPECT_EQ(parse_frame_range("2:5", 10), std::make_pair(2, 5));
    EXPECT_EQ(parse_frame_range("3:", 10), std::make_pair(3, 10));
    EXPECT_EQ(parse_frame_range(":4", 10), std::make_pair(0, 4));
    EXPECT_EQ(parse_frame_range(":", 10), std::make_pair(0, 10));
    EXPECT_EQ(parse_frame_range("5:100", 10), std::make_pair(5, 10));
    EXPECT_EQ(parse_frame_range("-3:", 10), std::make_pair(7, 10));
    EXPECT_EQ(parse_frame_range(" 1 : 2 ", 10), std::make_pair(1, 2));
}

TEST(FrameRange, Rejects) {
    EXPECT_THROW(parse_frame_range("5", 10), Error);
    EXPECT_THROW(parse_frame_range("a:b", 10), Error);
    EXPECT_THROW(parse_frame_range("1:2:3", 10), Error);
    EXPECT_THROW(parse_frame_range("5:5", 10), Error);
    EXPECT_THROW(parse_frame_range("20:", 10), Error);
    EXPECT_THROW(parse_frame_range("", 0), Error);
    try {
        parse_frame_range("x:", 10);
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("--frames"), std::string::npos);
    }
}

}  // namespace
}  // namespace monoscan::io

namespace monoscan::io {
namespace {
TEST(Dataset, DamagedFilesNeverCrash) {
    const fs::path root = testing::scratch_dir();
    write_dataset(small_dataset(root));
    const std::string yaml = testing::read_text(root / "dataset.yaml");
    const std::string csv = testing::read_text(root / "frames.csv");
    int rejected =
        testing::expect_no_crash(root / "dataset.yaml", yaml, 40, [&] { read_dataset(root); });
    EXPECT_GT(rejected, 10);
    testing::write_text(root / "dataset.yaml", yaml);
    rejected = testing::expect_no_crash(root / "frames.csv", csv, 40, [&] { read_dataset(root); });
    EXPECT_GT(rejected, 10);
}
}  // namespace
}  // namespace monoscan::io

#include "io/camera_yaml.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>

#include <opencv2/core.hpp>

#include "io_test_util.hpp"

namespace monoscan::io {
namespace {
namespace fs = std::filesystem;
using testing::expect_error;
using testing::read_text;
using testing::scratch_dir;
using testing::write_text;

const fs::path kLeft =
    fs::path(MONOSCAN_SHARED_DATA) / "calib" / "opencv-left" / "left_intrinsics.yml";

TEST(CameraYaml, ReadsOpenCvCalibrationSampleOutput) {
    if (!fs::exists(kLeft)) GTEST_SKIP() << "no shared data";
    const CameraModel c = read_camera_yaml(kLeft);
    EXPECT_EQ(c.width, 640);
    EXPECT_EQ(c.height, 480);
    EXPECT_NEAR(c.fx, 535.916, 1e-3);
    EXPECT_NEAR(c.fy, 535.916, 1e-3);
    EXPECT_NEAR(c.cx, 342.283, 1e-3);
    EXPECT_NEAR(c.cy, 235.571, 1e-3);
    EXPECT_NEAR(c.distortion[0], -0.26637260909660682, 1e-15);
    EXPECT_NEAR(c.distortion[4], 0.23839153080878486, 1e-15);
    EXPECT_EQ(c.mounting.height_m, CameraMounting{}.height_m);  // no mounting keys: defaults
}

CameraModel sample() {
    CameraModel c;
    c.width = 320;
    c.height = 240;
    c.fx = 300.25;
    c.fy = 301.5;
    c.cx = 160.125;
    c.cy = 119.75;
    c.distortion = {-0.3, 0.12, 0.001, -0.0005, -0.02};
    c.mounting.height_m = 0.55;
    c.mounting.pitch_rad = 20.0 * std::numbers::pi / 180.0;
    c.mounting.roll_rad = 1.0 * std::numbers::pi / 180.0;
    c.mounting.yaw_rad = -2.0 * std::numbers::pi / 180.0;
    c.mounting.x_m = 0.12;
    c.mounting.y_m = 0.01;
    return c;
}

TEST(CameraYaml, RoundTripAndOpenCvCanReadIt) {
    const fs::path dir = scratch_dir();
    const CameraModel c = sample();
    write_camera_yaml(dir / "cam.yml", c);
    const CameraModel r = read_camera_yaml(dir / "cam.yml");
    EXPECT_EQ(r.width, c.width);
    EXPECT_EQ(r.height, c.height);
    EXPECT_DOUBLE_EQ(r.fx, c.fx);
    EXPECT_DOUBLE_EQ(r.cy, c.cy);
    for (std::size_t i = 0; i < 5; ++i) EXPECT_DOUBLE_EQ(r.distortion[i], c.distortion[i]);
    EXPECT_NEAR(r.mounting.pitch_rad, c.mounting.pitch_rad, 1e-12);
    EXPECT_NEAR(r.mounting.yaw_rad, c.mounting.yaw_rad, 1e-12);
    EXPECT_NEAR(r.mounting.height_m, c.mounting.height_m, 1e-12);

    // Plain OpenCV reads the same matrices.
    cv::FileStorage fs((dir / "cam.yml").string(), cv::FileStorage::READ);
    ASSERT_TRUE(fs.isOpened());
    cv::Mat K, D;
    fs["camera_matrix"] >> K;
    fs["distortion_coefficients"] >> D;
    EXPECT_EQ(static_cast<int>(fs["image_width"]), 320);
    EXPECT_DOUBLE_EQ(K.at<double>(0, 0), c.fx);
    EXPECT_DOUBLE_EQ(K.at<double>(1, 2), c.cy);
    EXPECT_EQ(D.total(), 5u);
    EXPECT_DOUBLE_EQ(D.at<double>(4), c.distortion[4]);
    EXPECT_NEAR(static_cast<double>(fs["mount_pitch_deg"]), 20.0, 1e-12);
}

// Written as OpenCV's YAML whatever the name; OpenCV's JSON layout is read (JSON is YAML), its
// XML is refused: OpenCV's XML parser crashes on damaged files (fuzz/corpus/camera_yaml).
TEST(CameraYaml, JsonIsReadXmlIsRefused) {
    const CameraModel c = sample();
    const fs::path dir = scratch_dir();
    for (const char* name : {"cam.xml", "cam.json", "cam.txt"}) {
        write_camera_yaml(dir / name, c);
        EXPECT_EQ(read_text(dir / name).rfind("%YAML:1.0", 0), 0u) << name;
        EXPECT_DOUBLE_EQ(read_camera_yaml(dir / name).fx, c.fx) << name;
    }
    for (const char* format : {"xml", "json"}) {
        const fs::path file = dir / (std::string("opencv.") + format);
        {
            cv::FileStorage out(file.string(), cv::FileStorage::WRITE);
            out << "image_width" << c.width << "image_height" << c.height;
            out << "camera_matrix" << cv::Mat(cv::Matx33d(c.fx, 0, c.cx, 0, c.fy, c.cy, 0, 0, 1));
            out << "distortion_coefficients"
                << cv::Mat(cv::Matx<double, 5, 1>(c.distortion.data()));
            out << "mount_pitch_deg" << 20.0;
        }
        if (std::string(format) == "xml") {
            expect_error([&] { read_camera_yaml(file); }, file, 1, "an XML file");
            continue;
        }
        const CameraModel r = read_camera_yaml(file);
        EXPECT_DOUBLE_EQ(r.fx, c.fx);
        EXPECT_DOUBLE_EQ(r.distortion[4], c.distortion[4]);
        EXPECT_NEAR(r.mounting.pitch_rad, c.mounting.pitch_rad, 1e-12);
    }
}

TEST(CameraYaml, CalibrationRecordRoundTrip) {
    const fs::path dir = scratch_dir();
    // Without a record, no record keys.
    write_camera_yaml(dir / "plain.yml", sample());
    const CalibrationRecord none = read_calibration_record(dir / "plain.yml");
    EXPECT_FALSE(none.avg_reprojection_error_px.has_value());
    EXPECT_FALSE(none.nr_of_frames.has_value());
    // With one, OpenCV's keys, which read_camera_yaml accepts and read_calibration_record reads.
    CalibrationRecord record;
    record.avg_reprojection_error_px = 0.409;
    record.nr_of_frames = 13;
    write_camera_yaml(dir / "cam.yml", sample(), record);
    EXPECT_DOUBLE_EQ(read_camera_yaml(dir / "cam.yml").fx, sample().fx);
    const CalibrationRecord back = read_calibration_record(dir / "cam.yml");
    ASSERT_TRUE(back.avg_reprojection_error_px.has_value());
    EXPECT_DOUBLE_EQ(*back.avg_reprojection_error_px, 0.409);
    ASSERT_TRUE(back.nr_of_frames.has_value());
    EXPECT_EQ(*back.nr_of_frames, 13);
    cv::FileStorage fs((dir / "cam.yml").string(), cv::FileStorage::READ);
    EXPECT_DOUBLE_EQ(static_cast<double>(fs["avg_reprojection_error"]), 0.409);
    // Bad values: one-line errors naming the file and the key's line.
    const std::string text = read_text(dir / "cam.yml");
    const auto with_line = [&](const std::string& key, const std::string& line) {
        const std::size_t at = text.find(key + ":");
        const std::size_t end = text.find('\n', at);
        EXPECT_NE(at, std::string::npos) << key;
        return text.substr(0, at) + line + text.substr(end);
    };
    const auto line_of = [&](const std::string& key) {
        return 1 +
               static_cast<int>(std::count(
                   text.begin(), text.begin() + static_cast<std::ptrdiff_t>(text.find(key)), '\n'));
    };
    write_text(dir / "bad.yml", with_line("avg_reprojection_error", "avg_reprojection_error: -1."));
    expect_error([&] { read_calibration_record(dir / "bad.yml"); }, dir / "bad.yml",
                 line_of("avg_reprojection_error"), "avg_reprojection_error");
    write_text(dir / "bad2.yml", with_line("nr_of_frames", "nr_of_frames: 1.5"));
    expect_error([&] { read_calibration_record(dir / "bad2.yml"); }, dir / "bad2.yml",
                 line_of("nr_of_frames"), "nr_of_frames");
    record.avg_reprojection_error_px = -0.5;
    EXPECT_THROW(write_camera_yaml(dir / "neg.yml", sample(), record), std::invalid_argument);
    EXPECT_FALSE(fs::exists(dir / "neg.yml"));
}

TEST(CameraYaml, AcceptsFlatListsAndFourTerms) {
    const fs::path f = scratch_dir() / "c.yaml";
    write_text(f,
               "%YAML:1.0\n---\nimage_width: 10\nimage_height: 8\n"
               "camera_matrix: [5, 0, 4.5, 0, 6, 3.5, 0, 0, 1]\n"
               "distortion_coefficients: [0.1, 0.2, 0.0, 0.0]\nmount_height_m: 1.5\n");
    const CameraModel c = read_camera_yaml(f);
    EXPECT_DOUBLE_EQ(c.fy, 6.0);
    EXPECT_DOUBLE_EQ(c.distortion[1], 0.2);
    EXPECT_DOUBLE_EQ(c.distortion[4], 0.0);
    EXPECT_DOUBLE_EQ(c.mounting.height_m, 1.5);
}

class BadCameraYaml : public ::testing::Test {
  protected:
    void SetUp() override {
        file = scratch_dir() / "cam.yml";
        write_camera_yaml(file, sample());
        text = read_text(file);
    }
    void replace(const std::string& from, const std::string& to) {
        std::string t = text;
        const auto at = t.find(from);
        ASSERT_NE(at, std::string::npos) << from;
        t.replace(at, from.size(), to);
        write_text(file, t);
    }
    int line_of(const std::string& key) const {
        std::istringstream in(read_text(file));
        std::string line;
        for (int n = 1; std::getline(in, line); ++n)
            if (line.rfind(key, 0) == 0) return n;
        return -1;
    }
    fs::path file;
    std::string text;
};

TEST_F(BadCameraYaml, UnknownKeyWithLine) {
    replace("mount_x_m", "mount_z_m");
    expect_error([&] { read_camera_yaml(file); }, file, line_of("mount_z_m"),
                 "unknown key 'mount_z_m'");
}

TEST_F(BadCameraYaml, NaNNumber) {
    replace("mount_height_m: ", "mount_height_m: .nan #");
    expect_error([&] { read_camera_yaml(file); }, file, line_of("mount_height_m"), "NaN");
}

TEST_F(BadCameraYaml, NegativeFocalLengthAndSize) {
    replace("image_width: 320", "image_width: -320");
    expect_error([&] { read_camera_yaml(file); }, file, line_of("image_width"),
                 "positive whole number");
    write_text(file, text);
    text = read_text(file);
    replace("data: [ 3.0025", "data: [ -3.0025");
    expect_error([&] { read_camera_yaml(file); }, file, 0, "fx");
}

TEST_F(BadCameraYaml, WrongMatrixShapeOrMissing) {
    replace("rows: 3", "rows: 1");
    expect_error([&] { read_camera_yaml(file); }, file, 0, "camera_matrix");
    write_text(file, "%YAML:1.0\n---\nimage_width: 10\nimage_height: 8\n");
    expect_error([&] { read_camera_yaml(file); }, file, 0, "missing camera_matrix");
    write_text(file,
               "%YAML:1.0\n---\nimage_width: 10\nimage_height: 8\n"
               "camera_matrix: [5, 0.5, 4.5, 0, 6, 3.5, 0, 0, 1]\n");
    expect_error([&] { read_camera_yaml(file); }, file, 5, "zero skew");
    write_text(file,
               "%YAML:1.0\n---\nimage_width: 10\nimage_height: 8\n"
               "camera_matrix: [5, 0, 4.5, 0, 6, 3.5, 0, 0, 1]\n"
               "distortion_coefficients: [0, 0, 0, 0, 0, 0.3, 0, 0]\n");
    expect_error([&] { read_camera_yaml(file); }, file, 0, "5-term");
}

// In OpenCV's layout too, matrix errors and repeated keys name their line (yaml-cpp's marks).
TEST_F(BadCameraYaml, OpenCvLayoutErrorsHaveTheirLine) {
    replace("rows: 3", "rows: 1");
    expect_error([&] { read_camera_yaml(file); }, file, line_of("camera_matrix") + 4,
                 "camera_matrix: rows x cols (1 x 3) does not match the 9 numbers of data");
    write_text(file, text + "mount_x_m: 0.5\n");
    expect_error([&] { read_camera_yaml(file); }, file,
                 static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 1,
                 "duplicate key 'mount_x_m'");
}

TEST_F(BadCameraYaml, TruncatedOrGarbageOrMissing) {
    write_text(file, text.substr(0, text.find("data:") + 12));
    expect_error([&] { read_camera_yaml(file); }, file, 0, "");
    write_text(file, "\x01\x02 not yaml [[[");
    expect_error([&] { read_camera_yaml(file); }, file, 0, "");
    expect_error([&] { read_camera_yaml(file.parent_path() / "none.yml"); }, "none.yml", 0,
                 "file not found");
}

// OpenCV's YAML parser does not return on this file (fuzzing found it); yaml-cpp reads it as
// one text scalar, not a mapping of keys.
TEST_F(BadCameraYaml, FileThatHangsOpenCvIsRefused) {
    write_text(file, "%YAML:1.\n s:d\n_d\n-");
    expect_error([&] { read_camera_yaml(file); }, file, 2, "expected a mapping of keys");
    expect_error([&] { read_calibration_record(file); }, file, 2, "expected a mapping of keys");
}

TEST_F(BadCameraYaml, ControlBytesAreRefusedWithTheirLine) {  // another file OpenCV hangs on
    write_text(file, std::string("%YAML:1.0\n---\nimage_width: 3\x01\n", 30));
    expect_error([&] { read_camera_yaml(file); }, file, 3, "not a text file (control byte 1)");
}

}  // namespace
}  // namespace monoscan::io

namespace monoscan::io {
namespace {
TEST(CameraYaml, DamagedFilesNeverCrash) {
    const fs::path file = testing::scratch_dir() / "cam.yml";
    write_camera_yaml(file, sample());
    const int rejected = testing::expect_no_crash(file, testing::read_text(file), 40,
                                                  [&] { read_camera_yaml(file); });
    EXPECT_GT(rejected, 10);
}
}  // namespace
}  // namespace monoscan::io

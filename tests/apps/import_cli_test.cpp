// `monoscan import rgbd` and `monoscan import kitti` end to end on the real frames of
// ../shared/data (skipped when they are absent): the floor or road the labels give, the mounting
// the dataset gets, each frame's truth derived with that frame's own geometry, and one-line
// errors for inputs that do not fit together.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "cli_harness.hpp"
#include "core/camera_model.hpp"
#include "io/camera_yaml.hpp"
#include "io/dataset.hpp"
#include "io/images.hpp"

namespace {
namespace fs = std::filesystem;
using namespace monoscan::cli_test;  // CmdResult, run(), work_dir(), slurp(), lines()

const fs::path kShared = MONOSCAN_SHARED_DATA;
const fs::path kTum = kShared / "rgbd" / "tum-desk";
const fs::path kKitti = kShared / "road" / "kitti-um";

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

double degrees(double rad) { return rad * 180.0 / M_PI; }

// Share of a mask's pixels with the given value.
double share(const monoscan::io::Dataset& d, int frame, std::uint8_t value) {
    const auto mask = monoscan::io::read_mask(d.resolve(d.frames.at(frame).mask));
    return static_cast<double>(std::count(mask.data.begin(), mask.data.end(), value)) /
           static_cast<double>(mask.data.size());
}

// Columns of a frame's truth with a finite range.
int finite_ranges(const monoscan::io::Dataset& d, int frame) {
    const auto truth =
        monoscan::io::read_column_truth(d.resolve(d.frames.at(frame).truth), d.info.camera.width);
    return static_cast<int>(std::count_if(truth.floor_range_m.begin(), truth.floor_range_m.end(),
                                          [](float r) { return std::isfinite(r); }));
}

// A copy of KITTI's calib_um_000000.txt with `from` replaced by `to` in it.
fs::path edited_calib(const std::string& name, const std::string& from, const std::string& to) {
    std::string text = slurp(kKitti / "calib_um_000000.txt");
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    const fs::path out = work_dir() / name;
    std::ofstream(out, std::ios::binary) << text;
    return out;
}

std::string import_kitti(const std::string& calib, const fs::path& out) {
    return "import kitti --images " + quoted(kKitti / "um_00000[01].png") + " --labels " +
           quoted(kKitti / "um_road_*.png") + " --calib " + calib + " --out " + quoted(out);
}

// The failing command's one-line error names `file` and says `what`.
void expect_one_line_error(const CmdResult& r, const std::string& file, const std::string& what) {
    EXPECT_EQ(r.code, 1) << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
}

TEST(ImportRgbd, TumDeskFloorGivesTheMountingAndTheLabels) {
    if (!fs::exists(kTum / "1_depth.png")) GTEST_SKIP() << "no " << kTum;
    const fs::path out = work_dir() / "tum";
    const CmdResult r = run("import rgbd --color " + quoted(kTum / "[12].png") + " --depth " +
                            quoted(kTum / "[12]_depth.png") + " --depth-scale 0.0002 --camera " +
                            quoted(fs::path(MONOSCAN_SOURCE_DIR) / "data/cameras/tum-fr2.yaml") +
                            " --out " + quoted(out));
    ASSERT_EQ(r.code, 0) << r.err;
    const auto d = monoscan::io::read_dataset(out);
    ASSERT_EQ(d.frames.size(), 2u);
    // The floor fits of the two frames (docs/results.md): 1.585 and 1.595 m, pitch 30.7 and
    // 29.2 deg; the dataset takes their median.
    EXPECT_NEAR(d.info.camera.mounting.height_m, 1.590, 0.005);
    EXPECT_NEAR(degrees(d.info.camera.mounting.pitch_rad), 29.95, 0.1);
    EXPECT_DOUBLE_EQ(d.info.depth_scale_m, 0.0002);
    for (int f = 0; f < 2; ++f) {
        SCOPED_TRACE(f);
        EXPECT_TRUE(fs::exists(d.resolve(d.frames[f].depth)));
        EXPECT_GT(share(d, f, 255), 0.10);  // floor 14-15 %
        EXPECT_LT(share(d, f, 255), 0.20);
        EXPECT_GT(share(d, f, 0), 0.40);  // obstacle 50-52 %
        EXPECT_GT(finite_ranges(d, f), 300);
    }
    EXPECT_NE(r.out.find("1.png: floor"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("dataset mounting (median)"), std::string::npos) << r.out;
}

// The TUM cameras shipped for `import rgbd --camera`: each reads, is 640x480, and takes pixels to
// rays and back, out to the image corners (fr1's strong distortion terms included, where the
// iterative undistortion must converge).
TEST(TumCameras, ShippedFilesReadAndRoundTripPixels) {
    const fs::path dir = fs::path(MONOSCAN_SOURCE_DIR) / "data" / "cameras";
    for (const std::string name : {"tum-fr1.yaml", "tum-fr2.yaml", "tum-fr3.yaml"}) {
        const monoscan::CameraModel cam = monoscan::io::read_camera_yaml(dir / name);
        EXPECT_EQ(cam.width, 640) << name;
        EXPECT_EQ(cam.height, 480) << name;
        EXPECT_EQ(cam.has_distortion(), name == "tum-fr1.yaml") << name;
        for (const Eigen::Vector2d& pixel :
             {Eigen::Vector2d(0, 0), Eigen::Vector2d(639, 0), Eigen::Vector2d(0, 479),
              Eigen::Vector2d(639, 479), Eigen::Vector2d(320, 240)}) {
            const auto back = cam.project(cam.ray(pixel));
            ASSERT_TRUE(back.has_value()) << name;
            EXPECT_LT((*back - pixel).norm(), 1e-6) << name << " at " << pixel.transpose();
        }
    }
}

TEST(ImportRgbd, ColourAndDepthCountsMustAgree) {
    if (!fs::exists(kTum / "1_depth.png")) GTEST_SKIP() << "no " << kTum;
    const CmdResult r = run("import rgbd --color " + quoted(kTum / "[12].png") + " --depth " +
                            quoted(kTum / "1_depth.png") + " --depth-scale 0.0002 --camera " +
                            quoted(fs::path(MONOSCAN_SOURCE_DIR) / "data/cameras/tum-fr2.yaml") +
                            " --out " + quoted(work_dir() / "tum-bad"));
    expect_one_line_error(r, "1_depth.png", "matches 1 files but");
    EXPECT_FALSE(fs::exists(work_dir() / "tum-bad" / "dataset.yaml"));
}

fs::path tum_camera() { return fs::path(MONOSCAN_SOURCE_DIR) / "data/cameras/tum-fr2.yaml"; }

std::string import_rgbd(const fs::path& color_glob, const fs::path& depth_glob,
                        const fs::path& out) {
    return "import rgbd --color " + quoted(color_glob) + " --depth " + quoted(depth_glob) +
           " --depth-scale 0.0002 --camera " + quoted(tum_camera()) + " --out " + quoted(out);
}

bool same_pixels(const fs::path& a, const fs::path& b) {
    const cv::Mat x = cv::imread(a.string(), cv::IMREAD_UNCHANGED),
                  y = cv::imread(b.string(), cv::IMREAD_UNCHANGED);
    return !x.empty() && x.size() == y.size() && x.type() == y.type() &&
           cv::norm(x, y, cv::NORM_INF) == 0;
}

void put(const fs::path& from, const fs::path& to) {
    fs::copy_file(from, to, fs::copy_options::overwrite_existing);
}

// The two TUM frames as a TUM sequence in dir: rgb/ and depth/ with times as names (colour at
// 100.000 and 100.050 s, depth at 99.990 and 100.045 s). Returns the two folders.
std::pair<fs::path, fs::path> tum_sequence(const fs::path& dir) {
    const fs::path rgb = dir / "rgb", depth = dir / "depth";
    fs::create_directories(rgb);
    fs::create_directories(depth);
    put(kTum / "1.png", rgb / "100.000000.png");
    put(kTum / "2.png", rgb / "100.050000.png");
    put(kTum / "1_depth.png", depth / "99.990000.png");
    put(kTum / "2_depth.png", depth / "100.045000.png");
    return {rgb, depth};
}

TEST(ImportRgbd, TumFileNamesArePairedByTime) {
    if (!fs::exists(kTum / "1_depth.png")) GTEST_SKIP() << "no " << kTum;
    // A TUM-like sequence: the names are times, the two cameras run unsynchronised, and a
    // colour image may have no depth image within 0.02 s (100.5) or lose its nearest one to a
    // nearer colour image (200.000 loses 200.010 to 200.012).
    const auto [rgb, depth] = tum_sequence(work_dir() / "tum-seq");
    put(kTum / "1.png", rgb / "100.500000.png");
    put(kTum / "1.png", rgb / "200.000000.png");
    put(kTum / "2.png", rgb / "200.012000.png");
    put(kTum / "1_depth.png", depth / "100.700000.png");
    put(kTum / "2_depth.png", depth / "200.010000.png");
    const fs::path out = work_dir() / "tum-seq-out";
    const CmdResult r = run(import_rgbd(rgb / "*.png", depth / "*.png", out));
    ASSERT_EQ(r.code, 0) << r.err;
    const auto d = monoscan::io::read_dataset(out);
    ASSERT_EQ(d.frames.size(), 3u);
    const std::vector<double> stamps = {100.0, 100.05, 200.012};
    const std::vector<fs::path> colors = {kTum / "1.png", kTum / "2.png", kTum / "2.png"};
    const std::vector<fs::path> depths = {kTum / "1_depth.png", kTum / "2_depth.png",
                                          kTum / "2_depth.png"};
    for (int f = 0; f < 3; ++f) {
        SCOPED_TRACE(f);
        EXPECT_DOUBLE_EQ(d.frames[f].stamp, stamps[f]);
        EXPECT_TRUE(same_pixels(d.resolve(d.frames[f].image), colors[f]));
        EXPECT_TRUE(same_pixels(d.resolve(d.frames[f].depth), depths[f]));
    }
    EXPECT_NE(r.out.find("no depth image within 0.02 s: 2 colour images"), std::string::npos)
        << r.out;
    // A tighter window keeps only the pairs 2-5 ms apart.
    const CmdResult tight = run(import_rgbd(rgb / "*.png", depth / "*.png", out.string() + "-5ms") +
                                " --max-time-difference 0.006");
    ASSERT_EQ(tight.code, 0) << tight.err;
    EXPECT_EQ(monoscan::io::read_dataset(out.string() + "-5ms").frames.size(), 2u);
}

TEST(ImportRgbd, GroundTruthTrajectoryGivesTheRobotPoses) {
    if (!fs::exists(kTum / "1_depth.png")) GTEST_SKIP() << "no " << kTum;
    // The two frames as a TUM sequence, and a groundtruth.txt of their camera poses in a y-up
    // motion-capture world, made from chosen robot poses and the mounting the floor gives.
    const fs::path seq = work_dir() / "tum-gt";
    const auto [rgb, depth] = tum_sequence(seq);
    const std::string args = "import rgbd --color " + quoted(rgb / "*.png") + " --depth " +
                             quoted(depth / "*.png") + " --depth-scale 0.0002 --camera " +
                             quoted(tum_camera());
    ASSERT_EQ(run(args + " --out " + quoted(seq / "plain")).code, 0);
    const auto plain = monoscan::io::read_dataset(seq / "plain");
    EXPECT_FALSE(plain.frames[0].gt_pose);

    const std::vector<monoscan::Pose2> robots = {{1.0, 2.0, 0.3}, {1.5, 2.2, 0.5}};
    const Eigen::Isometry3d y_up(Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()));
    const auto camera_pose = [&](const monoscan::Pose2& r) {
        Eigen::Isometry3d T_robot(Eigen::AngleAxisd(r.theta, Eigen::Vector3d::UnitZ()));
        T_robot.translation() = Eigen::Vector3d(r.x, r.y, 0);
        return Eigen::Isometry3d(y_up * T_robot * plain.info.camera.T_robot_camera());
    };
    std::ofstream gt(seq / "groundtruth.txt");
    gt << "# ground truth trajectory\n# timestamp tx ty tz qx qy qz qw\n";
    gt.precision(17);
    for (const auto& [t, r] : std::vector<std::pair<double, monoscan::Pose2>>{
             {99.95, robots[0]}, {100.0, robots[0]}, {100.02, robots[1]}, {100.06, robots[1]}}) {
        const Eigen::Isometry3d T = camera_pose(r);
        const Eigen::Quaterniond q(T.linear());
        gt << t << " " << T.translation().x() << " " << T.translation().y() << " "
           << T.translation().z() << " " << q.x() << " " << q.y() << " " << q.z() << " " << q.w()
           << "\n";
    }
    gt.close();
    const CmdResult r = run(args + " --groundtruth " + quoted(seq / "groundtruth.txt") + " --out " +
                            quoted(seq / "posed"));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("ground truth: robot poses for 2 of 2 frames"), std::string::npos)
        << r.out;
    const auto posed = monoscan::io::read_dataset(seq / "posed");
    ASSERT_EQ(posed.frames.size(), 2u);
    // The world's up comes from each frame's own floor, which differs from the median mounting
    // the poses were made with by about a degree either way: here 0.6 mm and 0.04 deg.
    for (std::size_t f = 0; f < 2; ++f) {
        SCOPED_TRACE(f);
        ASSERT_TRUE(posed.frames[f].gt_pose);
        EXPECT_NEAR(posed.frames[f].gt_pose->x, robots[f].x, 0.01);
        EXPECT_NEAR(posed.frames[f].gt_pose->y, robots[f].y, 0.01);
        EXPECT_NEAR(posed.frames[f].gt_pose->theta, robots[f].theta, 0.005);
    }
    // A trajectory line with a number missing is a one-line error naming its line.
    std::ofstream(seq / "short.txt") << "# timestamp tx ty tz qx qy qz qw\n100 1 2 3 0 0 0\n";
    expect_one_line_error(
        run(args + " --groundtruth " + quoted(seq / "short.txt") + " --out " + quoted(seq / "bad")),
        "short.txt:2", "expected 8 numbers");
}

TEST(ImportRgbd, FramesWithoutAFloorAreLeftOutAndReported) {
    if (!fs::exists(kTum / "1_depth.png")) GTEST_SKIP() << "no " << kTum;
    // b.png: a depth image without a reading (the sensor saw nothing in range).
    const fs::path dir = work_dir() / "no-floor";
    fs::create_directories(dir);
    put(kTum / "1_depth.png", dir / "a.png");
    ASSERT_TRUE(cv::imwrite((dir / "b.png").string(), cv::Mat(480, 640, CV_16UC1, cv::Scalar(0))));
    const CmdResult r = run(import_rgbd(kTum / "[12].png", dir / "[ab].png", dir / "out"));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(monoscan::io::read_dataset(dir / "out").frames.size(), 1u);
    EXPECT_NE(r.out.find("left out, no floor plane: 1 frames (first b.png: "), std::string::npos)
        << r.out;
    // With no floor in any frame there is nothing to import: one line, and no dataset.
    const CmdResult none = run(import_rgbd(kTum / "2.png", dir / "b.png", dir / "none"));
    expect_one_line_error(none, "b.png", "no floor plane in any depth image");
    EXPECT_FALSE(fs::exists(dir / "none" / "dataset.yaml"));
    // With a depth scale 40 times too small every reading is nearer than the fit looks (0.2 m):
    // the error says what the readings became.
    const std::string tum_frame = "import rgbd --color " + quoted(kTum / "1.png") + " --depth " +
                                  quoted(kTum / "1_depth.png") + " --camera " +
                                  quoted(tum_camera()) + " --out ";
    expect_one_line_error(run(tum_frame + quoted(dir / "small") + " --depth-scale 0.000005"),
                          "1_depth.png", "m at --depth-scale 5e-06: is the scale right?");
    // Millimetres for TUM's fifths of a millimetre still find a plane, 4.3 m below the camera:
    // imported, with a warning.
    const CmdResult mm = run(tum_frame + quoted(dir / "mm") + " --depth-scale 0.001");
    EXPECT_EQ(mm.code, 0) << mm.err;
    EXPECT_NE(mm.err.find("warning: the camera is 4."), std::string::npos) << mm.err;
    EXPECT_NE(mm.err.find("is --depth-scale 0.001 right?"), std::string::npos) << mm.err;
}

TEST(ImportImages, NamesThatAreTimesGiveTheStampsAndTheOrder) {
    if (!fs::exists(kTum / "1.png")) GTEST_SKIP() << "no " << kTum;
    // 10.0 sorts before 9.5 by name; the frames go by time. Other names keep the frame index.
    const fs::path dir = work_dir() / "timed-images";
    fs::create_directories(dir);
    // Imports copies of 1.png and 2.png named `first` and `second`.
    const auto import_pair = [&](const std::string& first, const std::string& second) {
        const fs::path in = dir / (first + "-in"), out = dir / (first + "-out");
        fs::create_directories(in);
        put(kTum / "1.png", in / first);
        put(kTum / "2.png", in / second);
        EXPECT_EQ(run("import images --images " + quoted(in / "*.png") + " --camera " +
                      quoted(tum_camera()) + " --out " + quoted(out))
                      .code,
                  0);
        return monoscan::io::read_dataset(out);
    };
    const auto d = import_pair("9.5.png", "10.0.png");
    ASSERT_EQ(d.frames.size(), 2u);
    EXPECT_DOUBLE_EQ(d.frames[0].stamp, 9.5);
    EXPECT_DOUBLE_EQ(d.frames[1].stamp, 10.0);
    EXPECT_TRUE(same_pixels(d.resolve(d.frames[0].image), kTum / "1.png"));
    EXPECT_TRUE(same_pixels(d.resolve(d.frames[1].image), kTum / "2.png"));
    const auto plain = import_pair("a.png", "b.png");
    ASSERT_EQ(plain.frames.size(), 2u);
    EXPECT_DOUBLE_EQ(plain.frames[0].stamp, 0.0);
    EXPECT_DOUBLE_EQ(plain.frames[1].stamp, 1.0);
}

TEST(ImportKitti, OneCalibrationForEveryFrame) {
    if (!fs::exists(kKitti / "calib_um_000000.txt")) GTEST_SKIP() << "no " << kKitti;
    const fs::path out = work_dir() / "kitti-one";
    const CmdResult r = run(import_kitti(quoted(kKitti / "calib_um_000000.txt"), out));
    ASSERT_EQ(r.code, 0) << r.err;
    const auto d = monoscan::io::read_dataset(out);
    ASSERT_EQ(d.frames.size(), 2u);
    const auto& cam = d.info.camera;
    EXPECT_EQ(cam.width, 1242);
    EXPECT_EQ(cam.height, 375);
    EXPECT_DOUBLE_EQ(cam.fx, 721.5377);
    EXPECT_DOUBLE_EQ(cam.cy, 172.854);
    // Tr_cam_to_road: the road 1.597 m below the camera, pitched up 0.64 deg, rolled 0.31 deg.
    EXPECT_NEAR(cam.mounting.height_m, 1.5971, 0.0005);
    EXPECT_NEAR(degrees(cam.mounting.pitch_rad), -0.637, 0.005);
    EXPECT_NEAR(degrees(cam.mounting.roll_rad), 0.311, 0.005);
    for (int f = 0; f < 2; ++f) {
        SCOPED_TRACE(f);
        EXPECT_GT(share(d, f, 255), 0.12);  // road 13-15 %
        EXPECT_LT(share(d, f, 255), 0.16);
        EXPECT_GT(finite_ranges(d, f), 100);  // the road's left edge within 30 m
    }
}

TEST(ImportKitti, WithoutLabelsTheFramesAreForScanning) {
    if (!fs::exists(kKitti / "calib_um_000000.txt")) GTEST_SKIP() << "no " << kKitti;
    const fs::path out = work_dir() / "kitti-unlabelled";
    const CmdResult r =
        run("import kitti --images " + quoted(kKitti / "um_00000[01].png") + " --calib " +
            quoted(kKitti / "calib_um_000000.txt") + " --out " + quoted(out));
    ASSERT_EQ(r.code, 0) << r.err;
    const auto d = monoscan::io::read_dataset(out);
    ASSERT_EQ(d.frames.size(), 2u);
    EXPECT_TRUE(d.frames[0].mask.empty());
    EXPECT_TRUE(d.frames[0].truth.empty());
    EXPECT_NEAR(d.info.camera.mounting.height_m, 1.5971, 0.0005);  // the camera from the calib
    EXPECT_NE(r.out.find("  um_000000.png\n"), std::string::npos) << r.out;
}

TEST(ImportKitti, EachFramesTruthUsesItsOwnCalibration) {
    if (!fs::exists(kKitti / "calib_um_000000.txt")) GTEST_SKIP() << "no " << kKitti;
    // Frame 1's road plane 1.70 m below the camera instead of 1.597 m, the rest unchanged: its
    // floor ranges grow by exactly the ratio of the heights, frame 0's stay as they were.
    const std::string height = "-1.597134401910e+00";
    fs::create_directories(work_dir() / "calibs");
    fs::copy_file(kKitti / "calib_um_000000.txt", work_dir() / "calibs" / "c0.txt",
                  fs::copy_options::overwrite_existing);
    fs::rename(edited_calib("c1.txt", height, "-1.700000000000e+00"),
               work_dir() / "calibs" / "c1.txt");
    const fs::path one = work_dir() / "kitti-same", each = work_dir() / "kitti-each";
    ASSERT_EQ(run(import_kitti(quoted(kKitti / "calib_um_000000.txt"), one)).code, 0);
    const CmdResult r = run(import_kitti(quoted(work_dir() / "calibs" / "c?.txt"), each));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("um_000001.png: road"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("height 1.700 m"), std::string::npos) << r.out;

    const auto a = monoscan::io::read_dataset(one), b = monoscan::io::read_dataset(each);
    // The dataset's camera: the median of the two mountings.
    EXPECT_NEAR(b.info.camera.mounting.height_m, 0.5 * (a.info.camera.mounting.height_m + 1.70),
                1e-6);
    const int w = a.info.camera.width;
    const auto read = [w](const monoscan::io::Dataset& d, int f) {
        return monoscan::io::read_column_truth(d.resolve(d.frames[f].truth), w);
    };
    const auto a0 = read(a, 0), b0 = read(b, 0), a1 = read(a, 1), b1 = read(b, 1);
    const double ratio = 1.70 / 1.597134401910;
    int compared = 0;
    for (int c = 0; c < w; ++c) {
        ASSERT_EQ(std::isnan(a0.boundary_row[c]), std::isnan(b0.boundary_row[c])) << c;
        if (!std::isnan(a0.boundary_row[c])) {
            EXPECT_EQ(a0.boundary_row[c], b0.boundary_row[c]) << c;
        }
        if (std::isfinite(a0.floor_range_m[c])) {
            EXPECT_EQ(a0.floor_range_m[c], b0.floor_range_m[c]) << c;
        }
        ASSERT_EQ(std::isnan(a1.boundary_row[c]), std::isnan(b1.boundary_row[c])) << c;
        if (!std::isfinite(a1.floor_range_m[c]) || !std::isfinite(b1.floor_range_m[c])) continue;
        EXPECT_NEAR(b1.floor_range_m[c] / a1.floor_range_m[c], ratio, 1e-5) << c;
        ++compared;
    }
    EXPECT_GT(compared, 100);
}

TEST(ImportKitti, CalibrationsThatDoNotFitAreOneLineErrors) {
    if (!fs::exists(kKitti / "calib_um_000000.txt")) GTEST_SKIP() << "no " << kKitti;
    const fs::path dir = work_dir() / "bad-calibs";
    fs::create_directories(dir);
    for (const char* name : {"a.txt", "b.txt", "c.txt"})
        fs::copy_file(kKitti / "calib_um_000000.txt", dir / name,
                      fs::copy_options::overwrite_existing);
    // Three calibrations for two images.
    expect_one_line_error(run(import_kitti(quoted(dir / "*.txt"), work_dir() / "k1")), "*.txt",
                          "matches 3 files");
    // A second frame of another camera (another drive's intrinsics).
    fs::remove(dir / "c.txt");
    fs::rename(edited_calib("p2.txt", "P2: 7.215377000000e+02", "P2: 7.188560000000e+02"),
               dir / "b.txt");
    expect_one_line_error(run(import_kitti(quoted(dir / "?.txt"), work_dir() / "k2")), "b.txt",
                          "P2 differs from that of");
    EXPECT_FALSE(fs::exists(work_dir() / "k2" / "dataset.yaml"));
    // A file without the road plane, and a road plane with a number missing (line 8).
    const fs::path no_road = edited_calib("no-road.txt", "Tr_cam_to_road:", "Tr_cam_to_rood:");
    expect_one_line_error(run(import_kitti(quoted(no_road), work_dir() / "k3")), "no-road.txt",
                          "no 'Tr_cam_to_road' line");
    const fs::path short_row = edited_calib("short.txt", " 2.788606298060e-01", "");
    expect_one_line_error(run(import_kitti(quoted(short_row), work_dir() / "k4")), "short.txt:8",
                          "expected 12 numbers, got 11");
}

// A 320x240 MJPEG video at 10 frames/s whose frame k is a flat grey of 20 k + 10.
fs::path grey_ramp_video(int frames) {
    const fs::path file = work_dir() / "ramp.avi";
    cv::VideoWriter writer(file.string(), cv::CAP_OPENCV_MJPEG,
                           cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10.0, cv::Size(320, 240));
    EXPECT_TRUE(writer.isOpened());
    for (int k = 0; k < frames; ++k)
        writer.write(cv::Mat(240, 320, CV_8UC3, cv::Scalar::all(20 * k + 10)));
    return file;
}

fs::path camera_yaml(int width, int height) {
    const fs::path file = work_dir() / ("camera-" + std::to_string(width) + ".yaml");
    std::ofstream(file) << "%YAML:1.0\n---\nimage_width: " << width << "\nimage_height: " << height
                        << "\ncamera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
                           "   data: [ 260., 0., 159.5, 0., 260., 119.5, 0., 0., 1. ]\n"
                           "mount_height_m: 0.3\nmount_pitch_deg: 10\n";
    return file;
}

std::string import_video(const fs::path& video, const fs::path& camera, const fs::path& out) {
    return "import video --video " + quoted(video) + " --camera " + quoted(camera) + " --out " +
           quoted(out);
}

TEST(ImportVideo, FramesBecomeADatasetWithTheirTimes) {
    const fs::path video = grey_ramp_video(12), out = work_dir() / "video";
    // From 0.25 s on (frame 3), one frame in three: frames 3, 6 and 9.
    const CmdResult r =
        run(import_video(video, camera_yaml(320, 240), out) + " --start 0.25 --every 3");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("12 frames read at 10 frames/s, kept 3"), std::string::npos) << r.out;
    const auto d = monoscan::io::read_dataset(out);
    ASSERT_EQ(d.frames.size(), 3u);
    EXPECT_EQ(d.info.camera.width, 320);
    EXPECT_NEAR(d.info.camera.mounting.pitch_rad * 180 / M_PI, 10.0, 1e-9);
    for (int f = 0; f < 3; ++f) {
        SCOPED_TRACE(f);
        const int k = 3 + 3 * f;
        EXPECT_DOUBLE_EQ(d.frames[f].stamp, k / 10.0);
        const cv::Mat image = cv::imread(d.resolve(d.frames[f].image).string());
        ASSERT_EQ(image.size(), cv::Size(320, 240));
        EXPECT_NEAR(cv::mean(image)[1], 20 * k + 10, 3.0);  // JPEG keeps a flat grey
        EXPECT_TRUE(d.frames[f].mask.empty());
    }
    const CmdResult two =
        run(import_video(video, camera_yaml(320, 240), out.string() + "-2") + " --max-frames 2");
    ASSERT_EQ(two.code, 0) << two.err;
    EXPECT_EQ(monoscan::io::read_dataset(out.string() + "-2").frames.size(), 2u);
}

// Ranges of each line of a scans.jsonl ("inf" for no obstacle), and its stamps.
struct Scans {
    std::vector<double> stamps;
    std::vector<std::vector<double>> ranges;
};
Scans read_scans(const fs::path& file) {
    Scans s;
    std::ifstream in(file);
    for (std::string line; std::getline(in, line);) {
        const auto j = nlohmann::json::parse(line);
        s.stamps.push_back(j.at("stamp").get<double>());
        std::vector<double> r;
        for (const auto& v : j.at("ranges"))
            r.push_back(v.is_string() ? HUGE_VAL : v.is_null() ? NAN : v.get<double>());
        s.ranges.push_back(r);
    }
    return s;
}

// A camera YAML with a dataset's intrinsics, distortion and mounting.
fs::path camera_yaml_of(const monoscan::io::Dataset& d) {
    const fs::path file = work_dir() / (d.info.name + "-camera.yaml");
    const auto& c = d.info.camera;
    std::ofstream out(file);
    out.precision(17);
    out << "%YAML:1.0\n---\nimage_width: " << c.width << "\nimage_height: " << c.height
        << "\ncamera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [ " << c.fx
        << ", 0., " << c.cx << ", 0., " << c.fy << ", " << c.cy
        << ", 0., 0., 1. ]\ndistortion_coefficients: !!opencv-matrix\n   rows: 1\n   cols: 5\n"
           "   dt: d\n   data: [ "
        << c.distortion[0] << ", " << c.distortion[1] << ", " << c.distortion[2] << ", "
        << c.distortion[3] << ", " << c.distortion[4]
        << " ]\nmount_height_m: " << c.mounting.height_m
        << "\nmount_pitch_deg: " << c.mounting.pitch_rad * 180 / M_PI << "\n";
    return file;
}

// A small simulated lab dataset (6 frames, 320x240), made once per test process.
const monoscan::io::Dataset& small_sim() {
    static const monoscan::io::Dataset d = [] {
        const fs::path dir = work_dir() / "small-sim";
        EXPECT_EQ(run("sim --world lab --out " + quoted(dir) +
                      " --frames 6 --size 320x240 --rate 1 --no-sweep --sheet-frames 0")
                      .code,
                  0);
        return monoscan::io::read_dataset(dir);
    }();
    return d;
}

TEST(ImportImages, HandMadeMasksGiveTheLabelsAndTheTruth) {
    // The simulator's images and masks, brought in as a user brings photos and masks painted by
    // hand: the masks are kept, and each column's truth is the one the simulator derives.
    const auto& sim = small_sim();
    const fs::path out = work_dir() / "hand-masks";
    const CmdResult r =
        run("import images --images " + quoted(sim.root / "images/*.png") + " --masks " +
            quoted(sim.root / "masks/*.png") + " --camera " + quoted(camera_yaml_of(sim)) +
            " --out " + quoted(out) + " --range-max " + std::to_string(sim.info.range_max_m));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("000000.png + 000000.png: floor "), std::string::npos) << r.out;
    const auto d = monoscan::io::read_dataset(out);
    ASSERT_EQ(d.frames.size(), sim.frames.size());
    const int w = sim.info.camera.width;
    int columns = 0, same_row = 0, same_range = 0;
    for (std::size_t f = 0; f < d.frames.size(); ++f) {
        EXPECT_TRUE(same_pixels(d.resolve(d.frames[f].mask), sim.resolve(sim.frames[f].mask)));
        const auto a = monoscan::io::read_column_truth(d.resolve(d.frames[f].truth), w);
        const auto b = monoscan::io::read_column_truth(sim.resolve(sim.frames[f].truth), w);
        for (int c = 0; c < w; ++c) {
            ++columns;
            same_row += a.boundary_row[c] == b.boundary_row[c] ||
                        (std::isnan(a.boundary_row[c]) && std::isnan(b.boundary_row[c]));
            const double x = a.floor_range_m[c], y = b.floor_range_m[c];
            same_range += (std::isinf(x) && std::isinf(y)) || (std::isnan(x) && std::isnan(y)) ||
                          std::abs(x - y) <= 0.05 * y;
        }
    }
    // The boundary rows are the simulator's on every column. Its ranges come from the scene's
    // geometry, a mask's from the boundary row through the camera (one row spans 25 cm at 4 m
    // in 320x240): within 5 % on 1849 of these 1920 columns.
    EXPECT_EQ(same_row, columns);
    EXPECT_GE(same_range, columns * 95 / 100) << same_range << " of " << columns;
}

TEST(ImportImages, MasksThatDoNotFitAreOneLineErrors) {
    const auto& sim = small_sim();
    const std::string images = " --images " + quoted(sim.root / "images/*.png");
    const std::string camera = " --camera " + quoted(camera_yaml_of(sim));
    // One mask for six images.
    expect_one_line_error(
        run("import images" + images + " --masks " + quoted(sim.root / "masks/000000.png") +
            camera + " --out " + quoted(work_dir() / "m1")),
        "000000.png", "matches 1 files but");
    // A mask of another size.
    const fs::path masks = work_dir() / "small-masks";
    fs::create_directories(masks);
    for (const auto& f : sim.frames)
        cv::imwrite((masks / fs::path(f.mask).filename()).string(),
                    cv::Mat(120, 160, CV_8UC1, cv::Scalar(255)));
    expect_one_line_error(run("import images" + images + " --masks " + quoted(masks / "*.png") +
                              camera + " --out " + quoted(work_dir() / "m2")),
                          "000000.png", "320x240");
    EXPECT_FALSE(fs::exists(work_dir() / "m2"));
    // The same failure over an earlier import leaves that dataset as it was.
    const std::string good = "import images" + images + " --masks " +
                             quoted(sim.root / "masks/*.png") + camera + " --out " +
                             quoted(work_dir() / "m3");
    ASSERT_EQ(run(good).code, 0);
    expect_one_line_error(run("import images" + images + " --masks " + quoted(masks / "*.png") +
                              camera + " --out " + quoted(work_dir() / "m3")),
                          "000000.png", "320x240");
    const auto kept = monoscan::io::read_dataset(work_dir() / "m3");
    ASSERT_EQ(kept.frames.size(), sim.frames.size());
    EXPECT_TRUE(same_pixels(kept.resolve(kept.frames[0].mask), sim.resolve(sim.frames[0].mask)));
    // A folder that is not a dataset keeps what a dataset would replace.
    fs::create_directories(work_dir() / "photos" / "images");
    std::ofstream(work_dir() / "photos" / "images" / "holiday.jpg") << "a photo";
    expect_one_line_error(
        run("import images" + images + camera + " --out " + quoted(work_dir() / "photos")),
        "photos", "is not a dataset (no dataset.yaml) but holds 'images'");
    EXPECT_TRUE(fs::exists(work_dir() / "photos" / "images" / "holiday.jpg"));
}

TEST(ImportVideo, ScansOfAVideoCarryItsTimes) {
    // Simulated frames recorded as an MJPEG video at 5 frames/s, imported and scanned: the
    // scans carry the video's times, and most ranges are those of the frames' own scans (on
    // these frames 93 of 96 beams within 10 cm: JPEG moves the features of a few patches).
    const auto& frames = small_sim();
    const fs::path sim = frames.root, model = work_dir() / "video-model.yaml";
    ASSERT_EQ(run("train --dataset " + quoted(sim) + " --frames 0:3 --features paper --out " +
                  quoted(model))
                  .code,
              0);
    const fs::path video = work_dir() / "sim.avi";
    {
        cv::VideoWriter writer(video.string(), cv::CAP_OPENCV_MJPEG,
                               cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 5.0,
                               cv::Size(320, 240));
        ASSERT_TRUE(writer.isOpened());
        writer.set(cv::VIDEOWRITER_PROP_QUALITY, 100);
        for (const auto& f : frames.frames) writer.write(cv::imread(frames.resolve(f.image)));
    }
    const fs::path camera = camera_yaml_of(frames), imported = work_dir() / "video-ds";
    ASSERT_EQ(run(import_video(video, camera, imported) + " --range-max " +
                  std::to_string(frames.info.range_max_m))
                  .code,
              0);
    const fs::path from_video = work_dir() / "scans-video", from_frames = work_dir() / "scans-sim";
    ASSERT_EQ(run("scan --model " + quoted(model) + " --dataset " + quoted(imported) +
                  " --frames 3: --out " + quoted(from_video))
                  .code,
              0);
    ASSERT_EQ(run("scan --model " + quoted(model) + " --dataset " + quoted(sim) +
                  " --frames 3: --out " + quoted(from_frames))
                  .code,
              0);
    const Scans v = read_scans(from_video / "scans.jsonl"),
                f = read_scans(from_frames / "scans.jsonl");
    ASSERT_EQ(v.stamps.size(), 3u);
    ASSERT_EQ(f.stamps.size(), 3u);
    int beams = 0, agree = 0;
    for (std::size_t k = 0; k < 3; ++k) {
        EXPECT_DOUBLE_EQ(v.stamps[k], (3.0 + static_cast<double>(k)) / 5.0);
        ASSERT_EQ(v.ranges[k].size(), f.ranges[k].size());
        for (std::size_t b = 0; b < v.ranges[k].size(); ++b) {
            const double x = v.ranges[k][b], y = f.ranges[k][b];
            ++beams;
            // Both free, both withheld (NaN: a frame under the confidence threshold, whose free
            // beams scan does not claim), or the same range.
            agree += (std::isinf(x) && std::isinf(y)) || (std::isnan(x) && std::isnan(y)) ||
                     std::abs(x - y) <= 0.1;
        }
    }
    EXPECT_GE(agree, beams * 9 / 10) << agree << " of " << beams;
}

TEST(ImportVideo, BadInputIsOneLineAndWritesNothing) {
    const fs::path video = grey_ramp_video(4);
    const CmdResult size = run(import_video(video, camera_yaml(640, 480), work_dir() / "v1"));
    expect_one_line_error(size, "ramp.avi", "frames are 320x240 but");
    EXPECT_FALSE(fs::exists(work_dir() / "v1" / "dataset.yaml"));
    const fs::path text = work_dir() / "not-a-video.avi";
    std::ofstream(text) << "hello\n";
    expect_one_line_error(run(import_video(text, camera_yaml(320, 240), work_dir() / "v2")),
                          "not-a-video.avi", "cannot be read as a video (tried FFmpeg and MJPEG)");
    expect_one_line_error(
        run(import_video(video, camera_yaml(320, 240), work_dir() / "v3") + " --start 5"),
        "ramp.avi", "no frame at or after 5 s (the video has 4 frames)");
    const CmdResult every =
        run(import_video(video, camera_yaml(320, 240), work_dir() / "v4") + " --every 0");
    EXPECT_EQ(every.code, 1);
    EXPECT_EQ(lines(every.err), 1) << every.err;
}

TEST(ImportVideo, WithoutItsVideoModuleTheBinarySaysSoAndRunsTheRest) {
    // A copy of the binary without monoscan_video.so beside it: `import video` names the module
    // in one line and writes nothing; the other commands never load it.
    const fs::path alone = work_dir() / "alone";
    fs::create_directories(alone);
    fs::copy_file(MONOSCAN_BIN, alone / "monoscan", fs::copy_options::overwrite_existing);
    const CmdResult r = run_monoscan(
        work_dir(), import_video(grey_ramp_video(4), camera_yaml(320, 240), work_dir() / "v5"),
        alone / "monoscan");
    expect_one_line_error(r, (alone / "monoscan_video.so").string(),
                          "video support cannot be loaded");
    EXPECT_FALSE(fs::exists(work_dir() / "v5"));
    EXPECT_EQ(run_monoscan(work_dir(), "fit-range --help", alone / "monoscan").code, 0);
}

}  // namespace

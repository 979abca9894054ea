// The spatial commands (map, localize, plan) end to end through the monoscan binary, on a tiny
// hand-made CARMEN log of a 6 m x 4 m room with a box: --help, a map from the log's poses,
// tracking in it, a path across it, and bad input (a map whose YAML and PGM disagree, start or
// goal inside an obstacle or outside the map, odometry jumps, empty scans), with the exit codes
// of the CLI contract (0 ok, 1 bad input or no answer, 2 wrong arguments).

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "cli_harness.hpp"

namespace {
namespace fs = std::filesystem;
using namespace monoscan::cli_test;  // CmdResult, run(), work_dir(), slurp(), lines()

void write_text(const fs::path& p, const std::string& text) {
    std::ofstream out(p, std::ios::binary);
    out << text;
}

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

// The room: walls at x = 0, 6 and y = 0, 4, a box [3.5, 4.5] x [1.0, 1.6].
struct Segment {
    double x0, y0, x1, y1;
};
const std::vector<Segment>& room_walls() {
    static const std::vector<Segment> walls = {
        {0, 0, 6, 0},     {6, 0, 6, 4},       {6, 4, 0, 4},         {0, 4, 0, 0},
        {3.5, 1, 4.5, 1}, {4.5, 1, 4.5, 1.6}, {4.5, 1.6, 3.5, 1.6}, {3.5, 1.6, 3.5, 1}};
    return walls;
}

// Distance along the ray from (x, y) in direction a to the nearest wall, or `max` if none.
double cast(double x, double y, double a, double max) {
    const double dx = std::cos(a), dy = std::sin(a);
    double best = max;
    for (const Segment& s : room_walls()) {
        const double ex = s.x1 - s.x0, ey = s.y1 - s.y0;
        const double den = dx * ey - dy * ex;
        if (std::abs(den) < 1e-12) continue;
        const double t = ((s.x0 - x) * ey - (s.y0 - y) * ex) / den;
        const double u = ((s.x0 - x) * dy - (s.y0 - y) * dx) / den;
        if (t > 0 && u >= 0 && u <= 1) best = std::min(best, t);
    }
    return best;
}

struct LogPose {
    double x, y, theta;
};

// A drive along the room's free middle, one scan every 10 cm.
std::vector<LogPose> drive() {
    std::vector<LogPose> poses;
    for (int i = 0; i <= 30; ++i) poses.push_back({1.0 + 0.1 * i, 2.6, 0.0});
    for (int i = 1; i <= 8; ++i)
        poses.push_back({4.0 + 0.1 * i, 2.6 - 0.1 * i, -std::numbers::pi / 4});
    return poses;
}

// CARMEN FLASER lines (181 beams over 180 degrees, 8 m range) from `poses`; scans `empty_from`
// to `empty_to` - 1 are empty (every reading 0: invalid).
std::string carmen_log(const std::vector<LogPose>& poses, std::size_t empty_from = 1000,
                       std::size_t empty_to = 0) {
    std::ostringstream log;
    log << "PARAM robot_front_laser_fov 180\nPARAM robot_front_laser_resolution 1\n"
           "PARAM robot_front_laser_max 8\n";
    for (std::size_t k = 0; k < poses.size(); ++k) {
        const LogPose& p = poses[k];
        const bool empty = k >= empty_from && k < empty_to;
        log << "FLASER 181";
        for (int i = 0; i < 181; ++i) {
            const double a = p.theta + (i - 90) * std::numbers::pi / 180.0;
            log << ' ' << (empty ? 0.0 : cast(p.x, p.y, a, 8.0));
        }
        log << ' ' << p.x << ' ' << p.y << ' ' << p.theta << ' ' << p.x << ' ' << p.y << ' '
            << p.theta << ' ' << 0.1 * double(k) << " test " << 0.1 * double(k) << '\n';
    }
    return log.str();
}

class SpatialCli : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        write_text(log(), carmen_log(drive()));
        const CmdResult map = run("map --log " + quoted(log()) + " --out " + quoted(prefix()));
        ASSERT_EQ(map.code, 0) << map.err;
        // A laser log's scans carry no confidence: no count of scans under it.
        EXPECT_NE(map.out.find("scans inserted (0 without a pose), "), std::string::npos)
            << map.out;
    }
    static fs::path log() { return work_dir() / "room.log"; }
    static fs::path prefix() { return work_dir() / "room"; }
    static fs::path yaml() { return work_dir() / "room.yaml"; }
};

TEST_F(SpatialCli, HelpOnEverySpatialCommand) {
    for (const char* cmd : {"map", "localize", "plan"}) {
        const CmdResult r = run(std::string(cmd) + " --help");
        EXPECT_EQ(r.code, 0) << cmd;
        EXPECT_NE(r.out.find("--out"), std::string::npos) << cmd;
    }
}

TEST_F(SpatialCli, MapWritesMapServerFilesAndPicture) {
    EXPECT_TRUE(fs::exists(prefix().string() + ".pgm"));
    const cv::Mat png = cv::imread(prefix().string() + ".png");
    ASSERT_FALSE(png.empty());
    // The 6 m x 4 m room at 5 cm cells (plus the growth margin).
    EXPECT_GE(png.cols, 120);
    EXPECT_GE(png.rows, 80);
}

TEST_F(SpatialCli, PlanAcrossTheRoomAvoidsTheBox) {
    const fs::path csv = work_dir() / "path.csv", png = work_dir() / "path.png";
    const CmdResult r =
        run("plan --map " + quoted(yaml()) + " --start 1.6,1.3 --goal 5.3,1.3 --out " +
            quoted(csv) + " --png " + quoted(png));
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string text = slurp(csv);
    ASSERT_EQ(text.rfind("index,x,y\n", 0), 0u);
    // The box blocks the straight line at y = 1.3: the path goes around it, clear of it.
    std::istringstream in(text);
    std::string line;
    std::getline(in, line);
    int rows = 0;
    double far_from_line = 0.0;
    while (std::getline(in, line)) {
        double x = 0, y = 0;
        ASSERT_EQ(std::sscanf(line.c_str(), "%*d,%lf,%lf", &x, &y), 2) << line;
        EXPECT_FALSE(x > 3.4 && x < 4.6 && y > 0.9 && y < 1.7) << line;
        far_from_line = std::max(far_from_line, std::abs(y - 1.3));
        ++rows;
    }
    EXPECT_GT(rows, 70);  // at least 3.7 m of 5 cm cells
    EXPECT_GT(far_from_line, 0.4);
    EXPECT_FALSE(cv::imread(png.string()).empty());
}

TEST_F(SpatialCli, PlanReportsBlockedOutsideAndUnreachable) {
    const std::string base =
        "plan --map " + quoted(yaml()) + " --out " + quoted(work_dir() / "bad_path.csv");
    const CmdResult in_box = run(base + " --start 4.0,1.3 --goal 2,2");
    EXPECT_EQ(in_box.code, 1);
    EXPECT_NE(in_box.err.find("start in an obstacle"), std::string::npos) << in_box.err;
    EXPECT_EQ(lines(in_box.err), 1) << in_box.err;
    const CmdResult outside = run(base + " --start 2,2 --goal 50,1");
    EXPECT_EQ(outside.code, 1);
    EXPECT_NE(outside.err.find("goal outside the map"), std::string::npos) << outside.err;
    const CmdResult wall = run(base + " --start 2,2 --goal 5.95,2");
    EXPECT_EQ(wall.code, 1);
    EXPECT_NE(wall.err.find("goal in an obstacle"), std::string::npos) << wall.err;
    const CmdResult garbage = run(base + " --start one,two --goal 2,2");
    EXPECT_EQ(garbage.code, 2) << garbage.err;
    EXPECT_FALSE(fs::exists(work_dir() / "bad_path.csv"));
}

TEST_F(SpatialCli, PlanReportsNoPathBetweenSeparateRooms) {
    // A hand-made 6 m x 4 m map of 10 cm cells: free inside, walls around and at x = 3 m.
    const int w = 60, h = 40;
    std::string pgm = "P5\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n";
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            pgm += (x == 0 || y == 0 || x == w - 1 || y == h - 1 || x == 30) ? '\0' : '\xfe';
    write_text(work_dir() / "split.pgm", pgm);
    write_text(work_dir() / "split.yaml",
               "image: split.pgm\nresolution: 0.1\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
               "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
    const CmdResult r =
        run("plan --map " + quoted(work_dir() / "split.yaml") +
            " --start 1.5,2 --goal 4.5,2 --out " + quoted(work_dir() / "split_path.csv"));
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("no path"), std::string::npos) << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_FALSE(fs::exists(work_dir() / "split_path.csv"));
    // The same map plans within one side.
    EXPECT_EQ(run("plan --map " + quoted(work_dir() / "split.yaml") +
                  " --start 1,1 --goal 2,3 --out " + quoted(work_dir() / "left.csv"))
                  .code,
              0);
}

TEST_F(SpatialCli, MapWhoseYamlAndPgmDisagreeIsAnError) {
    const std::string plan_args =
        " --start 1,1 --goal 2,2 --out " + quoted(work_dir() / "disagree.csv");
    // The PGM header promises more pixels than the file holds.
    const std::string pgm = slurp(prefix().string() + ".pgm");
    write_text(work_dir() / "short.pgm", pgm.substr(0, pgm.size() / 2));
    std::string yaml_text = slurp(yaml());
    const auto image_at = yaml_text.find("image:");
    ASSERT_NE(image_at, std::string::npos);
    const auto image_end = yaml_text.find('\n', image_at);
    write_text(work_dir() / "short.yaml",
               yaml_text.substr(0, image_at) + "image: short.pgm" + yaml_text.substr(image_end));
    const CmdResult truncated = run("plan --map " + quoted(work_dir() / "short.yaml") + plan_args);
    EXPECT_EQ(truncated.code, 1);
    EXPECT_NE(truncated.err.find("short.pgm"), std::string::npos) << truncated.err;
    EXPECT_NE(truncated.err.find("truncated"), std::string::npos) << truncated.err;
    EXPECT_EQ(lines(truncated.err), 1) << truncated.err;
    // The YAML names an image that is not there.
    write_text(work_dir() / "missing.yaml",
               yaml_text.substr(0, image_at) + "image: nowhere.pgm" + yaml_text.substr(image_end));
    const CmdResult missing =
        run("localize --map " + quoted(work_dir() / "missing.yaml") + " --log " + quoted(log()) +
            " --out " + quoted(work_dir() / "missing.csv"));
    EXPECT_EQ(missing.code, 1);
    EXPECT_NE(missing.err.find("nowhere.pgm"), std::string::npos) << missing.err;
    EXPECT_FALSE(fs::exists(work_dir() / "missing.csv"));
}

TEST_F(SpatialCli, LocalizeTracksAndDrawsTheParticleCloud) {
    const fs::path csv = work_dir() / "track.csv", png = work_dir() / "cloud";
    const CmdResult r = run("localize --map " + quoted(yaml()) + " --log " + quoted(log()) +
                            " --odom-noise 0.05,2 --particles 200 --skip 5 --out " + quoted(csv) +
                            " --png " + quoted(png) + " --png-steps -1,10");
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string text = slurp(csv);
    EXPECT_EQ(text.rfind("index,stamp,x,y,theta\n", 0), 0u);
    EXPECT_EQ(lines(text), 1 + static_cast<int>(drive().size()));
    EXPECT_NE(r.out.find("status: converged"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("under confidence"), std::string::npos) << r.out;  // a laser log
    const auto at = r.out.find("mean position ");
    ASSERT_NE(at, std::string::npos) << r.out;
    EXPECT_LT(std::stod(r.out.substr(at + 14)), 0.1) << r.out;
    for (const char* step : {"_step-1.png", "_step10.png"})
        EXPECT_FALSE(cv::imread(png.string() + step).empty()) << step;
}

TEST_F(SpatialCli, LocalizeReportsOdometryJumpsAndEmptyScans) {
    // Odometry jumps 20 m at scan 12 (the corrected pose stays right), scans 20..24 see nothing.
    std::vector<LogPose> poses = drive();
    std::string text = carmen_log(poses, 20, 25);
    std::istringstream in(text);
    std::ostringstream jumped;
    std::string line;
    int laser = 0;
    while (std::getline(in, line)) {
        if (line.rfind("FLASER", 0) == 0 && laser++ >= 12) {
            // Fields after the 181 readings: x y theta odom_x odom_y odom_theta ...
            std::istringstream f(line);
            std::vector<std::string> t;
            for (std::string w; f >> w;) t.push_back(w);
            t[2 + 181 + 3] = std::to_string(std::stod(t[2 + 181 + 3]) + 20.0);
            line.clear();
            for (const std::string& w : t) line += (line.empty() ? "" : " ") + w;
        }
        jumped << line << '\n';
    }
    const fs::path bad_log = work_dir() / "jumps.log", csv = work_dir() / "jumps.csv";
    write_text(bad_log, jumped.str());
    const CmdResult r = run("localize --map " + quoted(yaml()) + " --log " + quoted(bad_log) +
                            " --particles 200 --out " + quoted(csv));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("1 odometry jumps"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("5 scans without usable beams"), std::string::npos) << r.out;
    EXPECT_EQ(lines(slurp(csv)), 1 + static_cast<int>(poses.size()));
    // --odom-noise without reference poses, or --global with --initial: usage errors.
    const CmdResult both = run("localize --map " + quoted(yaml()) + " --log " + quoted(bad_log) +
                               " --global --initial 1,1,0 --out " + quoted(work_dir() / "x.csv"));
    EXPECT_EQ(both.code, 2) << both.err;
}

// Scans whose confidence (the `# monoscan_confidence` comment `scan` writes before each laser
// line) is under --min-confidence (default 0.5) are not mapped, and move localize's particles
// by odometry only (docs/robustness.md, "Per-scan confidence").
TEST_F(SpatialCli, MapAndLocalizeSkipScansUnderTheConfidenceThreshold) {
    const std::vector<LogPose> poses = drive();
    std::istringstream in(carmen_log(poses));
    std::ostringstream flagged;
    int laser = 0, low = 0;
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("FLASER", 0) == 0) {
            const bool degraded = laser++ % 4 == 1;  // every fourth scan, from the second
            low += degraded;
            flagged << "# monoscan_confidence " << (degraded ? "0.2" : "0.9") << '\n';
        }
        flagged << line << '\n';
    }
    const fs::path log = work_dir() / "confidence.log";
    write_text(log, flagged.str());
    const std::string n = std::to_string(low);
    const CmdResult map = run("map --log " + quoted(log) + " --out " + quoted(work_dir() / "c"));
    ASSERT_EQ(map.code, 0) << map.err;
    EXPECT_NE(map.out.find(std::to_string(laser - low) + " scans inserted (0 without a pose, " + n +
                           " under confidence 0.5)"),
              std::string::npos)
        << map.out;
    const CmdResult all =
        run("map --log " + quoted(log) + " --min-confidence 0 --out " + quoted(work_dir() / "c0"));
    ASSERT_EQ(all.code, 0) << all.err;
    EXPECT_NE(all.out.find(std::to_string(laser) + " scans inserted"), std::string::npos)
        << all.out;
    const fs::path csv = work_dir() / "confidence.csv";
    const CmdResult loc = run("localize --map " + quoted(yaml()) + " --log " + quoted(log) +
                              " --particles 200 --out " + quoted(csv));
    ASSERT_EQ(loc.code, 0) << loc.err;
    EXPECT_NE(loc.out.find("skipped " + n + " scans under confidence 0.5"), std::string::npos)
        << loc.out;
    EXPECT_EQ(lines(slurp(csv)), 1 + laser);  // a pose for every scan, skipped or not
    EXPECT_NE(loc.out.find("status: converged"), std::string::npos) << loc.out;
    EXPECT_EQ(
        run("map --log " + quoted(log) + " --min-confidence 1.5 --out " + quoted(work_dir() / "c2"))
            .code,
        2);
}

// A camera file pitched 10 deg down from the truth: every frame scans with full confidence and
// short ranges, which do not follow the robot's motion (docs/robustness.md, "Scans against the
// motion"). map, localize and slam refuse them, naming --no-motion-check; the right file passes.
// 320 x 240 frames as scripts/degraded-frames (at 160 x 120 too few beams hit a wall).
TEST(SpatialCliMotion, ScansOfAWronglyPitchedCameraAreRefused) {
    const fs::path dir = work_dir() / "motion";
    fs::create_directories(dir);
    const fs::path clean = dir / "clean", pitched = dir / "pitched", model = dir / "model.yaml";
    ASSERT_EQ(run("-q sim --world lab --frames 30 --size 320x240 --no-sweep --sheet-frames 0 "
                  "--seed 3 --out " +
                  quoted(clean))
                  .code,
              0);
    ASSERT_EQ(
        run("-q train --dataset " + quoted(clean) + " --frames 0:10 --out " + quoted(model)).code,
        0);
    fs::copy(clean, pitched, fs::copy_options::recursive);
    std::string yaml = slurp(pitched / "dataset.yaml");
    const std::size_t at = yaml.find("mount_pitch_deg:");
    ASSERT_NE(at, std::string::npos);
    const std::size_t end = yaml.find('\n', at);
    const double pitch = std::stod(yaml.substr(at + 16, end - at - 16));
    yaml.replace(at, end - at, "mount_pitch_deg: " + std::to_string(pitch + 10.0));
    write_text(pitched / "dataset.yaml", yaml);
    for (const fs::path& d : {clean, pitched})
        ASSERT_EQ(run("-q scan --model " + quoted(model) + " --dataset " + quoted(d) +
                      " --frames 10: --out " + quoted(fs::path(d.string() + "-scans")))
                      .code,
                  0);
    const auto input = [&](const fs::path& d) {
        return " --dataset " + quoted(d) + " --scans " + quoted(fs::path(d.string() + "-scans"));
    };
    const CmdResult own = run("map" + input(clean) + " --out " + quoted(dir / "clean-map"));
    ASSERT_EQ(own.code, 0) << own.err;  // the right camera file: no false alarm
    const fs::path map = dir / "map";
    for (const std::string& command :
         {"map" + input(pitched) + " --out " + quoted(map),
          "localize --map " + quoted(dir / "clean-map.yaml") + input(pitched) + " --out " +
              quoted(dir / "track.csv"),
          "slam" + input(pitched) + " --out " + quoted(dir / "slam")}) {
        const CmdResult r = run(command);
        EXPECT_EQ(r.code, 1) << command << "\n" << r.err;
        EXPECT_EQ(lines(r.err), 1) << r.err;
        EXPECT_NE(r.err.find("the scans do not follow the "), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("--no-motion-check"), std::string::npos) << r.err;
    }
    EXPECT_FALSE(fs::exists(dir / "map.yaml"));
    EXPECT_FALSE(fs::exists(dir / "track.csv"));
    EXPECT_FALSE(fs::exists(dir / "slam.csv"));
    EXPECT_EQ(run("map" + input(pitched) + " --no-motion-check --out " + quoted(map)).code, 0);
    EXPECT_EQ(run("slam" + input(clean) + " --out " + quoted(dir / "slam-clean")).code, 0);
}

}  // namespace

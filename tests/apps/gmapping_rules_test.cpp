// The CARMEN logs monoscan writes, read by GMapping's rules (issue 39), map the simulated lab
// as it is. The reader below follows GMapping's own log reader (OpenSLAM gmapping:
// CarmenConfiguration::computeSensorMap, SensorStream::parseRange, and the scan matcher's
// use of the readings), not monoscan's:
//  - FLASER lines only; the pose is the line's odometry (odom_x odom_y odom_theta), the laser at
//    the robot's origin;
//  - the resolution is fixed by the beam count for 180/181, 360/361, 540/541, 682/683 and 769
//    beams, else laser_front_laser_resolution (degrees; 1 when absent); the field of view and
//    robot_front_laser_max PARAMs are not read;
//  - beams laid symmetrically: an odd count at (i - (n-1)/2) res, an even one at -n/2 res ...
//    -res, +res ... +n/2 res (no beam on the axis);
//  - readings above its maximum range (80 m) or of 0 are dropped; every other reading is an
//    obstacle at that range, with free space in front of it;
//  - a line longer than its line buffer ends the log (std::istream::getline fails).
// The map is built with monoscan's log-odds grid from those poses and readings, moved into the
// world frame by the first frame's true pose (odometry starts at the identity), and compared
// with the world's true map (drive::rasterize_true_map) near the path.

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <numbers>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Core>

#include "cli_harness.hpp"
#include "core/pose2.hpp"
#include "core/range_scan.hpp"
#include "drive/true_map.hpp"
#include "io/carmen.hpp"
#include "io/dataset.hpp"
#include "io/world_yaml.hpp"
#include "mapping/config.hpp"
#include "mapping/grid_geometry.hpp"
#include "mapping/log_odds_update.hpp"
#include "mapping/map_agreement.hpp"
#include "sim/scene.hpp"

namespace {
namespace fs = std::filesystem;
using namespace monoscan;
using namespace monoscan::cli_test;

constexpr double kGmappingMaxRangeM = 80.0;
constexpr std::size_t kLineBuffer = 8192;  // the GMapping build; SensorLog's is 4096

struct GmappingScan {
    Pose2 odom;
    std::vector<double> angles;  ///< radians
    std::vector<double> ranges;  ///< metres; NaN = dropped
};

double gmapping_resolution_deg(std::size_t n, const std::map<std::string, double>& params) {
    if (n == 180 || n == 181) return 1.0;
    if (n == 360 || n == 361 || n == 540 || n == 541) return 0.5;
    if (n == 682 || n == 683 || n == 769) return 360.0 / 1024.0;
    const auto it = params.find("laser_front_laser_resolution");
    return it == params.end() ? 1.0 : it->second;
}

std::vector<GmappingScan> read_like_gmapping(const fs::path& file) {
    std::ifstream in(file);
    std::map<std::string, double> params;
    std::vector<GmappingScan> scans;
    std::vector<char> buffer(kLineBuffer);
    while (in.getline(buffer.data(), static_cast<std::streamsize>(buffer.size()))) {
        std::istringstream line(buffer.data());
        std::string type;
        line >> type;
        if (type == "PARAM") {
            std::string name;
            double value = 0;
            if (line >> name >> value) params[name] = value;
            continue;
        }
        if (type != "FLASER") continue;
        std::size_t n = 0;
        line >> n;
        GmappingScan s;
        const double res = gmapping_resolution_deg(n, params) * std::numbers::pi / 180.0;
        for (std::size_t i = 0; i < n; ++i) {
            double r = 0;
            line >> r;
            s.ranges.push_back(r > kGmappingMaxRangeM || r == 0.0 ? NAN : r);
            const double k = n % 2       ? static_cast<double>(i) - static_cast<double>(n - 1) / 2.0
                             : i < n / 2 ? -static_cast<double>(n / 2 - i)
                                         : static_cast<double>(i - n / 2 + 1);
            s.angles.push_back(k * res);
        }
        double lx, ly, lt, ox, oy, ot;
        line >> lx >> ly >> lt >> ox >> oy >> ot;
        if (!line) break;
        s.odom = Pose2(ox, oy, ot);
        scans.push_back(std::move(s));
    }
    return scans;
}

struct MapScore {
    std::size_t scans = 0;
    double agreement = 0;  ///< mapping::map_agreement's fraction near the path
    /// Of the cells the map holds occupied, the fraction within one cell of a true obstacle
    /// (outside the true map counts as not): fake walls (no-return beams drawn as hits) lower it.
    double occupied_precision = 0;
};

// Maps `log` by GMapping's rules and scores it against the lab's true map.
MapScore score_log(const fs::path& log, const io::Dataset& dataset) {
    const std::vector<GmappingScan> scans = read_like_gmapping(log);
    MapScore score;
    score.scans = scans.size();
    if (scans.empty()) return score;
    mapping::MappingConfig config;
    config.resolution_m = 0.05;
    mapping::LogOddsInserter inserter(config);
    mapping::OccupancyGrid grid = mapping::make_occupancy_grid(config);
    // Odometry starts at the identity; the first frame's true pose puts it in the world.
    const Pose2 T_world_odom = *dataset.frames.front().gt_pose * scans.front().odom.inverse();
    std::vector<Eigen::Vector2d> path;
    for (const GmappingScan& s : scans) {
        const Pose2 pose = T_world_odom * s.odom;
        path.emplace_back(pose.x, pose.y);
        // An even count has a gap on the axis: its two sides go in as two evenly spaced scans.
        const int parts = s.angles.size() % 2 == 1 ? 1 : 2;
        for (int side = 0; side < parts; ++side) {
            RangeScan part;
            part.range_min = 0.0;
            part.range_max = kGmappingMaxRangeM;
            for (std::size_t i = 0; i < s.angles.size(); ++i) {
                if (parts == 2 && (s.angles[i] >= 0) != (side == 1)) continue;
                if (part.ranges.empty()) part.angle_min = s.angles[i];
                part.ranges.push_back(static_cast<float>(s.ranges[i]));
            }
            if (part.ranges.size() < 2) continue;
            part.angle_increment = s.angles[1] - s.angles[0];
            inserter.insert(part, pose, grid);
        }
    }
    const sim::Scene scene(io::load_world("lab"));
    drive::TrueMapConfig tm;
    tm.resolution_m = 0.05;
    const drive::TrueMap truth = drive::rasterize_true_map(scene, tm);
    const double radius_m = 3.0;
    score.agreement =
        mapping::map_agreement(grid, config, truth.grid, truth.config, path, radius_m).fraction();
    std::size_t occupied = 0, near_obstacle = 0;
    const mapping::GridGeometry& g = grid.geometry();
    const mapping::GridGeometry& tg = truth.grid.geometry();
    for (int y = 0; y < g.height(); ++y)
        for (int x = 0; x < g.width(); ++x) {
            if (mapping::cell_state(grid.at({x, y}), config) != mapping::CellState::kOccupied)
                continue;
            const Eigen::Vector2d c = g.center_of({x, y});
            ++occupied;
            bool hit = false;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const mapping::CellIndex t =
                        tg.cell_of(c + Eigen::Vector2d(0.05 * dx, 0.05 * dy));
                    hit = hit ||
                          (tg.contains(t) && mapping::cell_state(truth.grid.at(t), truth.config) ==
                                                 mapping::CellState::kOccupied);
                }
            near_obstacle += hit;
        }
    score.occupied_precision = occupied ? double(near_obstacle) / double(occupied) : 0.0;
    return score;
}

// The log as monoscan wrote it before issue 39: every no-return reading at the maximum range.
fs::path with_no_returns_at(const fs::path& log, const std::string& range_max,
                            const std::string& name) {
    std::string text = slurp(log);
    text = std::regex_replace(text, std::regex(" 81\\.910(?= )"), " " + range_max);
    const fs::path out = work_dir() / name;
    std::ofstream(out) << text;
    return out;
}

class GmappingRules : public ::testing::Test {
  protected:
    // A 40-frame lab run, a model trained on its first frames and its scans at 33 (odd), 32
    // and 180 (a count GMapping fixes at 1 degree) columns; made once per process.
    static void SetUpTestSuite() {
        const auto sim = run("sim --world lab --out '" + data().string() +
                             "' --frames 40 --size 320x240 --rate 2 --no-sweep --sheet-frames 0");
        ASSERT_EQ(sim.code, 0) << sim.err;
        sim_err() = sim.err;
        const auto train = run("train --dataset '" + data().string() +
                               "' --frames 0:8 --features paper --out '" + model().string() + "'");
        ASSERT_EQ(train.code, 0) << train.err;
        for (const char* columns : {"33", "32", "180"}) {
            const auto scan =
                run("scan --model '" + model().string() + "' --dataset '" + data().string() +
                    "' --columns " + columns + " --out '" + scans(columns).string() + "'");
            ASSERT_EQ(scan.code, 0) << scan.err;
            scan_err()[columns] = scan.err;
        }
    }
    static fs::path data() { return work_dir() / "lab"; }
    static fs::path model() { return work_dir() / "model.yaml"; }
    static fs::path scans(const std::string& columns) { return work_dir() / ("scans" + columns); }
    static std::string& sim_err() {
        static std::string s;
        return s;
    }
    static std::map<std::string, std::string>& scan_err() {
        static std::map<std::string, std::string> s;
        return s;
    }
};

TEST_F(GmappingRules, SimulatedLaserLogMapsTheLab) {
    const io::Dataset dataset = io::read_dataset(data());
    const fs::path log = data() / "laser.carmen";
    EXPECT_EQ(sim_err(), "");  // 361 beams at 0.5 degree: GMapping's own geometry, no warning
    const MapScore fixed = score_log(log, dataset);
    const MapScore old = score_log(with_no_returns_at(log, "8.000", "laser-old.carmen"), dataset);
    std::cout << "laser log: agreement " << fixed.agreement << " occupied precision "
              << fixed.occupied_precision << "; no-returns at 8 m: " << old.agreement << " / "
              << old.occupied_precision << "\n";
    EXPECT_EQ(fixed.scans, 40u);
    EXPECT_GE(fixed.agreement, 0.93);
    EXPECT_GE(fixed.occupied_precision, 0.95);
    // GMapping draws an obstacle for exactly the beams that hit one; at the old bytes also for
    // every no-return beam (most are later cleared again here, so the map changes little).
    const auto obstacles = [](const std::vector<GmappingScan>& scans) {
        std::size_t n = 0;
        for (const GmappingScan& s : scans)
            for (double r : s.ranges) n += std::isfinite(r);
        return n;
    };
    std::size_t returns = 0, none = 0;
    for (const io::CarmenLaser& l : io::read_carmen(log).lasers)
        for (float r : l.scan.ranges) returns += std::isfinite(r), none += std::isinf(r);
    EXPECT_GT(none, 100u);
    EXPECT_EQ(obstacles(read_like_gmapping(log)), returns);
    EXPECT_EQ(obstacles(read_like_gmapping(work_dir() / "laser-old.carmen")), returns + none);
}

TEST_F(GmappingRules, CameraScanLogMapsTheLab) {
    const io::Dataset dataset = io::read_dataset(data());
    const fs::path log = scans("33") / "scans.carmen";
    EXPECT_EQ(scan_err().at("33"), "");
    const std::string text = slurp(log);
    EXPECT_NE(text.find("\nODOM "), std::string::npos);
    const MapScore fixed = score_log(log, dataset);
    const MapScore old = score_log(with_no_returns_at(log, "5.000", "cam-old.carmen"), dataset);
    const MapScore even = score_log(scans("32") / "scans.carmen", dataset);
    std::cout << "camera log (33 beams): agreement " << fixed.agreement << " occupied precision "
              << fixed.occupied_precision << "; no-returns at 5 m: " << old.agreement << " / "
              << old.occupied_precision << "; 32 beams: " << even.agreement << " / "
              << even.occupied_precision << "\n";
    EXPECT_EQ(fixed.scans, 40u);
    EXPECT_GE(fixed.agreement, 0.90);
    EXPECT_GE(fixed.occupied_precision, 0.70);
    EXPECT_LT(old.occupied_precision, fixed.occupied_precision - 0.2);  // arcs at 5 m
}

TEST_F(GmappingRules, FixedBeamCountIsWarnedAndMapsWrong) {
    const std::string& err = scan_err().at("180");
    EXPECT_EQ(lines(err), 1) << err;
    EXPECT_NE(err.find("warning: scans.carmen: GMapping reads 180-beam"), std::string::npos) << err;
    const io::Dataset dataset = io::read_dataset(data());
    const MapScore wrong = score_log(scans("180") / "scans.carmen", dataset);
    const MapScore right = score_log(scans("33") / "scans.carmen", dataset);
    std::cout << "camera log (180 beams, read at 1 degree): agreement " << wrong.agreement
              << " occupied precision " << wrong.occupied_precision << "\n";
    EXPECT_LT(wrong.occupied_precision, right.occupied_precision - 0.2);
}

}  // namespace

namespace {

// Readers that follow ODOM lines get the motion: velocities that integrate to the poses.
TEST_F(GmappingRules, OdomLinesCarryTheMotion) {
    for (const fs::path& log : {data() / "laser.carmen", scans("33") / "scans.carmen"}) {
        const io::CarmenLog l = io::read_carmen(log);
        ASSERT_EQ(l.odometry.size(), 40u) << log;
        double moving = 0;
        for (std::size_t i = 1; i < l.odometry.size(); ++i) {
            const io::CarmenOdom &a = l.odometry[i - 1], &b = l.odometry[i];
            const double dt = b.timestamp - a.timestamp;
            const Pose2 d = a.pose.between(b.pose);
            EXPECT_NEAR(std::abs(b.tv) * dt, std::hypot(d.x, d.y), 1e-6) << log << " " << i;
            EXPECT_NEAR(b.rv * dt, d.theta, 1e-6) << log << " " << i;
            moving += std::abs(b.tv) > 0.01;
        }
        EXPECT_GT(moving, 30) << log;  // the robot drives, the velocities are not all 0
    }
}

}  // namespace

// `monoscan sim` end to end: the same arguments give byte-identical output folders, another
// seed changes the images (sensor noise) but not the geometry, and bad input gives a one-line
// error naming the world file and the item.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "cli_harness.hpp"

namespace {
namespace fs = std::filesystem;
using namespace monoscan::cli_test;  // CmdResult, run(), work_dir(), slurp(), lines()

/// Every regular file under `root` by relative path, with its bytes.
std::map<std::string, std::string> files_of(const fs::path& root) {
    std::map<std::string, std::string> files;
    for (const auto& e : fs::recursive_directory_iterator(root))
        if (e.is_regular_file()) files[fs::relative(e.path(), root).string()] = slurp(e.path());
    return files;
}

/// A tiny world (a 2 x 1.5 m pen with a box, a post and a light; coarse light maps) so that
/// the run is fast even in a sanitizer build.
const char* kTinyWorld = R"(name: tiny
materials:
  rug: {type: carpet, color: [0.33, 0.30, 0.27], color2: [0.6, 0.55, 0.5], scale: 0.1, contrast: 0.35}
  panel: {type: paint, color: [0.75, 0.74, 0.70]}
floor: {material: rug}
walls:
  - {from: [0, 0], to: [2, 0], height: 0.5, material: panel}
  - {from: [2, 0], to: [2, 1.5], height: 0.5, material: panel}
  - {from: [2, 1.5], to: [0, 1.5], height: 0.5, material: panel}
  - {from: [0, 1.5], to: [0, 0], height: 0.5, material: panel}
boxes:
  - {center: [1.5, 0.9], size: [0.3, 0.3], height: 0.3, yaw_deg: 20, material: panel}
cylinders:
  - {center: [1.2, 0.4], radius: 0.02, height: 0.4, material: panel}
lights:
  ambient: 0.3
  points:
    - {position: [1, 0.75, 2.0], intensity: 2.5, radius: 0.2}
render: {light_map_cell_m: 0.1}
start: {pose: [0.4, 0.4, 30]}
waypoints: [[0.4, 0.4], [1.0, 1.1], [0.4, 1.1]]
)";

/// 3 frames of the tiny world at 160x120.
CmdResult sim(const fs::path& out, int seed, const std::string& extra = "") {
    const fs::path world = work_dir() / "tiny.yaml";
    if (!fs::exists(world)) std::ofstream(world) << kTinyWorld;
    return run("sim --world '" + world.string() + "' --out '" + out.string() +
               "' --frames 3 --size 160x120 --seed " + std::to_string(seed) + " " + extra);
}

TEST(SimCli, OmniWritesTheRingAndTruthPerPanoramaColumn) {
    const fs::path out = work_dir() / "omni";
    const CmdResult r = sim(out, 5, "--omni");
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string yaml = slurp(out / "dataset.yaml");
    EXPECT_NE(yaml.find("omni:"), std::string::npos) << yaml;
    EXPECT_NE(yaml.find("columns: 160"), std::string::npos) << yaml;
    EXPECT_NE(yaml.find("outer_radius_px: 55"), std::string::npos) << yaml;  // 220 * 120 / 480
    const std::string truth = slurp(out / "truth/000001.csv");
    EXPECT_EQ(lines(truth), 161);  // header + one row per panorama column
    // In the closed pen every bearing meets a wall or the box within the 5 m range.
    EXPECT_EQ(truth.find(",nan,"), std::string::npos) << truth;
}

TEST(SimCli, SameArgumentsGiveByteIdenticalOutput) {
    const fs::path a = work_dir() / "a", b = work_dir() / "b", c = work_dir() / "c";
    for (const auto& [dir, seed] : {std::pair{a, 5}, std::pair{b, 5}, std::pair{c, 6}}) {
        const CmdResult r = sim(dir, seed);
        ASSERT_EQ(r.code, 0) << r.err;
    }
    const auto fa = files_of(a), fb = files_of(b), fc = files_of(c);
    // Images, masks, depth, truth, sweeps, the laser log, the dataset files, the contact sheet.
    for (const char* f :
         {"dataset.yaml", "frames.csv", "laser.carmen", "contact_sheet.png", "images/000002.png",
          "masks/000002.png", "depth/000002.png", "truth/000002.csv", "sweeps/000002.ply"})
        EXPECT_TRUE(fa.count(f)) << f;
    ASSERT_EQ(fa.size(), fb.size());
    for (const auto& [name, bytes] : fa) {
        ASSERT_TRUE(fb.count(name)) << name;
        EXPECT_TRUE(bytes == fb.at(name)) << name << " differs between two identical runs";
    }

    // Another seed: other sensor noise in every image; the geometry (the waypoint path, so the
    // masks) is the same.
    ASSERT_EQ(fc.size(), fa.size());
    for (int i = 0; i < 3; ++i) {
        const std::string image = "images/00000" + std::to_string(i) + ".png";
        const std::string mask = "masks/00000" + std::to_string(i) + ".png";
        EXPECT_FALSE(fa.at(image) == fc.at(image)) << image << " did not change with the seed";
        EXPECT_TRUE(fa.at(mask) == fc.at(mask)) << mask;
    }
}

void expect_one_line_error(const CmdResult& r, int code, const std::string& file,
                           const std::string& item) {
    EXPECT_EQ(r.code, code) << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(item), std::string::npos) << r.err;
}

TEST(SimCli, BadInputIsAOneLineErrorNamingTheWorldFileAndTheItem) {
    const std::string out = "--out '" + (work_dir() / "bad").string() + "'";
    expect_one_line_error(run("sim --world atlantis " + out), 1, "atlantis", "unknown world");
    // Flags are wrong usage (exit 2) naming the flag, not the world file (docs/robustness.md).
    expect_one_line_error(run("sim --world playpen --frames 0 " + out), 2, "--frames",
                          "must be in [1, 1e+06], got 0");
    expect_one_line_error(run("sim --world playpen --camera-height -0.1 " + out), 2,
                          "--camera-height", "must be in [0, 100], got -0.1");

    // World files: an unknown material, overlapping boxes, a degenerate cylinder.
    const std::string base = R"(name: bad
materials:
  rug: {type: carpet, color: [0.3, 0.3, 0.3]}
floor: {material: rug}
boxes:
  - {center: [1, 1], size: [0.5, 0.5], height: 0.4, material: rug}
  - {center: [3, 1], size: [0.5, 0.5], height: 0.4, material: rug}
cylinders:
  - {center: [2, 3], radius: 0.1, height: 0.4, material: rug}
)";
    const struct {
        const char* from;
        const char* to;
        const char* item;
    } cases[] = {
        {"center: [3, 1], size: [0.5, 0.5], height: 0.4, material: rug",
         "center: [3, 1], size: [0.5, 0.5], height: 0.4, material: oak",
         "boxes[1]: unknown material"},
        {"center: [3, 1]", "center: [1.2, 1]", "boxes[1]: overlaps boxes[0]"},
        {"radius: 0.1", "radius: 0", "cylinders[0]: degenerate"},
    };
    for (const auto& c : cases) {
        std::string text = base;
        text.replace(text.find(c.from), std::string(c.from).size(), c.to);
        const fs::path file = work_dir() / "bad.yaml";
        std::ofstream(file) << text;
        expect_one_line_error(run("sim --world '" + file.string() + "' " + out), 1, file.string(),
                              c.item);
    }
    EXPECT_FALSE(fs::exists(work_dir() / "bad" / "frames.csv"));
}

}  // namespace

// `monoscan flood` and `monoscan walls` end to end: usage and input errors in one line, and a
// run on the real TUM frames of ../shared/data (skipped when they are absent) whose scans eval
// scores and whose walls.jsonl has one record per frame.

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "cli_harness.hpp"

namespace {
namespace fs = std::filesystem;
using namespace monoscan::cli_test;

const fs::path kTum = fs::path(MONOSCAN_SHARED_DATA) / "rgbd" / "tum-desk";

TEST(FloodCli, HelpAndUsageErrors) {
    EXPECT_EQ(run("flood --help").code, 0);
    EXPECT_EQ(run("walls --help").code, 0);
    const CmdResult missing = run("flood --dataset '" + (work_dir() / "nope").string() +
                                  "' --out '" + (work_dir() / "o").string() + "'");
    EXPECT_EQ(missing.code, 1);
    EXPECT_NE(missing.err.find("nope"), std::string::npos) << missing.err;
    EXPECT_EQ(lines(missing.err), 1);
    const CmdResult neither = run("walls --out '" + (work_dir() / "w").string() + "'");
    EXPECT_EQ(neither.code, 2);
    EXPECT_NE(neither.err.find("--log or --dataset"), std::string::npos) << neither.err;
}

TEST(FloodCli, ScansTheRealFramesForEvalAndWalls) {
    if (!fs::exists(kTum / "1_depth.png")) GTEST_SKIP() << "no " << kTum;
    const fs::path d = work_dir() / "tum", scans = work_dir() / "flood";
    ASSERT_EQ(run("import rgbd --color '" + (kTum / "[12].png").string() + "' --depth '" +
                  (kTum / "[12]_depth.png").string() + "' --depth-scale 0.0002 --camera '" +
                  MONOSCAN_SOURCE_DIR + "/data/cameras/tum-fr2.yaml' --out '" + d.string() + "'")
                  .code,
              0);
    const CmdResult f = run("flood --dataset '" + d.string() + "' --out '" + scans.string() + "'");
    ASSERT_EQ(f.code, 0) << f.err;
    EXPECT_EQ(lines(slurp(scans / "scans.jsonl")), 2);
    // No confidence (it rates kNN scans): a 0 there would make map and slam skip every scan.
    EXPECT_EQ(slurp(scans / "scans.jsonl").find("confidence"), std::string::npos);
    EXPECT_EQ(lines(slurp(scans / "walls.jsonl")), 2);
    EXPECT_TRUE(fs::exists(scans / "scans.carmen"));
    const CmdResult e = run("eval --dataset '" + d.string() + "' --scans '" + scans.string() + "'");
    ASSERT_EQ(e.code, 0) << e.err;
    EXPECT_NE(e.out.find("boundary error px"), std::string::npos);
}

}  // namespace

// `monoscan report` end to end on a tiny simulated dataset: the folder it writes, its numbers
// against `eval --json`, the trajectory, and the refusals (scans of another dataset, --map
// without --slam). The page itself is checked in a browser by tests/browser.

#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_harness.hpp"

namespace monoscan::cli_test {
namespace {

class Report : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        const std::string d = data().string();
        ASSERT_EQ(run("sim --world lab --out '" + d +
                      "' --frames 5 --size 320x240 --rate 1 --no-sweep --sheet-frames 0")
                      .code,
                  0);
        ASSERT_EQ(
            run("train --dataset '" + d + "' --frames 0:3 --out '" + model().string() + "'").code,
            0);
        const CmdResult scan = run("scan --model '" + model().string() + "' --dataset '" + d +
                                   "' --columns 16 --out '" + scans().string() + "'");
        ASSERT_EQ(scan.code, 0) << scan.err;
    }
    static fs::path data() { return work_dir() / "data"; }
    static fs::path model() { return work_dir() / "model.yaml"; }
    static fs::path scans() { return work_dir() / "scans"; }
};

TEST_F(Report, WritesOneFolderWhoseNumbersAreEvals) {
    const fs::path out = work_dir() / "report";
    const CmdResult r = run("report --dataset '" + data().string() + "' --scans '" +
                            scans().string() + "' --out '" + out.string() + "' --max-frames 3");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("5 frames scored, 3 in the viewer"), std::string::npos) << r.out;
    const std::string page = slurp(out / "index.html");
    for (const char* f : {"000000.jpg", "000002.jpg", "000004.jpg"})
        EXPECT_TRUE(fs::exists(out / "frames" / f)) << f;
    EXPECT_FALSE(fs::exists(out / "frames" / "000001.jpg"));  // 3 of 5 frames, spread
    const fs::path json = work_dir() / "metrics.json";
    ASSERT_EQ(run("eval --no-pictures --dataset '" + data().string() + "' --scans '" +
                  scans().string() + "' --json '" + json.string() + "'")
                  .code,
              0);
    const auto m = nlohmann::json::parse(slurp(json));
    for (const char* key : {"frames", "columns", "boundary_missed", "range_beams"}) {
        const std::string row = "data-key=\"" + std::string(key) + "\" data-value=\"" +
                                std::to_string(m.at(key).get<long long>()) + "\"";
        EXPECT_NE(page.find(row), std::string::npos) << row;
    }
    // The true poses of the simulated frames are drawn, cropped, with a scale bar.
    EXPECT_NE(page.find("true poses (frames.csv)"), std::string::npos);
    EXPECT_NE(page.find("class=\"trajectory\""), std::string::npos);
}

TEST_F(Report, DrawsAGivenTrajectory) {
    const fs::path csv = work_dir() / "trajectory.csv";
    std::ofstream(csv) << "index,stamp,x,y,theta\n0,0,0,0,0\n1,1,0.5,0.1,0.1\n";
    const fs::path out = work_dir() / "report_slam";
    const CmdResult r =
        run("report --dataset '" + data().string() + "' --scans '" + scans().string() +
            "' --slam '" + csv.string() + "' --out '" + out.string() + "'");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(slurp(out / "index.html").find("estimated (trajectory.csv)"), std::string::npos);
    std::ofstream(csv) << "index,stamp,x,y\n";
    const CmdResult bad =
        run("report --dataset '" + data().string() + "' --scans '" + scans().string() +
            "' --slam '" + csv.string() + "' --out '" + out.string() + "'");
    EXPECT_EQ(bad.code, 1);
    EXPECT_NE(bad.err.find("trajectory.csv:1: expected the header"), std::string::npos) << bad.err;
}

TEST_F(Report, RefusesScansOfAnotherDataset) {
    // Fewer frames than scans.
    const fs::path small = work_dir() / "small";
    ASSERT_EQ(run("sim --world lab --out '" + small.string() +
                  "' --frames 3 --size 160x120 --rate 1 --no-sweep --sheet-frames 0")
                  .code,
              0);
    CmdResult r = run("report --dataset '" + small.string() + "' --scans '" + scans().string() +
                      "' --out '" + (work_dir() / "r1").string() + "'");
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("5 scans for a dataset of 3 frames"), std::string::npos) << r.err;
    // As many frames, other stamps.
    const fs::path other = work_dir() / "other";
    ASSERT_EQ(run("sim --world lab --out '" + other.string() +
                  "' --frames 5 --size 320x240 --rate 2 --no-sweep --sheet-frames 0")
                  .code,
              0);
    r = run("report --dataset '" + other.string() + "' --scans '" + scans().string() + "' --out '" +
            (work_dir() / "r2").string() + "'");
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("scans.jsonl:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("stamp"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(work_dir() / "r2" / "index.html"));
}

TEST_F(Report, UsageErrors) {
    const CmdResult r = run("report --dataset '" + data().string() + "' --scans '" +
                            scans().string() + "' --map m.yaml");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--map needs --slam"), std::string::npos) << r.err;
    EXPECT_EQ(run("report --help").code, 0);
    EXPECT_EQ(run("label --help").code, 0);
    const CmdResult none = run("label --images '" + (work_dir() / "nothing*.jpg").string() +
                               "' --out '" + (work_dir() / "labels").string() + "'");
    EXPECT_EQ(none.code, 1);
    EXPECT_NE(none.err.find("nothing*.jpg"), std::string::npos) << none.err;
    const CmdResult model_alone =
        run("label --images '" + (work_dir() / "nothing*.jpg").string() + "' --out '" +
            (work_dir() / "labels").string() + "' --model m.yaml");
    EXPECT_EQ(model_alone.code, 2);
    EXPECT_NE(model_alone.err.find("--model needs --camera"), std::string::npos) << model_alone.err;
}

}  // namespace
}  // namespace monoscan::cli_test

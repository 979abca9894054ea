// `monoscan selfsup` end to end on a tiny simulated run: labels from the sweeps, scans.jsonl in
// `monoscan scan`'s format (read back by `eval`), I_p pictures, the retraining log and the
// pixel metrics; and the range-sensor fallback when the sweeps are missing.

#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_harness.hpp"

namespace monoscan::cli_test {
namespace {

const fs::path& tiny_lab() {
    static const fs::path dir = [] {
        const fs::path d = work_dir() / "lab";
        const CmdResult r =
            run("sim --world lab --frames 3 --rate 1 --size 160x120 --out '" + d.string() + "'");
        EXPECT_EQ(r.code, 0) << r.err;
        return d;
    }();
    return dir;
}

TEST(SelfSupCli, RunsADatasetOnlineAndWritesScansPicturesLogAndMetrics) {
    const fs::path out = work_dir() / "ss";
    const CmdResult r =
        run("selfsup --dataset '" + tiny_lab().string() + "' --out '" + out.string() + "'");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("3 frames"), std::string::npos) << r.out;
    EXPECT_EQ(lines(slurp(out / "scans.jsonl")), 3);
    EXPECT_TRUE(fs::exists(out / "ip" / "000002.png"));
    const auto log = slurp(out / "retraining.jsonl");
    EXPECT_NE(log.find("\"frame\":0"), std::string::npos) << log;
    const auto m = nlohmann::json::parse(slurp(out / "metrics.json"));
    EXPECT_EQ(m.at("labels"), "sweep");
    EXPECT_EQ(m.at("pixel_confusion").size(), 2u);
    EXPECT_GT(m.at("pixel_accuracy").get<double>(), 0.5);
    EXPECT_TRUE(m.at("classifiers").contains("texture"));
    // eval reads the scans as it reads monoscan scan's.
    const CmdResult e =
        run("eval --dataset '" + tiny_lab().string() + "' --scans '" + out.string() + "' --json '" +
            (work_dir() / "eval.json").string() + "' --no-pictures");
    ASSERT_EQ(e.code, 0) << e.err;
    EXPECT_TRUE(
        nlohmann::json::parse(slurp(work_dir() / "eval.json")).contains("boundary_px_median"));
}

TEST(SelfSupCli, WithoutSweepsItKeepsRunningOnTheRangeSensorAlone) {
    const fs::path copy = work_dir() / "lab-nosweep";
    fs::remove_all(copy);
    fs::copy(tiny_lab(), copy, fs::copy_options::recursive);
    fs::remove_all(copy / "sweeps");
    const fs::path out = work_dir() / "ss-nosweep";
    const CmdResult r = run("selfsup --dataset '" + copy.string() + "' --labels sweep --out '" +
                            out.string() + "' --pictures-every 0");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(slurp(out / "retraining.jsonl").find("no range data"), std::string::npos);
    const std::string scans = slurp(out / "scans.jsonl");
    EXPECT_EQ(lines(scans), 3);
    EXPECT_EQ(scans.find("\"inf\""), std::string::npos);  // unknown is never reported as free
}

TEST(SelfSupCli, BadUsageAndBadInput) {
    EXPECT_EQ(run("selfsup --help").code, 0);
    EXPECT_EQ(run("selfsup --dataset x").code, 2);
    EXPECT_EQ(run("selfsup --dataset '" + tiny_lab().string() + "' --out y --labels laser").code,
              2);
    const CmdResult r =
        run("selfsup --dataset '" + (work_dir() / "nothing").string() + "' --out y");
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("nothing"), std::string::npos) << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
}

}  // namespace
}  // namespace monoscan::cli_test

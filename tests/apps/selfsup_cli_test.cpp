// `monoscan selfsup` end to end on a tiny simulated run: labels from the sweeps, scans.jsonl in
// `monoscan scan`'s format (read back by `eval`), I_p pictures, the retraining log and the
// pixel metrics; and the range-sensor fallback when the sweeps are missing. `train --method
// selfsup` -> `scan --model` -> `eval --model` with a model file; the bird's-eye grid; bad input
// (a sweep without ground, a black frame, a broken model file).

#include <filesystem>
#include <fstream>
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

TEST(SelfSupCli, TrainWritesAModelThatScanAndEvalUse) {
    const fs::path model = work_dir() / "ss-model.json";
    const CmdResult t = run("train --method selfsup --dataset '" + tiny_lab().string() +
                            "' --frames 0:1 --out '" + model.string() + "'");
    ASSERT_EQ(t.code, 0) << t.err;
    EXPECT_NE(t.out.find("labels sweep) on frame 0"), std::string::npos) << t.out;
    const auto m = nlohmann::json::parse(slurp(model));
    EXPECT_EQ(m.at("format"), "monoscan-selfsup-model");
    EXPECT_EQ(m.at("classifier"), "fused");
    EXPECT_GT(m.at("texture").at("svm").at("support_vectors").size(), 0u);
    const fs::path scans = work_dir() / "ss-scans";
    const CmdResult s = run("scan --model '" + model.string() + "' --dataset '" +
                            tiny_lab().string() + "' --frames 1:3 --out '" + scans.string() + "'");
    ASSERT_EQ(s.code, 0) << s.err;
    EXPECT_EQ(lines(slurp(scans / "scans.jsonl")), 2);
    const fs::path json = work_dir() / "ss-eval.json";
    const CmdResult e =
        run("eval --dataset '" + tiny_lab().string() + "' --scans '" + scans.string() +
            "' --model '" + model.string() + "' --json '" + json.string() + "' --no-pictures");
    ASSERT_EQ(e.code, 0) << e.err;
    const auto j = nlohmann::json::parse(slurp(json));
    EXPECT_EQ(j.at("pixel_frames"), 2);
    ASSERT_EQ(j.at("pixel_confusion").size(), 2u);
    EXPECT_GT(j.at("pixel_confusion")[0][0].get<long>(), 0);  // floor called floor
    EXPECT_GT(j.at("pixel_accuracy").get<double>(), 0.5);
    EXPECT_TRUE(j.at("classifiers").contains("colour"));
    EXPECT_TRUE(j.contains("boundary_px_median"));
    // A broken model: one line naming the file and the field; selfsup-only flags need the method.
    std::string text = slurp(model);
    text.replace(text.find("\"rho\":"), 6, "\"rhO\":");
    std::ofstream(work_dir() / "broken.json") << text;
    const CmdResult b =
        run("scan --model '" + (work_dir() / "broken.json").string() + "' --dataset '" +
            tiny_lab().string() + "' --out '" + (work_dir() / "ss-broken").string() + "'");
    EXPECT_EQ(b.code, 1);
    EXPECT_NE(b.err.find("broken.json: texture.svm.rho: missing"), std::string::npos) << b.err;
    EXPECT_EQ(lines(b.err), 1) << b.err;
    EXPECT_EQ(run("train --dataset '" + tiny_lab().string() + "' --labels sweep --out x.yaml").code,
              2);
}

TEST(SelfSupCli, NoGroundAndBlackFramesKeepItRunningOnTheRangeSensor) {
    const fs::path copy = work_dir() / "lab-bad";
    fs::remove_all(copy);
    fs::copy(tiny_lab(), copy, fs::copy_options::recursive);
    // Frame 0's sweep sees only a wall in front of the robot: no ground plane.
    std::ofstream ply(copy / "sweeps" / "000000.ply");
    ply << "ply\nformat ascii 1.0\nelement vertex 400\nproperty float x\nproperty float y\n"
           "property float z\nend_header\n";
    for (int i = 0; i < 400; ++i)
        ply << "0.6 " << (i % 20) * 0.1 - 1.0 << " " << (i / 20) * 0.08 << "\n";
    ply.close();
    // Frame 1 is black (a PPM; the image reader goes by content, not by name).
    std::ofstream black(copy / "images" / "000001.png", std::ios::binary);
    black << "P6\n160 120\n255\n" << std::string(160 * 120 * 3, '\0');
    black.close();
    const fs::path out = work_dir() / "ss-bad";
    const CmdResult r = run("selfsup --dataset '" + copy.string() + "' --out '" + out.string() +
                            "' --pictures-every 0 --grid --world lab");
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string log = slurp(out / "retraining.jsonl");
    EXPECT_NE(log.find("no ground plane"), std::string::npos) << log;
    EXPECT_NE(log.find("\"frame\":1"), std::string::npos) << log;
    EXPECT_NE(log.find("black"), std::string::npos) << log;
    const std::string scans = slurp(out / "scans.jsonl");
    EXPECT_EQ(lines(scans), 3);
    EXPECT_EQ(scans.find("\"inf\""), std::string::npos);
    // The grid of the frames with an I_p, and the plan on it.
    EXPECT_TRUE(fs::exists(out / "grid.yaml"));
    EXPECT_TRUE(fs::exists(out / "grid_plan.png"));
    const auto g = nlohmann::json::parse(slurp(out / "metrics.json")).at("grid");
    EXPECT_TRUE(g.contains("plan"));
    EXPECT_TRUE(g.at("agreement").contains("free_called_free"));
    // Training where no frame of the selection has usable labels: one line naming frames.csv.
    const CmdResult t = run("train --method selfsup --dataset '" + copy.string() +
                            "' --frames 0:1 --out '" + (work_dir() / "x.json").string() + "'");
    EXPECT_EQ(t.code, 1);
    EXPECT_NE(t.err.find("frames.csv"), std::string::npos) << t.err;
    EXPECT_NE(t.err.find("no ground plane"), std::string::npos) << t.err;
    EXPECT_EQ(lines(t.err), 1) << t.err;
}

}  // namespace
}  // namespace monoscan::cli_test

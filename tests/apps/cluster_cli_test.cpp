// `monoscan cluster` and `monoscan fan-test` end to end on a tiny simulated garden: the outputs,
// the metrics against the simulator's materials, and the bad-input messages.

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "cli_harness.hpp"

namespace monoscan::cli_test {
namespace {

const fs::path& tiny_garden() {
    static const fs::path dir = [] {
        const fs::path d = work_dir() / "garden";
        const CmdResult r =
            run("sim --world garden --frames 4 --rate 1 --size 160x120 --no-sweep "
                "--sheet-frames 0 --out '" +
                d.string() + "'");
        EXPECT_EQ(r.code, 0) << r.err;
        return d;
    }();
    return dir;
}

TEST(ClusterCli, BothCommandsHaveHelp) {
    for (const char* cmd : {"cluster", "fan-test"}) {
        const CmdResult r = run(std::string(cmd) + " --help");
        EXPECT_EQ(r.code, 0) << cmd << ": " << r.err;
        EXPECT_NE(r.out.find("--out"), std::string::npos) << cmd;
    }
}

TEST(ClusterCli, SimWritesInfraredMaterialsAndTheFanDepth) {
    const fs::path d = tiny_garden();
    EXPECT_TRUE(fs::exists(d / "infrared" / "000003.png"));
    EXPECT_TRUE(fs::exists(d / "material" / "000003.png"));
    EXPECT_TRUE(fs::exists(d / "depth_fan" / "000003.png"));
    const std::string yaml = slurp(d / "dataset.yaml");
    EXPECT_NE(yaml.find("colour_fov"), std::string::npos);
    EXPECT_NE(yaml.find("tall_grass"), std::string::npos);
    const cv::Mat ir = cv::imread((d / "infrared" / "000000.png").string(), cv::IMREAD_UNCHANGED);
    EXPECT_EQ(ir.type(), CV_16UC1);
}

TEST(ClusterCli, ClustersWritesMasksPicturesGridsAndMetrics) {
    const fs::path out = work_dir() / "cl";
    const CmdResult r =
        run("cluster --dataset '" + tiny_garden().string() + "' --out '" + out.string() + "'");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("clustered 4 frames"), std::string::npos) << r.out;
    for (const char* f :
         {"masks/000003.png", "clusters/000003.png", "cluster_ids/000003.png", "lookup.csv",
          "occupancy.yaml", "occupancy.pgm", "cluster_grid.png", "figure.png"})
        EXPECT_TRUE(fs::exists(out / f)) << f;
    const cv::Mat mask = cv::imread((out / "masks" / "000000.png").string(), cv::IMREAD_UNCHANGED);
    EXPECT_EQ(mask.size(), cv::Size(160, 120));
    const auto m = nlohmann::json::parse(slurp(out / "metrics.json"));
    for (const char* key :
         {"purity", "nmi", "clusters", "grass_drivable", "rigid_obstacle", "stability"})
        EXPECT_TRUE(m.contains(key)) << key;
    EXPECT_EQ(m.at("truth"), "materials");
    EXPECT_GT(m.at("purity").get<double>(), 0.3);
    EXPECT_LE(m.at("purity").get<double>(), 1.0);
    EXPECT_EQ(m.at("fan_tests"), 4);
    EXPECT_EQ(m.at("fan_unknown"), 0);
    EXPECT_EQ(m.at("fan_evidence"), "frame");  // the default: per region, in the frame's mask
    EXPECT_NE(slurp(out / "lookup.csv").find("id,terrain"), std::string::npos);
}

TEST(ClusterCli, TableThreeOneAndTheAutoencoderAreChecked) {
    const std::string base = "cluster --dataset '" + tiny_garden().string() + "' --out '" +
                             (work_dir() / "bad").string() + "'";
    const CmdResult table = run(base + " --builder fixed --search bcs");
    EXPECT_EQ(table.code, 2);
    EXPECT_NE(table.err.find("Table 3.1"), std::string::npos) << table.err;
    const CmdResult evidence = run(base + " --fan-evidence pixels");
    EXPECT_EQ(evidence.code, 2);
    EXPECT_NE(evidence.err.find("--fan-evidence"), std::string::npos) << evidence.err;
    const CmdResult model = run(base + " --model '" + (work_dir() / "m").string() + "'");
    EXPECT_EQ(model.code, 1);
    // With libtorch: the missing model folder is named; without: the build says it has none.
    EXPECT_NE(
        model.err.find(MONOSCAN_CLI_WITH_TORCH ? (work_dir() / "m").string()
                                               : std::string("this build has no autoencoder")),
        std::string::npos)
        << model.err;
    EXPECT_EQ(lines(model.err), 1);
}

#if MONOSCAN_CLI_WITH_TORCH
// The thesis's chain end to end: the autoencoder trained on the garden's five channels, then its
// features clustered.
TEST(ClusterCli, ClustersTheFeaturesOfATrainedAutoencoder) {
    const fs::path model = work_dir() / "garden-ae";
    const CmdResult train = run("train --method autoencoder --dataset '" + tiny_garden().string() +
                                "' --out '" + model.string() + "' --epochs 1 --crop 32");
    ASSERT_EQ(train.code, 0) << train.err;
    const fs::path out = work_dir() / "garden-ae-clusters";
    const CmdResult r = run("cluster --dataset '" + tiny_garden().string() + "' --model '" +
                            model.string() + "' --out '" + out.string() + "'");
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string metrics = slurp(out / "metrics.json");
    EXPECT_NE(metrics.find("\"encoder\": \"autoencoder\""), std::string::npos) << metrics;
    EXPECT_NE(metrics.find("\"purity\""), std::string::npos) << metrics;
}
#endif

TEST(ClusterCli, AFrameWithoutDepthIsNamed) {
    const fs::path copy = work_dir() / "garden-nodepth";
    fs::remove_all(copy);
    fs::copy(tiny_garden(), copy, fs::copy_options::recursive);
    std::string csv = slurp(copy / "frames.csv");
    const auto at = csv.find("depth/000001.png");
    ASSERT_NE(at, std::string::npos);
    csv.erase(at, std::string("depth/000001.png").size());
    std::ofstream(copy / "frames.csv", std::ios::binary) << csv;
    const CmdResult r = run("cluster --dataset '" + copy.string() + "' --out '" +
                            (work_dir() / "nd").string() + "'");
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("frames.csv:3"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("no depth image"), std::string::npos) << r.err;
}

TEST(ClusterCli, FanTestFindsMovementAndAFanThatDoesNotAnswerIsUnknown) {
    const fs::path out = work_dir() / "fan";
    const CmdResult ok = run("fan-test --dataset '" + tiny_garden().string() +
                             "' --frame 0 --out '" + out.string() + "'");
    ASSERT_EQ(ok.code, 0) << ok.err;
    EXPECT_TRUE(fs::exists(out / "moving.png"));
    EXPECT_EQ(nlohmann::json::parse(slurp(out / "fan_test.json")).at("status"), "ok");
    const fs::path silent = work_dir() / "fan-silent";
    const CmdResult unknown =
        run("fan-test --dataset '" + tiny_garden().string() + "' --out '" + silent.string() +
            "' --fan-device '" + (work_dir() / "tty.log").string() + "'");
    ASSERT_EQ(unknown.code, 0) << unknown.err;
    EXPECT_NE(unknown.out.find("unknown"), std::string::npos) << unknown.out;
    EXPECT_EQ(nlohmann::json::parse(slurp(silent / "fan_test.json")).at("status"), "unknown");
    EXPECT_EQ(slurp(work_dir() / "tty.log"), "FAN 0\n");
}

TEST(ClusterCli, FanTestNamesADepthImageOfAnotherSize) {
    const fs::path d = tiny_garden();
    const fs::path small = work_dir() / "small_depth.png";
    cv::imwrite(small.string(), cv::Mat(10, 10, CV_16UC1, cv::Scalar(1000)));
    const CmdResult r =
        run("fan-test --off '" + (d / "depth" / "000000.png").string() + "' --on '" +
            small.string() + "' --out '" + (work_dir() / "fs").string() + "'");
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("small_depth.png"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("10x10"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace monoscan::cli_test

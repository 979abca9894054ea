// `monoscan train --method autoencoder` end to end on a tiny simulated dataset: the model
// folder's files, the same seed giving the same training, and the refusals (a frame without
// depth, too few frames, a crop off the pooling grid). Without libtorch the method is refused
// as wrong usage, and that is what is tested then.

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "cli_harness.hpp"

namespace monoscan::cli_test {
namespace {

const fs::path& tiny_lab() {
    static const fs::path dir = [] {
        const fs::path d = work_dir() / "lab";
        const CmdResult r =
            run("sim --world lab --frames 4 --rate 1 --size 64x48 --no-sweep "
                "--sheet-frames 0 --out '" +
                d.string() + "'");
        EXPECT_EQ(r.code, 0) << r.err;
        return d;
    }();
    return dir;
}

CmdResult train(const std::string& out, const std::string& extra = "--crop 32") {
    return run("train --method autoencoder --dataset '" + tiny_lab().string() + "' --out '" +
               (work_dir() / out).string() + "' --epochs 2 " + extra);
}

TEST(AutoencoderCli, TrainsIntoAModelFolderAndTheSameSeedGivesTheSameTraining) {
    const CmdResult r = train("m1");
    if (!MONOSCAN_CLI_WITH_TORCH) {
        EXPECT_EQ(r.code, 2);
        EXPECT_NE(r.err.find("libtorch"), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(work_dir() / "m1"));
        return;
    }
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("on 3 frames (1 held out)"), std::string::npos) << r.out;
    const fs::path m = work_dir() / "m1";
    const std::string yaml = slurp(m / "model.yaml");
    EXPECT_NE(yaml.find("method: autoencoder"), std::string::npos) << yaml;
    EXPECT_NE(yaml.find("channels: 4"), std::string::npos) << yaml;
    EXPECT_NE(yaml.find("filters: [8, 16, 32, 64]"), std::string::npos) << yaml;
    EXPECT_GT(fs::file_size(m / "autoencoder.pt"), 1000u);
    EXPECT_EQ(lines(slurp(m / "training.csv")), 3);         // header + 2 epochs
    EXPECT_EQ(lines(slurp(m / "held_out_errors.csv")), 2);  // header + 1 frame
    // The first 3 AdaDelta steps of each of the 11 convolutions, and the loss scale chosen.
    EXPECT_EQ(lines(slurp(m / "first_steps.csv")), 1 + 3 * 11);
    EXPECT_NE(yaml.find("loss_scale: per_image"), std::string::npos) << yaml;
    ASSERT_EQ(train("m2").code, 0);
    EXPECT_EQ(slurp(m / "training.csv"), slurp(work_dir() / "m2" / "training.csv"));
}

TEST(AutoencoderCli, RefusesAFrameWithoutDepthTooFewFramesAndACropOffTheGrid) {
    const CmdResult crop = train("bad-crop", "--crop 40");
    EXPECT_EQ(crop.code, 2) << crop.err;
    if (!MONOSCAN_CLI_WITH_TORCH) return;
    EXPECT_NE(crop.err.find("multiple of 16"), std::string::npos) << crop.err;
    const CmdResult one = train("one", "--crop 32 --frames 0:1");
    EXPECT_EQ(one.code, 1);
    EXPECT_NE(one.err.find("at least 2 frames"), std::string::npos) << one.err;

    // The same dataset with frame 1's depth cell emptied.
    const fs::path copy = work_dir() / "no-depth";
    fs::remove_all(copy);
    fs::copy(tiny_lab(), copy, fs::copy_options::recursive);
    std::string table = slurp(copy / "frames.csv");
    const auto at = table.find("depth/000001.png");
    ASSERT_NE(at, std::string::npos) << table;
    table.erase(at, std::string("depth/000001.png").size());
    std::ofstream(copy / "frames.csv", std::ios::binary) << table;
    const CmdResult r = run("train --method autoencoder --dataset '" + copy.string() + "' --out '" +
                            (work_dir() / "m3").string() + "' --epochs 1");
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("frames.csv:3: frame 1 has no depth image"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(work_dir() / "m3"));
}

}  // namespace
}  // namespace monoscan::cli_test

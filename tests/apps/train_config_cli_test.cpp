// `monoscan train --config` and `--print-config` end to end: a model trained from a config file
// is byte for byte the one the equivalent flags train, flags override the file, the printed
// config trains the same model again, and a bad file is one line naming file:line and the key
// (exit 1) before any work.

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "cli_harness.hpp"

namespace {
namespace fs = std::filesystem;
using namespace monoscan::cli_test;

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

// A tiny simulated run: 6 frames of the lab through a 160x120 camera.
const fs::path& lab() {
    static const fs::path d = [] {
        const fs::path dir = work_dir() / "lab";
        const CmdResult r = run("sim --world lab --out " + q(dir) +
                                " --frames 6 --size 160x120 --no-sweep --sheet-frames 0");
        EXPECT_EQ(r.code, 0) << r.err;
        return dir;
    }();
    return d;
}

fs::path write_file(const std::string& name, const std::string& text) {
    const fs::path p = work_dir() / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
}

// Trains on the lab with `args`; returns the model file's bytes ("" on failure).
std::string train(const std::string& name, const std::string& args) {
    const fs::path out = work_dir() / name;
    const CmdResult r = run("train --dataset " + q(lab()) + " --out " + q(out) + " " + args);
    EXPECT_EQ(r.code, 0) << args << "\n" << r.err;
    return r.code == 0 ? slurp(out) : "";
}

const char* kFlags =
    "--features red_mean,green_mean,green_var --neighbors 5 --threshold 0.9 --confirm 2 "
    "--snap-edge grey --beam-edges --no-fit-raw-offset";
const char* kConfig =
    "features: red_mean,green_mean,green_var\n"
    "knn.neighbors: 5\n"
    "knn.threshold: 0.9\n"
    "search.confirm_patches: 2\n"
    "search.snap_edge: grey\n"
    "search.beam_edges: true\n"
    "fit_raw_offset: false\n";

// The model kFlags train (once per process).
const std::string& by_flags() {
    static const std::string bytes = train("flags.yaml", kFlags);
    return bytes;
}

TEST(TrainConfigCli, AConfigFileTrainsTheModelItsFlagsTrain) {
    const std::string& by_flags = ::by_flags();
    ASSERT_FALSE(by_flags.empty());
    const fs::path config = write_file("config.yaml", kConfig);
    EXPECT_EQ(train("config.yaml.model", "--config " + q(config)), by_flags);
    // The file differs from the defaults (else the equality would say nothing).
    EXPECT_NE(train("paper.yaml", "--features red_mean,green_mean,green_var"), by_flags);
    // A flag given with the file wins over the file's value.
    const fs::path other = write_file("other.yaml", std::string(kConfig) + "search.top_row: 0\n");
    const std::string overridden =
        train("override.yaml", "--config " + q(other) + " --neighbors 7 --snap-edge colour");
    const std::string flags7 =
        train("flags7.yaml",
              "--features red_mean,green_mean,green_var --neighbors 7 --threshold 0.9 "
              "--confirm 2 --snap-edge colour --beam-edges --no-fit-raw-offset");
    EXPECT_EQ(overridden, flags7);
    EXPECT_NE(overridden, by_flags);
}

TEST(TrainConfigCli, ThePrintedConfigTrainsTheSameModel) {
    const CmdResult p = run(std::string("train --print-config ") + kFlags);
    ASSERT_EQ(p.code, 0) << p.err;
    EXPECT_NE(p.out.find("\nknn.neighbors: 5\n"), std::string::npos) << p.out;
    EXPECT_NE(p.out.find("\nsearch.snap_edge: grey\n"), std::string::npos) << p.out;
    EXPECT_NE(p.out.find("\nfit_raw_offset: false\n"), std::string::npos) << p.out;
    EXPECT_NE(p.out.find("\nfeatures: red_mean,green_mean,green_var\n"), std::string::npos);
    EXPECT_EQ(p.out.find("raw_offset_px"), std::string::npos);  // learned, not set
    const fs::path printed = write_file("printed.yaml", p.out);
    EXPECT_EQ(train("printed.model", "--config " + q(printed)), by_flags());
    // Printing the printed config gives it back.
    const CmdResult again = run("train --print-config --config " + q(printed));
    ASSERT_EQ(again.code, 0) << again.err;
    EXPECT_EQ(again.out, p.out);
}

TEST(TrainConfigCli, ABadConfigIsOneLineNamingFileLineAndKey) {
    const fs::path bad = write_file("bad.yaml", "knn.neighbors: 5\nknn.threshold: -1\n");
    const fs::path out = work_dir() / "never.yaml";
    const CmdResult r =
        run("train --dataset " + q(lab()) + " --out " + q(out) + " --config " + q(bad));
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(r.err,
              "monoscan: error: " + bad.string() + ":2: knn.threshold: must be > 0, got -1\n");
    EXPECT_FALSE(fs::exists(out));
    // Checked before the dataset is read: a missing dataset is not what is reported.
    const fs::path unknown = write_file("unknown.yaml", "knn.k: 5\n");
    const CmdResult u = run("train --dataset " + q(work_dir() / "none") + " --out " + q(out) +
                            " --config " + q(unknown));
    EXPECT_EQ(u.code, 1);
    EXPECT_EQ(u.err, "monoscan: error: " + unknown.string() + ":1: unknown key 'knn.k'\n");
    // --config is the kNN method's.
    const CmdResult gp =
        run("train --method gp --dataset " + q(lab()) + " --out " + q(out) + " --config " + q(bad));
    EXPECT_EQ(gp.code, 2) << gp.err;
}

}  // namespace

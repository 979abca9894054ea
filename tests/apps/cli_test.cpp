// The monoscan binary end to end: sim -> train -> scan -> eval on a tiny simulated dataset,
// --help on the PixelLaser commands, and bad input (one-line errors, exit codes 1 / 2).

#include <fcntl.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "cli_harness.hpp"

namespace {
namespace fs = std::filesystem;
using namespace monoscan::cli_test;  // CmdResult, run(), work_dir(), slurp(), lines()

// One tiny lab dataset (6 frames, 320x240) and a model trained on its first 3 frames, shared
// by the tests below. ctest runs every test in its own process, so the fixture lives in the
// build folder and is made once per monoscan binary (stamped with the binary's modification
// time; a file lock makes the parallel processes wait for the first one). Tests only read it.
class Cli : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        fs::create_directories(root());
        const int lock = ::open((root() / "lock").c_str(), O_CREAT | O_RDWR, 0644);
        ASSERT_GE(lock, 0) << "cannot open " << (root() / "lock");
        ::flock(lock, LOCK_EX);
        const std::string stamp =
            std::to_string(fs::last_write_time(MONOSCAN_BIN).time_since_epoch().count());
        if (slurp(root() / "stamp") != stamp) make_fixture(stamp);
        ::flock(lock, LOCK_UN);
        ::close(lock);
        ASSERT_EQ(slurp(root() / "stamp"), stamp) << "the shared fixture could not be made";
    }
    static fs::path root() { return MONOSCAN_CLI_FIXTURE_DIR; }
    static fs::path data() { return root() / "lab"; }
    static fs::path model() { return root() / "model.yaml"; }
    /// `monoscan scan` of the fixture's frames 3:5 with `model`; returns the contents of the
    /// scan folder's `file` (e.g. scans.jsonl).
    static std::string scan_output(const fs::path& model, const std::string& file) {
        const fs::path out = work_dir() / ("scans-" + model.stem().string());
        const CmdResult r = run("scan --model '" + model.string() + "' --dataset '" +
                                data().string() + "' --frames 3:5 --out '" + out.string() + "'");
        EXPECT_EQ(r.code, 0) << r.err;
        return slurp(out / file);
    }
    /// `monoscan scan` of the fixture's frames 0:2 at 16 columns into work_dir() / name, and a
    /// second simulated lab dataset of 2 frames (`sim_args`: its size and rate) in
    /// work_dir() / other: scans and a dataset they are not of.
    static fs::path scans_and_another_dataset(const std::string& name, const std::string& other,
                                              const std::string& sim_args) {
        const fs::path scans = work_dir() / name;
        const CmdResult scan =
            run("scan --model '" + model().string() + "' --dataset '" + data().string() +
                "' --frames 0:2 --columns 16 --out '" + scans.string() + "'");
        EXPECT_EQ(scan.code, 0) << scan.err;
        const CmdResult sim = run("sim --world lab --out '" + (work_dir() / other).string() +
                                  "' --frames 2 " + sim_args + " --no-sweep --sheet-frames 0");
        EXPECT_EQ(sim.code, 0) << sim.err;
        return scans;
    }
    /// `monoscan train` on the fixture's frames 0:3 with `args` into work_dir() / name; checks
    /// that it succeeds and that the file records `setting` (a "key: value" line).
    struct Trained {
        fs::path file;
        std::string out;  ///< what train printed
    };
    static Trained train_recording(const std::string& name, const std::string& args,
                                   const std::string& setting) {
        const fs::path file = work_dir() / name;
        // The paper's method unless the case names a set (the default runs the feature study).
        const std::string set =
            args.find("--features") == std::string::npos ? "--features paper " : "";
        const CmdResult r = run("train --dataset '" + data().string() + "' --frames 0:3 " + set +
                                args + " --out '" + file.string() + "'");
        EXPECT_EQ(r.code, 0) << r.err;
        EXPECT_NE(slurp(file).find("  " + setting + "\n"), std::string::npos) << setting;
        return {file, r.out};
    }
    /// Writes `model`'s text with its setting line `from` (e.g. "  knn.neighbors: 10\n")
    /// replaced by `to` ("" drops it) to work_dir() / name; returns that file and the line.
    static std::pair<fs::path, int> edit_setting(const fs::path& model, const std::string& from,
                                                 const std::string& to, const std::string& name) {
        std::string text = slurp(model);
        const std::size_t at = text.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        if (at == std::string::npos) return {model, 0};
        text.replace(at, from.size(), to);
        const fs::path out = work_dir() / name;
        std::ofstream(out) << text;
        return {out, 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'))};
    }
    /// `model` marked as a version 1 file, the version that read settings absent from the file
    /// as what the code did before they existed (the migration in io/pixellaser_model).
    static fs::path as_version_1(const fs::path& model) {
        std::string text = slurp(model);
        const std::size_t at = text.find("version: 2\n");
        EXPECT_NE(at, std::string::npos);
        if (at != std::string::npos) text.replace(at, 10, "version: 1");
        std::ofstream(model) << text;
        return model;
    }
    /// Scanning with `model` fails (code 1) with one line naming the file, the line and what.
    static void expect_model_error(const std::pair<fs::path, int>& model, const std::string& what) {
        const CmdResult r =
            run("scan --model '" + model.first.string() + "' --dataset '" + data().string() +
                "' --frames 3:4 --out '" + (work_dir() / "x").string() + "'");
        EXPECT_EQ(r.code, 1);
        EXPECT_EQ(lines(r.err), 1) << r.err;
        EXPECT_NE(r.err.find(model.first.filename().string() + ":" + std::to_string(model.second) +
                             ": " + what),
                  std::string::npos)
            << r.err;
    }

    /// A model file without the setting `key` (written before it existed) reads it as 0: cut
    /// from `file` (where it is `key: value`), it scans as `file` with `key: 0` does.
    /// A file without the setting (written before it existed) scans as with `off`.
    static void expect_missing_setting_reads_as(const fs::path& file, const std::string& key,
                                                const std::string& value, const std::string& off) {
        const std::string line = key + ": " + value;
        const fs::path old_file =
            as_version_1(edit_setting(file, "  " + line + "\n", "", "old.yaml").first);
        // A version 2 file states every setting: one without it is refused, naming it.
        const fs::path v2 = edit_setting(file, "  " + line + "\n", "", "v2-missing.yaml").first;
        const int settings_line = [&] {  // the line of `settings:`, where the setting belongs
            const std::string text = slurp(v2);
            return 1 + static_cast<int>(std::count(
                           text.begin(), text.begin() + text.find("\nsettings:") + 1, '\n'));
        }();
        expect_model_error({v2, settings_line}, "settings: '" + key + "' is missing");
        const fs::path zero = edit_setting(file, line, key + ": " + off, "zero.yaml").first;
        EXPECT_EQ(scan_output(old_file, "scans.jsonl"), scan_output(zero, "scans.jsonl")) << key;
    }

  private:
    static void make_fixture(const std::string& stamp) {
        fs::remove(root() / "stamp");
        fs::remove_all(data());
        fs::remove(model());
        const CmdResult sim = run("sim --world lab --out '" + data().string() +
                                  "' --frames 6 --size 320x240 --rate 1 --no-sweep "
                                  "--sheet-frames 0");
        ASSERT_EQ(sim.code, 0) << sim.err;
        const CmdResult train =
            run("train --dataset '" + data().string() + "' --frames 0:3 --features paper --out '" +
                model().string() + "'");
        ASSERT_EQ(train.code, 0) << train.err;
        std::ofstream(root() / "stamp", std::ios::binary) << stamp;
    }
};

TEST_F(Cli, ScanAndEvalEndToEnd) {
    ASSERT_TRUE(fs::exists(model()));
    const fs::path scans = work_dir() / "scans";
    const CmdResult scan =
        run("scan --model '" + model().string() + "' --dataset '" + data().string() +
            "' --frames 3:6 --columns 16 --out '" + scans.string() + "'");
    ASSERT_EQ(scan.code, 0) << scan.err;
    for (const char* f : {"scans.jsonl", "scans.carmen"}) EXPECT_TRUE(fs::exists(scans / f)) << f;
    // scan writes scans only: nothing derived from the dataset's ground truth.
    EXPECT_EQ(std::distance(fs::directory_iterator(scans), fs::directory_iterator{}), 2);
    std::ifstream jsonl(scans / "scans.jsonl");
    std::string line;
    int records = 0;
    while (std::getline(jsonl, line)) {
        const auto j = nlohmann::json::parse(line);
        EXPECT_EQ(j.at("ranges").size(), 16u);
        EXPECT_EQ(j.at("columns").size(), 16u);
        EXPECT_EQ(j.at("raw_boundary").size(), 16u);                 // eval's error before snapping
        const double confidence = j.at("confidence").get<double>();  // scan_confidence.hpp
        EXPECT_GE(confidence, 0.0);
        EXPECT_LE(confidence, 1.0);
        ++records;
    }
    EXPECT_EQ(records, 3);
    EXPECT_NE(slurp(scans / "scans.carmen").find("FLASER 16 "), std::string::npos);
    EXPECT_NE(slurp(scans / "scans.carmen").find("\n# monoscan_confidence "), std::string::npos);

    const fs::path json = work_dir() / "eval" / "metrics.json";
    const CmdResult eval =
        run("eval --dataset '" + data().string() + "' --scans '" + scans.string() + "' --model '" +
            model().string() + "' --json '" + json.string() + "'");
    ASSERT_EQ(eval.code, 0) << eval.err;
    EXPECT_NE(eval.out.find("boundary error"), std::string::npos);
    const auto m = nlohmann::json::parse(slurp(json));
    for (const char* key : {"frames", "columns", "boundary_px_mean", "boundary_px_median",
                            "range_m_mean", "range_m_median", "patch_accuracy", "confusion"})
        EXPECT_TRUE(m.contains(key)) << key;
    EXPECT_EQ(m.at("frames").get<int>(), 3);
    EXPECT_EQ(m.at("confusion").size(), 2u);
    // The mean with missed rays scored at the horizon, equal to the paper's (which leaves them
    // out) when nothing was missed.
    EXPECT_NE(eval.out.find("  with missed rays     mean "), std::string::npos) << eval.out;
    const double with_missed = m.at("boundary_px_with_missed_mean").get<double>();
    if (m.at("boundary_missed").get<std::size_t>() == 0) {
        EXPECT_DOUBLE_EQ(with_missed, m.at("boundary_px_mean").get<double>());
    }
    EXPECT_GT(m.at("missed_row_px").get<double>(), 0.0);  // the test camera's horizon row
    EXPECT_GT(m.at("patch_accuracy").get<double>(), 0.5);
    // Every ray with a true boundary is in one group of the error breakdown.
    EXPECT_NE(eval.out.find("error by ray group"), std::string::npos) << eval.out;
    std::size_t grouped = 0;
    for (const auto& g : m.at("error_groups")) grouped += g.at("rays").get<std::size_t>();
    EXPECT_EQ(m.at("error_groups").size(), 6u);
    EXPECT_EQ(grouped,
              m.at("columns").get<std::size_t>() + m.at("boundary_missed").get<std::size_t>());
    EXPECT_TRUE(fs::exists(json.parent_path() / "histogram_boundary_px.png"));
    EXPECT_TRUE(fs::exists(json.parent_path() / "histogram_range_m.png"));
    EXPECT_TRUE(fs::exists(json.parent_path() / "overlays" / "000003.png"));

    // Frames are spread over the cores; on one core the scans and metrics are the same bytes.
    const fs::path serial = work_dir() / "scans-serial";
    const CmdResult one_core =
        run("--threads 1 scan --model '" + model().string() + "' --dataset '" + data().string() +
            "' --frames 3:6 --columns 16 --out '" + serial.string() + "'");
    ASSERT_EQ(one_core.code, 0) << one_core.err;
    EXPECT_EQ(slurp(serial / "scans.jsonl"), slurp(scans / "scans.jsonl"));
    EXPECT_EQ(slurp(serial / "scans.carmen"), slurp(scans / "scans.carmen"));
    // Without the model, eval scores boundaries and ranges only: no patch metrics.
    const CmdResult no_model = run("--threads 1 eval --dataset '" + data().string() +
                                   "' --scans '" + serial.string() + "' --no-pictures");
    ASSERT_EQ(no_model.code, 0) << no_model.err;
    const auto n = nlohmann::json::parse(slurp(serial / "metrics.json"));
    EXPECT_TRUE(n.at("patch_accuracy").is_null());
    EXPECT_EQ(n.at("boundary_px_mean"), m.at("boundary_px_mean"));
    EXPECT_EQ(n.at("boundary_px_raw_mean"), m.at("boundary_px_raw_mean"));
}

TEST_F(Cli, ScanPicturesShowTheBoundaryAndTheScan) {
    const fs::path plain = work_dir() / "scans-plain", pictured = work_dir() / "scans-pictures";
    const std::string args = "scan --model '" + model().string() + "' --dataset '" +
                             data().string() + "' --frames 4:6 --columns 16 --out ";
    ASSERT_EQ(run(args + "'" + plain.string() + "'").code, 0);
    ASSERT_EQ(run(args + "'" + pictured.string() + "' --pictures").code, 0);
    EXPECT_FALSE(fs::exists(plain / "pictures"));
    // Pictures are extra: the scans are the same with or without them.
    EXPECT_EQ(slurp(plain / "scans.jsonl"), slurp(pictured / "scans.jsonl"));
    for (const char* name : {"000004.png", "000005.png"}) {
        const cv::Mat pic = cv::imread((pictured / "pictures" / name).string());
        ASSERT_FALSE(pic.empty()) << name;
        EXPECT_EQ(pic.size(), cv::Size(320 + 240, 240)) << name;  // the image, then the plot
    }
}

TEST_F(Cli, FeatureStudyPrintsATable) {
    // With a smoothing and an augmentation other than the defaults, which the suggestion must
    // then carry.
    const CmdResult r =
        run("features --dataset '" + data().string() +
            "' --frames 0:2 --test-frames 2:4 --hsv-smoothing 3 --augment-gain 1.2");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("red_mean"), std::string::npos);
    EXPECT_NE(r.out.find("Pairs"), std::string::npos);
    // Both measures head the tables: the AUC that ranks the sets and the paper's accuracy.
    EXPECT_NE(r.out.find("    AUC   accuracy  feature(s)\n"), std::string::npos);
    // The candidate sets, one of them suggested.
    const std::size_t sets = r.out.find("The sets chosen between");
    ASSERT_NE(sets, std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\n  * ", sets), std::string::npos) << r.out;
    // The stopping-rule table, and a suggestion that `train` accepts as it is.
    EXPECT_NE(r.out.find("Where a column's search stops"), std::string::npos);
    const std::size_t at = r.out.find("To train on the suggested set: monoscan train ");
    ASSERT_NE(at, std::string::npos) << r.out;
    const std::size_t from = at + std::string("To train on the suggested set: monoscan ").size();
    const std::string args = r.out.substr(from, r.out.find(" ...", from) - from);
    EXPECT_NE(args.find(" --confirm "), std::string::npos) << args;
    EXPECT_NE(args.find(" --threshold "), std::string::npos) << args;
    EXPECT_NE(args.find(" --snap-radius "), std::string::npos) << args;
    EXPECT_NE(args.find(" --hsv-smoothing 3"), std::string::npos) << args;
    EXPECT_NE(args.find(" --floor-rows 5"), std::string::npos) << args;  // the default suggestion
    EXPECT_NE(args.find(" --beam-edges"), std::string::npos) << args;    // also suggested
    EXPECT_NE(args.find(" --grow-references"), std::string::npos) << args;  // and this
    // The study ran without and with --augment-gain 1.2 and says which it kept; the
    // suggestion carries the gain exactly when it kept it.
    EXPECT_NE(r.out.find("Brightness augmentation (train --augment-gain"), std::string::npos);
    const bool kept = r.out.find("the tables above are with 1.2\n") != std::string::npos;
    EXPECT_TRUE(kept || r.out.find("the tables above are without it\n") != std::string::npos);
    EXPECT_EQ(args.find(" --augment-gain 1.2") != std::string::npos, kept) << args;
    const fs::path suggested = work_dir() / "suggested.yaml";
    const CmdResult t = run(args + " --dataset '" + data().string() + "' --frames 0:2 --out '" +
                            suggested.string() + "'");
    EXPECT_EQ(t.code, 0) << args << ": " << t.err;
    EXPECT_NE(slurp(suggested).find("features.hsv_smoothing: 3\n"), std::string::npos);
    EXPECT_NE(slurp(suggested).find("search.floor_reference_rows: 5\n"), std::string::npos);
    EXPECT_NE(slurp(suggested).find("search.beam_edges: true\n"), std::string::npos);
    EXPECT_NE(slurp(suggested).find("search.grow_floor_references: true\n"), std::string::npos);
    EXPECT_NE(slurp(suggested).find(kept ? "augment_gain: 1.2\n" : "augment_gain: 1\n"),
              std::string::npos);
    // A given set: the search settings are chosen for it, and the suggestion says so.
    const CmdResult g =
        run("features --dataset '" + data().string() +
            "' --frames 0:1 --test-frames 1:2 --features red_mean,green_var --floor-rows 0 "
            "--no-beam-edges --no-grow-references");
    ASSERT_EQ(g.code, 0) << g.err;
    EXPECT_EQ(g.out.find("--floor-rows"), std::string::npos) << g.out;  // none asked for
    EXPECT_EQ(g.out.find("--beam-edges"), std::string::npos) << g.out;
    EXPECT_EQ(g.out.find("--grow-references"), std::string::npos) << g.out;
    EXPECT_NE(g.out.find("To train on the given set: monoscan train --features red_mean,green_var "
                         "--confirm "),
              std::string::npos)
        << g.out;
    const CmdResult bad = run("features --dataset '" + data().string() + "' --features bogus");
    EXPECT_EQ(bad.code, 2);
    EXPECT_NE(bad.err.find("--features: unknown feature 'bogus'"), std::string::npos) << bad.err;
}

TEST(CliHelp, EveryPixelLaserCommandHasHelp) {
    for (const char* cmd : {"sim", "train", "scan", "eval", "features", "fit-range", "import",
                            "import rgbd", "import kitti", "import images", "demo"}) {
        const CmdResult r = run(std::string(cmd) + " --help");
        EXPECT_EQ(r.code, 0) << cmd << ": " << r.err;
        EXPECT_NE(r.out.find("--"), std::string::npos) << cmd;
    }
}

TEST(CliFitRange, FitsExactHyperbola) {
    const fs::path pairs = work_dir() / "pairs.csv";
    std::ofstream out(pairs);
    out << "row,distance_m\n";
    for (int row = 260; row <= 460; row += 20)
        out << row << "," << 300.0 / (row - 240) + 0.1 << "\n";
    out.close();
    const CmdResult r = run("fit-range --pairs '" + pairs.string() + "'");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("horizon = 240.0"), std::string::npos) << r.out;
}

TEST_F(Cli, MissingFilesAreOneLineErrorsNamingTheFile) {
    const CmdResult r = run("scan --model /nonexistent/model.yaml --dataset '" + data().string() +
                            "' --out '" + (work_dir() / "x").string() + "'");
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("/nonexistent/model.yaml"), std::string::npos) << r.err;
    const CmdResult d =
        run("train --dataset /nonexistent/data --out '" + (work_dir() / "m.yaml").string() + "'");
    EXPECT_EQ(d.code, 1);
    EXPECT_EQ(lines(d.err), 1) << d.err;
    EXPECT_NE(d.err.find("/nonexistent/data"), std::string::npos) << d.err;
}

TEST_F(Cli, BadFramesAndColumns) {
    const CmdResult r = run("train --dataset '" + data().string() + "' --frames x:y --out '" +
                            (work_dir() / "m.yaml").string() + "'");
    EXPECT_TRUE(r.code == 1 || r.code == 2) << r.code;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    const CmdResult c =
        run("scan --model '" + model().string() + "' --dataset '" + data().string() +
            "' --columns many --out '" + (work_dir() / "x").string() + "'");
    EXPECT_EQ(c.code, 2) << c.err;
}

TEST_F(Cli, NumbersOutOfRangeSayWhatIsAllowed) {
    const std::string train = "train --dataset '" + data().string() + "' --out '" +
                              (work_dir() / "m.yaml").string() + "' ";
    for (const auto& [arg, message] :
         {std::pair{"--confirm 0", "--confirm: must be >= 1, got 0"},
          std::pair{"--snap-radius -1", "--snap-radius: must be >= 0, got -1"},
          std::pair{"--thin-contrast -1", "--thin-contrast: must be >= 0, got -1"},
          std::pair{"--side-contrast -1", "--side-contrast: must be >= 0, got -1"},
          std::pair{"--floor-rows 9", "--floor-rows: must be in [0, 8], got 9"},
          std::pair{"--augment-gain 0.5", "--augment-gain: must be in [1, 4], got 0.5"},
          std::pair{"--augment-gain 5", "--augment-gain: must be in [1, 4], got 5"}}) {
        const CmdResult r = run(train + arg);
        EXPECT_EQ(r.code, 2) << arg;
        EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
        EXPECT_LT(r.err.size(), 200u) << r.err;  // not the whole range of a double
    }
}

TEST_F(Cli, HsvSmoothingIsRecordedInTheModel) {
    // train records --hsv-smoothing; a model file without the setting (written before it
    // existed) was trained per pixel and must be read so: its scan equals the one of a model
    // trained with --hsv-smoothing 1, and differs from the default smoothing's.
    const auto scores = [](const fs::path& model) {  // a 2-frame scan, raw rows included
        return scan_output(model, "scans.jsonl");
    };
    const std::string features = "--features hue_mean,saturation_mean,saturation_var";
    const fs::path per_pixel =
        train_recording("hsv1.yaml", features + " --hsv-smoothing 1", "features.hsv_smoothing: 1")
            .file;
    const fs::path smoothed =
        train_recording("hsv5.yaml", features, "features.hsv_smoothing: 5").file;
    const fs::path old_file = as_version_1(
        edit_setting(per_pixel, "  features.hsv_smoothing: 1\n", "", "hsv-old.yaml").first);
    const std::string old_scores = scores(old_file);
    EXPECT_EQ(old_scores, scores(per_pixel));
    EXPECT_NE(old_scores, scores(smoothed));
    // A model file with another size names the file and the setting's line.
    expect_model_error(edit_setting(smoothed, "features.hsv_smoothing: 5",
                                    "features.hsv_smoothing: 4", "hsv-bad.yaml"),
                       "features.hsv_smoothing must be 1, 3 or 5, got 4");
    // Only the kernel sizes there are, said in one short line.
    const CmdResult bad =
        run("train --dataset '" + data().string() + "' --hsv-smoothing 4 --out '" +
            (work_dir() / "m.yaml").string() + "'");
    EXPECT_EQ(bad.code, 2);
    EXPECT_NE(bad.err.find("--hsv-smoothing: 4 not in {1,3,5}"), std::string::npos) << bad.err;
    EXPECT_LT(bad.err.size(), 200u) << bad.err;
}

TEST_F(Cli, SearchRulesAreRecordedInTheModel) {
    // Each rule beyond the paper: train records its option (off when not given), a file
    // without the setting (written before it existed) reads it as off, and a scan with the rule
    // runs (for side and beam edges: the scanner's strips hold the moved patches). Out-of-range
    // values: NumbersOutOfRangeSayWhatIsAllowed.
    for (const auto& [option, key, value, off] :
         {std::tuple{"--thin-contrast 6", "search.thin_min_contrast", "6", "0"},
          std::tuple{"--side-contrast 6", "search.side_min_contrast", "6", "0"},
          std::tuple{"--floor-rows 3", "search.floor_reference_rows", "3", "0"},
          std::tuple{"--beam-edges", "search.beam_edges", "true", "false"},
          std::tuple{"--grow-references --floor-rows 2", "search.grow_floor_references", "true",
                     "false"}}) {
        const std::string name = std::string(key).substr(7);
        const fs::path on =
            train_recording(name + ".yaml", option, std::string(key) + ": " + value).file;
        train_recording(name + "-off.yaml", "", std::string(key) + ": " + off);
        expect_missing_setting_reads_as(on, key, value, off);
        EXPECT_FALSE(scan_output(on, "scans.jsonl").empty()) << option;
    }
}

TEST_F(Cli, LightmapIsRecordedInTheModel) {
    // train --lightmap records the illumination normalisation and the scan applies it; a
    // version 2 file written before the setting existed (without it) reads as none.
    const Trained lit = train_recording("lit.yaml", "--lightmap 1", "lightmap_strength: 1");
    const Trained plain = train_recording("unlit.yaml", "", "lightmap_strength: 0");
    EXPECT_NE(scan_output(lit.file, "scans.jsonl"), scan_output(plain.file, "scans.jsonl"));
    const fs::path without =
        edit_setting(plain.file, "  lightmap_strength: 0\n", "", "unlit-v2-old.yaml").first;
    EXPECT_EQ(scan_output(without, "scans.jsonl"), scan_output(plain.file, "scans.jsonl"));
    const CmdResult bad = run("train --dataset '" + data().string() + "' --lightmap 2 --out '" +
                              (work_dir() / "m.yaml").string() + "'");
    EXPECT_EQ(bad.code, 2);
    EXPECT_NE(bad.err.find("--lightmap: must be in [0, 1], got 2"), std::string::npos) << bad.err;
}

TEST_F(Cli, AugmentGainIsRecordedInTheModel) {
    const Trained plain = train_recording("plain.yaml", "", "augment_gain: 1");
    const Trained augmented =
        train_recording("augment.yaml", "--augment-gain 1.4", "augment_gain: 1.4");
    // Four scaled copies of every training patch: five times the samples.
    const auto patches = [](const std::string& out) {
        const auto at = out.find("frames: ");
        return at == std::string::npos ? -1 : std::stoi(out.substr(at + 8));
    };
    EXPECT_GT(patches(plain.out), 0) << plain.out;
    EXPECT_EQ(patches(augmented.out), 5 * patches(plain.out)) << augmented.out;
    // The darker copies keep the frames' noise unless told otherwise, and it shows in the
    // samples: the two files differ in more than the key.
    EXPECT_NE(slurp(augmented.file).find("augment_keep_noise: true\n"), std::string::npos);
    const Trained scaled =
        train_recording("scaled.yaml", "--augment-gain 1.4 --augment-keep-noise false",
                        "augment_keep_noise: false");
    std::string scaled_text = slurp(scaled.file);
    const auto key = scaled_text.find("augment_keep_noise: false");
    ASSERT_NE(key, std::string::npos);
    scaled_text.replace(key, std::string("augment_keep_noise: false").size(),
                        "augment_keep_noise: true");
    EXPECT_NE(scaled_text, slurp(augmented.file));
    // Out-of-range values: NumbersOutOfRangeSayWhatIsAllowed.
}

TEST_F(Cli, SnapEdgeIsRecordedInTheModel) {
    const fs::path colour = train_recording("colour.yaml", "", "search.snap_edge: colour").file;
    const fs::path grey =
        train_recording("grey.yaml", "--snap-edge grey", "search.snap_edge: grey").file;
    // A file without the key (written before it existed) snapped to grey edges, and still does.
    const fs::path old_file = as_version_1(
        edit_setting(colour, "  search.snap_edge: colour\n", "", "snap-old.yaml").first);
    const std::string grey_scans = scan_output(grey, "scans.jsonl");
    EXPECT_EQ(scan_output(old_file, "scans.jsonl"), grey_scans);
    EXPECT_NE(scan_output(colour, "scans.jsonl"), grey_scans);  // so the check above can fail
    // Another word: in the file, its line; on the command line, what is allowed.
    expect_model_error(edit_setting(colour, "search.snap_edge: colour", "search.snap_edge: purple",
                                    "snap-bad.yaml"),
                       "search.snap_edge: expected grey or colour, got 'purple'");
    const CmdResult bad =
        run("train --dataset '" + data().string() + "' --snap-edge purple --out '" +
            (work_dir() / "m.yaml").string() + "'");
    EXPECT_EQ(bad.code, 2);
    EXPECT_NE(bad.err.find("--snap-edge: purple not in {colour,grey}"), std::string::npos)
        << bad.err;
    EXPECT_LT(bad.err.size(), 200u) << bad.err;
}

TEST_F(Cli, ModelFromAnotherFeatureSetIsRejected) {
    std::string text = slurp(model());
    const auto at = text.find("red_mean, ");
    ASSERT_NE(at, std::string::npos);
    text.erase(at, 10);
    const fs::path bad = work_dir() / "bad_model.yaml";
    std::ofstream(bad) << text;
    const CmdResult r = run("scan --model '" + bad.string() + "' --dataset '" + data().string() +
                            "' --out '" + (work_dir() / "x").string() + "'");
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("bad_model.yaml"), std::string::npos) << r.err;
}

// A copy of the dataset whose frames.csv points at other masks and no truth.
fs::path copy_with_masks(const fs::path& from, const std::string& name, const cv::Mat& mask) {
    const fs::path to = work_dir() / name;
    fs::remove_all(to);
    fs::copy(from, to, fs::copy_options::recursive);
    std::ifstream in(to / "frames.csv");
    std::ostringstream table;
    std::string line;
    std::getline(in, line);
    table << line << "\n";
    int i = 0;
    while (std::getline(in, line)) {
        // index,stamp,image,mask,depth,truth,...: new mask, no truth.
        std::vector<std::string> f;
        std::stringstream ss(line);
        std::string cell;
        while (std::getline(ss, cell, ',')) f.push_back(cell);
        while (f.size() < 12) f.emplace_back();
        f[3] = "alt_masks/" + std::to_string(i) + ".png";
        f[5] = "";
        fs::create_directories(to / "alt_masks");
        cv::imwrite((to / f[3]).string(), mask);
        for (std::size_t k = 0; k < f.size(); ++k) table << (k ? "," : "") << f[k];
        table << "\n";
        ++i;
    }
    in.close();
    std::ofstream(to / "frames.csv") << table.str();
    return to;
}

TEST_F(Cli, TrainByDefaultTrainsTheFeatureStudysChoice) {
    // No --features: the study runs on the training frames (first half against second half)
    // and its set and search settings are trained; a flag given wins over its choice.
    const fs::path chosen = work_dir() / "chosen.yaml";
    const CmdResult r = run("train --dataset '" + data().string() + "' --frames 0:2 --confirm 3 " +
                            "--out '" + chosen.string() + "'");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("features: the study chose "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("(frames 0:1 against 1:2)"), std::string::npos) << r.out;
    const std::string text = slurp(chosen);
    EXPECT_NE(text.find("  search.confirm_patches: 3\n"), std::string::npos);
    // The study suggests the floor references (5 rows); the paper has none.
    EXPECT_NE(text.find("  search.floor_reference_rows: 5\n"), std::string::npos);
    // One training frame cannot be split: the paper's method, said so.
    const fs::path one = work_dir() / "one.yaml";
    const CmdResult p =
        run("train --dataset '" + data().string() + "' --frames 0:1 --out '" + one.string() + "'");
    ASSERT_EQ(p.code, 0) << p.err;
    EXPECT_NE(p.out.find("features: paper (the feature study needs 2 training frames"),
              std::string::npos)
        << p.out;
    EXPECT_NE(slurp(one).find("  search.floor_reference_rows: 0\n"), std::string::npos);
    // --features paper: no study, nothing said about it.
    const CmdResult q = run("train --dataset '" + data().string() +
                            "' --frames 0:2 --features paper --out '" + one.string() + "'");
    ASSERT_EQ(q.code, 0) << q.err;
    EXPECT_EQ(q.out.find("features:"), std::string::npos) << q.out;
}

TEST_F(Cli, TrainingDataWithOneClassEmpty) {
    const fs::path d = copy_with_masks(data(), "all_floor", cv::Mat(240, 320, CV_8UC1, 255));
    const CmdResult r =
        run("train --dataset '" + d.string() + "' --frames 0:2 --features paper --out '" +
            (work_dir() / "m.yaml").string() + "'");
    EXPECT_EQ(r.code, 1) << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
}

TEST_F(Cli, EvalRefusesScansOfImagesOfAnotherSize) {
    // Scans of the 320-pixel-wide fixture scored against a 160-pixel-wide dataset would index
    // the wrong truth columns: eval must say so, naming the file and the record's line.
    const fs::path scans =
        scans_and_another_dataset("scans-320", "lab-160", "--size 160x120 --rate 1");
    const fs::path narrow = work_dir() / "lab-160";
    const CmdResult wrong =
        run("eval --dataset '" + narrow.string() + "' --scans '" + scans.string() + "'");
    EXPECT_EQ(wrong.code, 1) << wrong.err;
    EXPECT_EQ(lines(wrong.err), 1) << wrong.err;
    EXPECT_NE(wrong.err.find("scans.jsonl:1: frame 0: its 16 beams span image columns 310..10, "
                             "but on the dataset's 160-pixel-wide images they would span 155..5"),
              std::string::npos)
        << wrong.err;
    // The same scans against their own dataset pass the check.
    const CmdResult right = run("eval --dataset '" + data().string() + "' --scans '" +
                                scans.string() + "' --no-pictures");
    EXPECT_EQ(right.code, 0) << right.err;
}

TEST_F(Cli, EvalAndMapRefuseScansOfAnotherDataset) {
    // Scans of the fixture (one frame a second) against another dataset of the same image size
    // (two frames a second): frame 0 is at 0 s in both, frame 1 is not, so the record on line 2
    // is of another frame than the one it would be scored or mapped against.
    const fs::path scans =
        scans_and_another_dataset("scans-rate-1", "lab-rate-2", "--size 320x240 --rate 2");
    const fs::path other = work_dir() / "lab-rate-2";
    const std::string expected =
        "scans.jsonl:2: the scan of frame 1 is stamped 1 s, but frame 1 of ";
    for (const std::string& command :
         {"eval --dataset '" + other.string() + "' --scans '" + scans.string() + "'",
          "map --dataset '" + other.string() + "' --scans '" + scans.string() + "' --out '" +
              (work_dir() / "other-map").string() + "'"}) {
        const CmdResult wrong = run(command);
        EXPECT_EQ(wrong.code, 1) << command << "\n" << wrong.err;
        EXPECT_EQ(lines(wrong.err), 1) << wrong.err;
        EXPECT_NE(wrong.err.find(expected), std::string::npos) << wrong.err;
        EXPECT_NE(wrong.err.find("is at 0.5 s (scanned from another dataset"), std::string::npos)
            << wrong.err;
    }
    EXPECT_FALSE(fs::exists(work_dir() / "other-map.yaml"));
    // Against their own dataset both run.
    EXPECT_EQ(run("eval --dataset '" + data().string() + "' --scans '" + scans.string() +
                  "' --no-pictures")
                  .code,
              0);
    EXPECT_EQ(run("map --dataset '" + data().string() + "' --scans '" + scans.string() +
                  "' --out '" + (work_dir() / "own-map").string() + "'")
                  .code,
              0);
}

TEST_F(Cli, MaskOfTheWrongSize) {
    const fs::path d = copy_with_masks(data(), "small_masks", cv::Mat(24, 32, CV_8UC1, 255));
    const CmdResult r =
        run("train --dataset '" + d.string() + "' --frames 0:2 --features paper --out '" +
            (work_dir() / "m.yaml").string() + "'");
    EXPECT_EQ(r.code, 1) << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("alt_masks/0.png"), std::string::npos) << r.err;
}

}  // namespace

// The common commands' dispatch end to end: `train --method gp` writes a model that `scan`
// recognises and scans with (sigmas per beam), `scan --method flood` needs no model, and `eval`
// reports range_m_rmse and the share of true ranges within 1 and 2 sigma for both, the same
// numbers as `gp eval` on the GP's scans.

#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_harness.hpp"

namespace {
namespace fs = std::filesystem;
using namespace monoscan::cli_test;
using nlohmann::json;

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

// A tiny simulated run: 8 frames of the lab through a 160x120 camera.
const fs::path& lab() {
    static const fs::path d = [] {
        const fs::path dir = work_dir() / "lab";
        const CmdResult r = run("sim --world lab --out " + q(dir) +
                                " --frames 8 --size 160x120 --no-sweep --sheet-frames 0");
        EXPECT_EQ(r.code, 0) << r.err;
        return dir;
    }();
    return d;
}

json eval_json(const fs::path& scans, const std::string& frames) {
    const fs::path j = scans / "eval.json";
    const CmdResult e = run("eval --dataset " + q(lab()) + " --scans " + q(scans) + " --frames " +
                            frames + " --no-pictures --json " + q(j));
    EXPECT_EQ(e.code, 0) << e.err;
    EXPECT_NE(e.out.find("range rmse m"), std::string::npos) << e.out;
    return json::parse(slurp(j));
}

TEST(DispatchCli, TrainGpThenScanDetectsTheModelAndEvalScoresItsSigmas) {
    const fs::path model = work_dir() / "gp.json", scans = work_dir() / "gp-scans";
    const CmdResult t =
        run("train --method gp --dataset " + q(lab()) + " --frames 0:6 --out " + q(model));
    ASSERT_EQ(t.code, 0) << t.err;
    EXPECT_NE(t.out.find("trained edges"), std::string::npos) << t.out;
    const CmdResult s =
        run("scan --model " + q(model) + " --dataset " + q(lab()) + " --out " + q(scans));
    ASSERT_EQ(s.code, 0) << s.err;
    const std::string jsonl = slurp(scans / "scans.jsonl");
    ASSERT_EQ(lines(jsonl), 8);
    const json first = json::parse(jsonl.substr(0, jsonl.find('\n')));
    ASSERT_EQ(first.at("sigmas").size(), first.at("ranges").size());
    ASSERT_GT(first.at("ranges").size(), 40u);  // gp scan's default: every 2nd column
    int sigmas = 0;
    for (const auto& v : first.at("sigmas")) sigmas += v.is_number() && v.get<double>() > 0.0;
    EXPECT_GT(sigmas, 0);

    const json m = eval_json(scans, "6:8");
    ASSERT_TRUE(m.at("range_m_rmse").is_number());
    const double rmse = m.at("range_m_rmse").get<double>();
    EXPECT_GT(rmse, 0.0);
    EXPECT_LT(rmse, 5.0);
    const double w1 = m.at("range_within_1sigma").get<double>();
    const double w2 = m.at("range_within_2sigma").get<double>();
    EXPECT_GE(w1, 0.0);
    EXPECT_LE(w1, w2);
    EXPECT_LE(w2, 1.0);
    // The same numbers as `gp eval` (one implementation).
    const fs::path gj = work_dir() / "gp-eval.json";
    ASSERT_EQ(run("gp eval --dataset " + q(lab()) + " --scans " + q(scans) + " --frames 6:8 " +
                  "--json " + q(gj))
                  .code,
              0);
    const json g = json::parse(slurp(gj));
    EXPECT_NEAR(g.at("range_m_rmse").get<double>(), rmse, 1e-9);
    EXPECT_NEAR(g.at("range_within_1sigma").get<double>(), w1, 1e-9);

    // --columns N chooses the beams of a GP scan too.
    const fs::path few = work_dir() / "gp-few";
    ASSERT_EQ(run("scan --model " + q(model) + " --dataset " + q(lab()) + " --frames 0:1 " +
                  "--columns 16 --out " + q(few))
                  .code,
              0);
    const std::string one = slurp(few / "scans.jsonl");
    EXPECT_EQ(json::parse(one.substr(0, one.find('\n'))).at("ranges").size(), 16u);
}

TEST(DispatchCli, TrainGpPcaWithSmoothing) {
    const fs::path model = work_dir() / "gp-pca.json", scans = work_dir() / "gp-pca-scans";
    const CmdResult t = run("train --method gp --gp-features pca --gbp --dataset " + q(lab()) +
                            " --frames 0:4 --out " + q(model));
    ASSERT_EQ(t.code, 0) << t.err;
    EXPECT_NE(t.out.find("trained pca+gbp"), std::string::npos) << t.out;
    ASSERT_EQ(run("scan --model " + q(model) + " --dataset " + q(lab()) + " --frames 6:8 --out " +
                  q(scans))
                  .code,
              0);
    EXPECT_TRUE(eval_json(scans, "6:8").at("range_m_rmse").is_number());
}

TEST(DispatchCli, EvalScoresPanoramaScansForRange) {
    // An omnidirectional dataset: GP scans have a beam per panorama column, scored against the
    // panorama's truth (the same numbers as gp eval).
    const fs::path d = work_dir() / "omni", model = work_dir() / "omni.json",
                   scans = work_dir() / "omni-scans", j = work_dir() / "omni-eval.json";
    ASSERT_EQ(
        run("sim --world lab --omni --out " + q(d) + " --frames 3 --no-sweep --sheet-frames 0")
            .code,
        0);
    ASSERT_EQ(run("train --method gp --dataset " + q(d) + " --frames 0:2 --out " + q(model)).code,
              0);
    ASSERT_EQ(
        run("scan --model " + q(model) + " --dataset " + q(d) + " --frames 2:3 --out " + q(scans))
            .code,
        0);
    const CmdResult e = run("eval --dataset " + q(d) + " --scans " + q(scans) + " --json " + q(j));
    ASSERT_EQ(e.code, 0) << e.err;
    const json m = json::parse(slurp(j));
    const CmdResult g = run("gp eval --dataset " + q(d) + " --scans " + q(scans));
    ASSERT_EQ(g.code, 0) << g.err;
    const json gm = json::parse(g.out);
    EXPECT_NEAR(m.at("range_m_rmse").get<double>(), gm.at("range_m_rmse").get<double>(), 1e-9);
    EXPECT_NEAR(m.at("range_within_2sigma").get<double>(),
                gm.at("range_within_2sigma").get<double>(), 1e-9);
    EXPECT_EQ(m.at("range_rmse_beams").get<long>(), gm.at("beams").get<long>());
    // Patches need image columns: --model is refused on panorama scans.
    EXPECT_EQ(run("eval --dataset " + q(d) + " --scans " + q(scans) + " --model " + q(model)).code,
              2);
}

TEST(DispatchCli, ScanMethodFloodNeedsNoModel) {
    const fs::path scans = work_dir() / "flood-scans";
    const CmdResult s = run("scan --method flood --dataset " + q(lab()) + " --out " + q(scans));
    ASSERT_EQ(s.code, 0) << s.err;
    EXPECT_EQ(lines(slurp(scans / "scans.jsonl")), 8);
    EXPECT_TRUE(fs::exists(scans / "walls.jsonl"));
    const json m = eval_json(scans, "0:8");
    EXPECT_TRUE(m.at("boundary_px_mean").is_number());
    // The flood scans' sigmas come from the camera model: scored for calibration too.
    EXPECT_TRUE(m.at("range_within_1sigma").is_number());
}

TEST(DispatchCli, WrongCombinationsAreUsageErrors) {
    const std::string out = " --out " + q(work_dir() / "x");
    const CmdResult neither = run("scan --dataset " + q(lab()) + out);
    EXPECT_EQ(neither.code, 2);
    EXPECT_NE(neither.err.find("--model"), std::string::npos) << neither.err;
    EXPECT_EQ(lines(neither.err), 1);
    const CmdResult both = run("scan --method flood --model " + q(work_dir() / "gp.json") +
                               " --dataset " + q(lab()) + out);
    EXPECT_EQ(both.code, 2);
    const CmdResult gbp = run("train --dataset " + q(lab()) + " --gbp" + out);
    EXPECT_EQ(gbp.code, 2);
    EXPECT_NE(gbp.err.find("--method gp"), std::string::npos) << gbp.err;
    EXPECT_FALSE(fs::exists(work_dir() / "x"));
    EXPECT_EQ(run("train --method gp --gp-features nope --dataset " + q(lab()) + out).code, 2);
}

}  // namespace

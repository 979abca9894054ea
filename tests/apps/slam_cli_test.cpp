// `monoscan slam` end to end through the binary, on tiny hand-made CARMEN logs of a 6 m x 4 m
// room: the trajectory CSV contract and the map files, the same seed giving the same output,
// and bad input (no odometry, a truncated line, poses of 1e300, a jump of 1000 m, a scan with
// zero beams) with the CLI's exit codes.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli_harness.hpp"

namespace {
namespace fs = std::filesystem;
using namespace monoscan::cli_test;  // CmdResult, run(), work_dir(), slurp(), lines()

// Exact range from (x, y) along `a` to the walls x = 0, 6, y = 0, 4.
double room_range(double x, double y, double a) {
    double best = 1e9;
    const double c = std::cos(a), s = std::sin(a);
    if (c > 1e-9) best = std::min(best, (6 - x) / c);
    if (c < -1e-9) best = std::min(best, -x / c);
    if (s > 1e-9) best = std::min(best, (4 - y) / s);
    if (s < -1e-9) best = std::min(best, -y / s);
    return best;
}

// FLASER lines of 180 beams along x at y = 2; odometry = the pose unless `odom` changes it.
// `cut` drops the last characters of the file.
fs::path write_log(const std::string& name, int scans, double (*odom_x)(int k, double x) = nullptr,
                   int zero_beam_scan = -1, std::size_t cut = 0) {
    std::ostringstream log;
    log.precision(10);
    for (int k = 0; k < scans; ++k) {
        const double x = 1.0 + 0.2 * k, y = 2.0, th = 0.05 * std::sin(k);
        const double ox = odom_x ? odom_x(k, x) : x;
        const int n = k == zero_beam_scan ? 0 : 180;
        log << "FLASER " << n;
        for (int i = 0; i < n; ++i)
            log << ' ' << room_range(x, y, th - std::numbers::pi / 2 + i * std::numbers::pi / 180);
        log << ' ' << x << ' ' << y << ' ' << th << ' ' << ox << ' ' << y << ' ' << th << ' ' << k
            << " host " << k << '\n';
    }
    std::string text = log.str();
    text.resize(text.size() - cut);
    const fs::path p = work_dir() / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
}

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

TEST(SlamCli, WritesTheTrajectoryContractAndTheMapSameSeedSameOutput) {
    const fs::path log = write_log("room.log", 12);
    const fs::path a = work_dir() / "a", b = work_dir() / "b";
    const CmdResult r = run("slam --log " + q(log) + " --particles 8 --out " + q(a));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("ATE RMSE"), std::string::npos);
    for (const char* ext : {".csv", ".yaml", ".pgm", ".png"}) {
        fs::path f = a;
        f += ext;
        EXPECT_TRUE(fs::exists(f)) << f;
    }
    const std::string csv = slurp(a.string() + ".csv");
    EXPECT_EQ(csv.rfind("index,stamp,x,y,theta\n", 0), 0u);
    EXPECT_EQ(lines(csv), 13);  // header + one row per scan
    ASSERT_EQ(run("slam --log " + q(log) + " --particles 8 --out " + q(b)).code, 0);
    EXPECT_EQ(csv, slurp(b.string() + ".csv"));
    EXPECT_EQ(slurp(a.string() + ".pgm"), slurp(b.string() + ".pgm"));
    EXPECT_EQ(run("slam --log " + q(log) + " --method nope --out " + q(a)).code, 2);
}

TEST(SlamCli, BadInputGetsOneLineOrADocumentedSkip) {
    const fs::path out = work_dir() / "bad";
    // No odometry: the laser lines' odometry fields never move (and no ODOM line).
    const fs::path still = work_dir() / "still.log";
    std::ofstream(still, std::ios::binary) << "FLASER 3 1 1 1 0.1 0 0 0 0 0 1 h 1\n"
                                              "FLASER 3 1 1 1 0.2 0 0 0 0 0 2 h 2\n"
                                              "FLASER 3 1 1 1 0.3 0 0 0 0 0 3 h 3\n";
    CmdResult r = run("slam --log " + q(still) + " --out " + q(out));
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("no odometry"), std::string::npos) << r.err;
    EXPECT_EQ(lines(r.err), 1);
    // A log that ends mid-line.
    r = run("slam --log " + q(write_log("cut.log", 5, nullptr, -1, 30)) + " --out " + q(out));
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("cut.log:5"), std::string::npos) << r.err;
    // Poses of 1e300.
    r = run("slam --log " +
            q(write_log("huge.log", 5, [](int k, double x) { return k == 3 ? 1e300 : x; })) +
            " --out " + q(out));
    EXPECT_EQ(r.code, 1);
    // refused by the reader, at the line, with the limit
    EXPECT_NE(r.err.find("huge.log:4"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("position limit"), std::string::npos) << r.err;
    // A jump of 1000 m: skipped and counted.
    r = run("slam --log " +
            q(write_log("jump.log", 8, [](int k, double x) { return k >= 4 ? x + 1000 : x; })) +
            " --particles 4 --out " + q(out));
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("1 odometry jumps skipped"), std::string::npos) << r.out;
    // A scan with zero beams: moved by odometry only, counted.
    r = run("slam --log " + q(write_log("zero.log", 6, nullptr, 3)) + " --particles 4 --out " +
            q(out));
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("1 scans with too few returns"), std::string::npos) << r.out;
}

// Every fourth scan from the second marked degraded by the `# monoscan_confidence` comment that
// `scan` writes (0.2, the others 0.9); its 180 readings replaced by `reading` (0.5: a phantom
// wall half a metre ahead; 0: no reading, NaN). `comments` false: no comment at all.
fs::path degrade_log(const fs::path& clean, const std::string& name, const std::string& reading,
                     bool comments, int* degraded) {
    std::istringstream in(slurp(clean));
    std::ostringstream out;
    int k = 0;
    *degraded = 0;
    for (std::string line; std::getline(in, line); ++k) {
        const bool bad = k % 4 == 1;
        if (comments) out << "# monoscan_confidence " << (bad ? "0.2" : "0.9") << '\n';
        if (bad) {
            ++*degraded;
            std::istringstream f(line);
            std::vector<std::string> t;
            for (std::string w; f >> w;) t.push_back(w);
            for (int i = 0; i < 180; ++i) t[static_cast<std::size_t>(2 + i)] = reading;
            line.clear();
            for (const std::string& w : t) line += (line.empty() ? "" : " ") + w;
        }
        out << line << '\n';
    }
    const fs::path p = work_dir() / name;
    std::ofstream(p, std::ios::binary) << out.str();
    return p;
}

// Scans under --min-confidence (default 0.5) move the particles by odometry only and are not
// mapped, as in map and localize (docs/robustness.md, "Per-scan confidence"): the output is the
// same as for a log whose degraded scans have no reading at all, and the count is printed; a
// laser log without confidences prints no count.
TEST(SlamCli, ScansUnderTheConfidenceThresholdAreWithheld) {
    const fs::path clean = write_log("clean.log", 12);
    int degraded = 0;
    const fs::path phantom = degrade_log(clean, "phantom.log", "0.5", true, &degraded);
    const fs::path empty = degrade_log(clean, "empty.log", "0", false, &degraded);
    ASSERT_EQ(degraded, 3);
    const fs::path a = work_dir() / "conf_a", b = work_dir() / "conf_b", c = work_dir() / "conf_c";
    for (const char* method : {"rbpf", "coreslam"}) {
        const std::string m = std::string(" --particles 8 --method ") + method + " --out ";
        const CmdResult withheld = run("slam --log " + q(phantom) + m + q(a));
        ASSERT_EQ(withheld.code, 0) << withheld.err;
        EXPECT_NE(withheld.out.find("skipped 3 scans under confidence 0.5 (odometry only, not "
                                    "mapped)"),
                  std::string::npos)
            << withheld.out;
        EXPECT_EQ(withheld.out.find("too few returns"), std::string::npos) << withheld.out;
        const CmdResult none = run("slam --log " + q(empty) + m + q(b));
        ASSERT_EQ(none.code, 0) << none.err;
        EXPECT_EQ(none.out.find("under confidence"), std::string::npos) << none.out;
        EXPECT_EQ(slurp(a.string() + ".csv"), slurp(b.string() + ".csv")) << method;
        EXPECT_EQ(slurp(a.string() + ".pgm"), slurp(b.string() + ".pgm")) << method;
        // --min-confidence 0 trusts them: the phantom wall goes into the map.
        const CmdResult all = run("slam --log " + q(phantom) + " --min-confidence 0" + m + q(c));
        ASSERT_EQ(all.code, 0) << all.err;
        EXPECT_NE(all.out.find("skipped 0 scans under confidence 0"), std::string::npos) << all.out;
        EXPECT_NE(slurp(a.string() + ".pgm"), slurp(c.string() + ".pgm")) << method;
    }
    EXPECT_EQ(run("slam --log " + q(phantom) + " --min-confidence 1.5 --out " + q(a)).code, 2);
}

}  // namespace

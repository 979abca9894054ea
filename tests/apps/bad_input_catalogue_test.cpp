// The bad-input catalogue (docs/robustness.md): a table of hostile inputs across every format
// monoscan reads and its flags. Each case runs the binary once and asserts the exit code (1 bad
// input, 2 wrong usage), a single line on stderr that contains the expected text (file, line,
// what is wrong, the limit), and that no file or folder was created or changed: the case's own
// folder and the shared fixture are snapshotted (paths, sizes, modification times) before and
// after. The inputs are tiny so that the whole table runs in seconds.

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <ostream>
#include <regex>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "catalogue_cases.hpp"
#include "cli_harness.hpp"

namespace monoscan::catalogue {

// gtest prints a failing case by its name.
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

namespace {

using cli_test::CmdResult;
using cli_test::slurp;

// path -> "size mtime" of every entry under `root` (folders too).
std::map<std::string, std::string> snapshot(const fs::path& root) {
    std::map<std::string, std::string> out;
    std::error_code ec;
    if (!fs::exists(root, ec)) return out;
    for (auto it = fs::recursive_directory_iterator(root, ec); it != fs::end(it);
         it.increment(ec)) {
        const fs::path& p = it->path();
        const auto stamp = fs::last_write_time(p, ec).time_since_epoch().count();
        const auto size = it->is_regular_file(ec) ? fs::file_size(p, ec) : 0;
        out[p.string()] = std::to_string(size) + " " + std::to_string(stamp);
    }
    return out;
}

std::string diff(const std::map<std::string, std::string>& before,
                 const std::map<std::string, std::string>& after) {
    std::string out;
    for (const auto& [p, v] : after) {
        const auto it = before.find(p);
        if (it == before.end())
            out += "created " + p + "\n";
        else if (it->second != v)
            out += "changed " + p + "\n";
    }
    for (const auto& [p, v] : before)
        if (!after.count(p)) out += "removed " + p + "\n";
    return out;
}

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
    for (std::size_t at = 0; (at = text.find(from, at)) != std::string::npos; at += to.size())
        text.replace(at, from.size(), to);
    return text;
}

// The shared valid inputs, made once per monoscan binary in the build folder (a lock lets the
// parallel test processes wait for the first).
const Fixture& fixture() {
    static const Fixture f = [] {
        Fixture x;
        x.root = MONOSCAN_CATALOGUE_FIXTURE_DIR;
        fs::create_directories(x.root);
        const int lock = ::open((x.root / "lock").c_str(), O_CREAT | O_RDWR, 0644);
        ::flock(lock, LOCK_EX);
        const std::string stamp =
            std::to_string(fs::last_write_time(MONOSCAN_BIN).time_since_epoch().count());
        if (slurp(x.root / "stamp") != stamp) {
            make_fixture(x.root);
            std::ofstream(x.root / "stamp") << stamp;
        }
        ::flock(lock, LOCK_UN);
        ::close(lock);
        return x;
    }();
    return f;
}

class Catalogue : public ::testing::TestWithParam<Case> {};

TEST_P(Catalogue, RefusedWithOneLineAndNothingWritten) {
    const Case& c = GetParam();
    const Fixture& f = fixture();
    ASSERT_TRUE(fs::exists(f.root / "stamp")) << "the fixture could not be made";
    const fs::path dir = cli_test::work_dir() / c.name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    if (c.setup) c.setup(dir, f);
    const auto expand = [&](std::string s) {
        s = replace_all(s, "{dir}", dir.string());
        s = replace_all(s, "{data}", (f.root / "lab").string());
        s = replace_all(s, "{model}", (f.root / "model.yaml").string());
        s = replace_all(s, "{scans}", (f.root / "scans").string());
        s = replace_all(s, "{map}", (f.root / "map.yaml").string());
        s = replace_all(s, "{log}", (f.root / "room.log").string());
        s = replace_all(s, "{camera}", (f.root / "camera.yml").string());
        s = replace_all(s, "{other}", (f.root / "other").string());
        return s;
    };
    const auto dir_before = snapshot(dir), fixture_before = snapshot(f.root);
    // The harness's stdout/stderr files live in work_dir(), outside both snapshots.
    const CmdResult r = cli_test::run(expand(c.args));
    EXPECT_EQ(r.code, c.code) << c.args << "\n" << r.err;
    EXPECT_EQ(cli_test::lines(r.err), 1) << r.err;
    const std::string prefix = c.code == 2 ? "monoscan: usage error: " : "monoscan: error: ";
    EXPECT_EQ(r.err.rfind(prefix, 0), 0u) << r.err;
    const std::string expected = expand(c.message);
    EXPECT_NE(r.err.find(expected), std::string::npos)
        << "expected: " << expected << "\n     got: " << r.err;
    EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
    EXPECT_EQ(diff(dir_before, snapshot(dir)), "");
    EXPECT_EQ(diff(fixture_before, snapshot(f.root)), "");
    fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Cases, Catalogue, ::testing::ValuesIn(all_cases()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                             return info.param.name;
                         });

// The catalogue must stay a catalogue: at least 150 cases, names unique.
TEST(CatalogueSize, AtLeast150DistinctCases) {
    const std::vector<Case> cases = all_cases();
    EXPECT_GE(cases.size(), 150u);
    std::map<std::string, int> names;
    for (const Case& c : cases) EXPECT_EQ(++names[c.name], 1) << c.name;
}

// Every base input works with the commands the cases give bad variants to, so each case fails
// for the reason it names and not because the base is broken.
TEST(CatalogueBase, ValidInputsAreAccepted) {
    const Fixture& f = fixture();
    const fs::path dir = cli_test::work_dir() / "base";
    fs::create_directories(dir);
    write_valid_inputs(dir, f);
    for (const std::string& args : valid_commands()) {
        std::string a = replace_all(args, "{dir}", dir.string());
        a = replace_all(a, "{data}", (f.root / "lab").string());
        a = replace_all(a, "{model}", (f.root / "model.yaml").string());
        a = replace_all(a, "{scans}", (f.root / "scans").string());
        a = replace_all(a, "{map}", (f.root / "map.yaml").string());
        a = replace_all(a, "{log}", (f.root / "room.log").string());
        a = replace_all(a, "{camera}", (f.root / "camera.yml").string());
        const CmdResult r = cli_test::run(a);
        EXPECT_EQ(r.code, 0) << a << "\n" << r.err;
    }
    fs::remove_all(dir);
}

}  // namespace
}  // namespace monoscan::catalogue

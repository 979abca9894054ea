#pragma once
// Helpers shared by io's tests: scratch folders, small files, and an assertion that a call
// throws monoscan::Error whose one-line message names the file, the line and the problem.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "core/error.hpp"

namespace monoscan::io::testing {

/// Removes this process's scratch folders when it exits (ctest runs each test as its own
/// process, so that is when its test ends). Not the shared parent folder: the tests run in
/// parallel, and another process may be creating its folder inside it at that moment.
struct ScratchCleanup {
    std::vector<std::filesystem::path> dirs;
    ~ScratchCleanup() {
        std::error_code ec;
        for (const auto& d : dirs) std::filesystem::remove_all(d, ec);
    }
};
inline ScratchCleanup& scratch_cleanup() {
    static ScratchCleanup cleanup;
    return cleanup;
}

/// An empty folder unique to the running test (and process), removed when the process ends.
inline std::filesystem::path scratch_dir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const std::string name =
        std::string(info->test_suite_name()) + "_" + info->name() + "_" + std::to_string(getpid());
    const auto dir = std::filesystem::temp_directory_path() / "monoscan_io_tests" / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    scratch_cleanup().dirs.push_back(dir);
    return dir;
}

inline void write_text(const std::filesystem::path& path, const std::string& text) {
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
}

inline std::string read_text(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

/// `text` with the first `from` replaced by `to`; a test failure when `from` is missing.
inline std::string replace_once(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
}

/// Runs `f`, expects monoscan::Error; checks the message is one line, names the file's name and
/// (when line > 0) the line, and contains `fragment`.
template <typename F>
void expect_error(F&& f, const std::filesystem::path& file, int line, const std::string& fragment) {
    try {
        f();
        ADD_FAILURE() << "expected monoscan::Error containing '" << fragment << "'";
    } catch (const Error& e) {
        const std::string what = e.what();
        if (std::getenv("MONOSCAN_SHOW_ERRORS") != nullptr)
            std::cout << "  error: " << what << "\n";
        EXPECT_EQ(what.find('\n'), std::string::npos) << what;
        EXPECT_NE(what.find(file.filename().string()), std::string::npos) << what;
        if (line > 0) {
            EXPECT_EQ(e.line(), line) << what;
        }
        EXPECT_NE(what.find(fragment), std::string::npos) << what;
    }
}

/// How many times `what` occurs in `s` (overlapping occurrences too).
inline int count_occurrences(const std::string& s, const std::string& what) {
    int n = 0;
    for (auto at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
    return n;
}

/// `count` damaged copies of `text` (deterministic): bytes flipped, deleted, duplicated, the
/// text cut short. Readers must reject each with monoscan::Error or accept it, never crash.
inline std::vector<std::string> mutations(const std::string& text, int count, unsigned seed = 1) {
    std::mt19937 rng(seed);
    std::vector<std::string> out;
    const char alphabet[] = "0123456789.-+e,: \n\t[]{}\"#nanifNAP";
    for (int k = 0; k < count; ++k) {
        std::string t = text;
        const int edits = 1 + static_cast<int>(rng() % 4);
        for (int e = 0; e < edits && !t.empty(); ++e) {
            const std::size_t at = rng() % t.size();
            switch (rng() % 4) {
                case 0:
                    t[at] = alphabet[rng() % (sizeof alphabet - 1)];
                    break;
                case 1:
                    t.erase(at, 1 + rng() % 8);
                    break;
                case 2:
                    t.insert(at, t.substr(at, 1 + rng() % 8));
                    break;
                default:
                    t.resize(at);
                    break;
            }
        }
        out.push_back(t);
    }
    return out;
}

/// Runs `read` on every mutation of `text` written to `path`; counts those rejected.
template <typename F>
int expect_no_crash(const std::filesystem::path& path, const std::string& text, int count,
                    F&& read) {
    int rejected = 0;
    for (const std::string& t : mutations(text, count)) {
        write_text(path, t);
        try {
            read();
        } catch (const Error& e) {
            ++rejected;
            EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
        } catch (const std::exception& e) {
            ADD_FAILURE() << "not a monoscan::Error: " << e.what() << "\n--- input:\n" << t;
        }
    }
    return rejected;
}

}  // namespace monoscan::io::testing

#pragma once
// What every end-to-end test of the monoscan binary needs: a scratch folder per process, a way
// to run the binary and capture its exit code, stdout and stderr, and small text helpers.
// MONOSCAN_BIN (the built binary) is defined by tests/apps/CMakeLists.txt.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>

namespace monoscan::cli_test {

namespace fs = std::filesystem;

struct CmdResult {
    int code = -1;
    std::string out, err;
};

inline std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

/// One folder per test process (ctest runs the tests of a file in parallel processes), removed
/// when the process ends so test runs leave nothing behind.
class WorkDir {
  public:
    explicit WorkDir(const std::string& prefix)
        : path_(fs::temp_directory_path() / (prefix + "_" + std::to_string(getpid()))) {
        fs::remove_all(path_);
        fs::create_directories(path_);
    }
    ~WorkDir() {
        std::error_code ignored;
        fs::remove_all(path_, ignored);
    }
    WorkDir(const WorkDir&) = delete;
    WorkDir& operator=(const WorkDir&) = delete;
    const fs::path& path() const { return path_; }

  private:
    fs::path path_;
};

/// Runs `monoscan -q <args>` (args are passed to the shell as written) with output captured in
/// files of `work`; `binary` is the built one unless given.
inline CmdResult run_monoscan(const fs::path& work, const std::string& args,
                              const fs::path& binary = MONOSCAN_BIN) {
    const fs::path out = work / "stdout.txt", err = work / "stderr.txt";
    const std::string cmd = "'" + binary.string() + "' -q " + args + " >'" + out.string() +
                            "' 2>'" + err.string() + "'";
    const int status = std::system(cmd.c_str());
    CmdResult r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
}

/// This test process's scratch folder (the pid keeps parallel test processes apart).
inline const fs::path& work_dir() {
    static const WorkDir dir("monoscan_cli_test");
    return dir.path();
}

/// Runs `monoscan -q <args>` with its output captured in work_dir().
inline CmdResult run(const std::string& args) { return run_monoscan(work_dir(), args); }

/// Number of newline characters in s.
inline int lines(const std::string& s) {
    int n = 0;
    for (const char c : s) n += c == '\n';
    return n;
}

}  // namespace monoscan::cli_test

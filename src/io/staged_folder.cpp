#include "io/staged_folder.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <string>
#include <system_error>
#include <vector>

#include "core/error.hpp"

namespace monoscan::io {
namespace fs = std::filesystem;

namespace {
fs::path staging_sibling(const fs::path& target, const char* what) {
    const fs::path parent = target.parent_path().empty() ? fs::path(".") : target.parent_path();
    return parent /
           ("." + target.filename().string() + "." + what + "-" + std::to_string(getpid()));
}

fs::path normalized_target(fs::path target) {
    while (target.has_relative_path() && target.filename().empty()) target = target.parent_path();
    std::error_code ec;
    if (target.filename() == "." || target.filename() == "..")
        target = fs::weakly_canonical(target, ec);
    return target;
}
}  // namespace

void remove_stale_staging(const fs::path& target) {
    const fs::path parent = target.parent_path().empty() ? fs::path(".") : target.parent_path();
    std::error_code ec;
    if (!fs::is_directory(parent, ec)) return;
    std::vector<fs::path> stale;
    for (const char* what : {".partial-", ".old-"}) {
        const std::string prefix = "." + target.filename().string() + what;
        for (const auto& e : fs::directory_iterator(parent, ec)) {
            const std::string name = e.path().filename().string();
            if (name.rfind(prefix, 0) != 0) continue;
            const std::string pid_text = name.substr(prefix.size());
            if (pid_text.empty() || pid_text.size() > 9 ||
                pid_text.find_first_not_of("0123456789") != std::string::npos)
                continue;
            const auto pid = static_cast<pid_t>(std::stol(pid_text));
            if (pid != getpid() && kill(pid, 0) != 0 && errno == ESRCH) stale.push_back(e.path());
        }
    }
    for (const fs::path& p : stale) fs::remove_all(p, ec);
}

StagedFolder::StagedFolder(fs::path target) : target_(normalized_target(std::move(target))) {
    std::error_code ec;
    if (target_.filename().empty())
        throw Error(target_.string(), 0, "the output needs a folder of its own, not this one");
    if (fs::exists(target_, ec) && !fs::is_directory(target_, ec))
        throw Error(target_.string(), 0, "exists and is not a folder");
    remove_stale_staging(target_);
    staging_ = staging_sibling(target_, "partial");
    fs::remove_all(staging_, ec);
    if (!fs::create_directories(staging_, ec) || ec)
        throw Error(staging_.string(), 0, "cannot create the folder: " + ec.message());
}

StagedFolder::~StagedFolder() {
    if (committed_) return;
    std::error_code ignored;
    fs::remove_all(staging_, ignored);
}

void StagedFolder::commit(const std::string& last) {
    std::error_code ec;
    fs::create_directories(target_, ec);
    if (ec) throw Error(target_.string(), 0, "cannot create the folder: " + ec.message());
    const fs::path old = staging_sibling(target_, "old");
    fs::remove_all(old, ec);
    fs::create_directories(old, ec);
    std::vector<fs::path> entries;
    for (const auto& e : fs::directory_iterator(staging_)) entries.push_back(e.path().filename());
    std::sort(entries.begin(), entries.end());
    std::stable_partition(entries.begin(), entries.end(),
                          [&](const fs::path& p) { return p.string() != last; });
    for (const fs::path& name : entries) {
        if (fs::exists(target_ / name, ec)) {
            fs::rename(target_ / name, old / name, ec);
            if (ec) {
                committed_ = true;  // the staging folder holds the only copy: keep it
                throw Error((target_ / name).string(), 0,
                            "cannot move aside: " + ec.message() + " (the new files are in " +
                                staging_.string() + ")");
            }
        }
        fs::rename(staging_ / name, target_ / name, ec);
        if (ec) {
            committed_ = true;
            throw Error((target_ / name).string(), 0,
                        "cannot move into place: " + ec.message() + " (the new files are in " +
                            staging_.string() + ", what they replaced in " + old.string() + ")");
        }
    }
    committed_ = true;
    fs::remove_all(old, ec);
    fs::remove_all(staging_, ec);
}

}  // namespace monoscan::io

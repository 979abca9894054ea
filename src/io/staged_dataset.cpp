#include "io/staged_dataset.hpp"

#include <unistd.h>

#include <string>
#include <system_error>
#include <vector>

#include "core/error.hpp"
#include "io/staged_folder.hpp"

namespace monoscan::io {
namespace fs = std::filesystem;

namespace {
// A sibling of `target` named after it, the process and `what` (hidden: a leading dot).
fs::path sibling(const fs::path& target, const char* what) {
    const fs::path parent = target.parent_path().empty() ? fs::path(".") : target.parent_path();
    return parent /
           ("." + target.filename().string() + "." + what + "-" + std::to_string(getpid()));
}

// What a dataset folder is made of (the dataset format's files and folders).
constexpr const char* kDatasetEntries[] = {
    "images", "masks",      "depth",        "truth",
    "sweeps", "frames.csv", "laser.carmen", "contact_sheet.png"};
}  // namespace

StagedDataset::StagedDataset(fs::path target) : target_(std::move(target)) {
    // "run/" names the folder "run" (its filename is empty); "." and ".." name folders too.
    while (target_.has_relative_path() && target_.filename().empty())
        target_ = target_.parent_path();
    std::error_code ec;
    if (target_.filename() == "." || target_.filename() == "..")
        target_ = fs::weakly_canonical(target_, ec);
    if (target_.filename().empty())
        throw Error(target_.string(), 0, "a dataset needs a folder of its own, not this one");
    if (fs::exists(target_, ec)) {
        if (!fs::is_directory(target_, ec))
            throw Error(target_.string(), 0, "exists and is not a folder");
        // commit() replaces the entries a dataset is made of; in a folder that is not a
        // dataset they are someone else's.
        replaces_dataset_ = fs::exists(target_ / "dataset.yaml", ec);
        if (!replaces_dataset_)
            for (const char* entry : kDatasetEntries)
                if (fs::exists(target_ / entry, ec))
                    throw Error(target_.string(), 0,
                                std::string("is not a dataset (no dataset.yaml) but holds '") +
                                    entry +
                                    "', which a dataset written there would replace; give a new "
                                    "folder");
    }
    remove_stale_staging(target_);
    staging_ = sibling(target_, "partial");
    fs::remove_all(staging_, ec);
    if (!fs::create_directories(staging_, ec) || ec)
        throw Error(staging_.string(), 0, "cannot create the folder: " + ec.message());
}

StagedDataset::~StagedDataset() {
    if (committed_) return;
    std::error_code ignored;
    fs::remove_all(staging_, ignored);
}

void StagedDataset::commit() {
    std::error_code ec;
    fs::create_directories(target_, ec);
    if (ec) throw Error(target_.string(), 0, "cannot create the folder: " + ec.message());
    const fs::path old = sibling(target_, "old");
    const auto fail = [&](const fs::path& what) {
        committed_ = true;  // the staging folder now holds the only copy: keep it
        throw Error(what.string(), 0,
                    "cannot move into place: " + ec.message() + " (the new dataset is in " +
                        staging_.string() + ", what it replaced in " + old.string() + ")");
    };
    // The old dataset stops being one before any of its parts is replaced.
    fs::remove(target_ / "dataset.yaml", ec);
    if (ec) fail(target_ / "dataset.yaml");
    std::vector<fs::path> entries;
    for (const auto& e : fs::directory_iterator(staging_)) entries.push_back(e.path().filename());
    fs::remove_all(old, ec);
    fs::create_directories(old, ec);
    // An earlier dataset's parts the new one lacks (depth images of an RGB-D import under a
    // dataset of plain images) go too: nothing would name them.
    if (replaces_dataset_)
        for (const char* entry : kDatasetEntries)
            if (fs::exists(target_ / entry, ec) && !fs::exists(staging_ / entry, ec)) {
                fs::rename(target_ / entry, old / entry, ec);
                if (ec) fail(target_ / entry);
            }
    for (const fs::path& name : entries) {
        if (name == "dataset.yaml") continue;
        if (fs::exists(target_ / name)) {
            fs::rename(target_ / name, old / name, ec);
            if (ec) fail(target_ / name);
        }
        fs::rename(staging_ / name, target_ / name, ec);
        if (ec) fail(target_ / name);
    }
    if (fs::exists(staging_ / "dataset.yaml")) {
        fs::rename(staging_ / "dataset.yaml", target_ / "dataset.yaml", ec);
        if (ec) fail(target_ / "dataset.yaml");
    }
    committed_ = true;
    fs::remove_all(old, ec);
    fs::remove_all(staging_, ec);
}

}  // namespace monoscan::io

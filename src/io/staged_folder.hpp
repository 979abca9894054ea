#pragma once
// An output folder written as a whole (scan's scans.jsonl, scans.carmen and
// pictures/): every file goes into a hidden sibling folder first and commit() moves the entries
// into place together, so an interrupted or failed run leaves the target as it was. An entry of
// the same name is replaced whole (a pictures/ folder never mixes two runs' pictures); the
// target's other entries stay. Staging folders of killed runs on the same target are removed
// by the next run (remove_stale_staging).

#include <filesystem>
#include <string>

namespace monoscan::io {

/// Removes the siblings ".<name>.partial-<pid>" and ".<name>.old-<pid>" of `target` whose
/// process no longer exists (left by a run killed with kill -9). Folders of live processes are
/// left alone: a run writing the same target right now.
void remove_stale_staging(const std::filesystem::path& target);

class StagedFolder {
  public:
    /// Creates the staging folder beside `target` (after remove_stale_staging). Throws
    /// monoscan::Error naming `target` when it is a file or names no folder of its own.
    explicit StagedFolder(std::filesystem::path target);
    /// Removes the staging folder unless commit() ran.
    ~StagedFolder();
    StagedFolder(const StagedFolder&) = delete;
    StagedFolder& operator=(const StagedFolder&) = delete;

    const std::filesystem::path& path() const { return staging_; }  ///< write here
    const std::filesystem::path& target() const { return target_; }

    /// Moves every staged entry into the target, replacing entries of the same name; `last`
    /// (e.g. "scans.jsonl", what readers open first) goes in after the others.
    void commit(const std::string& last = "");

  private:
    std::filesystem::path target_, staging_;
    bool committed_ = false;
};

}  // namespace monoscan::io

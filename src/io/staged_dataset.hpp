#pragma once
// A dataset folder written as a whole. Commands that write a dataset (sim, import) write every
// file into a hidden sibling folder and move the result into place at the end, so a run that
// fails or is interrupted leaves the target as it was: an earlier dataset there stays whole and
// readable instead of pointing at images half replaced by the new run's.

#include <filesystem>

namespace monoscan::io {

class StagedDataset {
  public:
    /// Creates the staging folder beside `target`, first removing the staging folders that
    /// killed runs on the same target left (those of processes that no longer exist). Throws
    /// monoscan::Error naming `target` when it is a file, or a folder without dataset.yaml that
    /// holds an entry a dataset has (images/, masks/, frames.csv, ...): commit() would replace what
    /// is not a dataset's.
    explicit StagedDataset(std::filesystem::path target);
    /// Removes the staging folder unless commit() ran.
    ~StagedDataset();
    StagedDataset(const StagedDataset&) = delete;
    StagedDataset& operator=(const StagedDataset&) = delete;

    /// The folder to write into (the dataset's root while it is being made).
    const std::filesystem::path& path() const { return staging_; }
    const std::filesystem::path& target() const { return target_; }

    /// Moves every entry of the staging folder into the target, replacing an earlier dataset's
    /// (its images/, masks/, depth/, ..., also those the new dataset lacks), and leaves the
    /// target's other entries alone (scans the user keeps inside it). dataset.yaml is removed first
    /// and put back last, so even an interruption of these renames leaves no dataset that mixes two
    /// runs.
    void commit();

  private:
    std::filesystem::path target_, staging_;
    bool replaces_dataset_ = false;  ///< the target held a dataset when this was made
    bool committed_ = false;
};

}  // namespace monoscan::io

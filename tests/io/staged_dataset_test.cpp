#include "io/staged_dataset.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "core/error.hpp"
#include "io_test_util.hpp"

namespace monoscan::io {
namespace {
namespace fs = std::filesystem;

void put(const fs::path& file, const std::string& text) {
    fs::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << text;
}

// Entries of `dir` other than the dataset's own (what a leftover staging folder would be).
int hidden_entries(const fs::path& dir) {
    int n = 0;
    for (const auto& e : fs::directory_iterator(dir)) n += e.path().filename().string()[0] == '.';
    return n;
}

// An earlier dataset with two frames, and a scans folder the user keeps inside it.
fs::path earlier_dataset(const fs::path& dir) {
    const fs::path d = dir / "run";
    put(d / "dataset.yaml", "old yaml");
    put(d / "frames.csv", "old csv");
    put(d / "images" / "000000.png", "old 0");
    put(d / "images" / "000001.png", "old 1");
    put(d / "scans" / "scans.jsonl", "the user's scans");
    return d;
}

TEST(StagedDataset, CommitPutsTheFilesIntoANewFolder) {
    const fs::path dir = testing::scratch_dir();
    {
        StagedDataset staged(dir / "new" / "");  // a trailing slash names the same folder
        EXPECT_EQ(staged.target(), dir / "new");
        EXPECT_FALSE(fs::exists(dir / "new"));
        put(staged.path() / "images" / "000000.png", "new 0");
        put(staged.path() / "dataset.yaml", "new yaml");
        staged.commit();
    }
    EXPECT_EQ(testing::read_text(dir / "new" / "images" / "000000.png"), "new 0");
    EXPECT_EQ(testing::read_text(dir / "new" / "dataset.yaml"), "new yaml");
    EXPECT_EQ(hidden_entries(dir), 0);
}

TEST(StagedDataset, ARunThatFailsLeavesTheEarlierDatasetWhole) {
    const fs::path dir = testing::scratch_dir();
    const fs::path run = earlier_dataset(dir);
    try {
        StagedDataset staged(run);
        put(staged.path() / "images" / "000000.png", "new 0");
        throw Error("the import failed on frame 1");
    } catch (const Error&) {
    }
    EXPECT_EQ(testing::read_text(run / "dataset.yaml"), "old yaml");
    EXPECT_EQ(testing::read_text(run / "images" / "000000.png"), "old 0");
    EXPECT_EQ(testing::read_text(run / "images" / "000001.png"), "old 1");
    EXPECT_EQ(hidden_entries(dir), 0);
}

TEST(StagedDataset, CommitReplacesTheDatasetAndKeepsTheUsersOtherFiles) {
    const fs::path dir = testing::scratch_dir();
    const fs::path run = earlier_dataset(dir);
    {
        StagedDataset staged(run);
        put(staged.path() / "images" / "000000.png", "new 0");
        put(staged.path() / "frames.csv", "new csv");
        put(staged.path() / "dataset.yaml", "new yaml");
        staged.commit();
    }
    EXPECT_EQ(testing::read_text(run / "dataset.yaml"), "new yaml");
    EXPECT_EQ(testing::read_text(run / "frames.csv"), "new csv");
    EXPECT_EQ(testing::read_text(run / "images" / "000000.png"), "new 0");
    EXPECT_FALSE(fs::exists(run / "images" / "000001.png"));  // the old run's second frame
    EXPECT_EQ(testing::read_text(run / "scans" / "scans.jsonl"), "the user's scans");
    EXPECT_EQ(hidden_entries(dir), 0);
    // A dataset without depth images over one with them: the old depth images go too.
    put(run / "depth" / "000000.png", "old depth");
    {
        StagedDataset staged(run);
        put(staged.path() / "dataset.yaml", "plain yaml");
        staged.commit();
    }
    EXPECT_FALSE(fs::exists(run / "depth"));
    EXPECT_FALSE(fs::exists(run / "images"));
    EXPECT_TRUE(fs::exists(run / "scans" / "scans.jsonl"));
}

TEST(StagedDataset, RefusesToReplaceEntriesOfAFolderThatIsNotADataset) {
    const fs::path dir = testing::scratch_dir();
    put(dir / "photos" / "images" / "holiday.jpg", "a photo");
    try {
        StagedDataset staged(dir / "photos");
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), (dir / "photos").string());
        EXPECT_NE(std::string(e.what()).find("is not a dataset (no dataset.yaml) but holds "
                                             "'images'"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_EQ(testing::read_text(dir / "photos" / "images" / "holiday.jpg"), "a photo");
    // A folder with other things in it (scans written before the dataset) takes a dataset
    // beside them.
    put(dir / "work" / "scans.jsonl", "scans");
    {
        StagedDataset staged(dir / "work");
        put(staged.path() / "dataset.yaml", "new yaml");
        staged.commit();
    }
    EXPECT_EQ(testing::read_text(dir / "work" / "scans.jsonl"), "scans");
    EXPECT_EQ(testing::read_text(dir / "work" / "dataset.yaml"), "new yaml");
    put(dir / "a-file", "x");
    EXPECT_THROW(StagedDataset{dir / "a-file"}, Error);
    fs::create_directories(dir / "empty");
    EXPECT_NO_THROW(StagedDataset{dir / "empty"});
    // The root folder is its own parent: refused, without looping.
    EXPECT_THROW(StagedDataset{"/"}, Error);
    // "." is the folder it names: its staging folder lies beside it, not inside.
    const fs::path cwd = fs::current_path();
    fs::current_path(dir / "empty");
    {
        StagedDataset here(".");
        EXPECT_EQ(here.target(), fs::weakly_canonical(dir / "empty"));
        EXPECT_EQ(here.path().parent_path(), fs::weakly_canonical(dir));
    }
    fs::current_path(cwd);
    EXPECT_EQ(hidden_entries(dir), 0);
}

}  // namespace
}  // namespace monoscan::io

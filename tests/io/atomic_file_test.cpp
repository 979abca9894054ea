#include "io/atomic_file.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "io_test_util.hpp"

namespace monoscan::io {
namespace {
namespace fs = std::filesystem;

TEST(AtomicFile, WritesAndReplaces) {
    const fs::path dir = testing::scratch_dir();
    write_file_atomic(dir / "sub" / "a.txt", "one");
    EXPECT_EQ(testing::read_text(dir / "sub" / "a.txt"), "one");
    write_file_atomic(dir / "sub" / "a.txt", "two");
    EXPECT_EQ(testing::read_text(dir / "sub" / "a.txt"), "two");
    EXPECT_EQ(std::distance(fs::directory_iterator(dir / "sub"), fs::directory_iterator{}), 1);
}

TEST(AtomicFile, FailedWriteLeavesOldFileAndNoTemporary) {
    const fs::path dir = testing::scratch_dir();
    write_file_atomic(dir / "a.txt", "old");
    EXPECT_THROW(write_atomic_with(dir / "a.txt",
                                   [](const fs::path& tmp) {
                                       std::ofstream(tmp) << "half";
                                       throw Error("simulated failure");
                                   }),
                 Error);
    EXPECT_EQ(testing::read_text(dir / "a.txt"), "old");
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1);
}

}  // namespace
}  // namespace monoscan::io

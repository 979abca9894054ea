#include "core/error.hpp"

#include <gtest/gtest.h>

namespace monoscan {
namespace {

TEST(Error, NamesFileAndLine) {
    EXPECT_STREQ(Error("a.log", 12, "truncated line").what(), "a.log:12: truncated line");
    EXPECT_STREQ(Error("a.yaml", 0, "missing").what(), "a.yaml: missing");
    const Error e("x.csv", 3, "bad");
    EXPECT_EQ(e.file(), "x.csv");
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.message(), "bad");
}

}  // namespace
}  // namespace monoscan

#include "io/scan_sequence.hpp"

#include <gtest/gtest.h>

#include <string>

#include "core/error.hpp"
#include "io/dataset.hpp"
#include "io/scans_jsonl.hpp"

namespace monoscan::io {
namespace {

TEST(ScanSequence, AScanMustBeOfTheFrameOfItsIndex) {
    FrameRecord frame;
    frame.index = 7;
    frame.stamp = 3.5;
    ScanRecord scan;
    scan.frame = 7;
    scan.line = 8;
    scan.scan.stamp = 3.5;
    EXPECT_NO_THROW(check_scan_is_of_frame(scan, frame, "s/scans.jsonl", "d/frames.csv"));
    scan.scan.stamp = 3.5 + 1e-7;  // text round trips: within a microsecond
    EXPECT_NO_THROW(check_scan_is_of_frame(scan, frame, "s/scans.jsonl", "d/frames.csv"));
    scan.scan.stamp = 7.0;
    try {
        check_scan_is_of_frame(scan, frame, "s/scans.jsonl", "d/frames.csv");
        FAIL() << "a scan of another frame passed";
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), "s/scans.jsonl");
        EXPECT_EQ(e.line(), 8);
        EXPECT_EQ(e.message(),
                  "the scan of frame 7 is stamped 7 s, but frame 7 of d/frames.csv is at 3.5 s "
                  "(scanned from another dataset, or the dataset was made again since?)");
    }
}

}  // namespace
}  // namespace monoscan::io

#include "io/frame_data.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "io/images.hpp"
#include "io_test_util.hpp"

namespace monoscan::io {
namespace {
namespace fs = std::filesystem;
using testing::expect_error;
using testing::scratch_dir;

Dataset two_frames(const fs::path& root) {
    Dataset d;
    d.root = root;
    d.info.camera.width = 6;
    d.info.camera.height = 4;
    FrameRecord a;
    a.index = 0;
    a.image = "a.png";
    a.mask = "a_mask.png";
    a.depth = "a_depth.png";
    a.truth = "a.csv";
    FrameRecord b;
    b.index = 1;
    b.image = "b.png";
    d.frames = {a, b};
    cv::imwrite((root / "a.png").string(), cv::Mat(4, 6, CV_8UC3, cv::Scalar(1, 2, 3)));
    cv::imwrite((root / "b.png").string(), cv::Mat(5, 6, CV_8UC3, cv::Scalar(1, 2, 3)));
    write_mask(root / "a_mask.png", Mask(6, 4, Mask::kObstacle));
    write_depth(root / "a_depth.png", cv::Mat(4, 6, CV_16UC1, cv::Scalar(500)));
    ColumnTruth t;
    t.boundary_row.assign(6, 2.0f);
    t.floor_range_m.assign(6, 1.0f);
    write_column_truth(root / "a.csv", t);
    return d;
}

TEST(FrameData, LoadsWhatTheFrameHas) {
    const fs::path root = scratch_dir();
    const Dataset d = two_frames(root);
    EXPECT_EQ(load_frame_image(d, d.frames[0]).size(), cv::Size(6, 4));
    ASSERT_TRUE(load_frame_mask(d, d.frames[0]).has_value());
    EXPECT_EQ(load_frame_mask(d, d.frames[0])->at(3, 5), Mask::kObstacle);
    EXPECT_EQ(load_frame_depth(d, d.frames[0])->at<std::uint16_t>(0, 0), 500);
    EXPECT_EQ(load_frame_truth(d, d.frames[0])->boundary_row.size(), 6u);
    EXPECT_FALSE(load_frame_mask(d, d.frames[1]).has_value());
    EXPECT_FALSE(load_frame_depth(d, d.frames[1]).has_value());
    EXPECT_FALSE(load_frame_truth(d, d.frames[1]).has_value());
}

TEST(FrameData, ImageOfTheWrongSize) {
    const fs::path root = scratch_dir();
    const Dataset d = two_frames(root);
    expect_error([&] { load_frame_image(d, d.frames[1]); }, "b.png", 0,
                 "image is 6x5, expected 6x4");
}

}  // namespace
}  // namespace monoscan::io

#include "io/label_store.hpp"

#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "core/error.hpp"
#include "io/images.hpp"

namespace monoscan::io {
namespace {

namespace fs = std::filesystem;

class LabelStoreTest : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("monoscan_label_store_" + std::to_string(::getpid()));
        fs::remove_all(dir_);
        fs::create_directories(dir_ / "in");
        cv::Mat img(4, 6, CV_8UC3, cv::Scalar(10, 20, 30));
        cv::imwrite((dir_ / "in" / "a.png").string(), img);
        cv::imwrite((dir_ / "in" / "b.jpg").string(), img);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path dir_;
};

TEST(PlainFileName, RefusesPathsAndDots) {
    EXPECT_TRUE(is_plain_file_name("a.jpg"));
    EXPECT_TRUE(is_plain_file_name("..a.jpg"));  // a name that starts with dots is still a name
    for (const char* bad : {"", ".", "..", "../a.jpg", "x/a.jpg", "x\\a.jpg", "/etc/passwd"})
        EXPECT_FALSE(is_plain_file_name(bad)) << bad;
    EXPECT_FALSE(is_plain_file_name(std::string("a\0b", 3)));
}

TEST_F(LabelStoreTest, FindsOnlyItsOwnImages) {
    const LabelStore store({dir_ / "in" / "a.png", dir_ / "in" / "b.jpg"}, dir_ / "out");
    ASSERT_EQ(store.images().size(), 2u);
    EXPECT_EQ(store.images()[1].width, 6);
    EXPECT_EQ(store.images()[1].height, 4);
    EXPECT_NE(store.find("b.jpg"), nullptr);
    EXPECT_EQ(store.find("c.jpg"), nullptr);
    EXPECT_EQ(store.find("../in/b.jpg"), nullptr);
    EXPECT_EQ(store.mask_path(*store.find("b.jpg")), dir_ / "out" / "masks" / "b.png");
}

TEST_F(LabelStoreTest, SavesExactLabelsAndRefusesBadOnes) {
    const LabelStore store({dir_ / "in" / "a.png"}, dir_ / "out");
    const LabelImage& im = store.images()[0];
    EXPECT_FALSE(store.labelled(im));
    EXPECT_FALSE(store.mask_bytes(im));
    std::vector<std::uint8_t> labels(24, 128);
    labels[0] = 255;
    labels[23] = 0;
    store.save_mask(im, labels);
    EXPECT_TRUE(store.labelled(im));
    EXPECT_EQ(store.mask_bytes(im), labels);
    const cv::Mat onDisk = cv::imread(store.mask_path(im).string(), cv::IMREAD_UNCHANGED);
    ASSERT_EQ(onDisk.type(), CV_8UC1);
    EXPECT_EQ(onDisk.at<std::uint8_t>(0, 0), 255);
    EXPECT_EQ(onDisk.at<std::uint8_t>(3, 5), 0);
    EXPECT_EQ(onDisk.at<std::uint8_t>(1, 1), 128);
    // A wrong size or value leaves the saved mask as it was.
    EXPECT_THROW(store.save_mask(im, std::vector<std::uint8_t>(23, 255)), std::invalid_argument);
    std::vector<std::uint8_t> bad(24, 255);
    bad[5] = 64;
    EXPECT_THROW(store.save_mask(im, bad), std::invalid_argument);
    EXPECT_EQ(store.mask_bytes(im), labels);
    EXPECT_FALSE(store.image_png(im).empty());
}

TEST_F(LabelStoreTest, RefusesImagesWhoseMasksWouldCollide) {
    cv::imwrite((dir_ / "in" / "a.jpg").string(), cv::Mat(4, 6, CV_8UC3, cv::Scalar(0)));
    EXPECT_THROW(LabelStore({dir_ / "in" / "a.png", dir_ / "in" / "a.jpg"}, dir_ / "out"), Error);
    EXPECT_THROW(LabelStore({}, dir_ / "out"), Error);
    EXPECT_THROW(LabelStore({dir_ / "in" / "missing.png"}, dir_ / "out"), Error);
}

}  // namespace
}  // namespace monoscan::io

#include "io/images.hpp"

#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/text.hpp"

namespace monoscan::io {
namespace fs = std::filesystem;

namespace {

std::string describe_type(const cv::Mat& image) {
    const int depth = image.depth();
    const char* bits = depth == CV_8U    ? "8-bit"
                       : depth == CV_16U ? "16-bit"
                       : depth == CV_32F ? "32-bit float"
                                         : "unusual-depth";
    return std::string(bits) + " " + std::to_string(image.channels()) + "-channel";
}

void check_size(const fs::path& path, const cv::Mat& image, int width, int height) {
    if ((width > 0 && image.cols != width) || (height > 0 && image.rows != height))
        throw Error(path.string(), 0,
                    "image is " + std::to_string(image.cols) + "x" + std::to_string(image.rows) +
                        ", expected " + std::to_string(width) + "x" + std::to_string(height));
}

}  // namespace

cv::Mat read_image_unchanged(const fs::path& path) {
    require_file(path);
    cv::Mat image;
    try {
        image = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
    } catch (const cv::Exception& e) {
        throw Error(path.string(), 0, std::string("cannot decode image: ") + e.err);
    }
    if (image.empty()) throw Error(path.string(), 0, "cannot decode image (not an image file?)");
    return image;
}

cv::Mat read_color_image(const fs::path& path, int expected_width, int expected_height) {
    cv::Mat image = read_image_unchanged(path);
    if (image.depth() != CV_8U)
        throw Error(path.string(), 0,
                    "expected an 8-bit colour image, got " + describe_type(image));
    check_size(path, image, expected_width, expected_height);
    cv::Mat bgr;
    switch (image.channels()) {
        case 1:
            cv::cvtColor(image, bgr, cv::COLOR_GRAY2BGR);
            break;
        case 3:
            bgr = image;
            break;
        case 4:
            cv::cvtColor(image, bgr, cv::COLOR_BGRA2BGR);
            break;
        default:
            throw Error(path.string(), 0,
                        "expected an 8-bit colour image, got " + describe_type(image));
    }
    return bgr;
}

std::uint8_t snap_mask_value(std::uint8_t value) {
    if (value >= 192) return Mask::kTraversable;
    if (value <= 64) return Mask::kObstacle;
    return Mask::kUnknown;
}

Mask mat_to_mask(const cv::Mat& image) {
    if (image.type() != CV_8UC1)
        throw std::invalid_argument("mat_to_mask: expected a CV_8UC1 image, got type " +
                                    std::to_string(image.type()));
    Mask mask(image.cols, image.rows);
    for (int r = 0; r < image.rows; ++r) {
        const auto* row = image.ptr<std::uint8_t>(r);
        for (int c = 0; c < image.cols; ++c) mask.at(r, c) = snap_mask_value(row[c]);
    }
    return mask;
}

cv::Mat mask_to_mat(const Mask& mask) {
    cv::Mat image(mask.height, mask.width, CV_8UC1);
    if (!mask.data.empty()) std::copy(mask.data.begin(), mask.data.end(), image.data);
    return image;
}

Mask read_mask(const fs::path& path, int expected_width, int expected_height) {
    cv::Mat image = read_image_unchanged(path);
    if (image.depth() != CV_8U ||
        (image.channels() != 1 && image.channels() != 3 && image.channels() != 4))
        throw Error(path.string(), 0,
                    "expected an 8-bit greyscale mask, got " + describe_type(image));
    check_size(path, image, expected_width, expected_height);
    if (image.channels() > 1) {
        // A greyscale mask saved as colour is fine; a colour-coded one is not ours to guess.
        std::vector<cv::Mat> planes;
        cv::split(image, planes);
        if (cv::countNonZero(planes[0] != planes[1]) > 0 ||
            cv::countNonZero(planes[0] != planes[2]) > 0)
            throw Error(path.string(), 0,
                        "mask has colour pixels; expected greyscale 255 traversable, 0 obstacle, "
                        "128 unknown");
        image = planes[0];
    }
    return mat_to_mask(image);
}

void write_mask(const fs::path& path, const Mask& mask) {
    write_image_atomic(path, mask_to_mat(mask));
}

cv::Mat read_depth(const fs::path& path, int expected_width, int expected_height) {
    cv::Mat image = read_image_unchanged(path);
    if (image.type() != CV_16UC1)
        throw Error(path.string(), 0,
                    "expected a 16-bit single-channel depth image, got " + describe_type(image));
    check_size(path, image, expected_width, expected_height);
    return image;
}

void write_depth(const fs::path& path, const cv::Mat& depth) {
    if (depth.type() != CV_16UC1)
        throw std::invalid_argument("write_depth: expected a CV_16UC1 image");
    write_image_atomic(path, depth);
}

}  // namespace monoscan::io

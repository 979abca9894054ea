#include "io/images.hpp"

#include <cstdint>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include <zlib.h>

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

// Every chunk of a PNG whole: its length within the file and its CRC right, up to IEND. A file
// cut short or damaged is refused here; libpng would print "libpng error: ..." first.
void check_png_chunks(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto u8 = [&](std::size_t at) { return static_cast<unsigned char>(bytes[at]); };
    std::size_t at = 8;
    while (true) {
        if (at + 12 > bytes.size())
            throw Error(path.string(), 0, "truncated PNG file (cut short before its end chunk)");
        const std::uint32_t length = (std::uint32_t{u8(at)} << 24) |
                                     (std::uint32_t{u8(at + 1)} << 16) |
                                     (std::uint32_t{u8(at + 2)} << 8) | std::uint32_t{u8(at + 3)};
        if (length > bytes.size() - at - 12)
            throw Error(path.string(), 0, "truncated PNG file (a chunk runs past the end)");
        const auto* type = reinterpret_cast<const Bytef*>(bytes.data() + at + 4);
        const uLong crc = crc32(0L, type, static_cast<uInt>(length + 4));
        const std::size_t end = at + 8 + length;
        const std::uint32_t stored = (std::uint32_t{u8(end)} << 24) |
                                     (std::uint32_t{u8(end + 1)} << 16) |
                                     (std::uint32_t{u8(end + 2)} << 8) | std::uint32_t{u8(end + 3)};
        if (crc != stored)
            throw Error(path.string(), 0, "damaged PNG file (a chunk's CRC is wrong)");
        if (bytes.compare(at + 4, 4, "IEND") == 0) return;
        at = end + 4;
    }
}

// Before the decoder sees the file: a known image signature, and for PNG the size in its
// header within the image limit. Decoders print their own complaints (libpng's "Read Error",
// OpenCV's warnings) before failing; a file that is not an image, or an absurd one, is refused
// here with one line instead.
void check_image_header(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    unsigned char h[24] = {};
    in.read(reinterpret_cast<char*>(h), sizeof h);
    const auto n = static_cast<std::size_t>(in.gcount());
    const auto starts = [&](std::initializer_list<unsigned char> magic) {
        if (n < magic.size()) return false;
        std::size_t i = 0;
        for (const unsigned char c : magic)
            if (h[i++] != c) return false;
        return true;
    };
    if (starts({0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'})) {
        if (n < 24 || !(h[12] == 'I' && h[13] == 'H' && h[14] == 'D' && h[15] == 'R'))
            throw Error(path.string(), 0, "truncated PNG file (no image header)");
        const auto be32 = [&](int at) {
            return (std::uint32_t{h[at]} << 24) | (std::uint32_t{h[at + 1]} << 16) |
                   (std::uint32_t{h[at + 2]} << 8) | std::uint32_t{h[at + 3]};
        };
        const std::uint32_t w = be32(16), hgt = be32(20);
        if (w == 0 || hgt == 0 || w > kMaxImageSide || hgt > kMaxImageSide)
            throw Error(path.string(), 0,
                        "PNG of " + std::to_string(w) + "x" + std::to_string(hgt) +
                            " pixels; the image limit is " + std::to_string(kMaxImageSide) +
                            " pixels a side");
        check_png_chunks(path);
        return;
    }
    if (starts({0xff, 0xd8, 0xff})) {
        // A JPEG cut short lacks its end marker; libjpeg would warn on stderr and decode grey.
        in.clear();
        in.seekg(-2, std::ios::end);
        unsigned char tail[2] = {};
        in.read(reinterpret_cast<char*>(tail), 2);
        if (!in || tail[0] != 0xff || tail[1] != 0xd9)
            throw Error(path.string(), 0, "truncated JPEG file (no end-of-image marker)");
        return;
    }
    const bool known = starts({0xff, 0xd8, 0xff}) || starts({'B', 'M'}) ||
                       starts({'I', 'I', 42, 0}) || starts({'M', 'M', 0, 42}) ||
                       (n >= 2 && h[0] == 'P' && h[1] >= '1' && h[1] <= '6');
    if (!known)
        throw Error(path.string(), 0,
                    n == 0 ? "empty file, not an image"
                           : "not an image file (expected PNG, JPEG, BMP, TIFF or PNM)");
}

}  // namespace

cv::Mat read_image_unchanged(const fs::path& path) {
    require_file(path);
    check_image_header(path);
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

#include "io/label_store.hpp"

#include <cstring>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

#include <opencv2/imgcodecs.hpp>

#include "core/error.hpp"
#include "io/images.hpp"

namespace monoscan::io {

namespace fs = std::filesystem;

bool is_plain_file_name(std::string_view name) {
    return !name.empty() && name != "." && name != ".." &&
           name.find_first_of(std::string_view("/\\\0", 3)) == std::string_view::npos;
}

LabelStore::LabelStore(const std::vector<fs::path>& images, fs::path out) : out_(std::move(out)) {
    if (images.empty()) throw Error("no image to label");
    std::set<std::string> names, stems;
    for (const auto& p : images) {
        const cv::Mat img = read_color_image(p);
        LabelImage im{p.filename().string(), p, img.cols, img.rows};
        if (!names.insert(im.name).second || !stems.insert(p.stem().string()).second)
            throw Error(p.string(), 0,
                        "another image has the same name or stem (their masks would be one "
                        "file)");
        images_.push_back(std::move(im));
    }
}

const LabelImage* LabelStore::find(std::string_view name) const {
    if (!is_plain_file_name(name)) return nullptr;
    for (const auto& im : images_)
        if (im.name == name) return &im;
    return nullptr;
}

fs::path LabelStore::mask_path(const LabelImage& image) const {
    return out_ / "masks" / (image.path.stem().string() + ".png");
}

bool LabelStore::labelled(const LabelImage& image) const { return fs::exists(mask_path(image)); }

std::vector<std::uint8_t> LabelStore::image_png(const LabelImage& image) const {
    std::vector<std::uint8_t> png;
    if (!cv::imencode(".png", read_color_image(image.path, image.width, image.height), png))
        throw Error(image.path.string(), 0, "cannot encode as PNG");
    return png;
}

std::optional<std::vector<std::uint8_t>> LabelStore::mask_bytes(const LabelImage& image) const {
    if (!labelled(image)) return std::nullopt;
    const cv::Mat m = mask_to_mat(read_mask(mask_path(image)));
    if (m.cols != image.width || m.rows != image.height) return std::nullopt;
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(m.total()));
    for (int r = 0; r < m.rows; ++r)
        std::memcpy(bytes.data() + static_cast<std::size_t>(r) * m.cols, m.ptr(r),
                    static_cast<std::size_t>(m.cols));
    return bytes;
}

void LabelStore::save_mask(const LabelImage& image, std::span<const std::uint8_t> labels) const {
    const std::size_t n = static_cast<std::size_t>(image.width) * image.height;
    if (labels.size() != n)
        throw std::invalid_argument(
            "mask of " + std::to_string(labels.size()) + " bytes, expected " + std::to_string(n) +
            " (" + std::to_string(image.width) + "x" + std::to_string(image.height) + ")");
    cv::Mat m(image.height, image.width, CV_8UC1);
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint8_t v = labels[i];
        if (v != 0 && v != 128 && v != 255)
            throw std::invalid_argument("label " + std::to_string(v) + " at pixel " +
                                        std::to_string(i) + " (must be 0, 128 or 255)");
        m.data[i] = v;
    }
    write_mask(mask_path(image), mat_to_mask(m));
}

}  // namespace monoscan::io

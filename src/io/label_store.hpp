#pragma once
// The files of a labelling run (`monoscan label`): the images being labelled and their
// masks in `<out>/masks/<image stem>.png` (255 floor, 0 obstacle, 128 unknown; io/images.hpp),
// each written atomically so that a save cut off half-way leaves the previous mask whole.
// Images are named by their file name only: a name that is not one of the images being labelled
// (a path, "../x") finds nothing, so no request reaches a file outside the images being labelled.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace monoscan::io {

struct LabelImage {
    std::string name;            ///< file name, unique among the images
    std::filesystem::path path;  ///< where it is read from
    int width = 0, height = 0;   ///< pixels
};

/// True for a plain file name: not empty, no '/', '\\' or NUL, not "." or "..".
bool is_plain_file_name(std::string_view name);

class LabelStore {
  public:
    /// Reads each image's size. Throws monoscan::Error naming the file when one cannot be read,
    /// two share a file name or a stem (their masks would collide), or the list is empty.
    LabelStore(const std::vector<std::filesystem::path>& images, std::filesystem::path out);

    const std::vector<LabelImage>& images() const { return images_; }
    /// The image of that file name, or nullptr (also for any name that is not plain).
    const LabelImage* find(std::string_view name) const;
    std::filesystem::path mask_path(const LabelImage& image) const;
    bool labelled(const LabelImage& image) const;

    /// The image as PNG bytes (any format OpenCV reads is served as PNG to the browser).
    std::vector<std::uint8_t> image_png(const LabelImage& image) const;
    /// The saved mask as one byte per pixel, row-major, or nullopt when there is none (or it
    /// has another size).
    std::optional<std::vector<std::uint8_t>> mask_bytes(const LabelImage& image) const;
    /// Writes the mask atomically. Throws std::invalid_argument when `labels` is not
    /// width x height bytes or holds a value other than 0, 128 and 255.
    void save_mask(const LabelImage& image, std::span<const std::uint8_t> labels) const;

  private:
    std::vector<LabelImage> images_;
    std::filesystem::path out_;
};

}  // namespace monoscan::io

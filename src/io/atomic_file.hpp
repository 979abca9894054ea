#pragma once
// Atomic writes: data goes to a temporary file in the target's folder and is renamed over the
// target only when complete, so an interrupted run never leaves a half-written file.

#include <filesystem>
#include <functional>
#include <string_view>
#include <utility>
#include <vector>

namespace cv {
class Mat;
}

namespace monoscan::io {

/// Writes `contents` to `path` atomically. Creates missing parent folders. Throws
/// monoscan::Error naming the file on failure.
void write_file_atomic(const std::filesystem::path& path, std::string_view contents);

/// Calls `write(tmp_path)` to produce the file under a temporary name in the same folder, then
/// renames it to `path`. The temporary file keeps `path`'s extension (OpenCV picks the codec
/// from it). On an exception the temporary file is removed and the exception re-thrown.
void write_atomic_with(const std::filesystem::path& path,
                       const std::function<void(const std::filesystem::path& tmp)>& write);

/// cv::imwrite through write_atomic_with; throws monoscan::Error when encoding fails.
void write_image_atomic(const std::filesystem::path& path, const cv::Mat& image);

/// Several files that belong together (a map's .pgm, .yaml and .png): each is written under a
/// temporary name by add(), and commit() renames them all in the order added, so a run that
/// fails or is killed while writing leaves every target as it was. The destructor removes the
/// temporary files of a set that was not committed.
class AtomicFileSet {
  public:
    AtomicFileSet() = default;
    ~AtomicFileSet();
    AtomicFileSet(const AtomicFileSet&) = delete;
    AtomicFileSet& operator=(const AtomicFileSet&) = delete;

    void add(const std::filesystem::path& path,
             const std::function<void(const std::filesystem::path& tmp)>& write);
    void add_text(const std::filesystem::path& path, std::string_view contents);
    void add_image(const std::filesystem::path& path, const cv::Mat& image);
    /// Renames every temporary file onto its target (monoscan::Error naming a file that fails).
    void commit();

  private:
    std::vector<std::pair<std::filesystem::path, std::filesystem::path>> files_;  // tmp, path
    bool committed_ = false;
};

}  // namespace monoscan::io

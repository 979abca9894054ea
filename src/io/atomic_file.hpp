#pragma once
// Atomic writes: data goes to a temporary file in the target's folder and is renamed over the
// target only when complete, so an interrupted run never leaves a half-written file.

#include <filesystem>
#include <functional>
#include <string_view>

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

}  // namespace monoscan::io

#pragma once
// KITTI calibration files ("key: v1 v2 ..." lines, e.g. the road benchmark's calib/*.txt).

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace monoscan::io {

/// The `count` finite numbers of the first line whose key is `key`. Throws monoscan::Error
/// naming the file and line when the row has another count or a value that is not a finite
/// number, and naming the file when no line has the key.
std::vector<double> read_kitti_calib_row(const std::filesystem::path& path, const std::string& key,
                                         std::size_t count);

}  // namespace monoscan::io

#pragma once
// Point clouds as PLY files: the simulator's tilting-laser sweeps (docs/sim.md: binary
// little-endian, `element vertex N` with `float x, y, z`, robot frame, metres). ASCII PLY with
// the same three properties is read too.

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace monoscan::io {

/// Reads the x, y, z of every vertex. Throws monoscan::Error naming the file (and the header
/// line) when it is missing, not a PLY, has other vertex properties than float x, y, z, is
/// truncated, or holds a non-finite coordinate.
std::vector<Eigen::Vector3f> read_ply_points(const std::filesystem::path& path);

/// Writes points as binary little-endian PLY (float x, y, z), atomically; a non-empty
/// `comment` (one line) goes into the header as a `comment` line.
void write_ply_points(const std::filesystem::path& path, const std::vector<Eigen::Vector3f>& points,
                      const std::string& comment = "");

}  // namespace monoscan::io

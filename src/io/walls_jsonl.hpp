#pragma once
// walls.jsonl, written beside scans.jsonl by `monoscan flood`: one JSON object per frame,
//   {"frame": 12, "status": "ok", "unknown_beams": 0,
//    "segments": [[ax, ay, bx, by, points], ...]}
// with the flood fill's status (segment::flood_status_name: ok, leak, no_edges,
// no_floor_in_front, blind), the beams it flagged NaN, and the frame's wall segments in the
// robot frame (metres; docs/flood.md).

#include <filesystem>
#include <string>
#include <vector>

#include "segment/wall_segments.hpp"

namespace monoscan::io {

struct WallRecord {
    int frame = 0;
    std::string status = "ok";
    int unknown_beams = 0;
    std::vector<segment::WallSegment> segments;
};

void write_walls_jsonl(const std::filesystem::path& path, const std::vector<WallRecord>& walls);
/// Throws monoscan::Error naming the file and line on bad content.
std::vector<WallRecord> read_walls_jsonl(const std::filesystem::path& path);

}  // namespace monoscan::io

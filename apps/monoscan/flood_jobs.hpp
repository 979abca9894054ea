#pragma once
// The work of `monoscan flood` (cmd_flood.cpp parses its arguments), which `monoscan scan
// --method flood` runs too (scan_dispatch.cpp).

#include <filesystem>
#include <string>

#include "segment/flood_fill_floor.hpp"
#include "segment/wall_segments.hpp"

namespace monoscan::cli {

struct FloodOptions {
    std::filesystem::path dataset, out;
    std::string frames;
    std::string columns = "all";
    double cell_m = 0.05;
    double fill_range = segment::FloodFillConfig{}.fill_range;
    double fill_factor = segment::FloodFillConfig{}.fill_range_factor;
    int blur_px = segment::FloodFillConfig{}.blur_px;
    double min_wall_m = segment::WallConfig{}.min_length_m;
    bool pictures = false;
};

/// Scans the dataset's frames with the flood-fill floor and writes scans.jsonl, scans.carmen
/// and walls.jsonl into o.out. Throws monoscan::Error for bad input, UsageError for bad options.
void run_flood(const FloodOptions& o, bool quiet);

}  // namespace monoscan::cli

#pragma once
// World files (docs/worlds.md): YAML -> sim::World. Built-in worlds (worlds/*.yaml, embedded in
// the sim library) load by name. Every error names the file, the line and the item, e.g.
// "lab.yaml:42: boxes[3]: unknown material 'oak'".

#include <filesystem>
#include <string>
#include <string_view>

#include "sim/world.hpp"

namespace monoscan::io {

/// Parses world YAML; `source` names the file in error messages. Throws monoscan::Error on
/// malformed YAML, unknown keys or materials, bad numbers and on any sim::find_world_problem().
sim::World parse_world(std::string_view yaml, const std::string& source);

/// Reads and parses a world file.
sim::World read_world_file(const std::filesystem::path& path);

/// A built-in world by name ("lab", "corridors", "hall", "playpen"), or else a file path.
/// Throws monoscan::Error naming the world when it is neither.
sim::World load_world(const std::string& name_or_path);

}  // namespace monoscan::io

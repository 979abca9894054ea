#pragma once
// The worlds that ship with monoscan (worlds/*.yaml, embedded at build time): lab, corridors,
// hall, playpen. The text is YAML; io::load_world() parses it.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace monoscan::sim {

/// The YAML text of the built-in world `name`, or nullopt.
std::optional<std::string_view> builtin_world_yaml(std::string_view name);
/// Names of the built-in worlds, sorted.
std::vector<std::string> builtin_world_names();

namespace detail {
struct BuiltinWorld {
    const char* name;
    const char* yaml;
};
extern const BuiltinWorld kBuiltinWorlds[];  ///< terminated by {nullptr, nullptr}
}  // namespace detail

}  // namespace monoscan::sim

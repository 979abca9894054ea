#include "sim/builtin_worlds.hpp"

namespace monoscan::sim {

std::optional<std::string_view> builtin_world_yaml(std::string_view name) {
    for (const detail::BuiltinWorld* w = detail::kBuiltinWorlds; w->name != nullptr; ++w)
        if (name == w->name) return std::string_view(w->yaml);
    return std::nullopt;
}

std::vector<std::string> builtin_world_names() {
    std::vector<std::string> names;
    for (const detail::BuiltinWorld* w = detail::kBuiltinWorlds; w->name != nullptr; ++w)
        names.emplace_back(w->name);
    return names;
}

}  // namespace monoscan::sim

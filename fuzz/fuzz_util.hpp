#pragma once
// What every fuzz target needs: the input written to a file (the readers take paths), in a
// folder of this process, and the rule that bad input may only be refused with monoscan::Error
// or std::invalid_argument (what main() prints as one line). Anything else (a crash, a
// sanitizer report, another exception, a leak) is a finding.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/error.hpp"

namespace monoscan::fuzz {

/// This process's scratch folder (created on first use).
inline const std::filesystem::path& scratch() {
    static const std::filesystem::path dir = [] {
        auto d =
            std::filesystem::temp_directory_path() / ("monoscan-fuzz-" + std::to_string(getpid()));
        std::filesystem::create_directories(d);
        return d;
    }();
    return dir;
}

/// Writes `bytes` to scratch() / name and returns the path.
inline std::filesystem::path write_input(const std::string& name, std::string_view bytes) {
    const auto path = scratch() / name;
    std::filesystem::create_directories(path.parent_path());
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return path;
}

/// The input split at the first line "---8<---" into (before, after); no marker: (all, "").
inline std::pair<std::string_view, std::string_view> split_input(const std::uint8_t* data,
                                                                 std::size_t size) {
    const std::string_view all(reinterpret_cast<const char*>(data), size);
    constexpr std::string_view kMarker = "\n---8<---\n";
    const std::size_t at = all.find(kMarker);
    if (at == std::string_view::npos) return {all, {}};
    return {all.substr(0, at + 1), all.substr(at + kMarker.size())};
}

/// Runs `read`; a refusal the CLI prints as one line is fine, everything else propagates.
template <class F>
void refuse_or_accept(F&& read) {
    try {
        read();
    } catch (const monoscan::Error&) {
    } catch (const std::invalid_argument&) {
    }
}

}  // namespace monoscan::fuzz

#include "importers.hpp"

#include <glob.h>

#include <algorithm>

#include "core/error.hpp"

namespace monoscan::cli {
namespace fs = std::filesystem;

std::vector<fs::path> expand_glob(const std::string& pattern) {
    glob_t g{};
    const int rc = ::glob(pattern.c_str(), 0, nullptr, &g);
    std::vector<fs::path> out;
    if (rc == 0)
        for (std::size_t i = 0; i < g.gl_pathc; ++i) out.emplace_back(g.gl_pathv[i]);
    globfree(&g);
    if (out.empty()) throw Error(pattern, 0, "no file matches");
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace monoscan::cli

#include "io/kitti_calib.hpp"

#include <string_view>

#include "core/error.hpp"
#include "io/text.hpp"

namespace monoscan::io {

std::vector<double> read_kitti_calib_row(const std::filesystem::path& path, const std::string& key,
                                         std::size_t count) {
    LineReader reader(path);
    std::string line;
    while (reader.next(line)) {
        const auto colon = line.find(':');
        if (colon == std::string::npos || trim(std::string_view(line).substr(0, colon)) != key)
            continue;
        const auto fields = split_whitespace(std::string_view(line).substr(colon + 1));
        if (fields.size() != count)
            throw Error(path.string(), reader.line_number(),
                        key + ": expected " + std::to_string(count) + " numbers, got " +
                            std::to_string(fields.size()));
        std::vector<double> v;
        for (const auto f : fields)
            v.push_back(parse_finite(f, path.string(), reader.line_number(), key));
        return v;
    }
    throw Error(path.string(), 0, "no '" + key + "' line");
}

}  // namespace monoscan::io
